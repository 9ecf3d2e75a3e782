problem: vertical_flywheel.yaml
data: ../tests/data/abb_identify/drop_15000rpm.csv
fit: {ABB.z: {sigma: 2e-7}}
parameters: {rotor.shaft.0.elements: {initial: 1e9}}
