#include "touchdown/sim/problem_loader.h"

#include "touchdown/sim/problem_schema.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <yaml-cpp/yaml.h>

#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using ::touchdown::testing::IsNear;
using ::touchdown::testing::SourcePath;

// Every key of docs/problem-format.md with a non-default value.
constexpr const char* kFullProblem = R"(name: full-test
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
  BB1: {type: sliding, at: 0.2, clearance: 0.25e-3, journal_radius: 0.05,
        contact: {law: linear, stiffness: 2e8, damping: 2e3}, friction: 0.15,
        friction_velocity: 2e-3, housing: {mass: 20, stiffness: 5e8, damping: 2e4}}
  BB2: {type: rolling, at: 1.8, clearance: 0.3e-3, journal_radius: 0.05,
        contact: {law: hertz, stiffness: 1e10}, friction: 0.1,
        inner_race: {inertia: 0.02, drag_torque: 0.1}}
axial_backup_bearings:
  ABB: {at: 0.1, side: -z, radius: 0.12, airgap: 0.3e-3, stiffness: 2e8, damping: 5e3,
        friction: 0.1, friction_velocity: 5e-3, pads: 6}
loads:
  gravity: [0, -9.81, 0]
  axial_force: {table: [[0, 1000], [0.1, 5000], [0.5, 8000]]}
  unbalance: {U1: {at: 1.0, amount: 1e-3, phase_deg: 90}, U2: {at: 2.0, amount: 2e-3}}
speed_rpm: 6000
drop: {time: 0.02, fail: [AMB1, AAMB], decay: 0.002, drive: hold}
simulation: {duration: 0.5, sample_rate: 20000, rtol: 1e-8, atol: 1e-11, max_step: 1e-5,
             min_step: 1e-13, max_steps: 5e6, max_penetration: 0.5, max_abb_tilt: 0.8,
             rate_tolerance: uniform}
metrics: {window: all, bearings: [BB2]}
)";

// The smallest valid problem: only the rotor.
constexpr const char* kMinimal = R"(rotor:
  shaft:
    - {length: 1.0, od: 0.05}
)";

// A valid problem to break with overrides.
constexpr const char* kBase = R"(rotor:
  shaft:
    - {length: 1.0, od: 0.1, elements: 4}
  disks:
    D1: {at: 0.5, mass: 10, Ip: 0.1, Id: 0.05}
  damping: {modal_ratio: 0.01}
  reduction: {modes: 10}
supports:
  S1: {at: 0.0, kxx: 1e6, kyy: 1e6}
magnetic_bearings:
  AMB1: {type: radial, at: 0.25, stiffness: 1e7, damping: 1e4}
  AMB2: {type: radial, at: 0.75, ki: 100, ks: -1e5, pid: {kp: 1e4}}
backup_bearings:
  BB1: {at: 0.0, clearance: 0.2e-3, journal_radius: 0.05,
        contact: {stiffness: 1e8}, friction: 0.1}
  BB2: {type: rolling, at: 1.0, clearance: 0.2e-3, journal_radius: 0.05,
        contact: {stiffness: 1e8}, friction: 0.1, inner_race: {inertia: 0.01}}
axial_backup_bearings:
  ABB: {at: 0.0, radius: 0.05, airgap: 0.3e-3, stiffness: 1e8, friction: 0.1}
loads:
  gravity: [0, -9.81, 0]
  axial_force: 100
  unbalance: {U1: {at: 0.5, amount: 1e-4}}
speed_rpm: 3000
drop: {time: 0.01, fail: [AMB1], decay: 0.0, drive: off}
simulation: {duration: 0.1, sample_rate: 10000, rtol: 1e-6, atol: 1e-9}
metrics: {window: 0.01, bearings: [BB1]}
)";

ProblemSpec Load(const std::string& yaml, const std::vector<Override>& overrides = {}) {
  return LoadProblemFromString(yaml, "p.yaml", overrides);
}

ProblemSpec LoadBaseWith(const std::string& path, const std::string& value) {
  return Load(kBase, {{path, value}});
}

TEST(ProblemLoaderGood, FullProblemFillsEveryField) {
  const ProblemSpec p = Load(kFullProblem);
  EXPECT_EQ(p.name, "full-test");
  EXPECT_EQ(p.source_file, "");

  const RotorSpec& r = p.rotor;
  EXPECT_EQ(r.material.E, 200e9);
  EXPECT_EQ(r.material.G, 80e9);
  EXPECT_EQ(r.material.rho, 7800);
  ASSERT_EQ(r.shaft.size(), 3u);
  EXPECT_EQ(r.shaft[0].length, 0.5);
  EXPECT_EQ(r.shaft[0].od, 0.1);
  EXPECT_EQ(r.shaft[0].id, 0.02);
  EXPECT_EQ(r.shaft[0].elements, 2);
  EXPECT_EQ(r.shaft[0].material.rho, 7800);
  EXPECT_EQ(r.shaft[0].where.ToString(), "p.yaml:5:7");
  EXPECT_EQ(r.shaft[1].material.rho, 2700);  // own material, E and G inherited
  EXPECT_EQ(r.shaft[1].material.E, 200e9);
  EXPECT_EQ(r.shaft[1].material.G, 80e9);
  EXPECT_EQ(r.shaft[2].id, 0.0);
  EXPECT_EQ(r.shaft[2].elements, 1);

  ASSERT_EQ(r.disks.size(), 2u);
  EXPECT_EQ(r.disks[0].name, "D1");
  EXPECT_EQ(r.disks[0].at, 0.5);
  EXPECT_EQ(r.disks[0].mass, 30.0);
  EXPECT_EQ(r.disks[0].Ip, 0.3);
  EXPECT_EQ(r.disks[0].Id, 0.2);
  EXPECT_EQ(r.disks[0].where.ToString(), "p.yaml:9:5");
  EXPECT_EQ(r.disks[1].name, "D2");
  const double m2 = 8000 * std::numbers::pi / 4 * (0.16 - 0.04) * 0.1;
  EXPECT_TRUE(IsNear(r.disks[1].mass, m2, 1e-14));
  EXPECT_TRUE(IsNear(r.disks[1].Ip, m2 / 8 * 0.2, 1e-14));
  EXPECT_TRUE(IsNear(r.disks[1].Id, m2 / 16 * 0.2 + m2 * 0.01 / 12, 1e-14));

  EXPECT_EQ(r.damping.kind, DampingSpec::Kind::kRayleigh);
  EXPECT_EQ(r.damping.alpha, 1.5);
  EXPECT_EQ(r.damping.beta, 2e-5);
  EXPECT_EQ(r.reduction.kind, ReductionSpec::Kind::kMaxFrequency);
  EXPECT_EQ(r.reduction.max_frequency, 5000);
  EXPECT_FALSE(r.reduction.static_correction);
  EXPECT_FALSE(r.reduction.split_planes);
  EXPECT_EQ(r.shear_factor, 0.9);

  ASSERT_EQ(p.supports.size(), 1u);
  const SupportSpec& s = p.supports[0];
  EXPECT_EQ(s.name, "S1");
  EXPECT_EQ(s.at, 0.0);
  EXPECT_EQ(s.kxx, 1e6);
  EXPECT_EQ(s.kxy, -1e3);
  EXPECT_EQ(s.kyx, 2e3);
  EXPECT_EQ(s.kyy, 2e6);
  EXPECT_EQ(s.cxx, 10);
  EXPECT_EQ(s.cxy, 1);
  EXPECT_EQ(s.cyx, 2);
  EXPECT_EQ(s.cyy, 20);

  ASSERT_EQ(p.magnetic_bearings.size(), 3u);
  const auto& a1 = p.magnetic_bearings[0];
  EXPECT_EQ(a1.name, "AMB1");
  EXPECT_EQ(a1.type, MagneticBearingSpec::Type::kRadial);
  EXPECT_EQ(a1.model, MagneticBearingSpec::Model::kEquivalent);
  EXPECT_EQ(a1.at, 0.5);
  EXPECT_EQ(a1.stiffness, 2e7);
  EXPECT_EQ(a1.damping, 2e4);
  const auto& a2 = p.magnetic_bearings[1];
  EXPECT_EQ(a2.name, "AMB2");
  EXPECT_EQ(a2.model, MagneticBearingSpec::Model::kCurrentStiffness);
  EXPECT_EQ(a2.ki, 300);
  EXPECT_EQ(a2.ks, -6e5);
  EXPECT_EQ(a2.gap, 0.6e-3);
  EXPECT_EQ(a2.pid.kp, 2e4);
  EXPECT_EQ(a2.pid.ki, 1e5);
  EXPECT_EQ(a2.pid.kd, 20);
  EXPECT_EQ(a2.pid.tf, 5e-5);
  EXPECT_EQ(a2.current_max, 8);
  const auto& a3 = p.magnetic_bearings[2];
  EXPECT_EQ(a3.name, "AAMB");
  EXPECT_EQ(a3.type, MagneticBearingSpec::Type::kAxial);
  EXPECT_EQ(a3.stiffness, 5e7);
  EXPECT_EQ(a3.damping, 0.0);

  ASSERT_EQ(p.backup_bearings.size(), 2u);
  const auto& b1 = p.backup_bearings[0];
  EXPECT_EQ(b1.name, "BB1");
  EXPECT_EQ(b1.type, BackupBearingSpec::Type::kSliding);
  EXPECT_EQ(b1.at, 0.2);
  EXPECT_EQ(b1.clearance, 0.25e-3);
  EXPECT_EQ(b1.journal_radius, 0.05);
  EXPECT_EQ(b1.contact.law, ContactSpec::Law::kLinear);
  EXPECT_EQ(b1.contact.stiffness, 2e8);
  EXPECT_EQ(b1.contact.damping, 2e3);
  EXPECT_EQ(b1.friction, 0.15);
  EXPECT_EQ(b1.friction_velocity, 2e-3);
  EXPECT_TRUE(b1.housing.present);
  EXPECT_EQ(b1.housing.mass, 20);
  EXPECT_EQ(b1.housing.stiffness, 5e8);
  EXPECT_EQ(b1.housing.damping, 2e4);
  const auto& b2 = p.backup_bearings[1];
  EXPECT_EQ(b2.type, BackupBearingSpec::Type::kRolling);
  EXPECT_EQ(b2.contact.law, ContactSpec::Law::kHertz);
  EXPECT_EQ(b2.contact.stiffness, 1e10);
  EXPECT_EQ(b2.contact.damping, 0.0);
  EXPECT_EQ(b2.friction_velocity, 1e-3);
  EXPECT_FALSE(b2.housing.present);
  EXPECT_EQ(b2.inner_race.inertia, 0.02);
  EXPECT_EQ(b2.inner_race.drag_torque, 0.1);

  ASSERT_EQ(p.axial_backup_bearings.size(), 1u);
  const auto& abb = p.axial_backup_bearings[0];
  EXPECT_EQ(abb.name, "ABB");
  EXPECT_EQ(abb.at, 0.1);
  EXPECT_EQ(abb.side, AxialBackupBearingSpec::Side::kMinus);
  EXPECT_EQ(abb.radius, 0.12);
  EXPECT_EQ(abb.airgap, 0.3e-3);
  EXPECT_EQ(abb.stiffness, 2e8);
  EXPECT_EQ(abb.damping, 5e3);
  EXPECT_EQ(abb.friction, 0.1);
  EXPECT_EQ(abb.friction_velocity, 5e-3);
  EXPECT_EQ(abb.pads, 6);

  EXPECT_EQ(p.loads.gravity, (std::array<double, 3>{0, -9.81, 0}));
  EXPECT_EQ(p.loads.axial_force, 0.0);
  ASSERT_EQ(p.loads.axial_force_table.size(), 3u);
  EXPECT_EQ(p.loads.axial_force_table[1], (std::array<double, 2>{0.1, 5000}));
  ASSERT_EQ(p.loads.unbalance.size(), 2u);
  EXPECT_EQ(p.loads.unbalance[0].name, "U1");
  EXPECT_EQ(p.loads.unbalance[0].at, 1.0);
  EXPECT_EQ(p.loads.unbalance[0].amount, 1e-3);
  EXPECT_EQ(p.loads.unbalance[0].phase_deg, 90);
  EXPECT_EQ(p.loads.unbalance[1].phase_deg, 0);

  EXPECT_EQ(p.speed_rpm, 6000);
  EXPECT_EQ(p.drop.time, 0.02);
  EXPECT_EQ(p.drop.fail, (std::vector<std::string>{"AMB1", "AAMB"}));
  EXPECT_FALSE(p.drop.fail_all);
  EXPECT_EQ(p.drop.decay, 0.002);
  EXPECT_EQ(p.drop.drive, DropSpec::Drive::kHold);

  EXPECT_EQ(p.simulation.duration, 0.5);
  EXPECT_EQ(p.simulation.sample_rate, 20000);
  EXPECT_EQ(p.simulation.rtol, 1e-8);
  EXPECT_EQ(p.simulation.atol, 1e-11);
  EXPECT_EQ(p.simulation.max_step, 1e-5);
  EXPECT_EQ(p.simulation.min_step, 1e-13);
  EXPECT_EQ(p.simulation.max_steps, 5000000);
  EXPECT_EQ(p.simulation.max_penetration, 0.5);
  EXPECT_EQ(p.simulation.max_abb_tilt, 0.8);
  EXPECT_EQ(p.simulation.rate_tolerance, SimulationSpec::RateTolerance::kUniform);

  EXPECT_EQ(p.metrics.window, 0.0);
  EXPECT_EQ(p.metrics.bearings, (std::vector<std::string>{"BB2"}));
}

TEST(ProblemLoaderGood, MinimalProblemTakesDefaultsOfProblemSpec) {
  const ProblemSpec p = Load(kMinimal);
  const ProblemSpec d;  // defaults of problem_spec.h
  EXPECT_EQ(p.name, "");
  EXPECT_EQ(p.rotor.material.E, d.rotor.material.E);
  EXPECT_EQ(p.rotor.material.G, d.rotor.material.G);
  EXPECT_EQ(p.rotor.material.rho, d.rotor.material.rho);
  EXPECT_EQ(p.rotor.shaft[0].elements, 1);
  EXPECT_EQ(p.rotor.damping.kind, DampingSpec::Kind::kNone);
  EXPECT_EQ(p.rotor.reduction.kind, ReductionSpec::Kind::kModes);
  EXPECT_EQ(p.rotor.reduction.modes, d.rotor.reduction.modes);
  EXPECT_TRUE(p.rotor.reduction.static_correction);
  EXPECT_TRUE(p.rotor.reduction.split_planes);
  EXPECT_EQ(p.rotor.shear_factor, 0.0);
  EXPECT_TRUE(p.supports.empty() && p.magnetic_bearings.empty() && p.backup_bearings.empty() &&
              p.axial_backup_bearings.empty() && p.loads.unbalance.empty());
  EXPECT_EQ(p.loads.gravity, d.loads.gravity);
  EXPECT_EQ(p.loads.axial_force, 0.0);
  EXPECT_EQ(p.speed_rpm, 0.0);
  EXPECT_EQ(p.drop.time, d.drop.time);
  EXPECT_TRUE(p.drop.fail_all);
  EXPECT_TRUE(p.drop.fail.empty());
  EXPECT_EQ(p.drop.decay, d.drop.decay);
  EXPECT_EQ(p.drop.drive, DropSpec::Drive::kOff);
  EXPECT_EQ(p.simulation.duration, d.simulation.duration);
  EXPECT_EQ(p.simulation.sample_rate, d.simulation.sample_rate);
  EXPECT_EQ(p.simulation.rtol, d.simulation.rtol);
  EXPECT_EQ(p.simulation.atol, d.simulation.atol);
  EXPECT_EQ(p.simulation.max_step, d.simulation.max_step);
  EXPECT_EQ(p.simulation.min_step, d.simulation.min_step);
  EXPECT_EQ(p.simulation.max_steps, d.simulation.max_steps);
  EXPECT_EQ(p.simulation.rate_tolerance, d.simulation.rate_tolerance);
  // The documented integrator defaults (docs/problem-format.md, docs/performance.md).
  EXPECT_EQ(d.simulation.rtol, 1e-7);
  EXPECT_EQ(d.simulation.atol, 1e-10);
  EXPECT_EQ(d.simulation.rate_tolerance, SimulationSpec::RateTolerance::kModal);
  EXPECT_FALSE(d.simulation.contact_events);
  EXPECT_TRUE(LoadBaseWith("simulation.contact_events", "true").simulation.contact_events);
  EXPECT_FALSE(LoadBaseWith("simulation.contact_events", "false").simulation.contact_events);
  EXPECT_EQ(p.metrics.window, d.metrics.window);
  EXPECT_TRUE(p.metrics.bearings.empty());
}

TEST(ProblemLoaderGood, DropFailAbsentMeansAllEmptyMeansNone) {
  const std::string amb = std::string(kMinimal) +
                          "magnetic_bearings:\n  A: {type: radial, at: 0, stiffness: 1e7}\n"
                          "  B: {type: axial, at: 1, stiffness: 1e7}\n";
  const ProblemSpec all = Load(amb);
  EXPECT_TRUE(all.drop.fail_all);
  EXPECT_EQ(all.drop.fail, (std::vector<std::string>{"A", "B"}));
  const ProblemSpec all_word = Load(amb + "drop: {fail: all}\n");
  EXPECT_TRUE(all_word.drop.fail_all);
  const ProblemSpec none = Load(amb + "drop: {fail: []}\n");
  EXPECT_FALSE(none.drop.fail_all);
  EXPECT_TRUE(none.drop.fail.empty());
}

TEST(ProblemLoaderGood, DriveAcceptsOffHoldAndBooleanFalse) {
  const std::string base = kMinimal;
  EXPECT_EQ(Load(base + "drop: {drive: off}\n").drop.drive, DropSpec::Drive::kOff);
  EXPECT_EQ(Load(base + "drop: {drive: hold}\n").drop.drive, DropSpec::Drive::kHold);
  EXPECT_EQ(Load(base + "drop: {drive: false}\n").drop.drive, DropSpec::Drive::kOff);
  TD_EXPECT_THROW_WITH(Load(base + "drop: {drive: on}\n"), InputError, "p.yaml:4:15", "drop.drive",
                       "expected one of off, hold", "found 'on'");
}

TEST(ProblemLoaderGood, ReductionFullModesAndWindowNumber) {
  const std::string base = kMinimal;
  const ProblemSpec full = Load(base + "  reduction: full\n");
  EXPECT_EQ(full.rotor.reduction.kind, ReductionSpec::Kind::kFull);
  const ProblemSpec modes = Load(base + "  reduction: {modes: 8}\nmetrics: {window: 0.05}\n");
  EXPECT_EQ(modes.rotor.reduction.kind, ReductionSpec::Kind::kModes);
  EXPECT_EQ(modes.rotor.reduction.modes, 8);
  EXPECT_EQ(modes.metrics.window, 0.05);
  EXPECT_TRUE(Load(base + "supports:\n").supports.empty());
}

TEST(ProblemLoaderGood, AxialForceNumberAndSourceFileAndNameFromFile) {
  const ProblemSpec p = Load(std::string(kMinimal) + "loads: {axial_force: -2500}\n");
  EXPECT_EQ(p.loads.axial_force, -2500);
  EXPECT_TRUE(p.loads.axial_force_table.empty());
  const std::string path = SourcePath("problems/two_disk.yaml");
  const ProblemSpec f = LoadProblem(path);
  EXPECT_EQ(f.source_file, path);
  EXPECT_FALSE(f.name.empty());
}

TEST(ProblemLoaderGood, OverridesChangeValuesBeforeValidation) {
  const ProblemSpec p = Load(
      kBase, {ParseOverride("backup_bearings.BB1.friction=0.3"),
              ParseOverride("loads.gravity=[0, 0, -9.81]"),
              ParseOverride("rotor.shaft[0].elements=8"), ParseOverride("drop.fail=[AMB1, AMB2]"),
              ParseOverride("backup_bearings.BB1.housing={mass: 5, "
                            "stiffness: 1e9}")});
  EXPECT_EQ(p.backup_bearings[0].friction, 0.3);
  EXPECT_EQ(p.loads.gravity, (std::array<double, 3>{0, 0, -9.81}));
  EXPECT_EQ(p.rotor.shaft[0].elements, 8);
  EXPECT_EQ(p.drop.fail.size(), 2u);
  EXPECT_TRUE(p.backup_bearings[0].housing.present);
  EXPECT_EQ(p.backup_bearings[0].housing.stiffness, 1e9);
}

TEST(ProblemLoaderOverride, ParseOverrideSplitsAtFirstEquals) {
  const Override o = ParseOverride("loads.axial_force=a=b");
  EXPECT_EQ(o.path, "loads.axial_force");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_EQ(ParseOverride(" speed_rpm =100").path, "speed_rpm");
  TD_EXPECT_THROW_WITH(ParseOverride("loads.axial_force"), InputError, "--set",
                       "expected PATH=VALUE", "found 'loads.axial_force'");
  TD_EXPECT_THROW_WITH(ParseOverride("=5"), InputError, "expected PATH=VALUE");
}

TEST(ProblemLoaderOverride, BadOverriddenValueNamesTheOverride) {
  TD_EXPECT_THROW_WITH(LoadBaseWith("backup_bearings.BB1.friction", "-0.1"), InputError,
                       "--set backup_bearings.BB1.friction=-0.1", "backup_bearings.BB1.friction",
                       "expected a number >= 0", "found -0.1");
  TD_EXPECT_THROW_WITH(LoadBaseWith("loads.axial_force", "lots"), InputError,
                       "--set loads.axial_force=lots", "found 'lots'");
}

TEST(ProblemLoaderOverride, UnknownIntermediateAndUnknownFinalKey) {
  TD_EXPECT_THROW_WITH(LoadBaseWith("backup_bearing.BB1.friction", "0.2"), InputError,
                       "--set backup_bearing.BB1.friction=0.2", "backup_bearing",
                       "no key 'backup_bearing'", "did you mean 'backup_bearings'?");
  TD_EXPECT_THROW_WITH(LoadBaseWith("backup_bearings.BB1.frction", "0.2"), InputError,
                       "--set backup_bearings.BB1.frction=0.2", "backup_bearings.BB1.frction",
                       "unknown key 'frction'", "did you mean 'friction'?");
}

// ---- error classes, each naming file:line:col, key path, expected and found

TEST(ProblemLoaderErrors, UnknownKeyWithDidYouMean) {
  const std::string yaml = R"(rotor:
  shaft:
    - {length: 1.0, od: 0.05}
backup_bearings:
  BB1: {at: 0.5, clearance: 1e-4, journal_radius: 0.025, friction: 0.1,
        contact: {stifness: 1e8}}
)";
  TD_EXPECT_THROW_WITH(Load(yaml), InputError, "p.yaml:6:19",
                       "backup_bearings.BB1.contact.stifness",
                       "expected a key of backup_bearings.BB1.contact (one of: law, stiffness, "
                       "damping)",
                       "found unknown key 'stifness'", "did you mean 'stiffness'?");
  TD_EXPECT_THROW_WITH(Load(std::string(kMinimal) + "simulaton: {duration: 1}\n"), InputError,
                       "p.yaml:4:1", "simulaton", "expected a top-level key",
                       "did you mean 'simulation'?");
}

TEST(ProblemLoaderErrors, StudyFileGivenAsAProblemSaysWhatItIs) {
  // problems/ holds study and identification files too: `info` on one names the commands.
  const std::string study = R"(# a sweep
problem: turbo_2400kg.yaml
sweep: {axial_backup_bearings.ABB.radius: {from: 0.08, to: 0.14, steps: 4}}
)";
  TD_EXPECT_THROW_WITH(Load(study), InputError, "p.yaml:2:1", "problem", "expected a problem file",
                       "found a study or identification file",
                       "touchdown sweep, sensitivity, optimize or identify");
  // A problem with a stray `problem:` key is still a problem: the ordinary unknown-key error.
  TD_EXPECT_THROW_WITH(Load(std::string(kMinimal) + "problem: x\n"), InputError,
                       "expected a top-level key", "found unknown key 'problem'");
}

TEST(ProblemLoaderErrors, WrongTypes) {
  const std::string base = kMinimal;
  TD_EXPECT_THROW_WITH(Load(base + "speed_rpm: fast\n"), InputError, "p.yaml:4:12", "speed_rpm",
                       "expected a number >= 0", "found 'fast'");
  TD_EXPECT_THROW_WITH(Load("rotor:\n  shaft: {length: 1, od: 0.1}\n"), InputError, "p.yaml:2:10",
                       "rotor.shaft", "expected a sequence", "found a map");
  TD_EXPECT_THROW_WITH(Load(base + "loads: {gravity: 9.81}\n"), InputError, "p.yaml:4:18",
                       "loads.gravity", "expected a sequence of 3 numbers", "found 9.81");
  TD_EXPECT_THROW_WITH(Load(base + "loads: {gravity: [0, 9.81]}\n"), InputError, "loads.gravity",
                       "found a sequence of 2 elements");
  TD_EXPECT_THROW_WITH(Load(base + "supports: [S1, S2]\n"), InputError, "p.yaml:4:11", "supports",
                       "expected a map of components keyed by name", "found a sequence");
  TD_EXPECT_THROW_WITH(Load(base + "supports:\n  S1: 5\n"), InputError, "p.yaml:5:7", "supports.S1",
                       "expected a map", "found 5");
  TD_EXPECT_THROW_WITH(Load(base + "loads: {axial_force: [1, 2]}\n"), InputError,
                       "loads.axial_force", "expected a number (N) or {table: [[t, F], ...]}");
  TD_EXPECT_THROW_WITH(Load("- 1\n- 2\n"), InputError, "p.yaml:1:1",
                       "expected a map of problem keys", "found a sequence");
  TD_EXPECT_THROW_WITH(Load(""), InputError, "p.yaml", "expected a map of problem keys",
                       "found an empty value");
}

TEST(ProblemLoaderErrors, MissingRequiredKeys) {
  TD_EXPECT_THROW_WITH(Load("name: x\n"), InputError, "p.yaml:1:1", "rotor",
                       "expected required key 'rotor'", "found no such key");
  TD_EXPECT_THROW_WITH(Load("rotor:\n  shaft:\n    - {od: 0.05}\n"), InputError, "p.yaml:3:7",
                       "rotor.shaft[0].length", "expected required key 'length'");
  const std::string bb = std::string(kMinimal) +
                         "backup_bearings:\n  BB1: {at: 0.5, journal_radius: 0.025, friction: "
                         "0.1, contact: {stiffness: 1e8}}\n";
  TD_EXPECT_THROW_WITH(Load(bb), InputError, "p.yaml:5:8", "backup_bearings.BB1.clearance",
                       "expected required key 'clearance'", "found no such key");
  TD_EXPECT_THROW_WITH(Load(std::string(kMinimal) + "magnetic_bearings:\n  A: {at: 0.5}\n"),
                       InputError, "magnetic_bearings.A.type", "required key 'type'");
  TD_EXPECT_THROW_WITH(
      Load(std::string(kMinimal) + "magnetic_bearings:\n  A: {type: radial, at: 0.5}\n"),
      InputError, "magnetic_bearings.A.stiffness", "required key 'stiffness'");
}

TEST(ProblemLoaderErrors, NonPhysicalValueNamesLocation) {
  const std::string yaml = R"(rotor:
  shaft:
    - {length: 1.0, od: 0.05, id: 0.06}
)";
  TD_EXPECT_THROW_WITH(Load(yaml), InputError, "p.yaml:3:35", "rotor.shaft[0].id",
                       "expected an inner diameter below od = 0.05 m", "found 0.06");
}

struct BadValue {
  const char* path;
  const char* value;
  const char* expected;
};

void PrintTo(const BadValue& bad, std::ostream* os) { *os << bad.path << "=" << bad.value; }

class ProblemLoaderNonPhysical : public ::testing::TestWithParam<BadValue> {};

TEST_P(ProblemLoaderNonPhysical, IsRejectedWithPathExpectedAndFound) {
  const BadValue& bad = GetParam();
  const std::string label = std::string("--set ") + bad.path + "=" + bad.value;
  TD_EXPECT_THROW_WITH(LoadBaseWith(bad.path, bad.value), InputError, label.c_str(), bad.path,
                       bad.expected);
}

INSTANTIATE_TEST_SUITE_P(
    ProblemLoader, ProblemLoaderNonPhysical,
    ::testing::Values(
        BadValue{"rotor.disks.D1.mass", "-1", "expected a number > 0, found -1"},
        BadValue{"rotor.disks.D1.mass", "0", "expected a number > 0, found 0"},
        BadValue{"rotor.disks.D1.Ip", "-0.1", "expected a number >= 0"},
        BadValue{"rotor.shaft[0].length", "0", "expected a number > 0, found 0"},
        BadValue{"rotor.shaft[0].od", "-0.1", "expected a number > 0"},
        BadValue{"rotor.shaft[0].id", "0.1", "expected an inner diameter below od = 0.1 m"},
        BadValue{"rotor.shaft[0].elements", "0", "expected an integer >= 1, found 0"},
        BadValue{"rotor.shaft[0].elements", "2.5", "expected an integer >= 1, found 2.5"},
        BadValue{"rotor.reduction.modes", "0", "expected an integer >= 1, found 0"},
        BadValue{"rotor.damping.modal_ratio", "-0.01", "expected a number >= 0"},
        BadValue{"rotor.material", "{E: 2e11, G: 8e10, rho: 0}", "expected a number > 0"},
        BadValue{"supports.S1.kxx", "-1e6", "expected a number >= 0"},
        BadValue{"magnetic_bearings.AMB1.stiffness", "-1e7", "expected a number > 0"},
        BadValue{"magnetic_bearings.AMB2.ks", "1e5", "expected a number <= 0"},
        BadValue{"backup_bearings.BB1.clearance", "0", "expected a number > 0, found 0"},
        BadValue{"backup_bearings.BB1.contact.stiffness", "-1e8", "expected a number > 0"},
        BadValue{"backup_bearings.BB1.contact.damping", "-1", "expected a number >= 0"},
        BadValue{"backup_bearings.BB1.friction", "-0.1", "expected a number >= 0"},
        BadValue{"backup_bearings.BB1.journal_radius", "0", "expected a number > 0"},
        BadValue{"backup_bearings.BB2.inner_race.inertia", "0", "expected a number > 0"},
        BadValue{"axial_backup_bearings.ABB.pads", "1",
                 "expected 0 (a continuous ring) or a number of pads >= 3, found 1"},
        BadValue{"axial_backup_bearings.ABB.pads", "2", "found 2"},
        BadValue{"axial_backup_bearings.ABB.airgap", "0", "expected a number > 0"},
        BadValue{"axial_backup_bearings.ABB.friction", "-1", "expected a number >= 0"},
        BadValue{"loads.unbalance.U1.amount", "-1e-4", "expected a number >= 0"},
        BadValue{"speed_rpm", "-100", "expected a number >= 0"},
        BadValue{"drop.decay", "-1", "expected a number >= 0"},
        BadValue{"drop.time", "0.2", "expected drop.time (0.2 s) before the end of the run"},
        BadValue{"simulation.sample_rate", "0", "expected a number > 0, found 0"},
        BadValue{"simulation.rtol", "0", "expected a number > 0, found 0"},
        BadValue{"simulation.atol", "-1e-9", "expected a number > 0"},
        BadValue{"simulation.duration", "0", "expected a number > 0"},
        BadValue{"simulation.max_steps", "0", "expected an integer >= 1"},
        BadValue{"simulation.output_digits", "18", "expected an integer in [0, 17], found 18"},
        BadValue{"simulation.output_digits", "2.5", "expected an integer >= 0, found 2.5"},
        BadValue{"metrics.window", "-0.1", "expected a number >= 0"},
        BadValue{"metrics.window", "1e-6", "a window of at least one sample"},
        BadValue{"loads.axial_force", "{table: [[0, 1], [0, 2]]}",
                 "expected a time after the previous row's 0 s, found 0"}));

TEST(ProblemLoaderErrors, ContactEventsIsABoolean) {
  // simulation.contact_events: true or false (YAML 1.1 booleans), located in the file.
  const std::string base = kMinimal;
  TD_EXPECT_THROW_WITH(Load(base + "simulation: {contact_events: maybe}\n"), InputError,
                       "p.yaml:4:30", "simulation.contact_events", "expected true or false",
                       "maybe");
  TD_EXPECT_THROW_WITH(Load(base + "simulation: {contact_events: {on: 1}}\n"), InputError,
                       "p.yaml:4:30", "simulation.contact_events", "expected true or false");
  TD_EXPECT_THROW_WITH(LoadBaseWith("simulation.contact_events", "2"), InputError,
                       "--set simulation.contact_events=2", "expected true or false");
  EXPECT_TRUE(Load(base + "simulation: {contact_events: yes}\n").simulation.contact_events);
}

TEST(ProblemLoaderErrors, MaxPenetrationIsANumberAtLeastZero) {
  // simulation.max_penetration is a multiple of the BB clearance; 0 switches the check off.
  const std::string base = kMinimal;
  TD_EXPECT_THROW_WITH(Load(base + "simulation: {max_penetration: -0.5}\n"), InputError,
                       "p.yaml:4:31", "simulation.max_penetration", "expected a number >= 0",
                       "found -0.5");
  TD_EXPECT_THROW_WITH(Load(base + "simulation: {max_penetration: deep}\n"), InputError,
                       "p.yaml:4:31", "simulation.max_penetration", "expected a number >= 0",
                       "found 'deep'");
  TD_EXPECT_THROW_WITH(Load(base + "simulation: {max_penetration: [1, 2]}\n"), InputError,
                       "p.yaml:4:31", "simulation.max_penetration", "expected a number >= 0",
                       "found a sequence");
  TD_EXPECT_THROW_WITH(LoadBaseWith("simulation.max_penetration", "-1"), InputError,
                       "--set simulation.max_penetration=-1", "simulation.max_penetration",
                       "expected a number >= 0", "found -1");
  TD_EXPECT_THROW_WITH(LoadBaseWith("simulation.max_penetration", ".nan"), InputError,
                       "simulation.max_penetration", "expected a finite number", "found .nan");
  // Default 1 (x clearance); 0 is valid (no check), and a value is taken as given.
  EXPECT_EQ(Load(kMinimal).simulation.max_penetration, 1.0);
  EXPECT_EQ(LoadBaseWith("simulation.max_penetration", "0").simulation.max_penetration, 0.0);
  EXPECT_EQ(LoadBaseWith("simulation.max_penetration", "0.5").simulation.max_penetration, 0.5);
}

TEST(ProblemLoaderErrors, UnknownEnumValues) {
  const std::string base = kBase;
  struct Case {
    const char* path;
    const char* value;
    const char* expected;
  };
  for (const Case& c :
       {Case{"magnetic_bearings.AMB1.type", "radiall",
             "expected one of radial, axial, found 'radiall'"},
        Case{"backup_bearings.BB1.contact.law", "hertzian",
             "expected one of linear, hertz, found 'hertzian'"},
        Case{"axial_backup_bearings.ABB.side", "z", "expected one of +z, -z, both, found 'z'"},
        Case{"drop.drive", "stop", "expected one of off, hold, found 'stop'"},
        Case{"backup_bearings.BB1.type", "slidng",
             "expected one of sliding, rolling, found 'slidng'"},
        Case{"rotor.reduction", "none", "expected one of full, found 'none'"},
        Case{"simulation.rate_tolerance", "modl", "expected one of modal, uniform, found 'modl'"},
        Case{"rotor.reduction", "{modes: 6, split_planes: maybe}",
             "rotor.reduction.split_planes: expected true or false, found 'maybe'"},
        Case{"simulation.contact_events", "yes please", "expected true or false"},
        Case{"simulation.contact_events", "1.5", "expected true or false"},
        Case{"simulation.contact_events", "[true]", "expected true or false"}}) {
    TD_EXPECT_THROW_WITH(LoadBaseWith(c.path, c.value), InputError, c.path, c.expected);
  }
  const std::string yaml =
      std::string(kMinimal) + "magnetic_bearings:\n  A: {type: radal, at: 0.5, stiffness: 1e7}\n";
  TD_EXPECT_THROW_WITH(Load(yaml), InputError, "p.yaml:5:13", "magnetic_bearings.A.type",
                       "expected one of radial, axial", "found 'radal'", "did you mean 'radial'?");
}

TEST(ProblemLoaderErrors, DropFailNamesUnknownMagneticBearing) {
  const std::string yaml = std::string(kMinimal) +
                           "magnetic_bearings:\n  AMB1: {type: radial, at: 0.5, stiffness: 1e7}\n"
                           "drop: {fail: [AMB1, AMB3]}\n";
  TD_EXPECT_THROW_WITH(Load(yaml), InputError, "p.yaml:6:21", "drop.fail[1]",
                       "expected the name of a magnetic bearing (AMB1)", "found 'AMB3'",
                       "did you mean 'AMB1'?");
  TD_EXPECT_THROW_WITH(LoadBaseWith("drop.fail", "[AMB1, AMB1]"), InputError, "drop.fail[1]",
                       "expected each name once");
  TD_EXPECT_THROW_WITH(LoadBaseWith("drop.fail", "AMB1"), InputError, "drop.fail",
                       "expected a list of magnetic bearing names, [] or all");
}

TEST(ProblemLoaderErrors, MetricsBearingsNamesUnknownBackupBearing) {
  const std::string yaml = std::string(kMinimal) + "metrics: {bearings: [BB9]}\n";
  TD_EXPECT_THROW_WITH(Load(yaml), InputError, "p.yaml:4:22", "metrics.bearings[0]",
                       "expected the name of a radial backup bearing (none defined)",
                       "found 'BB9'");
  TD_EXPECT_THROW_WITH(LoadBaseWith("metrics.bearings", "[ABB]"), InputError,
                       "the name of a radial backup bearing (BB1, BB2)", "found 'ABB'");
}

TEST(ProblemLoaderErrors, PositionOutsideRotor) {
  const std::string yaml = std::string(kMinimal) + "supports:\n  S1: {at: 1.2}\n";
  TD_EXPECT_THROW_WITH(Load(yaml), InputError, "p.yaml:5:12", "supports.S1.at",
                       "expected a position in [0, 1] m", "found 1.2", "the rotor is 1 m long");
  TD_EXPECT_THROW_WITH(LoadBaseWith("rotor.disks.D1.at", "-0.1"), InputError, "rotor.disks.D1.at",
                       "found -0.1");
  TD_EXPECT_THROW_WITH(LoadBaseWith("axial_backup_bearings.ABB.at", "1.5"), InputError,
                       "axial_backup_bearings.ABB.at", "found 1.5");
  // Round-off of the section sum does not push the end outside.
  const std::string three = R"(rotor:
  shaft: [{length: 0.1, od: 0.05}, {length: 0.2, od: 0.05}]
supports: {S1: {at: 0.3}}
)";
  EXPECT_EQ(Load(three).supports[0].at, 0.3);
}

TEST(ProblemLoaderErrors, SyntaxErrorGivesLineAndColumn) {
  const std::string yaml = "rotor:\n  shaft: [{length: 1, od: 0.05}\nspeed_rpm: 3\n";
  TD_EXPECT_THROW_WITH(Load(yaml), InputError, "p.yaml:3:", "expected valid YAML", "syntax error");
}

TEST(ProblemLoaderErrors, FileNotFound) {
  TD_EXPECT_THROW_WITH(LoadProblem("/no/such/problem.yaml"), InputError, "/no/such/problem.yaml",
                       "no such file");
}

TEST(ProblemLoaderErrors, ComponentNamesUniqueAcrossKinds) {
  const std::string yaml = std::string(kMinimal) +
                           "supports:\n  X1: {at: 0}\n"
                           "backup_bearings:\n  X1: {at: 0.5, clearance: 1e-4, journal_radius: "
                           "0.025, friction: 0.1, contact: {stiffness: 1e8}}\n";
  TD_EXPECT_THROW_WITH(Load(yaml), InputError, "p.yaml:7:3", "backup_bearings.X1",
                       "expected a component name not used by another component", "found 'X1'",
                       "already used by supports.X1 at p.yaml:5:3");
  TD_EXPECT_THROW_WITH(LoadBaseWith("loads.unbalance", "{D1: {at: 0.5, amount: 1e-4}}"), InputError,
                       "loads.unbalance.D1", "already used by rotor.disks.D1");
  TD_EXPECT_THROW_WITH(Load(std::string(kMinimal) + "supports:\n  S1: {at: 0}\n  S1: {at: 1}\n"),
                       InputError, "p.yaml:6:3", "expected each key once");
  TD_EXPECT_THROW_WITH(Load(std::string(kMinimal) + "supports:\n  S.1: {at: 0}\n"), InputError,
                       "p.yaml:5:3", "supports.S.1", "a component name of letters");
}

TEST(ProblemLoaderErrors, MixedFormsAreErrors) {
  const std::string disk =
      std::string(kMinimal) + "  disks:\n    D1: {at: 0.5, mass: 10, Ip: 0.1, Id: 0.05, od: 0.3}\n";
  TD_EXPECT_THROW_WITH(Load(disk), InputError, "p.yaml:5:48", "rotor.disks.D1.od",
                       "expected either mass properties {mass, Ip, Id} or geometry {od, id, "
                       "width}, not both",
                       "found both 'mass' and 'od'");
  TD_EXPECT_THROW_WITH(LoadBaseWith("rotor.disks.D1", "{at: 0.5}"), InputError, "rotor.disks.D1",
                       "found neither");
  TD_EXPECT_THROW_WITH(LoadBaseWith("rotor.disks.D1", "{at: 0.5, mass: 1}"), InputError,
                       "rotor.disks.D1.Ip", "required key 'Ip'");
  TD_EXPECT_THROW_WITH(LoadBaseWith("magnetic_bearings.AMB1.ki", "100"), InputError,
                       "magnetic_bearings.AMB1.ki", "found both 'stiffness' and 'ki'");
  TD_EXPECT_THROW_WITH(LoadBaseWith("rotor.damping", "{modal_ratio: 0.01, rayleigh: {beta: 1}}"),
                       InputError, "rotor.damping.rayleigh", "either modal_ratio or rayleigh");
  TD_EXPECT_THROW_WITH(LoadBaseWith("rotor.damping", "{}"), InputError, "rotor.damping",
                       "found an empty map");
  TD_EXPECT_THROW_WITH(LoadBaseWith("rotor.reduction", "{modes: 5, max_frequency: 100}"),
                       InputError, "rotor.reduction.max_frequency", "either modes or");
}

TEST(ProblemLoaderErrors, InnerRaceOnlyOnRollingBearings) {
  TD_EXPECT_THROW_WITH(LoadBaseWith("backup_bearings.BB1.inner_race", "{inertia: 0.01}"),
                       InputError, "--set backup_bearings.BB1.inner_race={inertia: 0.01}",
                       "backup_bearings.BB1.inner_race",
                       "expected no inner_race on a sliding backup bearing", "set type: rolling");
  TD_EXPECT_THROW_WITH(LoadBaseWith("backup_bearings.BB1.type", "rolling"), InputError,
                       "backup_bearings.BB1.inner_race", "required key 'inner_race'");
}

TEST(ProblemLoaderGood, CurrentStiffnessDefaults) {
  const ProblemSpec p = Load(kBase);
  const auto& amb2 = p.magnetic_bearings[1];
  EXPECT_EQ(amb2.model, MagneticBearingSpec::Model::kCurrentStiffness);
  EXPECT_EQ(amb2.pid.kp, 1e4);
  EXPECT_EQ(amb2.pid.ki, 0.0);
  EXPECT_EQ(amb2.pid.kd, 0.0);
  EXPECT_EQ(amb2.pid.tf, PidSpec().tf);
  EXPECT_EQ(amb2.gap, 0.0);
  EXPECT_EQ(amb2.current_max, 0.0);
  EXPECT_EQ(p.axial_backup_bearings[0].side, AxialBackupBearingSpec::Side::kPlus);
  EXPECT_EQ(p.axial_backup_bearings[0].pads, 0);
  EXPECT_EQ(p.backup_bearings[0].type, BackupBearingSpec::Type::kSliding);
  EXPECT_EQ(p.backup_bearings[1].inner_race.drag_torque, 0.0);
}

// ---- the shipped problem files

TEST(ProblemLoaderFiles, EveryShippedProblemLoads) {
  namespace fs = std::filesystem;
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(SourcePath("problems"))) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string text = entry.path().string();
    SCOPED_TRACE(text);
    // Study files (sweep/optimize/identify) name a `problem:`; only problems are checked here.
    const YAML::Node node = YAML::LoadFile(text);
    if (node.IsMap() && node["problem"]) continue;
    EXPECT_NO_THROW(LoadProblem(text));
    ++loaded;
  }
  EXPECT_GE(loaded, 2);
}

TEST(ProblemLoaderFiles, TwoDiskMatchesFriswellExample) {
  const ProblemSpec p = LoadProblem(SourcePath("problems/two_disk.yaml"));
  ASSERT_EQ(p.rotor.shaft.size(), 1u);
  EXPECT_EQ(p.rotor.shaft[0].length, 1.5);
  EXPECT_EQ(p.rotor.shaft[0].od, 0.05);
  EXPECT_EQ(p.rotor.shaft[0].elements, 6);
  ASSERT_EQ(p.rotor.disks.size(), 2u);
  // Friswell et al. Example 5.9.1 disks from geometry: mass and inertias of a steel disk by hand.
  EXPECT_TRUE(IsNear(p.rotor.disks[0].mass, 32.58973, 1e-6));
  EXPECT_TRUE(IsNear(p.rotor.disks[0].Ip, 0.329564, 1e-5));
  EXPECT_TRUE(IsNear(p.rotor.disks[0].Id, 0.178089, 1e-5));
  EXPECT_TRUE(IsNear(p.rotor.disks[1].mass, 51.52526, 1e-6));
  EXPECT_TRUE(IsNear(p.rotor.disks[1].Ip, 0.805082, 1e-5));
  EXPECT_TRUE(IsNear(p.rotor.disks[1].Id, 0.423581, 1e-5));
  ASSERT_EQ(p.supports.size(), 2u);
  EXPECT_EQ(p.supports[1].at, 1.5);
  EXPECT_EQ(p.supports[1].kxx, 1e6);
  EXPECT_TRUE(p.magnetic_bearings.empty());
  EXPECT_TRUE(p.backup_bearings.empty());
}

TEST(ProblemLoaderFiles, Turbo2400kgHasThePaperLayout) {
  const ProblemSpec p = LoadProblem(SourcePath("problems/turbo_2400kg.yaml"));
  double length = 0, mass = 0;
  int elements = 0;
  for (const auto& s : p.rotor.shaft) {
    length += s.length;
    elements += s.elements;
    mass += s.material.rho * std::numbers::pi / 4 * (s.od * s.od - s.id * s.id) * s.length;
  }
  for (const auto& d : p.rotor.disks) mass += d.mass;
  EXPECT_EQ(elements + 1, 118);  // nodes
  EXPECT_NEAR(length, 3.8, 0.1);
  EXPECT_NEAR(mass, 2400, 100);
  std::vector<std::pair<double, std::string>> order;
  for (const auto& b : p.magnetic_bearings) order.emplace_back(b.at, b.name);
  for (const auto& b : p.backup_bearings) order.emplace_back(b.at, b.name);
  std::sort(order.begin(), order.end());
  std::vector<std::string> names;
  for (const auto& o : order) names.push_back(o.second);
  EXPECT_EQ(names, (std::vector<std::string>{"AAMB", "BB1", "AMB1", "AMB2", "BB2"}));
  EXPECT_EQ(p.drop.fail, (std::vector<std::string>{"AAMB", "AMB1", "AMB2"}));
  EXPECT_EQ(p.metrics.bearings, (std::vector<std::string>{"BB1", "BB2"}));
  ASSERT_EQ(p.axial_backup_bearings.size(), 1u);
  EXPECT_EQ(p.axial_backup_bearings[0].radius, 0.12);
}

TEST(ProblemLoaderErrors, EveryErrorIsReportedAtOnce) {
  // Four typos in four places: one load lists all four, each with its line, first one first.
  const std::string yaml = R"(rotor:
  shaft:
    - {length: 1.0, od: 0.1, elements: 4}
    - {length: 1.0, od: 0.1, elemnts: 4}
backup_bearings:
  BB1: {at: 0.0, clearance: 0.2e-3, journal_radius: 0.05, contact: {stiffness: 1e8},
        fricton: 0.1}
simulation: {duraton: 0.1}
metrics: {windw: 0.01}
)";
  try {
    Load(yaml);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    SCOPED_TRACE(m);
    EXPECT_EQ(m.rfind("p.yaml:4:30: rotor.shaft[1].elemnts", 0), 0u);  // first line first
    for (const char* part :
         {"p.yaml:4:30: rotor.shaft[1].elemnts", "p.yaml:7:9: backup_bearings.BB1.fricton",
          "p.yaml:8:14: simulation.duraton", "p.yaml:9:11: metrics.windw", "4 errors"}) {
      EXPECT_THAT(m, ::testing::HasSubstr(part));
    }
  }
  // Several unknown keys of one map are all listed.
  TD_EXPECT_THROW_WITH(Load(std::string(kMinimal) + "speedrpm: 1\nsimulaton: {}\n"), InputError,
                       "speedrpm", "did you mean 'speed_rpm'?", "simulaton",
                       "did you mean 'simulation'?", "2 errors");
}

TEST(ProblemLoaderOverride, CreatesMissingSectionsTheSchemaKnows) {
  // The smallest valid problem has no simulation section; two_disk.yaml neither.
  const ProblemSpec p = Load(kMinimal, {{"simulation.duration", "0.2"}});
  EXPECT_EQ(p.simulation.duration, 0.2);
  const ProblemSpec q = LoadProblem(SourcePath("problems/two_disk.yaml"),
                                    {{"simulation.duration", "0.2"}, {"drop.time", "0.01"}});
  EXPECT_EQ(q.simulation.duration, 0.2);
  EXPECT_EQ(q.drop.time, 0.01);
  const ProblemSpec r = Load(kMinimal, {{"rotor.damping.modal_ratio", "0.02"},
                                        {"loads.gravity", "[0, -9.81, 0]"},
                                        {"rotor.shaft[0].material.rho", "2700"}});
  EXPECT_EQ(r.rotor.damping.kind, DampingSpec::Kind::kModal);
  EXPECT_EQ(r.rotor.damping.modal_ratio, 0.02);
  EXPECT_EQ(r.loads.gravity[1], -9.81);
  EXPECT_EQ(r.rotor.shaft[0].material.rho, 2700);
  // An empty section is filled in the same way.
  EXPECT_EQ(
      Load(std::string(kMinimal) + "simulation:\n", {{"simulation.rtol", "1e-6"}}).simulation.rtol,
      1e-6);
  // Components are never created, unknown sections neither.
  TD_EXPECT_THROW_WITH(Load(kMinimal, {{"backup_bearings.BB1.friction", "0.2"}}), InputError,
                       "--set backup_bearings.BB1.friction=0.2", "backup_bearings.BB1",
                       "no key 'BB1'");
  TD_EXPECT_THROW_WITH(Load(kMinimal, {{"simulaton.duration", "0.2"}}), InputError, "simulaton",
                       "or a section to create (", "did you mean 'simulation'?");
  // A created rotor.material is a rotor material like any other: all three keys.
  TD_EXPECT_THROW_WITH(Load(kMinimal, {{"rotor.material.rho", "2700"}}), InputError,
                       "rotor.material.E", "required key 'E'");
  // A sequence is never created.
  TD_EXPECT_THROW_WITH(Load(kMinimal, {{"loads.unbalance.U1.amount", "1"}}), InputError,
                       "loads.unbalance.U1");
  TD_EXPECT_THROW_WITH(Load(kBase, {{"loads.unbalance.U9.amount", "1"}}), InputError,
                       "loads.unbalance.U9", "did you mean 'U1'?");
}

TEST(ProblemLoaderErrors, PhysicalLimitsAreErrorsWithTheReason) {
  struct Case {
    const char* path;
    const char* value;
    const char* message;
  };
  for (const Case& c : {
           Case{"rotor.shaft[0].od", "1e300", "expected a number in [1e-05, 10] m"},
           Case{"rotor.shaft[0].od", "400", "typed in mm?"},
           Case{"rotor.shaft[0].length", "1e300", "expected a number in [1e-06, 100] m"},
           Case{"rotor.material.G", "1e-12", "E and G are in Pa"},
           Case{"rotor.material.E", "211", "E and G are in Pa"},
           Case{"rotor.material.G", "81.2", "E and G are in Pa"},
           Case{"rotor.material.G", "1e9", "with E <= 3 G"},
           Case{"rotor.shear_factor", "1e-300", "a Timoshenko shear coefficient in [0.1, 2]"},
           Case{"rotor.disks.D1.mass", "1e300", "no rotor disk weighs"},
           Case{"speed_rpm", "1e300", "no rotor spins"},
           Case{"simulation.sample_rate", "1e300", "expected a number in [-1e+20, 1e+20] Hz"},
           Case{"simulation.duration", "3e5", "more than a day"},
           Case{"metrics.window", "1e300", "expected a number in [-1e+20, 1e+20] s"},
           Case{"backup_bearings.BB1.clearance", "20", "expected a number in [1e-09, 10] m"},
           Case{"rotor.shaft[0].elements", "1200", "an integer in [1, 500]"},
           Case{"backup_bearings.BB1.friction", "50", "no friction law"},
           Case{"loads.unbalance.U1.phase_deg", "1e300", "lost its digits"},
           Case{"simulation.max_steps", "1e30", "expected an integer in [1, 9007199254740992]"},
       }) {
    SCOPED_TRACE(std::string(c.path) + "=" + c.value);
    // kBase has no rotor.material (steel by default); a created one needs all three keys.
    TD_EXPECT_THROW_WITH(
        Load(kBase, {{"rotor.material", "{E: 211e9, G: 81.2e9, rho: 7810}"}, {c.path, c.value}}),
        InputError, c.path, c.message);
  }
  // The cap is on the whole rotor: 3 sections of 200 elements.
  TD_EXPECT_THROW_WITH(Load(R"(rotor:
  shaft:
    - {length: 1.0, od: 0.1, elements: 200}
    - {length: 1.0, od: 0.1, elements: 200}
    - {length: 1.0, od: 0.1, elements: 200}
)"),
                       InputError, "rotor.shaft", "at most 500 beam elements in all",
                       "600 elements");
}

TEST(ProblemLoaderWarnings, ImplausibleValuesAreWarningsWithLocation) {
  EXPECT_TRUE(LoadProblemFromStringWithWarnings(kBase, "p.yaml").warnings.empty());
  const LoadResult p =
      LoadProblemFromStringWithWarnings(kBase, "p.yaml", {{"rotor.shaft[0].material.E", "5e8"}});
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_THAT(p.warnings[0], ::testing::HasSubstr("--set rotor.shaft[0].material.E=5e8: warning: "
                                                  "rotor.shaft[0].material.E = 5e+08 Pa is "
                                                  "outside the usual range [1e+09, 1.2e+12] Pa"));
  const LoadResult q = LoadProblemFromStringWithWarnings(R"(rotor:
  shaft:
    - {length: 1.0, od: 0.1, elements: 4}
magnetic_bearings:
  AMB1: {type: radial, at: 0.25, ki: 100, ks: -1e5, gap: 0.2e-3, pid: {kp: 1e4}}
backup_bearings:
  BB1: {at: 0.0, clearance: 0.3e-3, journal_radius: 0.2, contact: {stiffness: 1e8},
        friction: 0.1}
axial_backup_bearings:
  ABB: {at: 1.0, radius: 0.02, airgap: 0.3e-3, stiffness: 1e8, friction: 0.1}
)",
                                                         "p.yaml");
  ASSERT_EQ(q.warnings.size(), 3u);
  EXPECT_THAT(q.warnings[0], ::testing::HasSubstr("p.yaml:7:53: warning: "
                                                  "backup_bearings.BB1.journal_radius = 0.2 m is "
                                                  "more than 1.5 times the shaft radius"));
  EXPECT_THAT(q.warnings[1], ::testing::HasSubstr("backup_bearings.BB1.clearance = 3e-04 m is "
                                                  "not smaller than the air gap of "
                                                  "magnetic_bearings.AMB1"));
  EXPECT_THAT(q.warnings[2], ::testing::HasSubstr("axial_backup_bearings.ABB.radius = 0.02 m is "
                                                  "inside the shaft"));
  EXPECT_EQ(ProblemWarnings(q.spec).size(), 3u);
  // The example of docs/problem-format.md.
  const LoadResult od =
      LoadProblemFromStringWithWarnings(kMinimal, "p.yaml", {{"rotor.shaft[0].od", "5"}});
  ASSERT_EQ(od.warnings.size(), 1u);
  EXPECT_THAT(od.warnings[0],
              ::testing::HasSubstr("warning: rotor.shaft[0].od = 5 m is outside the usual range "
                                   "[0.001, 3] m: diameters are in m (typed in mm?)"));
  TD_EXPECT_THROW_WITH(LoadBaseWith("backup_bearings.BB1.journal_radius", "0.0"), InputError,
                       "journal_radius");
}

TEST(ProblemLoaderErrors, HugeOverrideIndexAndOversizedFile) {
  TD_EXPECT_THROW_WITH(LoadBaseWith("rotor.shaft[99999999999999999999999].od", "1"), InputError,
                       "an index of rotor.shaft below 1");
  const std::string path = ::testing::TempDir() + "problem_loader_big.yaml";
  {
    std::ofstream out(path);
    out << kMinimal << "# " << std::string(17u << 20, 'x') << "\n";
  }
  TD_EXPECT_THROW_WITH(LoadProblem(path), InputError, "a file of at most 16 MiB");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace touchdown::sim
