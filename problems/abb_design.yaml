# ABB design study of the turbo rotor (problems/turbo_2400kg.yaml): the contact radius, stiffness,
# damping and pad friction of the axial backup bearing that minimise the drop severity vval_max
# in the worst of three process thrusts, with the distributed ring law. Run with
#     touchdown optimize problems/abb_design.yaml -o out/abb_design --threads 2
# What it measures: docs/optimize.md ("Ready studies"); one run's outcome, cost and sizing:
# docs/notes/abb-design-study.md.
problem: turbo_2400kg.yaml
scenarios:
  # The thrust that pushes the rotor onto the +z ring when the AMBs fail; every scenario uses
  # the distributed ring (docs/physics.md section 8.3) and a shorter record than the file's 1 s:
  # 0.6 s holds the drop at 0.05 s and the first 0.55 s of contact, where vval_max peaks (0.1 s
  # windows), at about 60 % of the cost of the full record.
  thrust_0kN:
    {loads.axial_force: 0, axial_backup_bearings.ABB.ring_model: distributed,
     simulation.duration: 0.6}
  thrust_10kN:
    {loads.axial_force: 10000, axial_backup_bearings.ABB.ring_model: distributed,
     simulation.duration: 0.6}
  thrust_20kN:
    {loads.axial_force: 20000, axial_backup_bearings.ABB.ring_model: distributed,
     simulation.duration: 0.6}
ensemble:
  # The unbalance phase is the nuisance that makes one run's vval_max scatter by about 10 %;
  # every design point sees the same three phases (common random numbers).
  members: 3
  seed: 1
  vary:
    loads.unbalance.U1.phase_deg: {uniform: [0, 360]}
variables:
  # R_ABB up to the 0.14 m rim of the 0.28 m runner disk.
  axial_backup_bearings.ABB.radius:    {lower: 0.08, upper: 0.14, initial: 0.12}
  axial_backup_bearings.ABB.stiffness: {lower: 1e8, upper: 2e9, initial: 5e8, scale: log}
  axial_backup_bearings.ABB.damping:   {lower: 2e3, upper: 5e4, initial: 1e4, scale: log}
  axial_backup_bearings.ABB.friction:  {lower: 0.05, upper: 0.3, initial: 0.1}
objective: {metric: vval_max, over_ensemble: mean, over_scenarios: max}
# The ABB may not be loaded much harder than the initial design loads it: its worst-case mean
# peak force (9.6e4 N, at 20 kN thrust) plus 25 %. A softer or better-damped ring that lowers
# vval_max is welcome, one that slams the runner harder is not.
constraints: [{metric: peak_force.ABB, over_ensemble: mean, over_scenarios: max, max: 1.2e5}]
algorithm: LN_COBYLA
initial_step: 0.25
max_evaluations: 16
validation: {members: 8, seed: 2}
