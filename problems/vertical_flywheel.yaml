# Vertical flywheel rotor on AMBs: the axial backup bearing (ABB) at the lower end carries the
# rotor weight after the drop, combined with the lower radial backup bearing at the same node
# (a combined axial-radial backup bearing, as is common in vertical machines; seed paper I.A).
# z runs upward from the lower shaft end; gravity acts along -z.
#
# Mass: shaft 7810 * pi/4 * 0.1^2 * 1.2 = 73.6 kg, flywheel 7810 * pi/4 * (0.6^2 - 0.1^2) * 0.07
# = 150.3 kg, total 223.9 kg, weight 2.20 kN.
name: vertical-flywheel
rotor:
  material: {E: 211e9, G: 81.2e9, rho: 7810}
  shaft:
    - {length: 0.05, od: 0.1, elements: 1}    # 0.00-0.05: lower journal, BB_low + ABB at 0.05
    - {length: 0.20, od: 0.1, elements: 4}    # 0.05-0.25: AMB_low rotor at 0.25
    - {length: 0.35, od: 0.1, elements: 7}    # 0.25-0.60: flywheel hub at 0.60
    - {length: 0.35, od: 0.1, elements: 7}    # 0.60-0.95: AMB_up rotor at 0.95
    - {length: 0.10, od: 0.1, elements: 2}    # 0.95-1.05: thrust disk (AAMB) at 1.05
    - {length: 0.10, od: 0.1, elements: 2}    # 1.05-1.15: upper journal, BB_up at 1.15
    - {length: 0.05, od: 0.1, elements: 1}    # 1.15-1.20: end
  disks:
    flywheel: {at: 0.60, od: 0.6, id: 0.1, width: 0.07}
    thrust_disk: {at: 1.05, od: 0.25, id: 0.1, width: 0.02}
  damping: {modal_ratio: 0.01}
  reduction: {modes: 12}
magnetic_bearings:
  AMB_low: {type: radial, at: 0.25, stiffness: 1e7, damping: 1e4}
  AMB_up: {type: radial, at: 0.95, stiffness: 1e7, damping: 1e4}
  AAMB: {type: axial, at: 1.05, stiffness: 2e7, damping: 3e4}   # carries the weight before the drop
backup_bearings:
  BB_low: {type: sliding, at: 0.05, clearance: 0.2e-3, journal_radius: 0.05,
           contact: {law: linear, stiffness: 2e8, damping: 2e3}, friction: 0.1}
  BB_up: {type: rolling, at: 1.15, clearance: 0.2e-3, journal_radius: 0.05,
          contact: {law: hertz, stiffness: 5e9, damping: 2e3}, friction: 0.1,
          inner_race: {inertia: 2e-3, drag_torque: 0.05}}
axial_backup_bearings:
  # Lower face of the combined bearing: catches the falling rotor (side -z), 3 pads.
  ABB: {at: 0.05, side: -z, radius: 0.06, airgap: 0.25e-3, stiffness: 3e8, damping: 1e4,
        friction: 0.1, pads: 3}
loads:
  gravity: [0, 0, -9.81]
  axial_force: 0
  unbalance: {U1: {at: 0.60, amount: 2e-4, phase_deg: 0}}
speed_rpm: 15000
drop: {time: 0.02, decay: 0.001, drive: off}     # `fail` absent: every AMB fails
simulation: {duration: 0.3, sample_rate: 20000, rtol: 1e-6, atol: 1e-10}
metrics: {window: 0.05}
