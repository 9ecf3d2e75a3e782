#!/usr/bin/env python3
"""Accuracy of integrator tolerance schemes on a chaotic drop, judged on an ensemble.

A rotor drop is chaotic after a few impacts: a single run's Vval moves by 10-20 % with the last
bit of rounding (see docs/validation.md), so one run cannot show whether a tolerance is tight
enough. This script runs every scheme on the same ensemble of unbalance phases and compares
(1) the early, deterministic part of each run against the tightest scheme (first-window Vval,
first-contact times, peak forces, the BB orbit up to a time), and (2) the ensemble mean and
standard error of the whole-record metrics.

  bench/tolerance_ensemble.py BUILD/bin/touchdown problems/turbo_2400kg.yaml OUTDIR [--members 8]
      [--duration 0.3] [--schemes modal_1e-7,modal_1e-8]

Each run goes to OUTDIR/<scheme>/m<k>/; finished runs are reused, so the study resumes. Every
scheme is (rate_tolerance, rtol, integrator); "events" is dopri5 with contact starts as events
(--set simulation.contact_events=true: the *_events schemes); another integrator ("imex",
"imex3", "imex5") sets simulation.integrator = imex and its order, for a build that has that key.
The CPU s per run (user + system of the child) is kept in OUTDIR/<scheme>/m<k>/cpu_s.
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

SCHEMES = {  # name: (rate_tolerance, rtol, integrator); atol = 1e-3 rtol as in the problem files
    "uniform_1e-8": ("uniform", 1e-8, "dopri5"),
    "uniform_1e-6": ("uniform", 1e-6, "dopri5"),
    "modal_1e-6": ("modal", 1e-6, "dopri5"),
    "modal_1e-7": ("modal", 1e-7, "dopri5"),
    "modal_1e-8": ("modal", 1e-8, "dopri5"),
    "modal_1e-7_events": ("modal", 1e-7, "events"),
    "modal_1e-8_events": ("modal", 1e-8, "events"),
}
for extra in os.environ.get("EXTRA_SCHEMES", "").split():
    name, rate, rtol, *integ = extra.split(":")  # name:rate_tolerance:rtol[:integrator]
    SCHEMES[name] = (rate, float(rtol), integ[0] if integ else "dopri5")
REFERENCE = "uniform_1e-8"


def run(exe, problem, out, scheme, member, members, duration):
    rate, rtol, integ = SCHEMES[scheme]
    d = os.path.join(out, scheme, f"m{member}")
    if os.path.exists(os.path.join(d, "summary.json")):
        return d
    phase = 360.0 * member / members
    cmd = [exe, "simulate", problem, "-o", d, "--quiet",
           "--set", f"simulation.rate_tolerance={rate}",
           "--set", f"simulation.rtol={rtol}", "--set", f"simulation.atol={rtol * 1e-3}",
           "--set", f"loads.unbalance.U1.phase_deg={phase}"]
    if integ == "events":
        cmd += ["--set", "simulation.contact_events=true"]
    elif integ != "dopri5":
        order = integ[4:] or "4"
        cmd += ["--set", "simulation.integrator=imex", "--set", f"simulation.imex_order={order}"]
    if duration > 0:
        cmd += ["--set", f"simulation.duration={duration}"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"{' '.join(cmd)} failed ({status})")
    with open(os.path.join(d, "cpu_s"), "w") as f:
        f.write(f"{usage.ru_utime + usage.ru_stime}\n")
    return d


def cpu(d):
    p = os.path.join(d, "cpu_s")
    return float(open(p).read()) if os.path.exists(p) else float("nan")


def orbit(d, t_end):
    with open(os.path.join(d, "timeseries.csv")) as f:
        rows = csv.DictReader(f)
        out = []
        for r in rows:
            t = float(r["time"])
            if t > t_end:
                break
            out.append((t, float(r["BB1.x"]), float(r["BB1.y"]), float(r["BB1.force"])))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("exe")
    ap.add_argument("problem")
    ap.add_argument("out")
    ap.add_argument("--members", type=int, default=8)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--schemes", default="", help="comma-separated subset of the schemes "
                    "(the reference is always run)")
    ap.add_argument("--duration", type=float, default=0.0,
                    help="s, simulation.duration of every run (0 = the file's)")
    ap.add_argument("--orbit-until", type=float, default=0.07,
                    help="s, end of the orbit and early-peak comparison (first impact: 0.059 s)")
    a = ap.parse_args()
    if a.schemes:
        keep = set(a.schemes.split(",")) | {REFERENCE}
        for name in list(SCHEMES):
            if name not in keep:
                del SCHEMES[name]
    jobs = [(s, m) for s in SCHEMES for m in range(a.members)]
    with ThreadPoolExecutor(a.jobs) as ex:
        dirs = dict(zip(jobs, ex.map(lambda j: run(a.exe, a.problem, a.out, j[0], j[1], a.members, a.duration), jobs)))
    summ = {j: json.load(open(os.path.join(d, "summary.json"))) for j, d in dirs.items()}
    print(f"{'scheme':14} {'steps':>8} {'wall s':>6} {'CPU s':>6} | early vs {REFERENCE}: "
          f"{'orbit':>8} {'win1':>8} {'peak BB1 early':>8} | ensemble mean +- s.e.: "
          f"{'vval_max':>14} {'vval BB1':>14} {'vval BB2':>14} | paired vval_max - reference")
    for s in SCHEMES:
        steps = [summ[(s, m)]["steps"] for m in range(a.members)]
        wall = [summ[(s, m)]["wall_time"] for m in range(a.members)]
        cpus = [cpu(dirs[(s, m)]) for m in range(a.members)]
        e_orbit, e_win, e_peak = 0.0, 0.0, 0.0
        for m in range(a.members):
            ref, cur = summ[(REFERENCE, m)], summ[(s, m)]
            o_ref, o_cur = orbit(dirs[(REFERENCE, m)], a.orbit_until), orbit(dirs[(s, m)], a.orbit_until)
            if len(o_ref) != len(o_cur):
                sys.exit(f"{s} m{m}: {len(o_cur)} samples to {a.orbit_until} s, reference has "
                         f"{len(o_ref)} (a run that ended early?); see {dirs[(s, m)]}/summary.json")
            scale = max(math.hypot(r[1], r[2]) for r in o_ref)
            e_orbit = max(e_orbit, max(math.hypot(r1[1] - r2[1], r1[2] - r2[2])
                                       for r1, r2 in zip(o_ref, o_cur)) / scale)
            w_ref = ref["vval_windows"]["BB1"][0]["vval"]
            e_win = max(e_win, abs(cur["vval_windows"]["BB1"][0]["vval"] - w_ref) / w_ref)
            p_ref, p_cur = max(r[3] for r in o_ref), max(r[3] for r in o_cur)
            e_peak = max(e_peak, abs(p_cur - p_ref) / p_ref)

        def paired(key):
            d = [key(summ[(s, m)]) - key(summ[(REFERENCE, m)]) for m in range(a.members)]
            return f"{statistics.mean(d):7.1f}+-{statistics.stdev(d) / math.sqrt(len(d)):5.1f}"

        def ms(key):
            v = [key(summ[(s, m)]) for m in range(a.members)]
            return f"{statistics.mean(v):7.1f}+-{statistics.stdev(v) / math.sqrt(len(v)):5.1f}"
        print(f"{s:14} {statistics.mean(steps):8.0f} {statistics.mean(wall):6.2f} "
              f"{statistics.mean(cpus):6.2f} | "
              f"{' ' * 18}{e_orbit:8.1e} {e_win:8.1e} {e_peak:8.1e} | {' ' * 22}"
              f"{ms(lambda d: d['vval_max'])} {ms(lambda d: d['vval']['BB1'])} "
              f"{ms(lambda d: d['vval']['BB2'])} | {paired(lambda d: d['vval_max'])}")


if __name__ == "__main__":
    sys.exit(main())
