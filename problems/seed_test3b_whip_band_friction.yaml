# Test 3b of docs/study-seed.md, second part: does the seed ring's whip band move with the ABB
# friction coefficient mu? Same contacts, record and phases as seed_test3b_whip_band.yaml
# (legacy contacts of turbo_2400kg.yaml, 1 s, 4 phases), R_ABB = 0.12 m, legacy damping,
# mu = 0.05, 0.15 and 0.2 (the file's 0.1 is the c_x1 scenario of seed_test3b_whip_band.yaml).
#     touchdown sweep problems/seed_test3b_whip_band_friction.yaml -o out/seed_test3b_friction --threads 2
problem: turbo_2400kg.yaml
scenarios:
  mu_0.05: {axial_backup_bearings.ABB.ring_model: seed, axial_backup_bearings.ABB.friction: 0.05}
  mu_0.15: {axial_backup_bearings.ABB.ring_model: seed, axial_backup_bearings.ABB.friction: 0.15}
  mu_0.2: {axial_backup_bearings.ABB.ring_model: seed, axial_backup_bearings.ABB.friction: 0.2}
ensemble:
  members: 4
  vary:
    loads.unbalance.U1.phase_deg: {values: [0, 90, 180, 270]}
objective: {metric: vval.BB1, over_ensemble: mean, over_scenarios: max}
metrics: [vval.BB1, vval.BB2, vval_max, peak_force.ABB, end_time, steps]
sweep: {loads.axial_force: {from: 2000, to: 26000, steps: 49}}
