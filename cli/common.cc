#include "common.h"

namespace touchdown::cli {

sim::ProblemSpec LoadSpec(const CommonOptions& options) {
  std::vector<sim::Override> overrides;
  for (const std::string& s : options.sets) overrides.push_back(sim::ParseOverride(s));
  return sim::LoadProblem(options.problem, overrides);
}

std::shared_ptr<const sim::Model> LoadModel(const CommonOptions& options) {
  return sim::AssembleModel(LoadSpec(options));
}

}  // namespace touchdown::cli
