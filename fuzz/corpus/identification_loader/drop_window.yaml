problem: vertical_flywheel.yaml
data:
  - file: ../tests/data/abb_identify/drop_7500rpm.csv
    overrides: {drop.fail: [AAMB], speed_rpm: 7500}
    window: {from: 0.02, to: 0.05}
fit: {rotor.speed: {sigma: 0.01}}
parameters:
  axial_backup_bearings.ABB.friction: {initial: 0.3, lower: 0, upper: 1}
options: {loss: cauchy, max_iterations: 5}
