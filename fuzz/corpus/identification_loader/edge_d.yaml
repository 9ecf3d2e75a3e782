problem: vertical_flywheel.yaml
data: [{file: x.csv, overrides: {drop.fail: 5, rotor.shaft.99999999999999999999.od: 1}}]
fit: {ABB.z: {sigma: 1e-320}}
parameters: {drop.time: {initial: 0}}
