problem: turbo_2400kg.yaml
variables:
  axial_backup_bearings.ABB.radius: {lower: 0.05, upper: 0.14, initial: 0.1}
objective: {metric: vval_max, over_ensemble: p90, over_scenarios: mean}
constraints: [{metric: peak_force.ABB, max: 5e4}, {metric: first_contact_time.BB1, min: 0}]
algorithm: AUGLAG
local_algorithm: LN_COBYLA
multistart: {starts: 2, seed: 4}
max_evaluations: 20
max_time: 60
xtol_rel: 1e-3
initial_step: 0.2
gradient_step: 0.05
validation: {members: 0}
