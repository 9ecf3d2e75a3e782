problem: vertical_flywheel.yaml
data: ../tests/data/abb_identify/drop_15000rpm.csv
fit: {ABB.z: {sigma: 2e-7}}
window: {from: .nan, to: .inf}
parameters: {axial_backup_bearings.ABB.stiffness: {initial: 1e8}}
