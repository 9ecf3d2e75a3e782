#pragma once
// Shared fixtures of the identify tests: a small vertical machine whose axial AMB fails (the
// rotor lands on a 3-pad ABB under its weight while the radial AMBs hold), and scratch folders.
#include <filesystem>
#include <fstream>
#include <string>

namespace touchdown::identify::testing_util {

// 1 m shaft, 46 kg disk, 107 kg in all; ABB (3 pads, -z face) at the lower end. K = 2e8 N/m,
// C = 5e3 N s/m, mu = 0.1: the rotor falls 0.2 mm in 6.4 ms, then bounces at about 220 Hz.
inline constexpr const char* kVerticalProblem = R"(rotor:
  shaft:
    - {length: 0.05, od: 0.1, elements: 1}
    - {length: 0.45, od: 0.1, elements: 4}
    - {length: 0.5, od: 0.1, elements: 4}
  disks:
    D1: {at: 0.5, od: 0.4, id: 0.1, width: 0.05}
  damping: {modal_ratio: 0.01}
  reduction: {modes: 4}
magnetic_bearings:
  AMB1: {type: radial, at: 0.05, stiffness: 1e7, damping: 1e4}
  AMB2: {type: radial, at: 1.0, stiffness: 1e7, damping: 1e4}
  AAMB: {type: axial, at: 1.0, stiffness: 2e7, damping: 3e4}
axial_backup_bearings:
  ABB: {at: 0.0, side: -z, radius: 0.05, airgap: 0.2e-3, stiffness: 2e8, damping: 5e3,
        friction: 0.1, pads: 3}
loads:
  gravity: [0, 0, -9.81]
  unbalance: {U1: {at: 0.5, amount: 1e-4}}
speed_rpm: 6000
drop: {time: 0.002, fail: [AAMB], drive: off}
simulation: {duration: 0.03, sample_rate: 5000, rtol: 1e-9, atol: 1e-12}
)";

struct Scratch {
  explicit Scratch(const std::string& name)
      : path((std::filesystem::temp_directory_path() / ("touchdown_test_" + name)).string()) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~Scratch() { std::filesystem::remove_all(path); }
  std::string path;
};

inline void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace touchdown::identify::testing_util
