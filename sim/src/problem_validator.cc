// ValidateProblem: the loader's checks on a ProblemSpec, without the YAML text.
#include "problem_validator.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "problem_schema_registry.h"
#include "touchdown/sim/problem_schema.h"

namespace touchdown::sim {

namespace {

constexpr double kPositionTolerance = 1e-9;  ///< relative to rotor length, for `at` at the ends

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none defined" : s;
}

class Checker {
 public:
  explicit Checker(const ProblemSpec& spec) : spec_(spec) {}

  void Fail(const SourceLocation& where, const std::string& path, const std::string& expected,
            const std::string& found, const std::string& hint = "") {
    findings_.push_back({where, path, expected, found, hint});
  }
  SourceLocation File() const { return SourceLocation{spec_.source_file}; }

  void Run() {
    if (spec_.rotor.shaft.empty())
      Fail(File(), "rotor.shaft", "at least one shaft section", "an empty sequence");
    double length = 0;
    for (const auto& s : spec_.rotor.shaft) length += s.length;
    for (const auto& g : schema::Groups()) CheckGroup(g, length);
    CheckNames();
    CheckTable();
    CheckDrop();
    CheckMetrics();
  }

  std::vector<ProblemFinding> findings_;

 private:
  void CheckGroup(const schema::Group& g, double length) {
    const std::size_t n = g.count(spec_);
    for (std::size_t i = 0; i < n; ++i) {
      const void* object = g.item(const_cast<ProblemSpec&>(spec_), i);
      const SourceLocation where = g.where(spec_, i);
      for (const auto& f : g.fields) {
        if (!f.IsActive(object)) continue;
        const bool numeric =
            f.info.type == FieldType::kNumber || f.info.type == FieldType::kInteger;
        if (!numeric) continue;
        const std::string path = g.KeyPath(spec_, i, f);
        const double v = f.get_number(object);
        if (const std::string expected = schema::NumberExpectation(f, v); !expected.empty()) {
          Fail(where, path, expected, FormatNumber(v));
          continue;
        }
        if (f.key == "at") CheckAt(v, length, where, path);
      }
      if (g.prefix == "rotor.shaft") {
        const auto& s = spec_.rotor.shaft[i];
        if (s.id >= s.od && std::isfinite(s.od) && s.od > 0) {
          Fail(where, g.ItemPath(spec_, i) + ".id",
               "an inner diameter below od = " + FormatNumber(s.od) + " m", FormatNumber(s.id));
        }
      }
      if (g.prefix == "axial_backup_bearings") {
        const auto& a = spec_.axial_backup_bearings[i];
        if (a.pads == 1 || a.pads == 2) {
          Fail(where, g.ItemPath(spec_, i) + ".pads",
               "0 (a continuous ring) or a number of pads >= 3", FormatNumber(a.pads));
        }
      }
    }
  }

  void CheckAt(double at, double length, const SourceLocation& where, const std::string& path) {
    const double tol = kPositionTolerance * length;
    if (at < -tol || at > length + tol) {
      Fail(
          where, path, "a position in [0, " + FormatNumber(length) + "] m", FormatNumber(at),
          "the rotor is " + FormatNumber(length) + " m long, z = 0 at the start of rotor.shaft[0]");
    }
  }

  void CheckNames() {
    struct Used {
      std::string name, path;
      SourceLocation where;
    };
    std::vector<Used> used;
    for (const auto& g : schema::Groups()) {
      if (g.kind != schema::Group::Kind::kNamed) continue;
      for (std::size_t i = 0; i < g.count(spec_); ++i) {
        const std::string name = g.name(spec_, i);
        const std::string path = g.ItemPath(spec_, i);
        const SourceLocation where = g.where(spec_, i);
        const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
          return std::isalnum(c) != 0 || c == '_' || c == '-';
        });
        if (!ok) {
          Fail(where, path, "a component name of letters, digits, '_' and '-'", Quote(name),
               "names appear in --set paths and channel names such as <name>.x");
        }
        const auto it =
            std::find_if(used.begin(), used.end(), [&](const Used& u) { return u.name == name; });
        if (it != used.end()) {
          Fail(where, path, "a component name not used by another component", Quote(name),
               "already used by " + it->path + " at " + it->where.ToString());
        }
        used.push_back({name, path, where});
      }
    }
  }

  void CheckTable() {
    const auto& table = spec_.loads.axial_force_table;
    for (std::size_t i = 0; i < table.size(); ++i) {
      const std::string row = "loads.axial_force.table[" + std::to_string(i) + "]";
      for (int k = 0; k < 2; ++k) {
        if (!std::isfinite(table[i][k]))
          Fail(File(), row + "[" + std::to_string(k) + "]", "a finite number",
               FormatNumber(table[i][k]));
      }
      if (i > 0 && table[i][0] <= table[i - 1][0]) {
        Fail(File(), row + "[0]",
             "a time after the previous row's " + FormatNumber(table[i - 1][0]) + " s",
             FormatNumber(table[i][0]));
      }
    }
  }

  template <class Spec>
  static std::vector<std::string> Names(const std::vector<Spec>& specs) {
    std::vector<std::string> names;
    for (const auto& s : specs) names.push_back(s.name);
    return names;
  }

  void CheckNameList(const std::vector<std::string>& names, const std::vector<std::string>& allowed,
                     const std::string& path, const std::string& what) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string item = path + "[" + std::to_string(i) + "]";
      if (std::find(allowed.begin(), allowed.end(), names[i]) == allowed.end()) {
        Fail(File(), item, "the name of " + what + " (" + JoinNames(allowed) + ")", Quote(names[i]),
             DidYouMeanHint(names[i], allowed));
      } else if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) !=
                 names.begin() + static_cast<long>(i)) {
        Fail(File(), item, "each name once", Quote(names[i]) + " again");
      }
    }
  }

  void CheckDrop() {
    if (!spec_.drop.fail_all) {
      CheckNameList(spec_.drop.fail, Names(spec_.magnetic_bearings), "drop.fail",
                    "a magnetic bearing");
    }
    const auto& drop = spec_.drop;
    const auto& sim = spec_.simulation;
    if (std::isfinite(drop.time) && std::isfinite(sim.duration) && drop.time >= sim.duration) {
      Fail(File(), "drop.time",
           "drop.time (" + FormatNumber(drop.time) +
               " s) before the end of the run (simulation.duration " + FormatNumber(sim.duration) +
               " s)",
           FormatNumber(drop.time));
    }
  }

  void CheckMetrics() {
    CheckNameList(spec_.metrics.bearings, Names(spec_.backup_bearings), "metrics.bearings",
                  "a radial backup bearing");
    const double window = spec_.metrics.window;
    const double fs = spec_.simulation.sample_rate;
    if (window > 0 && fs > 0 && std::isfinite(fs) && window * fs < 1.0) {
      Fail(File(), "metrics.window",
           "0, all, or a window of at least one sample (>= " + FormatNumber(1.0 / fs) + " s)",
           FormatNumber(window));
    }
  }

  const ProblemSpec& spec_;
};

}  // namespace

std::vector<ProblemFinding> CheckProblem(const ProblemSpec& spec) {
  Checker checker(spec);
  checker.Run();
  return std::move(checker.findings_);
}

void ValidateProblem(const ProblemSpec& spec) {
  const std::vector<ProblemFinding> findings = CheckProblem(spec);
  if (!findings.empty()) throw findings.front().ToError();
}

}  // namespace touchdown::sim
