// Where the seed ring's whip band should lie (docs/study-seed.md, test 3b).
//   seed_band_analysis PROBLEM [--set PATH=VALUE ...] [--forces FROM TO STEP] [--radii R ...]
// 1. Quasi-static: the linear statics of the rotor lying in its radial backup bearings (contact
//    in series with the housing, both BBs in contact) under gravity, with and without the tilt
//    of the ABB node held at zero: the BB reactions, the free tilt, the moment M_0 that holds it,
//    the holding moment per newton of lateral force there (h_F), and the force
//    F_edge = M_0 / R where the seed ring's moment F_N R straightens the thrust end.
// 2. With --forces: for each axial force, the dropped equilibrium (no unbalance) and the
//    eigenvalue of largest real part of the linearised post-drop equations
//    (touchdown/sim/dropped_stability.h): growth rate, frequency, ABB tilt, BB forces.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "touchdown/sim/dropped_stability.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/rotor_statics.h"

namespace {

double Series(double a, double b) { return a > 0 && b > 0 ? 1 / (1 / a + 1 / b) : (a > 0 ? a : b); }

int Run(int argc, char** argv) {
  using namespace touchdown;
  using namespace touchdown::sim;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: seed_band_analysis PROBLEM [--set PATH=VALUE ...] [--forces FROM TO STEP]"
                 " [--radii R ...]\n");
    return 2;
  }
  std::vector<Override> overrides;
  std::vector<double> radii, forces;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc) {
      overrides.push_back(ParseOverride(argv[++i]));
    } else if (a == "--forces" && i + 3 < argc) {
      const double from = std::atof(argv[i + 1]), to = std::atof(argv[i + 2]),
                   step = std::atof(argv[i + 3]);
      i += 3;
      for (double f = from; f <= to + 1e-9 * std::abs(to); f += step) forces.push_back(f);
    } else if (a == "--radii") {
      while (i + 1 < argc && argv[i + 1][0] != '-') radii.push_back(std::atof(argv[++i]));
    } else {
      std::fprintf(stderr, "seed_band_analysis: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  const ProblemSpec spec = LoadProblem(argv[1], overrides);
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
  // Holding moment per newton of lateral force at the ABB node (the ring's friction), tilt held.
  const RotorStaticsResult unit =
      SolveRotorStatics(*rotor, springs, {abb_node}, {0, 0}, {{abb_node, {1, 0}}});
  const double h_f = unit.holding[0].norm();
  std::printf("holding moment per N of lateral force at %s: h_F = %.4f m\n", abb.name.c_str(), h_f);
  if (radii.empty()) radii.push_back(abb.radius);
  for (double r : radii) std::printf("R_ABB %.3f m: edge F_edge = M_0 / R = %.0f N\n", r, m0 / r);
  if (forces.empty()) return 0;
  std::printf("\nF_ax (N), growth (1/s), frequency (Hz), ABB tilt (rad), BB1 / BB2 force (N)\n");
  std::vector<double> previous;
  for (double force : forces) {
    std::vector<Override> o = overrides;
    o.push_back(ParseOverride("loads.axial_force=" + std::to_string(force)));
    ProblemSpec s = LoadProblem(argv[1], o);
    for (UnbalanceSpec& u : s.loads.unbalance) u.amount = 0;
    const auto model = AssembleModel(s, rotor);
    DroppedStabilityOptions options;
    options.initial_state = previous;  // continuation from the last equilibrium found,
    if (!previous.empty()) options.first_pseudo_step = 1e3;  // by Newton steps
    const DroppedStabilitySummary d = AnalyzeDroppedStability(*model, options);
    if (d.converged) previous = d.state;
    if (!d.converged) {
      std::printf("%8.0f  %s\n", force, d.termination.c_str());
      continue;
    }
    std::printf("%8.0f  %10.4g  %8.3f  %10.4g  %9.1f %9.1f\n", force, d.least_stable.real(),
                std::abs(d.least_stable.imag()) / (2 * M_PI), d.abb_tilt.at(0), d.bb_force.at(0),
                d.bb_force.at(1));
  }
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
