problem: turbo_2400kg.yaml
scenarios:
  low: {loads.axial_force: 0}
  high: {loads.axial_force: 2e4, axial_backup_bearings.ABB.ring_model: distributed}
ensemble:
  members: 3
  seed: 7
  vary:
    backup_bearings.BB1.friction: {normal: {mean: 0.15, std: 0.02}, truncate: [0.1, 0.2]}
    axial_backup_bearings.ABB.stiffness: {lognormal: {median: 5e8, sigma: 0.3}}
metrics: [vval_max, peak_force.ABB]
sweep:
  axial_backup_bearings.ABB.radius: {from: 0.05, to: 0.14, steps: 4}
  backup_bearings.BB1.friction: {values: [0.1, 0.2]}
