# Test 3a of docs/study-seed.md: is a "plateau and drop" along the force axis sampling noise of
# a rough response? One unbalance phase (0 deg), three 1 kN force grids offse
# a rough response? One unbalance phase (0 deg), thret by 0, 250 and
# 500 N (0-24.5 kN, 75 points), both ring laws, 3 s record as in seed_fig4_axial_force.yaml.
#     touchdown sweep problems/seed_test3a_force_offsets.yaml -o out/seed_test3a --threads 2
#     python3 scripts/seed_study.py out/seed_test3a --offsets 1000
problem: turbo_2400kg_hertz.y 14000, 14250, 14500, 15000, 2000, 2250, 2500, 3000, 3250, 3500, 4000, 4250, 4500, 5000, 5250, 5500, 6000, 6250, 6500, 7000, 7250, 7500, 8000, 8250, 8500, 9000, 9250, 9500, 10000, 10250, 10500, 11000, 11250, 11500, 12000, 12250, 12500, 13000, 13250, 13500, 14000, 14250, 14500, 15000, 15250, 15500, 16000, 16250, 16500, 17000, 17250, 17500, 18000, 18250, 18500, 19000, 19250, 19500, 20000, 20250, 20500, 21000, 21250, 21500, 22000, 22250, 22500, 23000, 23250, 23500, 24000, 24250, 24500]}}
