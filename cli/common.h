#pragma once
/// Shared CLI plumbing: loading a problem with --set overrides, the model JSON, and the one
/// mapping from exceptions to exit statuses and messages.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"

namespace touchdown::cli {

/// Parses every --set, loads and validates the problem (throws InputError).
sim::ProblemSpec LoadSpec(const CommonOptions& options);

/// Loads and assembles the model (throws InputError).
std::shared_ptr<const sim::Model> LoadModel(const CommonOptions& options);

/// Prints the model's warnings (implausible values, an unstable levitated system) to standard
/// error, one "warning: ..." line each.
void PrintWarnings(const sim::Model& model);

/// The `info --json` object (docs/outputs.md): nodes, elements, length (m), mass (kg), Ip, Id_cg
/// (kg m^2), cg (m), reduced modes, speed_rpm, and `components` {name: {type, at (m), node, ...}}
/// with each component's geometry where it has one: disk mass (kg), Ip, Id (kg m^2); bb bb_type,
/// clearance and journal_radius (m); abb radius, airgap (m), side, pads (and ring_model for
/// pads = 0: "seed" or "distributed").
nlohmann::json InfoJson(const sim::Model& m);

/// InfoJson plus what a drawing of the rotor needs (written by `simulate` as DIR/model.json):
/// `node_z` (m, one per node) and `shaft`: one {z0, z1, od, id} per element (m).
nlohmann::json ModelJson(const sim::Model& m);

/// What the command is doing, for messages about failures that carry no context of their own
/// (out of memory, a library's exception): "loading problems/x.yaml". Nested stages restore the
/// outer one when they end.
class Stage {
 public:
  explicit Stage(std::string what);
  ~Stage();
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;
  static const std::string& Current();  ///< "" outside any stage

 private:
  std::string previous_;
  int uncaught_;
};

/// The exit status and message (printed on stderr, prefixed "error: ") for an exception thrown
/// by a command: InputError 2; IoError 1; out of memory, a JSON library's error, a number
/// that does not convert (std::invalid_argument / std::out_of_range) 2, said with the stage and
/// never as the library's raw text; any other exception 1.
int ReportException(std::exception_ptr e);

/// Runs `body`, storing its exit status in g_exit_status; exceptions through ReportException.
template <typename F>
void RunCommand(F&& body) {
  try {
    g_exit_status = body();
  } catch (...) {
    g_exit_status = ReportException(std::current_exception());
  }
}

}  // namespace touchdown::cli
