problem: vertical_flywheel.yaml
ensemble: {members: 2, seed: 3, vary: {loads.unbalance.U1.phase_deg: {uniform: [0, 360]}}}
variables:
  axial_backup_bearings.ABB.stiffness: {lower: 1e7, upper: 1e9, initial: 1e8, scale: log}
  axial_backup_bearings.ABB.friction: {lower: 0.05, upper: 0.3}
objective: {metric: vval_max}
sensitivity: {method: oat, step: auto, metrics: [vval_max, peak_force.ABB]}
