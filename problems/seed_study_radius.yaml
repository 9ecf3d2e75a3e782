# Seed paper Fig. 8: severity Vval of the drop vs the radius R_ABB where the ABB makes contact.
# Study file (SPEC section 7) for the `sweep` command; until that exists,
# scripts/seed_study.py runs it through `touchdown simulate --set`:
#     python3 scripts/seed_study.py problems/seed_study_radius.yaml
# Everything else is problems/turbo_2400kg.yaml as it stands: 118 nodes, 2389 kg, 6000 rpm,
# drop at 0.05 s of all three AMBs, 5 kN axial process force onto the +z ring ABB, 1 s record.
# Results and discussion: docs/study-seed.md.
problem: turbo_2400kg.yaml
# A drop is chaotic over many impacts (docs/validation.md), so every grid point is run for three
# unbalance phases; the robust curve is the mean over them, and their spread is the noise.
scenarios:
  phase0:   {loads.unbalance.U1.phase_deg: 0}
  phase120: {loads.unbalance.U1.phase_deg: 120}
  phase240: {loads.unbalance.U1.phase_deg: 240}
objective: {metric: vval_max, over_scenarios: mean}
# steps = number of grid points, both ends included (SPEC section 7 leaves this open; with this
# reading its own example, from 0.02 to 0.2 in 10 steps, has a round 0.02 m spacing).
# 19 points: 0.02, 0.03, ..., 0.20 m.
sweep: {axial_backup_bearings.ABB.radius: {from: 0.02, to: 0.20, steps: 19}}
