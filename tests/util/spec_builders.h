#pragma once
/// Problem fixtures for known-answer tests: programmatic specs (no YAML needed), the short-rotor
/// drop as YAML, and assembling and running a drop from YAML with --set style overrides.
#include <memory>
#include <string>
#include <vector>

#include "touchdown/sim/problem_spec.h"

namespace touchdown::sim {
struct Model;              // touchdown/sim/model.h
struct SimulationSummary;  // touchdown/sim/simulator.h
}  // namespace touchdown::sim

namespace touchdown::testing {

/// A 0.2 m, 50 mm steel shaft (4 elements) with a 5 kg disk (Ip 0.01 kg m^2) at mid-span,
/// vertical (gravity -z), held laterally by two radial AMBs that stay on; the axial AMB fails at
/// 1 ms and the rotor settles on a 3-pad ABB at z = 0 (side -z, R = 0.03 m, airgap 0.1 mm,
/// K 1e6 N/m, C 2e3 N s/m, mu 0.2) spinning at 150 rpm with the drive off. The pads' braking
/// torque stops it at t_drop + Ip_total Omega0 / (mu m g R) (0.36 s at mu 0.2): from the drop
/// to the stop, axially at rest at both ends, the pads' normal impulse is m g (t - t_drop).
/// Rigid body plus one flexible mode (no static correction: the short shaft is stiff); by default
/// a 0.6 s record at 5 kHz, about 3000 steps and a few tens of milliseconds.
std::string SpinDownProblemYaml(double duration = 0.6, int sample_rate = 5000);

/// Mass (kg) and polar inertia (kg m^2) of that rotor, computed from its geometry.
double SpinDownMass();
double SpinDownIp();

/// Steel of Friswell et al. (E 211 GPa, G 81.2 GPa, rho 7810 kg/m^3).
sim::MaterialSpec Steel();

/// A uniform shaft of one section, no components.
sim::ProblemSpec UniformShaft(double length, double od, int elements,
                              const sim::MaterialSpec& material = Steel(), double id = 0);

/// Adds an isotropic, undamped support at z.
void AddSupport(sim::ProblemSpec* p, const std::string& name, double at, double k, double c = 0);

/// Adds a disk by mass properties.
void AddDisk(sim::ProblemSpec* p, const std::string& name, double at, double mass, double Ip,
             double Id);

/// Friswell et al. (2010) Example 5.9.1: 1.5 m, 50 mm shaft in `elements` elements, steel disks
/// (od 0.28 and 0.35 m, width 70 mm, bore 50 mm) at 0.5 and 1.0 m, supports 1 MN/m at the ends.
sim::ProblemSpec FriswellTwoDisk(int elements);

/// The short, stiff rotor of the drop tests as YAML (`name` and `rotor`): 0.5 m of 0.1 m steel
/// shaft in ten 50 mm elements, a 20 kg disk at mid-span (50.67 kg in all), symmetric about
/// z = 0.25 m, 6 modes, undamped. `rotor_extra` goes inside the rotor map (lines indented by two
/// spaces, e.g. "  damping: {modal_ratio: 0.01}\n"); the caller appends the other sections.
std::string ShortRotorYaml(const std::string& rotor_extra = "");

/// ShortRotorYaml with modal damping 0.01 on two equivalent AMBs (AMB1, AMB2 at z = 0.1 and
/// 0.4 m: 2e6 N/m, 2e3 N s/m) with a sliding backup bearing next to each (BB1, BB2 at z = 0.05
/// and 0.45 m: clearance 0.25 mm, journal radius 50 mm, linear contact 1e8 N/m and 1e3 N s/m,
/// friction 0.1). Not spinning, gravity -y; both AMBs fail at 10 ms (no decay). 50 ms at
/// 200 kHz, rtol 1e-8, atol 1e-12, metrics window 10 ms. Overrides select the case.
std::string ShortRotorDrop();

/// ShortRotorYaml (no structural damping) on two radial AMBs that stay on (AMB1, AMB2 at z = 0.1
/// and 0.4 m: 2e6 N/m, 2e3 N s/m) and an axial AMB (AAMB, 1e6 N/m, 2e3 N s/m) that fails at
/// 10 ms (no decay); a constant axial force of 2000 N along +z then pushes the rotor across the
/// 0.2 mm airgap onto a ring ABB at z = 0.05 m (side +z, R 0.08 m, 1e8 N/m, 2e4 N s/m, mu 0.2).
/// No gravity, 3000 rpm, drive off; 3 s at 2 kHz, rtol 1e-7, atol 1e-11, one metrics window.
std::string AxialShortRotorYaml();

/// Loads `yaml` (source "<inline>") with the overrides `sets` ("PATH=VALUE", as for --set) and
/// assembles the model.
std::shared_ptr<const sim::Model> AssembleFromYaml(const std::string& yaml,
                                                   const std::vector<std::string>& sets = {});

/// Simulates `model` with default options, writing the time series and summary to
/// `output_dir` (nothing is written if empty).
sim::SimulationSummary RunDrop(const sim::Model& model, const std::string& output_dir = "");

/// RunDrop(*AssembleFromYaml(yaml, sets), output_dir).
sim::SimulationSummary RunDrop(const std::string& yaml, const std::vector<std::string>& sets = {},
                               const std::string& output_dir = "");

}  // namespace touchdown::testing
