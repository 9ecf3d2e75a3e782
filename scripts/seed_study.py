#!/usr/bin/env python3
"""Run a one-variable sweep study (`problem:`, `scenarios:` or a listed `ensemble:`, `sweep:`)
through `touchdown simulate --set`, keeping each run's timeseries long enough to compute the ABB
channels' contact fraction, mean force and largest tilt, and the per-window histories that
summary.json does not give. `touchdown sweep` runs the same files and writes sweep.csv and
evaluations.csv (docs/optimize.md); this script remains for those extra columns.
Python 3 standard library only.

    python3 scripts/seed_study.py problems/seed_fig8_radius.yaml
    python3 scripts/seed_study.py problems/seed_fig9_axial_force.yaml --jobs 2
    # the same grid with 40 modes, written next to the baseline as radius-modes40:
    python3 scripts/seed_study.py problems/seed_fig8_radius.yaml \
        --variant modes40 --set 'rotor.reduction={modes: 40}'
    # a noise check at a few points and one scenario:
    python3 scripts/seed_study.py problems/seed_fig8_radius.yaml --variant rtol1e-7 \
        --set simulation.rtol=1e-7 --set simulation.atol=1e-10 --values 0.02,0.12,0.2 \
        --scenarios phase0

Every run goes to OUT/<study>[-<variant>]/<point>/ (summary.json, extra.json, cmd.txt); a point
whose summary.json exists is skipped, so an interrupted study resumes where it stopped. After
each run the script reads timeseries.csv for the ABB channels (contact fraction, mean force,
largest tilt; `extra.json`) and then deletes it (3 MB per run) unless --keep-timeseries.

Two CSV files are written to --csv-dir (default docs/study-seed):
  <study>[-<variant>].csv       one row per run: variable, scenario, then the metrics;
  <study>[-<variant>]_mean.csv  one row per grid point: statistics over the scenarios
                                (mean, median, min, max, sample std, every scenario's value,
                                and the mean without runaway runs, see --runaway-force).
--history also writes <study>[-<variant>]_history.csv (speed and Vval per 0.1 s window; needs
the timeseries, so run with --keep-timeseries or --reextract). --table prints the per-point
curve as a markdown table with sparklines. docs/study-seed.md shows what came out of it.
"""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import re
import subprocess
import sys
import threading
import time

# ----------------------------------------------------------------------------------------------
# A small reader for the YAML subset of study files: block mappings by indentation, flow
# mappings {k: v, ...} and flow lists [a, b], plain or quoted scalars, # comments.
# Anything else (block lists, anchors, multi-line scalars) is an error with its line number.


class StudyError(Exception):
    pass


def _strip_comment(line):
    out, quote = [], None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1] in " \t"):
            break
        out.append(ch)
    return "".join(out).rstrip()


_NUM = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def _scalar(text):
    t = text.strip()
    if len(t) >= 2 and t[0] == t[-1] and t[0] in "'\"":
        return t[1:-1]
    if _NUM.match(t):
        v = float(t)
        return int(v) if re.match(r"^[+-]?\d+$", t) else v
    if t in ("true", "false"):
        return t == "true"
    if t in ("null", "~", ""):
        return None
    return t


class _Flow:
    def __init__(self, text, where):
        self.s, self.i, self.where = text, 0, where

    def error(self, what):
        raise StudyError(f"{self.where}: {what} at column {self.i + 1} of '{self.s}'")

    def ws(self):
        while self.i < len(self.s) and self.s[self.i] in " \t":
            self.i += 1

    def value(self):
        self.ws()
        if self.i >= len(self.s):
            self.error("expected a value")
        ch = self.s[self.i]
        if ch == "{":
            return self.mapping()
        if ch == "[":
            return self.seq()
        return _scalar(self.token(",}]"))

    def token(self, stops):
        self.ws()
        start = self.i
        if self.i < len(self.s) and self.s[self.i] in "'\"":
            q = self.s[self.i]
            end = self.s.find(q, self.i + 1)
            if end < 0:
                self.error("unterminated quote")
            self.i = end + 1
            return self.s[start:self.i]
        while self.i < len(self.s) and self.s[self.i] not in stops:
            # a ':' ends a key only when followed by a space (keys contain dots, values '+z')
            if ":" in stops and self.s[self.i] == ":" and (
                    self.i + 1 == len(self.s) or self.s[self.i + 1] in " \t"):
                break
            self.i += 1
        return self.s[start:self.i].strip()

    def mapping(self):
        self.i += 1
        out = {}
        while True:
            self.ws()
            if self.i < len(self.s) and self.s[self.i] == "}":
                self.i += 1
                return out
            key = _scalar(self.token(":,}"))
            self.ws()
            if self.i >= len(self.s) or self.s[self.i] != ":":
                self.error("expected ':' after a key")
            self.i += 1
            if key in out:
                self.error(f"duplicate key '{key}'")
            out[str(key)] = self.value()
            self.ws()
            if self.i < len(self.s) and self.s[self.i] == ",":
                self.i += 1
            elif self.i < len(self.s) and self.s[self.i] == "}":
                continue
            else:
                self.error("expected ',' or '}'")

    def seq(self):
        self.i += 1
        out = []
        while True:
            self.ws()
            if self.i < len(self.s) and self.s[self.i] == "]":
                self.i += 1
                return out
            out.append(self.value())
            self.ws()
            if self.i < len(self.s) and self.s[self.i] == ",":
                self.i += 1
            elif self.i < len(self.s) and self.s[self.i] == "]":
                continue
            else:
                self.error("expected ',' or ']'")


def parse_flow(text, where="value"):
    f = _Flow(text, where)
    v = f.value()
    f.ws()
    if f.i != len(f.s):
        f.error("trailing text")
    return v


def load_study(path):
    with open(path, encoding="utf-8") as fh:
        raw = fh.read().splitlines()
    lines = []  # (lineno, indent, text)
    for n, line in enumerate(raw, 1):
        t = _strip_comment(line)
        if not t.strip():
            continue
        if "\t" in t[: len(t) - len(t.lstrip())]:
            raise StudyError(f"{path}:{n}: tabs in indentation")
        lines.append((n, len(t) - len(t.lstrip()), t.strip()))

    def block(i, indent):
        out = {}
        while i < len(lines):
            n, ind, text = lines[i]
            if ind < indent:
                break
            if ind > indent:
                raise StudyError(f"{path}:{n}: unexpected indentation")
            if text.startswith("- "):
                raise StudyError(f"{path}:{n}: block lists are not supported; use [a, b]")
            m = re.match(r"^((?:'[^']*'|\"[^\"]*\"|[^:'\"])+?):(?:\s+(.*))?$", text)
            if not m:
                raise StudyError(f"{path}:{n}: expected 'key: value', found '{text}'")
            key, rest = str(_scalar(m.group(1))), m.group(2)
            if key in out:
                raise StudyError(f"{path}:{n}: duplicate key '{key}'")
            i += 1
            if rest is None or rest == "":
                if i < len(lines) and lines[i][1] > indent:
                    out[key], i = block(i, lines[i][1])
                else:
                    out[key] = None
            else:
                out[key] = parse_flow(rest, f"{path}:{n}")
        return out, i

    doc, _ = block(0, lines[0][1] if lines else 0)
    return doc


# ----------------------------------------------------------------------------------------------
# Study definition

def fmt_value(v):
    """Short, exact-enough text for a grid value (used in --set and in directory names)."""
    if isinstance(v, int) or (isinstance(v, float) and v.is_integer() and abs(v) >= 1):
        return str(int(v))
    return repr(float(f"{v:.12g}"))


def grid(spec, where):
    for k in ("from", "to", "steps"):
        if k not in spec:
            raise StudyError(f"{where}: missing '{k}'")
    a, b, n = spec["from"], spec["to"], spec["steps"]
    if not isinstance(n, int) or n < 1:
        raise StudyError(f"{where}.steps: expected an integer >= 1, found {n}")
    if n == 1:
        return [a]
    vals = [a + (b - a) * k / (n - 1) for k in range(n)]
    if all(isinstance(x, int) for x in (a, b)) and all(abs(v - round(v)) < 1e-9 for v in vals):
        return [int(round(v)) for v in vals]
    return [float(f"{v:.12g}") for v in vals]


class Study:
    def __init__(self, path):
        self.path = path
        doc = load_study(path)
        for key in doc:
            if key not in ("problem", "scenarios", "ensemble", "sweep", "objective", "variables",
                           "constraints", "algorithm", "max_evaluations", "metrics"):
                raise StudyError(f"{path}: unknown key '{key}'")
        if "problem" not in doc or "sweep" not in doc:
            raise StudyError(f"{path}: a sweep study needs 'problem:' and 'sweep:'")
        self.problem = os.path.normpath(os.path.join(os.path.dirname(path), doc["problem"]))
        sweep = doc["sweep"]
        if not isinstance(sweep, dict) or len(sweep) != 1:
            raise StudyError(f"{path}: sweep: this script runs exactly one variable")
        (self.variable, spec), = sweep.items()
        self.values = grid(spec, f"{path}: sweep.{self.variable}")
        scen = doc.get("scenarios") or {"default": {}}
        self.scenarios = {str(k): dict(v or {}) for k, v in scen.items()}
        # An ensemble of listed values (`vary: {PATH: {values: [..]}}`, as in the seed_fig*
        # sweep files) becomes one run per value, named like the scenarios of the CSVs
        # (loads.unbalance.U1.phase_deg 120 -> phase120).
        vary = (doc.get("ensemble") or {}).get("vary") or {}
        if vary:
            if len(vary) != 1 or len(self.scenarios) != 1:
                raise StudyError(f"{path}: this script runs one listed ensemble draw or scenarios")
            (vpath, dist), = vary.items()
            if not isinstance(dist, dict) or "values" not in dist:
                raise StudyError(f"{path}: ensemble.vary.{vpath}: this script needs values: [..]")
            stem = vpath.split(".")[-1].replace("_deg", "")
            self.scenarios = {f"{stem}{fmt_value(v)}": {vpath: v} for v in dist["values"]}
        obj = doc.get("objective") or {}
        self.objective = obj.get("metric", "vval_max")
        self.over = obj.get("over_scenarios", "mean")
        stem = os.path.splitext(os.path.basename(path))[0]
        self.name = re.sub(r"^seed_(study|fig\d+)_", "", stem)
        self.short = self.variable.split(".")[-1]


# ----------------------------------------------------------------------------------------------
# Metrics

# The per-run columns after the variable and the scenario, in order (dotted summary.json paths,
# `extra.` for the values this script computes from timeseries.csv).
METRICS = [
    "vval_max", "vval.BB1", "vval.BB2",
    "peak_force.BB1", "peak_force.BB2", "peak_force.ABB",
    "first_contact_time.BB1", "first_contact_time.ABB",
    "stop_time", "speed_final",
    "whirl.BB1.frequency_hz", "whirl.BB2.frequency_hz",
    "whirl.BB1.contact_fraction", "whirl.BB2.contact_fraction",
    "extra.ABB.contact_fraction", "extra.ABB.mean_force", "extra.ABB.tilt_max",
    "extra.vval_max_time", "steps", "wall_time", "status", "runaway",
]
# Columns of the per-point table that get statistics over the scenarios.
STATS = [m for m in METRICS if m not in ("status", "first_contact_time.BB1", "stop_time",
                                         "runaway")]


def lookup(d, dotted):
    cur = d
    for part in dotted.split("."):
        if not isinstance(cur, dict) or part not in cur:
            return None
        cur = cur[part]
    return cur


def timeseries_extra(run_dir, drop_time, every=0.05):
    """ABB contact fraction, mean force and largest tilt after the drop, and the spin speed every
    `every` seconds (from timeseries.csv; None if the file is gone)."""
    path = os.path.join(run_dir, "timeseries.csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="") as fh:
        rd = csv.reader(fh)
        head = next(rd)
        col = {h: i for i, h in enumerate(head)}
        it, iF, iT = col["time"], col.get("ABB.force"), col.get("ABB.tilt")
        iW = col.get("rotor.speed")
        n = contact = 0
        fsum = tmax = 0.0
        speed, next_t = [], 0.0
        for row in rd:
            t = float(row[it])
            if iW is not None and t >= next_t - 1e-9:
                speed.append([round(t, 6), float(row[iW])])
                next_t += every
            if t < drop_time - 1e-12 or iF is None:
                continue
            f = float(row[iF])
            n += 1
            contact += f > 0
            fsum += f
            if iT is not None:
                tmax = max(tmax, abs(float(row[iT])))
    out = {"speed_history": speed}
    if n:
        out["ABB"] = {"contact_fraction": contact / n, "mean_force": fsum / n, "tilt_max": tmax}
    return out


def vval_max_time(summary):
    """Centre of the worst Vval window (any BB), s."""
    best, when = -1.0, None
    for windows in (summary.get("vval_windows") or {}).values():
        for w in windows:
            if w["vval"] > best:
                best, when = w["vval"], 0.5 * (w["t_start"] + w["t_end"])
    return when


# ----------------------------------------------------------------------------------------------
# Running

class Runner:
    def __init__(self, args, study):
        self.args, self.study = args, study
        tag = study.name + (f"-{args.variant}" if args.variant else "")
        self.tag = tag
        self.root = os.path.join(args.out, tag)
        self.lock = threading.Lock()
        self.done = 0
        self.t0 = time.monotonic()
        self.busy = 0.0

    def point_name(self, value, scen):
        return f"{self.study.short}_{fmt_value(value)}-{scen}"

    def sets(self, value, scen):
        s = [f"{self.study.variable}={fmt_value(value)}"]
        s += [f"{k}={fmt_value(v) if isinstance(v, (int, float)) else v}"
              for k, v in self.study.scenarios[scen].items()]
        s += self.args.set
        return s

    def run_one(self, value, scen, total):
        d = os.path.join(self.root, self.point_name(value, scen))
        summ = os.path.join(d, "summary.json")
        if os.path.exists(summ):
            return "skipped"
        os.makedirs(d, exist_ok=True)
        cmd = [self.args.touchdown, "simulate", self.study.problem, "-o", d, "--quiet"]
        for s in self.sets(value, scen):
            cmd += ["--set", s]
        with open(os.path.join(d, "cmd.txt"), "w") as fh:
            fh.write(" ".join(f"'{c}'" if " " in c or "{" in c else c for c in cmd) + "\n")
        t = time.monotonic()
        p = subprocess.run(cmd, capture_output=True, text=True)
        dt = time.monotonic() - t
        with open(os.path.join(d, "log.txt"), "w") as fh:
            fh.write(f"exit {p.returncode}\n{p.stdout}{p.stderr}")
        if not os.path.exists(summ):
            msg = (p.stderr or p.stdout).strip().splitlines()
            with self.lock:
                print(f"  ERROR {self.point_name(value, scen)}: exit {p.returncode}: "
                      f"{msg[-1] if msg else ''}", flush=True)
            return "error"
        with open(summ) as fh:
            summary = json.load(fh)
        extra = timeseries_extra(d, summary.get("drop_time", 0.0)) or {}
        extra["vval_max_time"] = vval_max_time(summary)
        with open(os.path.join(d, "extra.json"), "w") as fh:
            json.dump(extra, fh, indent=1)
        if not self.args.keep_timeseries:
            try:
                os.remove(os.path.join(d, "timeseries.csv"))
            except FileNotFoundError:
                pass
        with self.lock:
            self.done += 1
            self.busy += dt
            el = time.monotonic() - self.t0
            left = total - self.done
            eta = el / self.done * left if self.done else 0
            print(f"  [{self.done}/{total}] {self.study.short}={fmt_value(value)} {scen}: "
                  f"{summary.get('status')}, vval_max {summary.get('vval_max', float('nan')):.1f}"
                  f" 1/s, {dt:.1f} s; elapsed {el:.0f} s, ETA {eta:.0f} s", flush=True)
        return "ran"

    def reextract(self):
        """Recompute extra.json of every run whose timeseries.csv is still there."""
        for v in self.study.values:
            for sc in self.study.scenarios:
                d = os.path.join(self.root, self.point_name(v, sc))
                if not os.path.exists(os.path.join(d, "timeseries.csv")):
                    continue
                with open(os.path.join(d, "summary.json")) as fh:
                    summary = json.load(fh)
                extra = timeseries_extra(d, summary.get("drop_time", 0.0)) or {}
                extra["vval_max_time"] = vval_max_time(summary)
                with open(os.path.join(d, "extra.json"), "w") as fh:
                    json.dump(extra, fh, indent=1)
                print(f"  re-extracted {d}")

    def write_history(self):
        """<tag>_history.csv: per run and Vval window, the spin speed at the window start and the
        window's Vval at each BB (plot data for run-downs)."""
        path = os.path.join(self.args.csv_dir, f"{self.tag}_history.csv")
        n = 0
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow([self.study.variable, "scenario", "t_start", "t_end", "speed_rpm",
                        "vval.BB1", "vval.BB2"])
            for v in self.study.values:
                for sc in self.study.scenarios:
                    d = os.path.join(self.root, self.point_name(v, sc))
                    if not os.path.exists(os.path.join(d, "summary.json")):
                        continue
                    with open(os.path.join(d, "summary.json")) as f2:
                        summary = json.load(f2)
                    extra = {}
                    if os.path.exists(os.path.join(d, "extra.json")):
                        with open(os.path.join(d, "extra.json")) as f2:
                            extra = json.load(f2)
                    hist = extra.get("speed_history") or []
                    wins = summary.get("vval_windows") or {}
                    bb1, bb2 = wins.get("BB1") or [], wins.get("BB2") or []
                    for k, win in enumerate(bb1):
                        t0 = win["t_start"]
                        sp = [o for t, o in hist if abs(t - t0) < 1e-6]
                        w.writerow([cell(v), sc, cell(t0), cell(win["t_end"]),
                                    cell(sp[0] * 60 / (2 * math.pi)) if sp else "",
                                    cell(win["vval"]),
                                    cell(bb2[k]["vval"]) if k < len(bb2) else ""])
                        n += 1
        print(f"{self.tag}: {n} windows -> {path}")

    def run(self):
        todo = [(v, s) for v in self.values() for s in self.scenario_names()]
        pending = [(v, s) for v, s in todo if not os.path.exists(
            os.path.join(self.root, self.point_name(v, s), "summary.json"))]
        print(f"{self.tag}: {len(todo)} runs ({len(self.values())} points x "
              f"{len(self.scenario_names())} scenarios), {len(todo) - len(pending)} done, "
              f"{len(pending)} to run, {self.args.jobs} at a time -> {self.root}", flush=True)
        if self.args.dry_run:
            for v, s in pending:
                print("  would run", self.point_name(v, s), " ".join(self.sets(v, s)))
            return
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.args.jobs) as ex:
            futs = [ex.submit(self.run_one, v, s, len(pending)) for v, s in pending]
            for f in concurrent.futures.as_completed(futs):
                f.result()
        if pending:
            print(f"{self.tag}: ran {self.done} in {time.monotonic() - self.t0:.0f} s wall "
                  f"({self.busy:.0f} s summed over runs)", flush=True)

    def values(self):
        if not self.args.values:
            return self.study.values
        want = [float(x) for x in self.args.values.split(",")]
        vals = [v for v in self.study.values if any(abs(v - w) <= 1e-9 * max(1, abs(w))
                                                    for w in want)]
        if len(vals) != len(want):
            raise StudyError(f"--values {self.args.values}: not all on the grid {self.study.values}")
        return vals

    def scenario_names(self):
        if not self.args.scenarios:
            return list(self.study.scenarios)
        names = self.args.scenarios.split(",")
        for n in names:
            if n not in self.study.scenarios:
                raise StudyError(f"--scenarios: no scenario '{n}' (have {list(self.study.scenarios)})")
        return names

    # ------------------------------------------------------------------------------------------
    # Collecting

    def collect(self):
        """Rows of every finished run under this tag (all values and scenarios found on disk)."""
        rows = []
        for v in self.study.values:
            for s in self.study.scenarios:
                d = os.path.join(self.root, self.point_name(v, s))
                p = os.path.join(d, "summary.json")
                if not os.path.exists(p):
                    continue
                with open(p) as fh:
                    summary = json.load(fh)
                extra = {}
                if os.path.exists(os.path.join(d, "extra.json")):
                    with open(os.path.join(d, "extra.json")) as fh:
                        extra = json.load(fh)
                summary["extra"] = extra
                row = {self.study.variable: v, "scenario": s}
                for m in METRICS:
                    row[m] = lookup(summary, m)
                peaks = [row[k] for k in ("peak_force.BB1", "peak_force.BB2")
                         if isinstance(row[k], (int, float))]
                # Newer simulators stop such a run themselves (simulation.max_penetration).
                stopped = (row["status"] == "failed" and
                           "max_penetration" in str(summary.get("message", "")))
                row["runaway"] = int(stopped or (bool(peaks) and
                                                 max(peaks) >= self.args.runaway_force))
                rows.append(row)
        return rows

    def write_csv(self, rows):
        os.makedirs(self.args.csv_dir, exist_ok=True)
        runs = os.path.join(self.args.csv_dir, f"{self.tag}.csv")
        with open(runs, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow([self.study.variable, "scenario"] + METRICS)
            for r in rows:
                w.writerow([cell(r[self.study.variable]), r["scenario"]] +
                           [cell(r[m]) for m in METRICS])
        scen = list(self.study.scenarios)
        points = []
        for v in self.study.values:
            rs = [r for r in rows if r[self.study.variable] == v]
            if not rs:
                continue
            p = {self.study.variable: v, "runs": len(rs),
                 "failed": sum(r["status"] == "failed" for r in rs),
                 "runaway": sum(r["runaway"] for r in rs)}
            for m in STATS:
                xs = [r[m] for r in rs if isinstance(r[m], (int, float))]
                p[m + ".mean"] = sum(xs) / len(xs) if xs else None
                if m == self.study.objective:
                    p[m + ".min"] = min(xs) if xs else None
                    p[m + ".max"] = max(xs) if xs else None
                    p[m + ".std"] = (math.sqrt(sum((x - p[m + ".mean"]) ** 2 for x in xs)
                                               / (len(xs) - 1)) if len(xs) > 1 else None)
                    p[m + ".median"] = median(xs)
                    ok = [r[m] for r in rs if not r["runaway"] and isinstance(r[m], (int, float))]
                    p[m + ".mean_no_runaway"] = sum(ok) / len(ok) if ok else None
                    for s in scen:
                        hit = [r[m] for r in rs if r["scenario"] == s]
                        p[f"{m}.{s}"] = hit[0] if hit else None
            points.append(p)
        mean = os.path.join(self.args.csv_dir, f"{self.tag}_mean.csv")
        if points:
            keys = list(points[0])
            with open(mean, "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow(keys)
                for p in points:
                    w.writerow([cell(p.get(k)) for k in keys])
        print(f"{self.tag}: {len(rows)} runs -> {runs}, {len(points)} points -> {mean}")
        return points

    def table(self, points):
        m = self.study.objective
        scen = list(self.study.scenarios)
        head = ([self.study.short] + [s for s in scen] +
                ["mean", "median", "min–max", "runaway", "mean w/o runaway",
                 "peak BB1 (kN)", "peak ABB (kN)", "ABB contact", "speed_final"])
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for p in points:
            vals = [fmt_value(p[self.study.variable])]
            vals += [num(p.get(f"{m}.{s}")) for s in scen]
            vals += [num(p.get(f"{m}.mean")), num(p.get(f"{m}.median")),
                     f"{num(p.get(m + '.min'))}–{num(p.get(m + '.max'))}",
                     f"{p['runaway']}/{p['runs']}", num(p.get(m + ".mean_no_runaway")),
                     num((p.get("peak_force.BB1.mean") or 0) / 1e3, 1),
                     num((p.get("peak_force.ABB.mean") or 0) / 1e3, 1),
                     num(p.get("extra.ABB.contact_fraction.mean"), 3),
                     num(p.get("speed_final.mean"), 2)]
            print("| " + " | ".join(vals) + " |")
        print(f"\n(table of {m}, 1/s; runaway = runs with a BB peak force >= "
              f"{self.args.runaway_force:g} N)")
        for label in ("mean", "median", "mean_no_runaway"):
            ys = [p.get(f"{m}.{label}") for p in points]
            good = [y for y in ys if y is not None]
            if good:
                print(f"{m} {label}: {sparkline(ys)}   ({num(min(good))} … {num(max(good))})")
        for s in scen:
            ys = [p.get(f"{m}.{s}") for p in points]
            print(f"{m} {s}: {sparkline(ys)}")


def median(xs):
    if not xs:
        return None
    ys = sorted(xs)
    n = len(ys)
    return ys[n // 2] if n % 2 else 0.5 * (ys[n // 2 - 1] + ys[n // 2])


def cell(x):
    if x is None:
        return ""
    if isinstance(x, float):
        return f"{x:.6g}"
    return str(x)


def num(x, digits=1):
    if x is None:
        return "–"
    return f"{x:.{digits}f}"


def sparkline(ys):
    bars = "▁▂▃▄▅▆▇█"
    good = [y for y in ys if y is not None]
    if not good:
        return ""
    lo, hi = min(good), max(good)
    span = hi - lo or 1.0
    return "".join(" " if y is None else bars[min(7, int((y - lo) / span * 8))] for y in ys)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", nargs="+", help="study file(s) with problem:, scenarios:, sweep:")
    ap.add_argument("--touchdown", default="build/bin/touchdown", help="the executable")
    ap.add_argument("--out", default="out/seed-study", help="run directories")
    ap.add_argument("--csv-dir", default="docs/study-seed", help="where the CSV files go")
    ap.add_argument("--jobs", type=int, default=2, help="parallel runs (at most 2)")
    ap.add_argument("--variant", default="", help="tag for extra --set overrides")
    ap.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                    help="extra override for every run (repeatable; use with --variant)")
    ap.add_argument("--values", default="", help="comma-separated subset of the grid")
    ap.add_argument("--scenarios", default="", help="comma-separated subset of the scenarios")
    ap.add_argument("--keep-timeseries", action="store_true")
    ap.add_argument("--collect-only", action="store_true", help="only write the CSV files")
    ap.add_argument("--reextract", action="store_true",
                    help="recompute extra.json from the timeseries.csv files that were kept")
    ap.add_argument("--history", action="store_true",
                    help="also write <study>[-<variant>]_history.csv (speed and Vval per window)")
    ap.add_argument("--dry-run", action="store_true", help="list the runs, run nothing")
    ap.add_argument("--table", action="store_true", help="print the per-point markdown table")
    ap.add_argument("--runaway-force", type=float, default=5e5,
                    help="a run whose BB1 or BB2 peak force reaches this (N), or that the simulator "
                         "stopped for exceeding simulation.max_penetration, counts as a runaway "
                         "whip (column `runaway`; the per-point table also gives the mean without "
                         "them). Default 0.5 MN: 1 mm BB penetration at 5e8 N/m, four clearances")
    args = ap.parse_args()
    if args.jobs < 1 or args.jobs > 2:
        ap.error("--jobs must be 1 or 2 (the machine has 2 cores)")
    if args.set and not args.variant:
        ap.error("--set needs --variant NAME, so the runs do not mix with the baseline")
    if not args.collect_only and not args.dry_run and not os.access(args.touchdown, os.X_OK):
        ap.error(f"--touchdown {args.touchdown}: not an executable (run `make build`)")
    try:
        for path in args.study:
            r = Runner(args, Study(path))
            if args.reextract:
                r.reextract()
            if not args.collect_only:
                r.run()
            if not args.dry_run:
                pts = r.write_csv(r.collect())
                if args.history:
                    r.write_history()
                if args.table and pts:
                    r.table(pts)
    except StudyError as e:
        print(f"seed_study: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
