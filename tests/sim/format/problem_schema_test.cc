#include "touchdown/sim/problem_schema.h"

#include <algorithm>
#include <set>

#include "touchdown/sim/problem_loader.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

constexpr const char* kProblem = R"(rotor:
  shaft:
    - {length: 0.5, od: 0.1, elements: 2}
    - {length: 0.5, od: 0.12, id: 0.02, elements: 2}
  disks:
    D1: {at: 0.5, mass: 10, Ip: 0.1, Id: 0.05}
  damping: {modal_ratio: 0.01}
  reduction: {modes: 10}
magnetic_bearings:
  AMB1: {type: radial, at: 0.25, stiffness: 1e7, damping: 1e4}
  AMB2: {type: radial, at: 0.75, ki: 100, ks: -1e5, pid: {kp: 1e4}}
backup_bearings:
  BB1: {at: 0.0, clearance: 0.2e-3, journal_radius: 0.05, contact: {stiffness: 1e8},
        friction: 0.1}
axial_backup_bearings:
  ABB: {at: 0.0, radius: 0.05, airgap: 0.3e-3, stiffness: 1e8, friction: 0.1}
loads:
  gravity: [0, -9.81, 0]
  unbalance: {U1: {at: 0.5, amount: 1e-4, phase_deg: 30}}
speed_rpm: 3000
simulation: {duration: 0.1}
)";

ProblemSpec Problem() { return LoadProblemFromString(kProblem, "p.yaml"); }

TEST(ProblemSchemaGet, ReadsTheKeysByTheirSetPaths) {
  const ProblemSpec p = Problem();
  EXPECT_EQ(GetNumber(p, "axial_backup_bearings.ABB.stiffness"), 1e8);
  EXPECT_EQ(GetNumber(p, "loads.unbalance.U1.phase_deg"), 30);
  EXPECT_EQ(GetNumber(p, "backup_bearings.BB1.contact.stiffness"), 1e8);
  EXPECT_EQ(GetNumber(p, "simulation.duration"), 0.1);
  EXPECT_EQ(GetNumber(p, "rotor.shaft[1].id"), 0.02);
  EXPECT_EQ(GetNumber(p, "rotor.shaft.1.od"), 0.12);  // the `--set` list syntax without brackets
  EXPECT_EQ(GetNumber(p, "loads.gravity[1]"), -9.81);
  EXPECT_EQ(GetNumber(p, "rotor.shaft[0].elements"), 2);
  EXPECT_EQ(GetNumber(p, "magnetic_bearings.AMB2.pid.kp"), 1e4);
  EXPECT_EQ(GetNumber(p, "magnetic_bearings.AMB2.pid.tf"), 1e-4);  // default
  EXPECT_EQ(GetNumber(p, "speed_rpm"), 3000);
  EXPECT_EQ(GetNumber(p, "rotor.material.E"), 211e9);
  EXPECT_EQ(GetText(p, "backup_bearings.BB1.contact.law"), "linear");
  EXPECT_EQ(GetText(p, "axial_backup_bearings.ABB.side"), "+z");
  EXPECT_EQ(GetText(p, "rotor.reduction.split_planes"), "true");
  EXPECT_EQ(GetText(p, "simulation.rtol"), "1e-07");
}

TEST(ProblemSchemaSet, ChangesExactlyTheNamedValue) {
  ProblemSpec p = Problem();
  const ProblemSpec before = p;
  SetNumber(&p, "axial_backup_bearings.ABB.stiffness", 3e8);
  EXPECT_EQ(p.axial_backup_bearings[0].stiffness, 3e8);
  EXPECT_FALSE(p == before);
  SetNumber(&p, "axial_backup_bearings.ABB.stiffness", 1e8);
  EXPECT_TRUE(p == before);

  SetNumber(&p, "loads.unbalance.U1.phase_deg", -45);
  EXPECT_EQ(p.loads.unbalance[0].phase_deg, -45);
  SetNumber(&p, "rotor.shaft[1].elements", 5);
  EXPECT_EQ(p.rotor.shaft[1].elements, 5);
  SetNumber(&p, "simulation.max_steps", 1e6);
  EXPECT_EQ(p.simulation.max_steps, 1000000);
  SetText(&p, "backup_bearings.BB1.contact.law", "hertz");
  EXPECT_EQ(p.backup_bearings[0].contact.law, ContactSpec::Law::kHertz);
  SetText(&p, "rotor.reduction.static_correction", "false");
  EXPECT_FALSE(p.rotor.reduction.static_correction);
  SetText(&p, "simulation.duration", "0.25");
  EXPECT_EQ(p.simulation.duration, 0.25);
  SetText(&p, "name", "renamed");
  EXPECT_EQ(p.name, "renamed");
}

TEST(ProblemSchemaSet, UnknownPathsGetDidYouMean) {
  ProblemSpec p = Problem();
  TD_EXPECT_THROW_WITH(SetNumber(&p, "backup_bearings.BB1.contact.stifness", 1), InputError,
                       "backup_bearings.BB1.contact.stifness", "did you mean 'contact.stiffness'?");
  TD_EXPECT_THROW_WITH(SetNumber(&p, "backup_bearings.BB3.friction", 1), InputError,
                       "backup_bearings.BB3", "one of backup_bearings (BB1)",
                       "did you mean 'BB1'?");
  TD_EXPECT_THROW_WITH(GetNumber(p, "simulaton.duration"), InputError, "no such key",
                       "did you mean 'simulation.duration'?");
  TD_EXPECT_THROW_WITH(GetNumber(p, "rotor.shaft[7].od"), InputError, "rotor.shaft[7]",
                       "an index of rotor.shaft below 2");
  TD_EXPECT_THROW_WITH(GetNumber(p, "rotor.shaft[99999999999999999999999].od"), InputError,
                       "an index of rotor.shaft below 2");
  TD_EXPECT_THROW_WITH(GetNumber(p, "rotor..shaft"), InputError, "a dotted key path");
  TD_EXPECT_THROW_WITH(GetNumber(p, ""), InputError, "a dotted key path");
}

TEST(ProblemSchemaSet, NonNumericAndInactiveKeysAreClearErrors) {
  ProblemSpec p = Problem();
  TD_EXPECT_THROW_WITH(SetNumber(&p, "backup_bearings.BB1.type", 1), InputError,
                       "backup_bearings.BB1.type", "expected a numeric key",
                       "one of sliding, rolling", "use GetText/SetText");
  TD_EXPECT_THROW_WITH(GetNumber(p, "name"), InputError, "expected a numeric key");
  // AMB1 uses the equivalent model: its PID gains are not in use.
  TD_EXPECT_THROW_WITH(SetNumber(&p, "magnetic_bearings.AMB1.pid.kp", 1), InputError,
                       "magnetic_bearings.AMB1.pid.kp", "a key in use",
                       "only with the current-stiffness model");
  TD_EXPECT_THROW_WITH(SetNumber(&p, "rotor.damping.rayleigh.alpha", 1), InputError,
                       "only with damping: {rayleigh}");
  TD_EXPECT_THROW_WITH(SetText(&p, "backup_bearings.BB1.contact.law", "herz"), InputError,
                       "expected one of linear, hertz, found 'herz'", "did you mean 'hertz'?");
  TD_EXPECT_THROW_WITH(SetText(&p, "simulation.duration", "fast"), InputError,
                       "expected a number > 0, found 'fast'");
}

TEST(ProblemSchemaSet, RangeErrorsReadLikeTheLoaders) {
  ProblemSpec p = Problem();
  // The loader's text for the same value, after its location.
  const auto loader_text = [](const std::string& path, const std::string& value) {
    try {
      LoadProblemFromString(kProblem, "p.yaml", {{path, value}});
    } catch (const InputError& e) {
      const std::string m = e.what();
      return m.substr(m.find(path + ": "));
    }
    return std::string("no error");
  };
  const auto set_text = [&](const std::string& path, double value) {
    try {
      SetNumber(&p, path, value);
    } catch (const InputError& e) {
      const std::string m = e.what();
      return m.substr(m.find(path + ": "));
    }
    return std::string("no error");
  };
  EXPECT_EQ(set_text("backup_bearings.BB1.clearance", -1),
            loader_text("backup_bearings.BB1.clearance", "-1"));
  EXPECT_EQ(set_text("simulation.duration", 0), loader_text("simulation.duration", "0"));
  EXPECT_EQ(set_text("rotor.shaft[0].elements", 0), loader_text("rotor.shaft[0].elements", "0"));
  EXPECT_EQ(set_text("rotor.shaft[0].elements", 2.5),
            loader_text("rotor.shaft[0].elements", "2.5"));
  EXPECT_EQ(set_text("rotor.shaft[0].elements", 1e9),
            loader_text("rotor.shaft[0].elements", "1e9"));
  EXPECT_EQ(set_text("magnetic_bearings.AMB2.ks", 5),
            loader_text("magnetic_bearings.AMB2.ks", "5"));
  EXPECT_THAT(set_text("simulation.rtol", std::nan("")),
              ::testing::HasSubstr("expected a finite number, found nan"));
  EXPECT_THAT(set_text("simulation.rtol", HUGE_VAL),
              ::testing::HasSubstr("expected a finite number, found inf"));
  EXPECT_EQ(p, Problem());  // nothing was set
}

TEST(ProblemSchemaPaths, NumericPathsAreEveryNumberInUse) {
  ProblemSpec p = Problem();
  const std::vector<std::string> paths = NumericPaths(p);
  const std::set<std::string> unique(paths.begin(), paths.end());
  EXPECT_EQ(unique.size(), paths.size());
  for (const char* expected :
       {"speed_rpm", "rotor.material.E", "rotor.shaft[1].id", "rotor.disks.D1.Ip",
        "rotor.damping.modal_ratio", "rotor.reduction.modes", "magnetic_bearings.AMB1.stiffness",
        "magnetic_bearings.AMB2.pid.kd", "backup_bearings.BB1.contact.damping",
        "axial_backup_bearings.ABB.pads", "loads.gravity[2]", "loads.axial_force",
        "loads.unbalance.U1.amount", "drop.time", "simulation.max_steps", "metrics.window"}) {
    EXPECT_EQ(unique.count(expected), 1u) << expected;
  }
  for (const char* absent :
       {"magnetic_bearings.AMB1.pid.kp", "magnetic_bearings.AMB2.stiffness",
        "rotor.damping.rayleigh.alpha", "backup_bearings.BB1.inner_race.inertia",
        "backup_bearings.BB1.housing.mass", "axial_backup_bearings.ABB.ring_points",
        "rotor.reduction.max_frequency", "name", "backup_bearings.BB1.type"}) {
    EXPECT_EQ(unique.count(absent), 0u) << absent;
  }
  // Every listed path reads and writes back.
  for (const auto& path : paths) {
    SCOPED_TRACE(path);
    const double v = GetNumber(p, path);
    SetNumber(&p, path, v);
    EXPECT_EQ(GetNumber(p, path), v);
    EXPECT_EQ(DescribeField(p, path).type == FieldType::kNumber ||
                  DescribeField(p, path).type == FieldType::kInteger,
              true);
  }
  EXPECT_EQ(p, Problem());
  // FieldPaths adds the non-numeric keys; every one reads as text.
  for (const auto& path : FieldPaths(p)) EXPECT_NO_THROW(GetText(p, path)) << path;
}

TEST(ProblemSchemaFields, RegistryDescribesEveryKey) {
  std::set<std::string> patterns;
  for (const FieldInfo& f : ProblemFields()) {
    EXPECT_TRUE(patterns.insert(f.pattern).second) << f.pattern;
    EXPECT_FALSE(f.doc.empty()) << f.pattern;
    if (f.type == FieldType::kNumber) {
      EXPECT_FALSE(f.units.empty()) << f.pattern;
    }
    if (f.type == FieldType::kChoice) {
      EXPECT_GE(f.choices.size(), 2u) << f.pattern;
    }
  }
  EXPECT_EQ(patterns.count("backup_bearings.<name>.contact.stiffness"), 1u);
  EXPECT_EQ(patterns.count("rotor.shaft[i].od"), 1u);
  EXPECT_EQ(patterns.count("loads.gravity[1]"), 1u);
  const ProblemSpec p = Problem();
  const FieldInfo& k = DescribeField(p, "backup_bearings.BB1.contact.stiffness");
  EXPECT_EQ(k.Expected(), "a number > 0");
  EXPECT_FALSE(k.structural);
  EXPECT_TRUE(DescribeField(p, "rotor.shaft[0].od").structural);
  EXPECT_TRUE(DescribeField(p, "backup_bearings.BB1.at").structural);
  EXPECT_EQ(DescribeField(p, "rotor.shaft[0].elements").Expected(), "an integer in [1, 500]");
}

TEST(ProblemSchemaEnums, NameTablesRoundTrip) {
  EXPECT_EQ(ToName(ContactSpec::Law::kHertz), "hertz");
  EXPECT_EQ(ToName(AxialBackupBearingSpec::Side::kMinus), "-z");
  DropSpec::Drive drive = DropSpec::Drive::kOff;
  EXPECT_TRUE(FromName("hold", &drive));
  EXPECT_EQ(drive, DropSpec::Drive::kHold);
  EXPECT_FALSE(FromName("Hold", &drive));
  EXPECT_EQ(NameList<BackupBearingSpec::Type>(), (std::vector<std::string>{"sliding", "rolling"}));
  for (const auto& e : EnumNames<SimulationSpec::RateTolerance>()) {
    SimulationSpec::RateTolerance back{};
    EXPECT_TRUE(FromName(ToName(e.value), &back));
    EXPECT_EQ(back, e.value);
  }
}

TEST(ProblemSchemaEquality, IgnoresProvenanceOnly) {
  const ProblemSpec a = LoadProblemFromString(kProblem, "a.yaml");
  ProblemSpec b = LoadProblemFromString(std::string("\n\n") + kProblem, "b.yaml");
  b.source_file = "elsewhere.yaml";
  EXPECT_NE(a.rotor.disks[0].where.line, b.rotor.disks[0].where.line);
  EXPECT_TRUE(a == b);
  b.rotor.disks[0].Id *= 1 + 1e-15;
  EXPECT_FALSE(a == b);
}

}  // namespace
}  // namespace touchdown::sim
