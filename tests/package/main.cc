// Loads a problem through the installed touchdown::sim and prints the rotor mass.
#include <cstdio>

#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const auto model = touchdown::sim::AssembleModel(touchdown::sim::LoadProblem(argv[1]));
  std::printf("mass %.3f kg, %d nodes\n", model->rotor.mass, model->n_nodes);
  return model->n_nodes > 0 ? 0 : 1;
}
