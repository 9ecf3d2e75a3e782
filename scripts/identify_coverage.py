#!/usr/bin/env python3
"""Coverage of the identification's 1-sigma intervals over noise seeds (docs/validation.md).

For each seed: synthesize two noisy axial drop tests of a vertical machine (the problem of
tests/identify/identify_test_util.h, or --problem), identify K_ABB, C_ABB, mu_ABB from a start
20-60 % off, and record z = (estimate - truth) / std_error per parameter. With correct standard
errors z is standard normal: 68.3 % of |z| < 1, 95.4 % of |z| < 2.

    scripts/identify_coverage.py [--bin build/bin/touchdown] [--seeds 40] [--threads 2]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
TRUTH = {"axial_backup_bearings.ABB.stiffness": 2e8,
         "axial_backup_bearings.ABB.damping": 5e3,
         "axial_backup_bearings.ABB.friction": 0.1}
NOISE = {"ABB.z": 1e-7, "ABB.force": 20, "rotor.speed": 1e-3}


def small_problem():
    text = open(os.path.join(ROOT, "tests/identify/identify_test_util.h")).read()
    return re.search(r'kVerticalProblem = R"\((.*?)\)";', text, re.S).group(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build/bin/touchdown"))
    ap.add_argument("--seeds", type=int, default=40)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="td_coverage_")
    problem = os.path.join(tmp, "vertical.yaml")
    open(problem, "w").write(small_problem())
    zs = {p: [] for p in TRUTH}
    walls, sims = [], []
    for seed in range(1, a.seeds + 1):
        files = []
        for k, rpm in enumerate((6000, 3000)):
            f = os.path.join(tmp, f"d{seed}_{rpm}.csv")
            cmd = [a.bin, "synthesize", problem, "--set", f"speed_rpm={rpm}", "-o", f,
                   "--channels", ",".join(["ABB.z", "ABB.tilt", "ABB.force", "rotor.speed"]),
                   "--seed", str(1000 * seed + k)]
            for c, s in NOISE.items():
                cmd += ["--noise", f"{c}={s}"]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            files.append((f, rpm))
        ident = os.path.join(tmp, f"id{seed}.yaml")
        with open(ident, "w") as out:
            out.write("problem: vertical.yaml\ndata:\n")
            for f, rpm in files:
                out.write(f"  - {{file: {os.path.basename(f)}, overrides: {{speed_rpm: {rpm}}}}}\n")
            out.write("fit: {" + ", ".join(f"{c}: {{sigma: {s}}}" for c, s in NOISE.items()) + "}\n")
            out.write("window: {from: 0.004, to: 0.03}\nparameters:\n"
                      "  axial_backup_bearings.ABB.stiffness: {initial: 2.4e8, lower: 1e6, upper: 1e10}\n"
                      "  axial_backup_bearings.ABB.damping: {initial: 8e3, lower: 0, upper: 1e6}\n"
                      "  axial_backup_bearings.ABB.friction: {initial: 0.12, lower: 0, upper: 1}\n"
                      "options: {max_iterations: 30, relative_step: 1e-3}\n")
        outdir = os.path.join(tmp, f"out{seed}")
        subprocess.run([a.bin, "identify", ident, "-o", outdir, "--threads", str(a.threads), "-q"],
                       check=True, stdout=subprocess.DEVNULL)
        r = json.load(open(os.path.join(outdir, "result.json")))
        walls.append(r["wall_time"])
        sims.append(r["simulations"])
        line = [f"seed {seed:3d} {r['termination']:>14s}"]
        for p, truth in TRUTH.items():
            e = r["parameters"][p]
            z = (e["value"] - truth) / e["std_error"]
            zs[p].append(z)
            line.append(f"{p.split('.')[-1]} z={z:+.2f}")
        print("  ".join(line), flush=True)
    allz = [z for v in zs.values() for z in v]
    n = len(allz)
    c1 = sum(abs(z) < 1 for z in allz) / n
    c2 = sum(abs(z) < 2 for z in allz) / n
    print(f"\n{a.seeds} seeds x {len(TRUTH)} parameters = {n} intervals")
    print(f"1-sigma coverage {100 * c1:.1f} % (expected 68.3 %, binomial sd "
          f"{100 * math.sqrt(0.683 * 0.317 / n):.1f} %); 2-sigma {100 * c2:.1f} % (95.4 %)")
    for p, v in zs.items():
        m = sum(v) / len(v)
        s = math.sqrt(sum((z - m) ** 2 for z in v) / max(1, len(v) - 1))
        print(f"  {p}: mean z {m:+.2f}, sd of z {s:.2f} (1 if the std errors are right)")
    print(f"wall per fit {sum(walls) / len(walls):.2f} s, simulations per fit "
          f"{sum(sims) / len(sims):.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
