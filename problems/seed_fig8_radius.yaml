# Seed paper Fig. 8: severity of the drop against the radius R_ABB at which the ABB makes
# contact (docs/study-seed.md). Run with
#     touchdown sweep problems/seed_fig8_radius.yaml -o out/seed_fig8 --threads 2
#     python3 scripts/seed_study.py out/seed_fig8          # the tables of docs/study-seed.md
# Base problem: turbo_2400kg_hertz.yaml, 5 kN axial force onto the +z ring ABB, 3 s record.
# R_ABB above 0.14 m lies beyond the 0.28 m runner disk: a parameter study, as in the paper.
problem: turbo_2400kg_hertz.yaml
scenarios:
  seed: {axial_backup_bearings.ABB.ring_model: seed, simulation.duration: 3}
  distributed: {axial_backup_bearings.ABB.ring_model: distributed, simulation.duration: 3}
# Eight unbalance phases, the same at every grid point (common random numbers).
ensemble:
  members: 8
  vary:
    loads.unbalance.U1.phase_deg: {values: [0, 45, 90, 135, 180, 225, 270, 315]}
objective: {metric: vval.BB1, over_ensemble: mean, over_scenarios: max}
metrics: [vval.BB1, vval.BB2, vval_max, peak_force.BB1, peak_force.BB2, peak_force.ABB, speed_final, whirl.BB1.contact_fraction, whirl.BB2.contact_fraction, end_time, steps]
# 0.02, 0.04, ..., 0.20 m (10 points).
# R_ABB = 0.02, 0.04, ..., 0.20 m. The ABB stiffness and damping follow the radius as in
# turbo_2400kg_hertz.yaml: the bronze ring face (E 110 GPa, 20 mm wide, 10 mm thick) has
# E 2 pi R w / t = 2.77e10 N/m at 0.02 m and 2.77e11 at 0.20 m, in series with the 2e9 N/m thrust
# housing: K = 1.87e9 ... 1.99e9 N/m; c = 2 zeta sqrt(K m), zeta 0.1222 (e = 0.7), m = 2389 kg.
# (docs/study-seed/seed_fig8_radius_fixed_k/ has the same sweep at the file's fixed 2.0e9 / 5.3e5.)
sweep:
  axial_backup_bearings.ABB.radius:
    from: 0.02
    to: 0.20
    steps: 10
    with:
      axial_backup_bearings.ABB.stiffness: [1.87e9, 1.93e9, 1.95e9, 1.96e9, 1.97e9, 1.98e9, 1.98e9, 1.98e9, 1.98e9, 1.99e9]
      axial_backup_bearings.ABB.damping: [5.16e5, 5.25e5, 5.28e5, 5.29e5, 5.30e5, 5.31e5, 5.31e5, 5.32e5, 5.32e5, 5.32e5]
