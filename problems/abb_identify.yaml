# Identification of the axial backup bearing of the vertical flywheel (vertical_flywheel.yaml):
# stiffness K_ABB, damping C_ABB and friction mu_ABB of its 3-pad ABB from two axial drop tests
# at 15000 and 7500 rpm. In an axial drop test only the axial AMB is switched off: the rotor
# (224 kg) falls through the 0.25 mm airgap onto the pads and bounces to rest while the radial
# AMBs keep it centred, so the only brake on the spin is the ABB's friction.
#
# The measured files are synthetic (docs/identify.md shows how they were made with
# `touchdown synthesize`): the simulated drop with K = 3e8 N/m, C = 1e4 N s/m, mu = 0.1, sampled
# at 10 kHz, with sensor noise 0.2 um on the gap, 50 N on the ABB force and 0.01 rad/s on the
# speed (rtol 1e-10). The fit simulates at rtol 1e-9 (docs/identify.md: central differences)
# and starts far from these values.
#
#   touchdown identify problems/abb_identify.yaml -o out/abb_identify
problem: vertical_flywheel.yaml
data:
  - file: ../tests/data/abb_identify/drop_15000rpm.csv
    overrides: {drop.fail: [AAMB], speed_rpm: 15000, simulation.sample_rate: 10000,
                simulation.rtol: 1e-9}
  - file: ../tests/data/abb_identify/drop_7500rpm.csv
    overrides: {drop.fail: [AAMB], speed_rpm: 7500, simulation.sample_rate: 10000,
                simulation.rtol: 1e-9}
fit:
  ABB.z: {sigma: 2e-7}       # m, gap sensor
  ABB.force: {sigma: 50}     # N, load cells under the pads (sum)
  rotor.speed: {sigma: 0.01} # rad/s, tachometer
window: {from: 0.02, to: 0.07}   # from the drop to 43 ms after the landing
parameters:
  axial_backup_bearings.ABB.stiffness: {initial: 1e8, lower: 1e6, upper: 1e10}
  axial_backup_bearings.ABB.damping: {initial: 3e3, lower: 0, upper: 1e6}
  axial_backup_bearings.ABB.friction: {initial: 0.3, lower: 0, upper: 1}
options: {start_from_equation_error: true, max_iterations: 30, function_tolerance: 1e-6,
          parameter_tolerance: 1e-6}
