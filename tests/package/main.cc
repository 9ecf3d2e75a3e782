// Loads a problem through the installed touchdown::sim and prints the rotor mass; checks that
// touchdown::optimize links (the content hash of the empty string is SHA-1's known value).
#include <cstdio>

#include "touchdown/optimize/evaluator.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const auto model = touchdown::sim::AssembleModel(touchdown::sim::LoadProblem(argv[1]));
  std::printf("mass %.3f kg, %d nodes\n", model->rotor.mass, model->n_nodes);
  const bool hash_ok =
      touchdown::optimize::ContentHash("") == "da39a3ee5e6b4b0d3255bfef95601890afd80709";
  return model->n_nodes > 0 && hash_ok ? 0 : 1;
}
