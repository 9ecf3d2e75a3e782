problem: vertical_flywheel.yaml
data: ../tests/data/abb_identify/drop_15000rpm.csv
fit: {ABB.z: {sigma: 2e-7}}
parameters: {speed_rpm: {initial: 1e308, lower: -1e308, upper: 1e308}}
