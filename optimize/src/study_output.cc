// Private: atomic JSON/text output of the studies.
#include "study_output.h"

#include "touchdown/core/error.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace touchdown::optimize {

void WriteTextAtomically(const std::string& dir, const std::string& name, const std::string& text) {
  if (dir.empty()) return;
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const fs::path path = fs::path(dir) / name;
  const fs::path tmp = fs::path(dir) / (name + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw IoError("write", tmp.string(), std::strerror(errno));
  }
  fs::rename(tmp, path);
}

void WriteJsonAtomically(const std::string& dir, const std::string& name, const nlohmann::json& j) {
  WriteTextAtomically(dir, name, j.dump(2) + "\n");
}

nlohmann::json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::vector<std::string> ScenarioNames(const StudySpec& study) {
  std::vector<std::string> names;
  for (const Scenario& s : study.scenarios) names.push_back(s.name);
  return names;
}

}  // namespace touchdown::optimize
