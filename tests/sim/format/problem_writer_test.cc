#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/problem_schema.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using ::touchdown::testing::SourcePath;

// Every form of every key: geometry disk, Rayleigh damping, max_frequency reduction, both AMB
// models, rolling bearing with housing, Hertz contact, padded and distributed-ring ABBs,
// axial force table, named drop list, metrics list.
constexpr const char* kEveryForm = R"(name: "every form: 'quoted' \"name\""
rotor:
  material: {E: 200e9, G: 80e9, rho: 7800}
  shaft:
    - {length: 0.5, od: 0.1, id: 0.02, elements: 2}
    - {length: 1.0, od: 0.2, elements: 4, material: {rho: 2700}}
    - {length: 0.5, od: 0.1}
  disks:
    D1: {at: 0.5, mass: 30.0, Ip: 0.3, Id: 0.2}
    D2: {at: 1.5, od: 0.4, id: 0.2, width: 0.1, material: {rho: 8000}}
  damping: {rayleigh: {alpha: 1.5, beta: 2e-5}}
  reduction: {max_frequency: 5000, static_correction: false, split_planes: false}
  shear_factor: 0.9
supports:
  S1: {at: 0.0, kxx: 1e6, kxy: -1e3, kyx: 2e3, kyy: 2e6, cxx: 10, cxy: 1, cyx: 2, cyy: 20}
magnetic_bearings:
  AMB1: {type: radial, at: 0.5, stiffness: 2e7, damping: 2e4}
  AMB2: {type: radial, at: 1.5, ki: 300, ks: -6e5, gap: 0.6e-3,
         pid: {kp: 2e4, ki: 1e5, kd: 20, tf: 5e-5}, current_max: 8}
  AAMB: {type: axial, at: 0.1, stiffness: 5e7}
backup_bearings:
  BB1: {type: sliding, at: 0.25, clearance: 0.25e-3, journal_radius: 0.05,
        contact: {law: linear, stiffness: 2e8, damping: 2e3}, friction: 0.15,
        friction_velocity: 2e-3, housing: {mass: 20, stiffness: 5e8, damping: 2e4}}
  BB2: {type: rolling, at: 1.75, clearance: 0.3e-3, journal_radius: 0.05,
        contact: {law: hertz, stiffness: 1e10}, friction: 0.1,
        inner_race: {inertia: 0.02, drag_torque: 0.1}}
axial_backup_bearings:
  ABB: {at: 0.25, side: -z, radius: 0.12, airgap: 0.3e-3, stiffness: 2e8, damping: 5e3,
        friction: 0.1, friction_velocity: 5e-3, pads: 6}
  ABB2: {at: 1.75, side: both, radius: 0.1, airgap: 0.3e-3, stiffness: 2e8, friction: 0.1,
         ring_model: distributed, ring_points: 12}
loads:
  gravity: [0, -9.81, 0.1]
  axial_force: {table: [[0, 1000], [0.1, 5000], [0.5, 8000]]}
  unbalance: {U1: {at: 1.0, amount: 1e-3, phase_deg: 90}, U2: {at: 2.0, amount: 2e-3}}
speed_rpm: 6000.5
drop: {time: 0.02, fail: [AMB1, AAMB], decay: 0.002, drive: hold}
simulation: {duration: 0.5, sample_rate: 20000, rtol: 1e-8, atol: 1e-11, max_step: 1e-5,
             min_step: 1e-13, max_steps: 5e6, max_penetration: 0.5, max_abb_tilt: 0.8,
             rate_tolerance: uniform, output_digits: 7}
metrics: {window: all, bearings: [BB2]}
)";

constexpr const char* kSmallest = R"(rotor:
  shaft:
    - {length: 1.0, od: 0.05}
)";

ProblemSpec Reload(const ProblemSpec& spec) {
  return LoadProblemFromString(WriteProblemYaml(spec), "written.yaml");
}

TEST(ProblemWriter, EveryFormReloadsEqual) {
  const ProblemSpec p = LoadProblemFromString(kEveryForm, "every.yaml");
  const std::string yaml = WriteProblemYaml(p);
  SCOPED_TRACE(yaml);
  const ProblemSpec q = LoadProblemFromString(yaml, "written.yaml");
  EXPECT_TRUE(q == p);
  EXPECT_EQ(q.name, "every form: 'quoted' \"name\"");
  // Writing is a fixed point: the written text of the reloaded spec is the same text.
  EXPECT_EQ(WriteProblemYaml(q), yaml);
  // The disk given by geometry is written by its mass properties, the section material that
  // differs from the rotor's is kept.
  EXPECT_THAT(yaml, ::testing::HasSubstr("D2: {at: 1.5, mass:"));
  EXPECT_THAT(yaml, ::testing::HasSubstr("rho: 2700"));
}

TEST(ProblemWriter, SmallestProblemAndDefaultsReloadEqual) {
  const ProblemSpec p = LoadProblemFromString(kSmallest, "small.yaml");
  EXPECT_TRUE(Reload(p) == p);
  ProblemSpec full = p;
  full.rotor.reduction.kind = ReductionSpec::Kind::kFull;
  full.drop.fail_all = false;
  full.drop.fail.clear();
  full.name = "yes";  // a YAML 1.1 boolean spelling: must stay a string
  EXPECT_TRUE(Reload(full) == full);
}

TEST(ProblemWriter, NumbersRoundTripExactly) {
  ProblemSpec p = LoadProblemFromString(kSmallest, "small.yaml");
  // Diameters within their physical limit [1e-5, 10] m; the extremes of the double range on
  // a key with no limit of its own (|F| <= 1e20 N): a subnormal and 1e18.
  for (double v : {0.1, 1.0 / 3.0, 2.0 / 7.0 * 1e-4, 1.23456789123456789, 0.30000000000000004,
                   9.999999999999998}) {
    SetNumber(&p, "rotor.shaft[0].od", v);
    EXPECT_EQ(Reload(p).rotor.shaft[0].od, v);
  }
  for (double v : {5e-324 * 1e10, -1.7976931348623157e308 / 1e290, 123456789.123456789}) {
    SetNumber(&p, "loads.axial_force", v);
    EXPECT_EQ(Reload(p).loads.axial_force, v);
  }
}

/// The problems shipped in problems/ (study files name a `problem:` and are skipped).
std::vector<std::string> ShippedProblems() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath("problems"))) {
    if (entry.path().extension() != ".yaml") continue;
    const YAML::Node node = YAML::LoadFile(entry.path().string());
    if (node.IsMap() && node["rotor"]) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ProblemWriter, EveryShippedProblemReloadsEqual) {
  const std::vector<std::string> files = ShippedProblems();
  ASSERT_GE(files.size(), 3u);
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    const ProblemSpec p = LoadProblem(file);
    EXPECT_TRUE(Reload(p) == p);
  }
}

TEST(ProblemWriter, RandomVariationsOfShippedProblemsReloadEqual) {
  // For each problem, 40 variants with 1 to 4 numeric keys scaled by a random factor in
  // [0.5, 2] (integers: +-1); variants that fail validation are skipped, the rest must reload
  // to an equal spec.
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> factor(0.5, 2.0);
  int checked = 0;
  for (const auto& file : ShippedProblems()) {
    const ProblemSpec base = LoadProblem(file);
    const std::vector<std::string> paths = NumericPaths(base);
    std::uniform_int_distribution<std::size_t> pick(0, paths.size() - 1);
    for (int variant = 0; variant < 40; ++variant) {
      ProblemSpec p = base;
      const int changes = 1 + variant % 4;
      std::string what;
      try {
        for (int c = 0; c < changes; ++c) {
          const std::string& path = paths[pick(rng)];
          const double v = GetNumber(p, path);
          const bool integer = DescribeField(p, path).type == FieldType::kInteger;
          const double changed =
              integer ? v + (rng() % 2 ? 1 : -1) : (v == 0 ? 0.5 : v) * factor(rng);
          SetNumber(&p, path, changed);
          what += path + "=" + GetText(p, path) + " ";
        }
        ValidateProblem(p);
      } catch (const InputError&) {
        continue;
      }
      SCOPED_TRACE(file + ": " + what);
      EXPECT_TRUE(Reload(p) == p);
      ++checked;
    }
  }
  EXPECT_GE(checked, 60);
}

}  // namespace
}  // namespace touchdown::sim
