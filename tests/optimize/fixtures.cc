#include "optimize/fixtures.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace touchdown::testing {

std::string FreshTempDir(const std::string& name) {
  namespace fs = std::filesystem;
  // One per process: ctest runs the tests of one fixture in parallel processes.
  const fs::path dir =
      fs::temp_directory_path() / ("td_opt_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string WriteTextFile(const std::string& dir, const std::string& name,
                          const std::string& text) {
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace touchdown::testing
