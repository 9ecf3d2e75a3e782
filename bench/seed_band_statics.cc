// Where the seed ring's whip band should lie (docs/study-seed.md, test 3b): the linear statics
// of the rotor lying in its radial backup bearings (contact in series with the housing, both
// BBs in contact) under gravity, with and without the tilt of the ABB node held at zero.
//   seed_band_statics PROBLEM [R_ABB ...]
// prints the BB reactions, the free tilt at the ABB node, the moment M_0 that holds it at zero,
// the edge F_edge = M_0 / R_ABB above which the seed ring's moment F_N R straightens the thrust
// end (its lateral friction then loses the static tilt that points it), and the onset
// F_on = mu_BB N_BB1 / mu_ABB at which the ring's lateral friction mu_ABB F_N equals the
// friction capacity of BB1.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/rotor_statics.h"

namespace {

double Series(double a, double b) { return a > 0 && b > 0 ? 1 / (1 / a + 1 / b) : (a > 0 ? a : b); }

int Run(int argc, char** argv) {
  using namespace touchdown::sim;
  if (argc < 2) {
    std::fprintf(stderr, "usage: seed_band_statics PROBLEM [R_ABB ...]\n");
    return 2;
  }
  const ProblemSpec spec = LoadProblem(argv[1]);
  if (spec.backup_bearings.size() < 2 || spec.axial_backup_bearings.empty()) {
    std::fprintf(stderr, "%s: needs two radial backup bearings and an axial one\n", argv[1]);
    return 2;
  }
  const auto rotor = AssembleRotor(spec);
  std::vector<StaticSpring> springs;
  for (const BackupBearingSpec& bb : spec.backup_bearings)
    springs.push_back({rotor->NodeAt(bb.at), Series(bb.contact.stiffness, bb.housing.stiffness)});
  const AxialBackupBearingSpec& abb = spec.axial_backup_bearings[0];
  const int abb_node = rotor->NodeAt(abb.at);
  const Eigen::Vector2d g(spec.loads.gravity[0], spec.loads.gravity[1]);
  const RotorStaticsResult free = SolveRotorStatics(*rotor, springs, {}, g);
  const RotorStaticsResult held = SolveRotorStatics(*rotor, springs, {abb_node}, g);
  const double weight = rotor->mass.mass * g.norm();
  std::printf("rotor weight %.1f N; BB springs (contact in series with housing)", weight);
  for (const StaticSpring& s : springs) std::printf(" %.4g", s.stiffness);
  std::printf(" N/m\n");
  for (std::size_t b = 0; b < springs.size(); ++b)
    std::printf("%s at %.3f m: reaction %.1f N free, %.1f N with the ABB tilt held\n",
                spec.backup_bearings[b].name.c_str(), spec.backup_bearings[b].at,
                free.reaction[b].norm(), held.reaction[b].norm());
  const double tilt = std::hypot(free.q(4 * abb_node + 2), free.q(4 * abb_node + 3));
  const double m0 = held.holding[0].norm();
  std::printf("%s at %.3f m: free tilt %.4g rad; holding moment M_0 %.1f N m\n", abb.name.c_str(),
              abb.at, tilt, m0);
  const double n1 = free.reaction[0].norm();
  const double mu_bb = spec.backup_bearings[0].friction;
  std::printf("onset F_on = mu_BB N_BB1 / mu_ABB = %.3g * %.1f / %.3g = %.0f N\n", mu_bb, n1,
              abb.friction, mu_bb * n1 / abb.friction);
  std::vector<double> radii;
  for (int i = 2; i < argc; ++i) radii.push_back(std::atof(argv[i]));
  if (radii.empty()) radii.push_back(abb.radius);
  for (double r : radii) std::printf("R_ABB %.3f m: edge F_edge = M_0 / R = %.0f N\n", r, m0 / r);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seed_band_statics: %s\n", e.what());
    return 1;
  }
}
