# Test 3c of docs/study-seed.md: Fig. 8 with rolling BBs, where the ABB braking torque
# mu F_N R_ABB and not the BB friction sets the spin-down (the paper's braking argument needs
# that). turbo_2400kg_hertz.yaml with both BBs rolling (inner race 0.03 kg m^2, drag 1 N m),
# 5 kN, 5 s record, four radii of the Fig. 8 range (0.02, 0.08, 0.12, 0.20 m), both ring laws, 8 unbalance
# phases (1e6 steps, about 18 CPU-s per run).
#     touchdown sweep problems/seed_test3c_rolling_bbs.yaml -o out/seed_test3c --threads 2
#     python3 scripts/seed_study.py out/seed_test3c
problem: turbo_2400kg_hertz.yaml
scenarios:
  seed: {axial_backup_bearings.ABB.ring_model: seed, simulation.duration: 5,
         backup_bearings.BB1.type: rolling, backup_bearings.BB1.inner_race.inertia: 0.03,
         backup_bearings.BB1.inner_race.drag_torque: 1,
         backup_bearings.BB2.type: rolling, backup_bearings.BB2.inner_race.inertia: 0.03,
         backup_bearings.BB2.inner_race.drag_torque: 1}
  distributed: {axial_backup_bearings.ABB.ring_model: distributed, simulation.duration: 5,
                backup_bearings.BB1.type: rolling, backup_bearings.BB1.inner_race.inertia: 0.03,
                backup_bearings.BB1.inner_race.drag_torque: 1,
                backup_bearings.BB2.type: rolling, backup_bearings.BB2.inner_race.inertia: 0.03,
                backup_bearings.BB2.inner_race.drag_torque: 1}
ensemble:
  members: 8
  vary:
    loads.unbalance.U1.phase_deg: {values: [0, 45, 90, 135, 180, 225, 270, 315]}
objective: {metric: vval.BB1, over_ensemble: mean, over_scenarios: max}
metrics: [vval.BB1, vval.BB2, vval_max, speed_final, peak_force.BB1, end_time, steps]
sweep: {axial_backup_bearings.ABB.radius: {values: [0.02, 0.08, 0.12, 0.20]}}
