#pragma once
/// Provenance of an output directory: every command that writes a directory also writes
///   - DIR/problem.yaml: the resolved problem (the problem after every --set override), and
///   - DIR/run.json: the run record (command line, problem path, overrides, tool version and git
///     commit, problem hash, start time, wall time, status and exit status),
/// and stamps each JSON file it writes with a `provenance` object {command, problem,
/// problem_name, problem_hash, source_hash, overrides, run_id}, so that `report` can tell when the
/// files of a directory come from different problems, overrides or runs. See docs/outputs.md.
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "touchdown/sim/problem_spec.h"

namespace touchdown::cli {

/// Project version (e.g. "0.1.0") and the git commit the executable was built from
/// ("<40 hex>[-dirty]" or "unknown"); both baked in at build time.
std::string ToolVersion();
std::string ToolCommit();

/// Stores the process's command line for run records (called once by main).
void SetCommandLine(int argc, char** argv);

/// One command's run.
class RunRecord {
 public:
  /// Starts the clock. `problem_path` and `overrides` as given on the command line.
  RunRecord(std::string command, std::string problem_path, std::vector<std::string> overrides);

  /// Records the loaded problem: its name, its resolved YAML text and the hashes.
  void SetProblem(const sim::ProblemSpec& spec);

  /// The resolved problem as YAML (after SetProblem).
  const std::string& resolved_yaml() const { return resolved_yaml_; }
  /// "fnv1a64:<16 hex>" of sim::WriteProblemYaml of the problem with its overrides (after
  /// SetProblem): equal problems have equal hashes, whatever file and overrides gave them.
  const std::string& problem_hash() const { return problem_hash_; }
  /// The same of the problem file's text alone (no overrides): which problem it is.
  const std::string& source_hash() const { return source_hash_; }
  const std::string& run_id() const { return run_id_; }

  /// {command, problem, problem_name, problem_hash, source_hash, overrides, run_id}: stamped
  /// into each JSON output.
  nlohmann::json Provenance() const;
  /// The whole run.json: Provenance() plus command_line, overrides, version, commit,
  /// start_time (ISO 8601 UTC), wall_time (s, so far), status ("running", "completed",
  /// "rotor_stopped", "failed", "ok") and exit_status (null while running), outputs (names).
  nlohmann::json RunJson(const std::string& status, int exit_status,
                         const std::vector<std::string>& outputs) const;

 private:
  std::string command_, problem_path_, problem_name_;
  std::vector<std::string> overrides_;
  std::string resolved_yaml_, problem_hash_, source_hash_, run_id_, start_time_;
  std::chrono::steady_clock::time_point start_;
};

/// FNV-1a 64-bit hash of `text` as "fnv1a64:<16 hex digits>" (identity, not security).
std::string HashText(const std::string& text);

/// The resolved problem as YAML text: sim::WriteProblemYaml of `spec` (every key, the overrides
/// already applied, numbers in shortest round-trip form; it reloads to a spec equal to `spec`)
/// behind a comment naming the problem file and the --set overrides.
std::string ResolvedProblemYaml(const sim::ProblemSpec& spec, const std::string& problem_path,
                                const std::vector<std::string>& overrides);

}  // namespace touchdown::cli
