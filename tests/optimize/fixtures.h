#pragma once
/// Fixtures of the study tests: a tiny vertical rotor whose spin-down on its ABB has a closed
/// form, temporary directories and files.
#include <string>

namespace touchdown::testing {

/// A 0.2 m, 50 mm steel shaft (4 elements) with a 5 kg disk (Ip 0.01 kg m^2) at mid-span,
/// vertical (gravity -z), held laterally by two radial AMBs that stay on; the axial AMB fails at
/// 1 ms and the rotor settles on a 3-pad ABB at z = 0 (side -z, R = 0.03 m, airgap 0.1 mm,
/// K 1e6 N/m, C 2e3 N s/m, mu 0.2) spinning at 150 rpm with the drive off. The pads' braking
/// torque stops it at t_drop + Ip_total Omega0 / (mu m g R) (0.36 s at mu 0.2): from the drop
/// to the stop, axially at rest at both ends, the pads' normal impulse is m g (t - t_drop).
/// Rigid body plus one flexible mode (no static correction: the short shaft is stiff), 0.6 s
/// record at 5 kHz; a run takes about 3000 steps and a few tens of milliseconds.
std::string SpinDownProblemYaml();

/// Mass (kg) and polar inertia (kg m^2) of that rotor, computed from its geometry.
double SpinDownMass();
double SpinDownIp();

/// A fresh, empty directory under the system temp dir named after `name` (removed first).
std::string FreshTempDir(const std::string& name);

/// Writes `text` to dir/name and returns the path.
std::string WriteTextFile(const std::string& dir, const std::string& name, const std::string& text);

}  // namespace touchdown::testing
