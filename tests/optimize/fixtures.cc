#include "optimize/fixtures.h"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace touchdown::testing {

std::string SpinDownProblemYaml() {
  return R"(name: spin-down
rotor:
  material: {E: 211e9, G: 81.2e9, rho: 7810}
  shaft:
    - {length: 0.2, od: 0.05, elements: 4}
  disks:
    disk: {at: 0.1, mass: 5, Ip: 0.01, Id: 0.006}
  reduction: {modes: 1, static_correction: false}
magnetic_bearings:
  AMB1: {type: radial, at: 0.05, stiffness: 1e6, damping: 1e3}
  AMB2: {type: radial, at: 0.15, stiffness: 1e6, damping: 1e3}
  AAMB: {type: axial, at: 0.2, stiffness: 1e6, damping: 2e3}
axial_backup_bearings:
  ABB: {at: 0.0, side: -z, radius: 0.03, airgap: 0.1e-3, stiffness: 1e6, damping: 2e3,
        friction: 0.2, pads: 3}
loads:
  gravity: [0, 0, -9.81]
speed_rpm: 150
drop: {time: 0.001, fail: [AAMB], decay: 0, drive: off}
simulation: {duration: 0.6, sample_rate: 5000, rtol: 1e-6, atol: 1e-9}
metrics: {window: 0}
)";
}

double SpinDownMass() {
  const double shaft = 0.2 * M_PI * 0.025 * 0.025 * 7810;
  return shaft + 5.0;
}

double SpinDownIp() {
  const double shaft = 0.2 * M_PI * 0.025 * 0.025 * 7810;
  return 0.5 * shaft * 0.025 * 0.025 + 0.01;
}

std::string FreshTempDir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("td_opt_" + name);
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
