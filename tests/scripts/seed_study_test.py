#!/usr/bin/env python3
"""ctest seed_study_script: scripts/seed_study.py on a small synthetic sweep directory.

The synthetic study has 4 force points x 2 scenarios x 4 members with
vval.BB1 = 100 + 0.002 F + m (distributed) and 5 more (seed), plus one seed member stopped by
the tilt bound at 2 kN (its value 9999 must not be averaged in), one stopped by the penetration
bound at 1 kN and one `rotor_stopped` at 3 kN (5000, not averaged in either)."""
import csv
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "seed_study.py")
FORCES = [0, 1000, 2000, 3000]
SCEN = ["seed", "distributed"]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def near(a, b, tol=1e-9):
    return abs(float(a) - b) <= tol * max(1.0, abs(b))


def write(d):
    with open(os.path.join(d, "history.csv"), "w") as f:
        f.write("point,loads.axial_force,objective,objective.std_error,failed,status,reason\n")
        for p, x in enumerate(FORCES):
            f.write(f"{p},{x},0,0,0,ok,\n")
    cols = ["point", "scenario", "member", "key", "status", "reason", "end_time", "vval.BB1",
            "vval.BB2", "vval_max"]
    with open(os.path.join(d, "evaluations.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for p, x in enumerate(FORCES):
            for s in SCEN:
                for m in range(4):
                    v = 100 + 0.002 * x + m + (5 if s == "seed" else 0)
                    status, reason, end = "completed", "reached simulation.duration", 5
                    if s == "seed" and p == 2 and m == 1:
                        status, end, v = "failed", 0.31, 9999
                        reason = "ABB tilt 400 um (> simulation.max_abb_tilt = 1 x airgap)"
                    if s == "seed" and p == 1 and m == 3:
                        status, end, v = "failed", 0.22, 8888
                        reason = "BB1 penetration beyond simulation.max_penetration"
                    if s == "seed" and p == 3 and m == 2:
                        status, reason, end, v = "rotor_stopped", "rotor stopped", 4.0, 5000
                    w.writerow([p, s, m, "k", status, reason, end, v, v / 2, 2 * v])


def main():
    with tempfile.TemporaryDirectory() as tmp:
        d = os.path.join(tmp, "fig9")
        os.makedirs(d)
        write(d)
        out = os.path.join(tmp, "csv")
        md = os.path.join(tmp, "tables.md")
        rc = subprocess.call([sys.executable, SCRIPT, d, "--csv-dir", out, "--markdown", md])
        check(rc == 0, f"exit status {rc}")
        rows = list(csv.DictReader(open(os.path.join(out, "fig9_points.csv"))))
        cell = {(r["scenario"], float(r["x"])): r for r in rows}
        c = cell[("seed", 2000)]
        check(c["completed"] == "3" and c["failed"] == "1" and c["runaway"] == "1"
              and c["tilt_stops"] == "1", f"seed 2 kN counts {c}")
        # mean over members 0, 2, 3 only: 100 + 4 + 5 + (0 + 2 + 3)/3
        check(near(c["vval.BB1.mean"], 109 + 5 / 3), f"seed 2 kN mean {c['vval.BB1.mean']}")
        check(near(c["vval.BB1.max"], 112), "failed value excluded from max")
        check(near(c["stop_time_min"], 0.31), "failed run's end time")
        c = cell[("seed", 1000)]
        check(c["runaway"] == "1" and c["tilt_stops"] == "0", "penetration stop is a runaway")
        c = cell[("seed", 3000)]
        check(c["completed"] == "3" and c["rotor_stopped"] == "1" and c["failed"] == "0",
              f"rotor_stopped counted {c}")
        check(near(c["vval.BB1.mean"], 111 + 4 / 3), "rotor_stopped not averaged")
        c = cell[("distributed", 0)]
        # members 0..3: mean 101.5, sample std sqrt(5/3), se sqrt(5/3)/2
        check(near(c["vval.BB1.mean"], 101.5) and near(c["vval.BB1.se"], (5 / 3) ** 0.5 / 2),
              f"distributed 0 kN mean/se {c}")
        trend = {(r["scenario"], r["metric"]): r
                 for r in csv.DictReader(open(os.path.join(out, "fig9_trend.csv")))}
        t = trend[("seed", "vval.BB1")]
        check(near(t["slope"], 0.002) and t["members"] == "4", f"seed slope {t}")
        t = trend[("distributed", "vval_max")]
        check(near(t["slope"], 0.004), f"distributed vval_max slope {t}")
        text = open(md).read()
        check("| 2 | 3/4 | 1 (1) |" in text, "markdown row of the tilt stop")
        check("| 3 | 3/4 | 0 (0), 1 stopped |" in text, "markdown row of the stopped rotor")
        # paired step between adjacent points, distributed: 0.002 * 1000 = 2 for every member
        dist_table = text[text.index("**distributed**"):]
        check("| 2.0 ± 0.0 | – |" in dist_table, "paired step to the previous point")
        # slope per kN in the markdown: 0.002 per N = 2.00 per kN
        check("2.00 ± 0.00 (4)" in text, "trend per kN")
        # paired seed - distributed = 5 on the common members
        check("| 2 | 5.0 ± 0.0 (3) |" in text, "paired difference")
        # --offsets 2000: grids {0, 2000} and {1000, 3000}; the distributed single-member mean
        # curve rises by 0.002 per N, so points 1000 N apart differ by exactly 2.
        # (offset tables are for single-member studies: member 0 of the synthetic study)
        d1 = os.path.join(tmp, "single")
        os.makedirs(d1)
        with open(os.path.join(d, "history.csv")) as f:
            open(os.path.join(d1, "history.csv"), "w").write(f.read())
        with open(os.path.join(d, "evaluations.csv")) as f:
            lines = f.read().splitlines()
        open(os.path.join(d1, "evaluations.csv"), "w").write(
            "\n".join([lines[0]] + [l for l in lines[1:] if l.split(",")[2] == "0"]) + "\n")
        md2 = os.path.join(tmp, "offsets.md")
        rc = subprocess.call([sys.executable, SCRIPT, d1, "--offsets", "2000", "--metrics",
                              "vval.BB1", "--markdown", md2])
        text = open(md2).read()
        dist = text[text.index("**distributed**, vval.BB1"):]
        check(rc == 0 and "| 1 | 3 | 2.0 |" in dist and "| 2 | 2 | 4.0 |" in dist,
              "offset table RMS differences")
        subprocess.call([sys.executable, SCRIPT, d, "--offsets", "2000", "--markdown", md2])
        check("grids offset" not in open(md2).read(), "no offset table for an ensemble study")
        # Two sweep axes: the first splits the scenarios, the second is the table's axis.
        d2 = os.path.join(tmp, "two_axes")
        os.makedirs(d2)
        with open(os.path.join(d2, "history.csv"), "w") as f:
            f.write("point,speed_rpm,loads.axial_force,failed,status,reason\n")
            f.write("0,3300,0,0,ok,\n1,3300,8000,0,ok,\n2,3600,0,0,ok,\n3,3600,8000,0,ok,\n")
        with open(os.path.join(d2, "evaluations.csv"), "w") as f:
            f.write("point,scenario,member,key,status,reason,vval.BB1\n")
            for p, v in enumerate([10, 20, 13, 26]):
                for m in range(2):
                    f.write(f"{p},dist,{m},k,completed,,{v + m}\n")
        md3 = os.path.join(tmp, "two.md")
        rc = subprocess.call([sys.executable, SCRIPT, d2, "--metrics", "vval.BB1", "--markdown", md3])
        text = open(md3).read()
        check(rc == 0 and "**dist, speed_rpm = 3600**" in text, "two-axis scenario label")
        # paired (3300) - (3600): 10 - 13 = -3 at 0 kN, 20 - 26 = -6 at 8 kN
        check("| 0 | -3.0 ± 0.0 (2) |" in text and "| 8 | -6.0 ± 0.0 (2) |" in text,
              "two-axis paired difference")
        # A linked column (`with:` of the sweep: a function of the axis) is not an axis; the
        # runaway band is the longest run of points with half or more members run away.
        d4 = os.path.join(tmp, "band")
        os.makedirs(d4)
        runaways = [0, 2, 0, 2, 2, 0, 2, 0]  # of 2 members: band = points 3..4; 1 and 6 alone
        with open(os.path.join(d4, "history.csv"), "w") as f:
            f.write("point,loads.axial_force,axial_backup_bearings.ABB.stiffness,failed,status,"
                    "reason\n")
            for p in range(len(runaways)):
                f.write(f"{p},{1000 * p},{1e9 + 1e8 * (p % 3 == 0)},0,ok,\n")
        with open(os.path.join(d4, "evaluations.csv"), "w") as f:
            f.write("point,scenario,member,key,status,reason,vval.BB1\n")
            for p, r in enumerate(runaways):
                for m in range(2):
                    if m < r:
                        f.write(f"{p},seed,{m},k,failed,BB1 penetration beyond "
                                f"simulation.max_penetration,\n")
                    else:
                        f.write(f"{p},seed,{m},k,completed,,{50 + p}\n")
        md4 = os.path.join(tmp, "band.md")
        out4 = os.path.join(tmp, "band_csv")
        rc = subprocess.call([sys.executable, SCRIPT, d4, "--metrics", "vval.BB1", "--markdown",
                              md4, "--csv-dir", out4])
        text = open(md4).read()
        check(rc == 0 and "band along loads.axial_force" in text, f"band table ({rc})")
        check("| seed | 8/16 | `02022020` | 3 | 4 | 2 | 2 |" in text, "band onset, edge, outside")
        b = list(csv.DictReader(open(os.path.join(out4, "band_bands.csv"))))
        check(len(b) == 1 and near(b[0]["onset"], 3000) and near(b[0]["edge"], 4000),
              f"bands csv {b}")
        rc = subprocess.call([sys.executable, SCRIPT, os.path.join(tmp, "missing")],
                             stderr=subprocess.DEVNULL)
        check(rc == 2, f"missing directory: exit {rc}")
    for f in failures:
        print("FAIL:", f)
    print("seed_study_test:", "ok" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
