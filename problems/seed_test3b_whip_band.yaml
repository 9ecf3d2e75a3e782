# Test 3b of docs/study-seed.md: where does the seed ring's whip band lie, and does it move with
# the contact damping c (onset predicted to scale with c/mu) and with the ABB radius R (edge
# predicted to scale with 1/R)? The legacy contacts of turbo_2400kg.yaml (restitution 0.94 at the
# BBs, 0.99 at the ABB), under which the seed ring runs away at 9-16 and 19-21 kN; 1 s records.
# Seed ring; three contact dampings (BB and ABB contact damping x0.5, x1, x2 of the legacy
# 5e3 / 1e4 N s/m); three radii; 0.5 kN force steps from 2 to 26 kN; 4 unbalance phases.
#     touchdown sweep problems/seed_test3b_whip_band.yaml -o out/seed_test3b_whip_band --threads 2
problem: turbo_2400kg.yaml
scenarios:
  c_x0.5: {axial_backup_bearings.ABB.ring_model: seed,
           backup_bearings.BB1.contact.damping: 2.5e3, backup_bearings.BB2.contact.damping: 2.5e3,
           axial_backup_bearings.ABB.damping: 5e3}
  c_x1: {axial_backup_bearings.ABB.ring_model: seed}
  c_x2: {axial_backup_bearings.ABB.ring_model: seed,
         backup_bearings.BB1.contact.damping: 1e4, backup_bearings.BB2.contact.damping: 1e4,
         axial_backup_bearings.ABB.damping: 2e4}
ensemble:
  members: 4
  vary:
    loads.unbalance.U1.phase_deg: {values: [0, 90, 180, 270]}
objective: {metric: vval.BB1, over_ensemble: mean, over_scenarios: max}
metrics: [vval.BB1, vval.BB2, vval_max, peak_force.ABB, end_time, steps]
sweep:
  axial_backup_bearings.ABB.radius: {values: [0.08, 0.12, 0.16]}
  loads.axial_force: {from: 2000, to: 26000, steps: 49}
