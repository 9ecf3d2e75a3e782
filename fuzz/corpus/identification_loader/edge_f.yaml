problem: vertical_flywheel.yaml
data: ../tests/data/abb_identify/drop_15000rpm.csv
fit: {ABB.z: {sigma: 2e-7}}
parameters: {simulation.sample_rate: {initial: 1e300}}
window: {from: 0, to: 1e-300}
