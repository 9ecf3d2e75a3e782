# Seed paper Fig. 8: severity vval_max of the drop against the radius R_ABB where the ABB makes
# contact. A sweep study (docs/optimize.md):
#     touchdown sweep problems/seed_fig8_radius.yaml -o out/seed_fig8 --threads 2
#     # the distributed ring law (docs/study-seed.md compares both):
#     touchdown sweep problems/seed_fig8_radius.yaml -o out/seed_fig8_distributed \
#         --set axial_backup_bearings.ABB.ring_model=distributed
# Everything else is problems/turbo_2400kg.yaml as it stands: 118 nodes, 2389 kg, 6000 rpm,
# drop at 0.05 s of all three AMBs, 5 kN axial process force onto the +z ring ABB, 1 s record.
# Results and discussion: docs/study-seed.md.
problem: turbo_2400kg.yaml
# A drop is chaotic over many impacts (docs/validation.md), so every grid point is run for three
# unbalance phases; sweep.csv gives their mean and its standard error per metric, and
# evaluations.csv every run.
ensemble:
  members: 3
  vary:
    loads.unbalance.U1.phase_deg: {values: [0, 120, 240]}
objective: {metric: vval_max, over_ensemble: mean}
metrics: [vval_max, vval.BB1, vval.BB2, peak_force.BB1, peak_force.BB2, peak_force.ABB, first_contact_time.ABB, speed_final, whirl.BB1.frequency_hz, whirl.BB2.frequency_hz, whirl.BB1.contact_fraction, whirl.BB2.contact_fraction, steps]
# steps = number of grid points, both ends included: 0.02, 0.03, ..., 0.20 m (19 points).
sweep: {axial_backup_bearings.ABB.radius: {from: 0.02, to: 0.20, steps: 19}}
