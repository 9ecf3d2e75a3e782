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
