problem: vertical_flywheel.yaml
variables:
  axial_backup_bearings.ABB.damping: {lower: 1e3, upper: 1e5, scale: log}
  axial_backup_bearings.ABB.friction: {lower: 0.05, upper: 0.3}
sensitivity: {method: morris, trajectories: 4, levels: 4, seed: 1, metrics: [stop_time]}
