#!/usr/bin/env python3
"""Tables of the seed-paper study (docs/study-seed.md) from `touchdown sweep` outputs.

`touchdown sweep` runs the study files and writes every simulation to DIR/evaluations.csv and
every grid point to DIR/history.csv (docs/optimize.md). This script only reads those two files
and formats them; it computes nothing that is not a statistic of their rows.

    # run a study (resumable: `touchdown sweep --resume`) and print its tables:
    python3 scripts/seed_study.py problems/seed_fig9_axial_force.yaml --touchdown build/bin/touchdown
    # the tables of an existing study directory:
    python3 scripts/seed_study.py out/seed-study/seed_fig9_axial_force
    # every table of docs/study-seed.md (runs what is missing, then formats):
    python3 scripts/seed_study.py problems/seed_fig8_radius.yaml problems/seed_fig9_axial_force.yaml \
        --touchdown build/bin/touchdown --csv-dir docs/study-seed --markdown docs/study-seed/tables.md

An argument ending in .yaml is a study file: it is run with `touchdown sweep FILE -o
OUT/<stem> --resume --threads N -q` (--out, default out/seed-study; --threads, default 2) and
its directory is then formatted. Any other argument is a study directory.

Per grid point and scenario (ring law), over the ensemble members:
  * members: completed / total. A member counts only when its status is `completed` (it reached
    simulation.duration). `failed` members (a validity bound: `max_penetration` or
    `max_abb_tilt` = a runaway; or an integrator failure) and `rotor_stopped` members are counted
    and listed, never averaged in: a stopped record is shorter, so its Vval is not comparable;
  * mean, standard error (sample std / sqrt(n)), min and max of each metric over the completed
    members;
  * the range of the failed members' end times.
Per scenario: the trend of each metric along the sweep axis, as the mean over the members of
each member's least-squares slope over its completed points (common random numbers: a member
keeps its unbalance phase at every point), with its standard error; members with fewer than 3
completed points are left out. Between the first two scenarios: the paired difference per point
over the members completed in both.

CSV written to --csv-dir (optional): <stem>_points.csv (one row per point and scenario) and
<stem>_trend.csv. Python 3 standard library only. Exit status 0, or 2 on unreadable input.
"""

import argparse
import csv
import math
import os
import re
import subprocess
import sys

METRICS_DEFAULT = ["vval.BB1", "vval.BB2", "vval_max"]
RUNAWAY = re.compile(r"max_penetration|max_abb_tilt")


class InputError(Exception):
    pass


def read_csv(path):
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            return list(csv.DictReader(fh))
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}") from e


def number(text):
    if text is None or text == "":
        return None
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def mean_se(values):
    n = len(values)
    if n == 0:
        return None, None
    m = sum(values) / n
    if n < 2:
        return m, None
    var = sum((v - m) ** 2 for v in values) / (n - 1)
    return m, math.sqrt(var / n)


def slope(xs, ys):
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


class Study:
    """history.csv + evaluations.csv of one `touchdown sweep` directory."""

    def __init__(self, directory):
        self.dir = directory
        history = read_csv(os.path.join(directory, "history.csv"))
        evals = read_csv(os.path.join(directory, "evaluations.csv"))
        if not history:
            raise InputError(f"{directory}/history.csv: no grid point (has the sweep run?)")
        fixed = {"point", "objective", "objective.std_error", "failed", "status", "reason"}
        columns = [k for k in history[0].keys() if k not in fixed]
        # A column that is a function of an earlier axis is a linked value (`with:` of the
        # sweep, e.g. a stiffness derived from the swept radius), not an axis.
        axes = []
        for c in columns:
            if not any(len({(r[a], r[c]) for r in history}) == len({r[a] for r in history})
                       for a in axes):
                axes.append(c)
        self.linked = [c for c in columns if c not in axes]
        if len(axes) not in (1, 2):
            raise InputError(f"{directory}/history.csv: expected one or two sweep axes, found {axes}")
        # Two axes: the first one (varying slowest) splits the scenarios ("seed, speed_rpm =
        # 3300"), the second one is the table's axis.
        self.axis = axes[-1]
        group = {int(r["point"]): (f", {axes[0]} = {float(r[axes[0]]):g}" if len(axes) == 2 else "")
                 for r in history}
        xs = sorted({float(r[self.axis]) for r in history})
        self.x = dict(enumerate(xs))
        pid = {int(r["point"]): xs.index(float(r[self.axis])) for r in history}
        self.scenarios = []
        self.rows = {}  # (x index, scenario) -> [row], in member order
        for r in evals:
            p = int(r["point"])
            if p not in pid:
                raise InputError(f"{directory}/evaluations.csv: point {p} not in history.csv")
            scen = r["scenario"] + group[p]
            if scen not in self.scenarios:
                self.scenarios.append(scen)
            self.rows.setdefault((pid[p], scen), []).append(r)
        for rows in self.rows.values():
            rows.sort(key=lambda r: int(r["member"]))
        self.points = sorted(self.x, key=lambda p: self.x[p])

    def cell(self, p, s, metrics):
        rows = self.rows.get((p, s), [])
        ok = [r for r in rows if r["status"] == "completed"]
        failed = [r for r in rows if r["status"] == "failed"]
        stopped = [r for r in rows if r["status"] == "rotor_stopped"]
        runaway = [r for r in failed if RUNAWAY.search(r["reason"] or "")]
        out = {
            "x": self.x[p], "scenario": s, "members": len(rows), "completed": len(ok),
            "failed": len(failed), "runaway": len(runaway), "rotor_stopped": len(stopped),
            "tilt_stops": sum(1 for r in failed if "max_abb_tilt" in (r["reason"] or "")),
        }
        ends = [number(r.get("end_time")) for r in failed + stopped]
        ends = [e for e in ends if e is not None]
        out["stop_time_min"] = min(ends) if ends else None
        out["stop_time_max"] = max(ends) if ends else None
        for m in metrics:
            vals = [number(r.get(m)) for r in ok]
            vals = [v for v in vals if v is not None]
            mu, se = mean_se(vals)
            out[m + ".mean"], out[m + ".se"] = mu, se
            out[m + ".min"] = min(vals) if vals else None
            out[m + ".max"] = max(vals) if vals else None
        return out

    def member_values(self, p, s, metric):
        """member -> value of the completed members."""
        return {int(r["member"]): number(r.get(metric))
                for r in self.rows.get((p, s), [])
                if r["status"] == "completed" and number(r.get(metric)) is not None}

    def trend(self, s, metric, x_from=None):
        per_member = {}
        for p in self.points:
            if x_from is not None and self.x[p] < x_from:
                continue
            for m, v in self.member_values(p, s, metric).items():
                per_member.setdefault(m, []).append((self.x[p], v))
        slopes = [slope([a for a, _ in pts], [b for _, b in pts])
                  for pts in per_member.values() if len(pts) >= 3]
        mu, se = mean_se(slopes)
        return {"scenario": s, "metric": metric, "from": x_from, "slope": mu, "slope.se": se,
                "members": len(slopes)}

    def paired(self, p, s1, s2, metric):
        a, b = self.member_values(p, s1, metric), self.member_values(p, s2, metric)
        common = sorted(set(a) & set(b))
        mu, se = mean_se([a[m] - b[m] for m in common])
        return mu, se, len(common)


def fmt(v, digits=1):
    return "–" if v is None else f"{v:.{digits}f}"


def fmt_pm(mu, se, digits=1):
    if mu is None:
        return "–"
    return fmt(mu, digits) if se is None else f"{mu:.{digits}f} ± {se:.{digits}f}"


def units(axis):
    """(column label, display scale, trend unit, trend scale) of a sweep axis."""
    if axis.endswith("axial_force"):
        return "F_ax (kN)", 1e-3, "kN", 1e3
    if axis.endswith(".radius"):
        return "R_ABB (m)", 1.0, "cm", 1e-2
    return axis, 1.0, "unit", 1.0


def unit(metric):
    if metric.startswith("vval"):
        return "1/s"
    if metric.startswith("peak_force"):
        return "N"
    if metric == "speed_final":
        return "rad/s"
    if metric.endswith("_time"):
        return "s"
    return "-"


def markdown(study, name, metrics, trend_from=None):
    label, scale, tunit, tscale = units(study.axis)
    lines = [f"### {name}: {study.axis} ({len(study.points)} points, "
             f"scenarios {', '.join(study.scenarios)})", ""]
    if len(study.scenarios) >= 2:
        # All scenarios side by side (mean ± standard error), then the paired difference of
        # the first metric between the first two scenarios.
        sc = study.scenarios
        heads = [x.split(",")[0] for x in sc]
        tails = [x.split(", ", 1)[1] if ", " in x else x for x in sc]
        short = heads if len(set(heads)) == len(sc) else \
            tails if len(set(tails)) == len(sc) else sc
        head = [label, "completed (" + " / ".join(short) + ")"] + \
            [f"{m} {t}" for m in metrics for t in short] + [f"{metrics[0]} {short[0]} − {short[1]}"]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for p in study.points:
            cells = [study.cell(p, s, metrics) for s in sc]
            done = " / ".join(f"{c['completed']}/{c['members']}" for c in cells)
            row = [f"{study.x[p] * scale:g}", done] + \
                [fmt_pm(c[m + ".mean"], c[m + ".se"]) for m in metrics for c in cells]
            mu, se, n = study.paired(p, sc[0], sc[1], metrics[0])
            row.append(fmt_pm(mu, se))
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")
    for s in study.scenarios:
        head = [label, "completed", "failed (runaway)"] + [f"{m} ({unit(m)})" for m in metrics] + \
               [f"Δ{metrics[0]} from the previous point (paired)", "failed runs end (s)"]
        lines += [f"**{s}**", "", "| " + " | ".join(head) + " |",
                  "|" + "---|" * len(head)]
        prev = None
        for p in study.points:
            c = study.cell(p, s, metrics)
            step = "–"
            if prev is not None:
                a = study.member_values(prev, s, metrics[0])
                b = study.member_values(p, s, metrics[0])
                mu, se = mean_se([b[m] - a[m] for m in sorted(set(a) & set(b))])
                step = fmt_pm(mu, se)
            prev = p
            ends = "–" if c["stop_time_min"] is None else \
                f"{c['stop_time_min']:.2f}–{c['stop_time_max']:.2f}"
            fail = f"{c['failed']} ({c['runaway']})"
            if c["rotor_stopped"]:
                fail += f", {c['rotor_stopped']} stopped"
            row = [f"{c['x'] * scale:g}", f"{c['completed']}/{c['members']}", fail] + \
                [fmt_pm(c[m + ".mean"], c[m + ".se"]) for m in metrics] + [step, ends]
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")
    lines += [f"Trend: mean of the members' least-squares slopes ± standard error, per {tunit} "
              "(members used):", "", "| scenario | points | " + " | ".join(metrics) + " |",
              "|---|---|" + "---|" * len(metrics)]
    for x_from in [None] + ([trend_from] if trend_from is not None else []):
        where = "all" if x_from is None else f"{label.split(' ')[0]} ≥ {x_from * scale:g}"
        for s in study.scenarios:
            cells = []
            for m in metrics:
                t = study.trend(s, m, x_from)
                mu = None if t["slope"] is None else t["slope"] * tscale
                se = None if t["slope.se"] is None else t["slope.se"] * tscale
                cells.append(f"{fmt_pm(mu, se, 2)} ({t['members']})")
            lines.append(f"| {s} | {where} | " + " | ".join(cells) + " |")
    lines.append("")
    if len(study.scenarios) >= 2:
        s1, s2 = study.scenarios[0], study.scenarios[1]
        lines += [f"Paired difference {s1} − {s2} (members completed in both):", "",
                  f"| {label} | " + " | ".join(metrics) + " |", "|---|" + "---|" * len(metrics)]
        for p in study.points:
            cells = []
            for m in metrics:
                mu, se, n = study.paired(p, s1, s2, m)
                cells.append(f"{fmt_pm(mu, se)} ({n})")
            lines.append(f"| {study.x[p] * scale:g} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def bands(study):
    """Per scenario with a runaway: runaways per point, the band (the longest run of
    consecutive points where at least half the members ran away: onset, edge) and the
    runaways outside it, below and above."""
    out = []
    for s in study.scenarios:
        cells = [study.cell(p, s, []) for p in study.points]
        if not any(c["runaway"] for c in cells):
            continue
        half = [c["members"] > 0 and 2 * c["runaway"] >= c["members"] for c in cells]
        onset = edge = None  # the longest run of points with half or more runaways
        i = 0
        while i < len(half):
            if not half[i]:
                i += 1
                continue
            j = i
            while j + 1 < len(half) and half[j + 1]:
                j += 1
            if onset is None or j - i > edge - onset:
                onset, edge = i, j
            i = j + 1
        out.append({"scenario": s, "pattern": "".join(str(c["runaway"]) for c in cells),
                    "runaways": sum(c["runaway"] for c in cells),
                    "runs": sum(c["members"] for c in cells),
                    "onset": cells[onset]["x"] if onset is not None else None,
                    "edge": cells[edge]["x"] if edge is not None else None,
                    "below_onset": sum(c["runaway"] for c in cells[:onset]) if onset is not None
                    else None,
                    "above_edge": sum(c["runaway"] for c in cells[edge + 1:]) if edge is not None
                    else None})
    return out


def bands_markdown(study, name, rows):
    if not rows:
        return ""
    label, scale = units(study.axis)[:2]
    xs = [study.x[p] * scale for p in study.points]
    lines = [f"### {name}: runaway band along {study.axis}", "",
             f"Runaways per point ({label} {xs[0]:g} to {xs[-1]:g}, one digit per point), the "
             "band (the longest run of points where at least half the members ran away: onset "
             "and edge), and the runaways outside it:", "",
             "| scenario | runaways / runs | runaways per point | onset | edge | below the onset | above the edge |",
             "|---|---|---|---|---|---|---|"]
    for b in rows:
        f = lambda v: "–" if v is None else f"{v * scale:g}"
        top = b["edge"] is not None and b["edge"] == study.x[study.points[-1]]
        edge = ("≥ " if top else "") + f(b["edge"])  # the band runs past the grid
        lines.append(f"| {b['scenario']} | {b['runaways']}/{b['runs']} | `{b['pattern']}` | "
                     f"{f(b['onset'])} | {edge} | "
                     f"{'–' if b['below_onset'] is None else b['below_onset']} | "
                     f"{'–' if b['above_edge'] is None else b['above_edge']} |")
    return "\n".join(lines) + "\n"


def offsets_markdown(study, metric, step):
    """Single-member grids offset from each other: value per base point and offset, and the RMS
    difference of the member-mean curve between points h apart (h = the offsets and step)."""
    scale = units(study.axis)[1]
    lines = []
    xs = [study.x[p] for p in study.points]
    offs = sorted({round(x % step, 9) for x in xs})
    for s in study.scenarios:
        val = {}
        for p in study.points:
            c = study.cell(p, s, [metric])
            val[study.x[p]] = c[metric + ".mean"] if c["completed"] == c["members"] else None
        head = ["base"] + [f"+{o * scale:g}" for o in offs]
        lines += [f"**{s}**, {metric} (1/s), grids offset by {', '.join(f'{o * scale:g}' for o in offs)}"
                  " (– = failed run)", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for base in sorted({x - (x % step) for x in xs}):
            lines.append(f"| {base * scale:g} | " + " | ".join(
                fmt(val.get(round(base + o, 9))) for o in offs) + " |")
        lines += ["", "RMS difference between points h apart (pairs of completed runs):", "",
                  "| h | pairs | RMS difference (1/s) |", "|---|---|---|"]
        for h in sorted({o for o in offs if o > 0} | {step}):
            d = [val[x + h] - val[x] for x in xs
                 if val.get(x) is not None and val.get(round(x + h, 9)) is not None
                 and (x + h) in val]
            rms = math.sqrt(sum(v * v for v in d) / len(d)) if d else None
            lines.append(f"| {h * scale:g} | {len(d)} | {fmt(rms)} |")
        lines.append("")
    return "\n".join(lines)


def write_csv(path, rows):
    if not rows:
        return
    keys = list(rows[0].keys())
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=keys, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r[k] is None else (f"{r[k]:.10g}" if isinstance(r[k], float)
                                                      else r[k])) for k in keys})


def run_sweep(study_file, args):
    stem = os.path.splitext(os.path.basename(study_file))[0]
    out = os.path.join(args.out, stem)
    cmd = [args.touchdown, "sweep", study_file, "-o", out, "--resume", "--threads",
           str(args.threads), "-q"]
    print("+", " ".join(cmd), file=sys.stderr)
    rc = subprocess.call(cmd)
    if rc != 0:
        raise InputError(f"{' '.join(cmd)}: exit status {rc}")
    return out, stem


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("inputs", nargs="+", help="study files (.yaml, run first) or sweep directories")
    ap.add_argument("--touchdown", default="touchdown", help="the touchdown executable")
    ap.add_argument("--out", default="out/seed-study", help="where study files are run")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--metrics", default=",".join(METRICS_DEFAULT),
                    help="comma-separated metric columns (default %(default)s)")
    ap.add_argument("--csv-dir", help="write <name>_points.csv and <name>_trend.csv here")
    ap.add_argument("--markdown", help="write the tables to this file (default: stdout)")
    ap.add_argument("--trend-from", action="append", default=[], metavar="AXIS=VALUE",
                    help="also give the trends of that sweep axis over the points >= VALUE "
                         "(repeatable)")
    ap.add_argument("--offsets", type=float,
                    help="also tabulate the grids offset within this axis step (studies with one "
                         "member per point)")
    args = ap.parse_args(argv)
    metrics = [m for m in args.metrics.split(",") if m]
    trend_from = {}
    for item in args.trend_from:
        axis, _, value = item.partition("=")
        try:
            trend_from[axis] = float(value)
        except ValueError:
            ap.error(f"--trend-from {item}: expected AXIS=VALUE")
    try:
        parts = []
        for item in args.inputs:
            if item.endswith(".yaml"):
                directory, name = run_sweep(item, args)
            else:
                directory, name = item, os.path.basename(os.path.normpath(item))
            study = Study(directory)
            x_from = trend_from.get(study.axis)
            parts.append(markdown(study, name, metrics, x_from))
            band_rows = bands(study)
            band_table = bands_markdown(study, name, band_rows)
            if band_table:
                parts.append(band_table)
            single = all(len(r) == 1 for r in study.rows.values())
            if args.offsets and single:  # offset grids: single-member studies only
                for m in metrics:
                    parts.append(offsets_markdown(study, m, args.offsets))
            if args.csv_dir:
                os.makedirs(args.csv_dir, exist_ok=True)
                write_csv(os.path.join(args.csv_dir, name + "_points.csv"),
                          [study.cell(p, s, metrics) for s in study.scenarios
                           for p in study.points])
                if band_table:
                    write_csv(os.path.join(args.csv_dir, name + "_bands.csv"), band_rows)
                write_csv(os.path.join(args.csv_dir, name + "_trend.csv"),
                          [study.trend(s, m, f) for f in [None] + (
                              [x_from] if x_from is not None else [])
                           for s in study.scenarios for m in metrics])
        text = "\n".join(parts)
        if args.markdown:
            with open(args.markdown, "w", encoding="utf-8") as fh:
                fh.write(text)
        else:
            sys.stdout.write(text)
    except InputError as e:
        print(f"seed_study.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
