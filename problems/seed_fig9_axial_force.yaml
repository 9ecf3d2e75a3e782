# Seed paper Fig. 9: severity vval_max of the drop against the axial process force on the rotor.
# A sweep study (docs/optimize.md):
#     touchdown sweep problems/seed_fig9_axial_force.yaml -o out/seed_fig9 --threads 2
#     touchdown sweep problems/seed_fig9_axial_force.yaml -o out/seed_fig9_distributed \
#         --set axial_backup_bearings.ABB.ring_model=distributed
# Everything else is problems/turbo_2400kg.yaml as it stands: 118 nodes, 2389 kg, 6000 rpm,
# drop at 0.05 s of all three AMBs (so the +z ring ABB at R_ABB = 0.12 m takes the force),
# 1 s record. Results and discussion: docs/study-seed.md.
problem: turbo_2400kg.yaml
# Three unbalance phases per grid point (see seed_fig8_radius.yaml).
ensemble:
  members: 3
  vary:
    loads.unbalance.U1.phase_deg: {values: [0, 120, 240]}
objective: {metric: vval_max, over_ensemble: mean}
metrics: [vval_max, vval.BB1, vval.BB2, peak_force.BB1, peak_force.BB2, peak_force.ABB, first_contact_time.ABB, speed_final, whirl.BB1.frequency_hz, whirl.BB2.frequency_hz, whirl.BB1.contact_fraction, whirl.BB2.contact_fraction, steps]
# steps = number of grid points, both ends included: 0, 1000, ..., 25000 N (26 points).
sweep: {loads.axial_force: {from: 0, to: 25000, steps: 26}}
