problem: vertical_flywheel.yaml
data: ../tests/data/abb_identify/drop_15000rpm.csv
fit: {ABB.z: {sigma: 2e-7}}
parameters: {simulation.duration: {initial: -0.0}}
