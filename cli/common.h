#pragma once
/// Shared CLI plumbing: loading a problem with --set overrides, JSON printing.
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

/// The `info --json` object (SPEC sec. 3): nodes, elements, length (m), mass (kg), Ip, Id_cg
/// (kg m^2), cg (m), reduced modes, speed_rpm, and `components` {name: {type, at (m), node, ...}}
/// with each component's geometry where it has one: disk mass (kg), Ip, Id (kg m^2); bb bb_type,
/// clearance and journal_radius (m); abb radius, airgap (m), side, pads (and ring_model for
/// pads = 0: "seed" or "distributed").
nlohmann::json InfoJson(const sim::Model& m);

/// InfoJson plus what a drawing of the rotor needs (written by `simulate` as DIR/model.json):
/// `node_z` (m, one per node) and `shaft`: one {z0, z1, od, id} per element (m).
nlohmann::json ModelJson(const sim::Model& m);

/// Writes `j` (indented) to dir/name, creating dir; throws std::runtime_error naming the path.
void WriteJsonFile(const std::string& dir, const std::string& name, const nlohmann::json& j);

/// Writes `text` to dir/name, creating dir; checks every write and the close, throws
/// std::runtime_error naming the path.
void WriteTextFile(const std::string& dir, const std::string& name, const std::string& text);

/// Runs `body`, mapping InputError to exit status 2 and other exceptions to 1 (message on stderr).
template <typename F>
void RunCommand(F&& body) {
  try {
    g_exit_status = body();
  } catch (const sim::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    g_exit_status = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    g_exit_status = 1;
  }
}

}  // namespace touchdown::cli
