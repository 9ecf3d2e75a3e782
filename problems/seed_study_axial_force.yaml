# Seed paper Fig. 9: severity Vval of the drop vs the axial process force on the rotor.
# Study file (SPEC section 7) for the `sweep` command; until that exists,
# scripts/seed_study.py runs it through `touchdown simulate --set`:
#     python3 scripts/seed_study.py problems/seed_study_axial_force.yaml
# Everything else is problems/turbo_2400kg.yaml as it stands: 118 nodes, 2389 kg, 6000 rpm,
# drop at 0.05 s of all three AMBs (so the +z ring ABB at R_ABB = 0.12 m takes the force),
# 1 s record. Results and discussion: docs/study-seed.md.
problem: turbo_2400kg.yaml
# A drop is chaotic over many impacts (docs/validation.md), so every grid point is run for three
# unbalance phases; the robust curve is the mean over them, and their spread is the noise.
scenarios:
  phase0:   {loads.unbalance.U1.phase_deg: 0}
  phase120: {loads.unbalance.U1.phase_deg: 120}
  phase240: {loads.unbalance.U1.phase_deg: 240}
objective: {metric: vval_max, over_scenarios: mean}
# steps = number of grid points, both ends included: 0, 1000, ..., 25000 N (26 points).
sweep: {loads.axial_force: {from: 0, to: 25000, steps: 26}}
