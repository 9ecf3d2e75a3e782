problem: vertical_flywheel.yaml
data: ../tests/data/abb_identify/drop_15000rpm.csv
fit: {ABB.z: {sigma: 2e-7}, ABB.tilt: {sigma: 1e-5}}
window: [{from: 0.02, to: 0.04}, {from: 0.05, to: 0.06}]
parameters:
  axial_backup_bearings.ABB.stiffness: {initial: 1e8}
options: {method: equation_error, loss: huber, loss_scale: 2, threads: 1, relative_step: 1e-4,
          max_condition: 1e6, max_relative_std_error: 0.2}
