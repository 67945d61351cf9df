#!/usr/bin/python3
"""Report for a benchmark folder written by `opspace bench`.

Usage: python3 scripts/report.py DIR

Reads DIR/summary.csv, DIR/timing.csv, DIR/bench.json and DIR/runs/<scenario>/<controller>/<repeat>/
trace.csv; writes DIR/report.md and DIR/figures/*.png, and prints a compact table and the
paper-claim verdicts to stdout. The output depends only on the inputs: scenarios and controllers
are taken in bench.json order (extras found only in summary.csv follow, sorted), floats have a
fixed format, figures use the Agg backend and carry no varying metadata.

Exit codes: 0 written, 2 unusable input (one line on stderr).
"""

import csv
import json
import math
import os
import re
import sys
import textwrap

# ---------------------------------------------------------------------------------------------
# Names used by the paper claims (controller labels and scenario names of the C++ bench).
# ---------------------------------------------------------------------------------------------
PLAIN = "osc_plain"
COLLAPSE = "row_collapse"
BLEND = "row_collapse_blend"
NONSINGULAR = "nonsingular"
WRIST_FEASIBLE = "wrist_feasible"
WRIST_ESCAPE = "wrist_escape"
ELBOW_ESCAPE = "elbow_escape"
SINGULAR_SCENARIOS = ("wrist_feasible", "wrist_escape", "elbow_escape", "head_escape", "wrist_elbow")

# ---------------------------------------------------------------------------------------------
# Claim thresholds (printed in the report next to each claim).
# ---------------------------------------------------------------------------------------------
# Claim 1: row_collapse rms errors on wrist_feasible <= ratio x its nonsingular ones.
FEASIBLE_MAX_RMS_RATIO = 1.5
# Claim 2: row_collapse rms errors on elbow_escape <= ratio x its nonsingular ones.
ELBOW_MAX_RMS_RATIO = 1.5
# Claim 3: row_collapse on wrist_escape.
WRIST_ESCAPE_MIN_MAX_ORI_RATIO = 3.0   # max_ori_err_deg >= this x nonsingular max_ori_err_deg
WRIST_ESCAPE_MAX_FINAL_ORI_DEG = 1.0   # final_ori_err_deg <= this
WRIST_ESCAPE_MAX_FINAL_ORI_FRACTION = 0.2  # final_ori_err_deg <= this x max_ori_err_deg
WRIST_ESCAPE_MAX_FINAL_POS_MM = 2.0    # final_pos_err_mm <= this
# Claim 4: osc_plain fails near singularity.
PLAIN_FAIL_STATUSES = ("diverged", "failed", "singular", "saturated")
PLAIN_FAIL_STATUS_MIN_FRACTION = 0.5   # of its evaluated repeats ending with a failure status
PLAIN_TORQUE_RATIO_LIMIT = 1.0         # peak_cmd_torque_ratio > this
PLAIN_RMS_POS_FACTOR = 5.0             # rms_pos_err_mm > this x row_collapse's
PLAIN_MIN_SCENARIO_FRACTION = 0.5      # of SINGULAR_SCENARIOS, and wrist_feasible is required
# Claim 5: blending lowers the switch jerk: lower peak torque rate on strictly more than this
# fraction of the scenarios where row_collapse switches.
BLEND_MAJORITY_FRACTION = 0.5

DEFAULT_TORQUE_LIMITS_NM = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]

HOLDS, FAILS = "holds", "does not hold"
NOT_EVALUATED = "not evaluated (missing runs)"

SUMMARY_COLUMNS = ["scenario", "controller", "strategy", "potentials", "repeat", "seed", "status",
                   "failed_plugin", "rms_pos_err_mm", "max_pos_err_mm", "final_pos_err_mm",
                   "rms_ori_err_deg", "max_ori_err_deg", "final_ori_err_deg",
                   "peak_cmd_torque_ratio", "saturated_fraction", "peak_torque_rate_Nm_s",
                   "peak_joint_speed_rad_s", "time_singular_s", "restarts", "cycles"]
METRICS = SUMMARY_COLUMNS[8:]
TIMING_COLUMNS = ["scenario", "controller", "repeat", "cycle_us_median", "cycle_us_p99",
                  "heap_allocs_per_cycle", "wall_s"]
TABLE_METRICS = [  # (column, header)
    ("rms_pos_err_mm", "rms pos (mm)"), ("max_pos_err_mm", "max pos (mm)"),
    ("final_pos_err_mm", "final pos (mm)"), ("rms_ori_err_deg", "rms ori (deg)"),
    ("max_ori_err_deg", "max ori (deg)"), ("final_ori_err_deg", "final ori (deg)"),
    ("peak_cmd_torque_ratio", "peak torque ratio"), ("saturated_fraction", "saturated fraction"),
    ("peak_torque_rate_Nm_s", "peak torque rate (N m/s)"),
    ("peak_joint_speed_rad_s", "peak joint speed (rad/s)"), ("time_singular_s", "time singular (s)"),
    ("restarts", "restarts")]


class InputError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Formatting
# ---------------------------------------------------------------------------------------------
def fmt(v):
    """Fixed float format: 4 significant digits, no negative zero, 'n/a' for None."""
    if v is None:
        return "n/a"
    if isinstance(v, float) and math.isnan(v):
        return "nan"
    if isinstance(v, float) and math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if v == 0:
        return "0"
    return "%.4g" % v


def md_cell(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def md_table(header, rows):
    out = ["| " + " | ".join(md_cell(h) for h in header) + " |",
           "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(md_cell(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def safe_name(s):
    return re.sub(r"[^A-Za-z0-9_.-]", "_", s)


# ---------------------------------------------------------------------------------------------
# Inputs
# ---------------------------------------------------------------------------------------------
def parse_float(s):
    s = s.strip()
    if s == "":
        return None
    try:
        return float(s)
    except ValueError:
        return None


def read_csv(path, columns):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise InputError("%s is empty" % path)
            header = [h.strip() for h in header]
            missing = [c for c in columns if c not in header]
            if missing:
                raise InputError("%s lacks column(s) %s" % (path, ",".join(missing)))
            idx = [header.index(c) for c in columns]
            rows = []
            for rec in reader:
                if not rec or all(not x.strip() for x in rec):
                    continue
                rec = rec + [""] * (len(header) - len(rec))
                rows.append({c: rec[i].strip() for c, i in zip(columns, idx)})
            return rows
    except OSError as e:
        raise InputError("cannot read %s: %s" % (path, e.strerror or e))


def parse_int(s, default=0):
    try:
        return int(float(s))
    except (TypeError, ValueError):
        return default


def load_summary(d):
    path = os.path.join(d, "summary.csv")
    if not os.path.isfile(path):
        raise InputError("%s not found" % path)
    runs = []
    for r in read_csv(path, SUMMARY_COLUMNS):
        run = {"scenario": r["scenario"], "controller": r["controller"],
               "strategy": r["strategy"], "potentials": r["potentials"],
               "repeat": parse_int(r["repeat"]), "seed": r["seed"], "status": r["status"] or "?",
               "failed_plugin": r["failed_plugin"]}
        for m in METRICS:
            run[m] = parse_float(r[m])
        runs.append(run)
    return runs


def load_timing(d):
    path = os.path.join(d, "timing.csv")
    if not os.path.isfile(path):
        return None
    out = []
    for r in read_csv(path, TIMING_COLUMNS):
        t = {"scenario": r["scenario"], "controller": r["controller"],
             "repeat": parse_int(r["repeat"])}
        for m in TIMING_COLUMNS[3:]:
            t[m] = parse_float(r[m])
        out.append(t)
    return out


def load_bench(d, warnings):
    path = os.path.join(d, "bench.json")
    if not os.path.isfile(path):
        warnings.append("bench.json not found: names, conditions and torque limits are defaults")
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            b = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError("cannot parse %s: %s" % (path, e))
    if not isinstance(b, dict):
        raise InputError("%s is not a JSON object" % path)
    return b


def torque_limits(bench, warnings):
    lim = bench.get("torque_limits_Nm")
    if (isinstance(lim, list) and len(lim) == 6
            and all(isinstance(x, (int, float)) and x > 0 for x in lim)):
        return [float(x) for x in lim]
    warnings.append("bench.json has no valid torque_limits_Nm: using the PUMA 560 defaults %s"
                    % DEFAULT_TORQUE_LIMITS_NM)
    return list(DEFAULT_TORQUE_LIMITS_NM)


def ordered(from_bench, found):
    seen, out = set(), []
    for n in from_bench:
        if n not in seen:
            seen.add(n)
            out.append(n)
    out += sorted(n for n in set(found) if n not in seen)
    return out


TRACE_COLUMNS = ["t", "pos_err_mm", "ori_err_deg", "host_singular"] + \
                ["tau_cmd%d" % i for i in range(1, 7)]


def read_trace(path):
    """Columns needed for the figures as numpy arrays, or None if unreadable."""
    import numpy as np
    try:
        with open(path, encoding="utf-8") as f:
            header = f.readline().strip().split(",")
        if any(c not in header for c in TRACE_COLUMNS):
            return None
        idx = [header.index(c) for c in TRACE_COLUMNS]
        try:   # fast path: numpy's C parser on the numeric columns only
            data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=idx, dtype=float, ndmin=2)
            cols = [data[:, k].copy() for k in range(len(idx))]
        except ValueError:   # e.g. a truncated last line: parse line by line, dropping bad lines
            n = len(header)
            cols = [[] for _ in idx]
            with open(path, encoding="utf-8") as f:
                f.readline()
                for ln in f:
                    r = ln.rstrip("\n").split(",")
                    if len(r) != n:
                        continue
                    try:
                        vals = [float(r[i]) for i in idx]
                    except ValueError:
                        continue
                    for c, v in zip(cols, vals):
                        c.append(v)
            cols = [np.array(c, dtype=float) for c in cols]
    except OSError:
        return None
    out = dict(zip(TRACE_COLUMNS, cols))
    if out["t"].size == 0:
        return None
    return out


# ---------------------------------------------------------------------------------------------
# Aggregation
# ---------------------------------------------------------------------------------------------
class Cell:
    """All repeats of one (scenario, controller)."""

    def __init__(self, runs):
        self.runs = sorted(runs, key=lambda r: r["repeat"])
        self.evaluated = [r for r in self.runs
                          if r["status"] != "crashed" and r["rms_pos_err_mm"] is not None]
        self.n = len(self.evaluated)
        self.mean, self.std = {}, {}
        for m in METRICS:
            vals = [r[m] for r in self.evaluated if r[m] is not None]
            if not vals:
                self.mean[m] = self.std[m] = None
                continue
            mu = sum(vals) / len(vals)
            self.mean[m] = mu
            if len(vals) > 1:
                if all(math.isfinite(v) for v in vals):
                    self.std[m] = math.sqrt(sum((v - mu) ** 2 for v in vals) / (len(vals) - 1))
                else:
                    self.std[m] = float("nan")
            else:
                self.std[m] = None

    def status_text(self):
        counts = {}
        for r in self.runs:
            fp = r["failed_plugin"]
            if fp.startswith(r["status"]):   # crashed runs: "crashed (signal 11)" is in this field
                s = fp
            else:
                s = r["status"] + (" (%s)" % fp if fp else "")
            counts[s] = counts.get(s, 0) + 1
        if len(self.runs) == 1:
            return next(iter(counts))
        return ", ".join("%d %s" % (counts[s], s) for s in sorted(counts))

    def cell_text(self, m, multi):
        mu, sd = self.mean[m], self.std[m]
        if mu is None:
            return "n/a"
        if multi and sd is not None:
            return "%s ± %s" % (fmt(mu), fmt(sd))
        return fmt(mu)


def median(vals):
    v = sorted(vals)
    if not v:
        return None
    k = len(v) // 2
    return v[k] if len(v) % 2 else 0.5 * (v[k - 1] + v[k])


# ---------------------------------------------------------------------------------------------
# Claims (three-valued: True, False, None = cannot be decided from the runs present)
# ---------------------------------------------------------------------------------------------
def and3(vals):
    if any(v is False for v in vals):
        return False
    if any(v is None for v in vals):
        return None
    return True


def or3(vals):
    if any(v is True for v in vals):
        return True
    if any(v is None for v in vals):
        return None
    return False


def verdict(v):
    return {True: HOLDS, False: FAILS, None: NOT_EVALUATED}[v]


def mark(v):
    return {True: "yes", False: "no", None: "n/a"}[v]


def mode_switches(d, scen, ctrl, repeats):
    """Changes of the strategy's mode column over a run's trace (summed over the repeats that
    have one), or None when no trace is there: a mode switch is what can cause jerk."""
    total, found = 0, False
    for r in repeats:
        p = os.path.join(d, "runs", scen, ctrl, str(r), "trace.csv")
        if not os.path.isfile(p):
            continue
        with open(p, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, [])
            if "mode" not in header:
                continue
            k, prev = header.index("mode"), None
            for row in reader:
                if prev is not None and row[k] != prev:
                    total += 1
                prev = row[k]
        found = True
    return total if found else None


class Claims:
    def __init__(self, cells, scenarios, switches=None):
        self.cells = cells
        self.scenarios = scenarios
        self.switches = switches or {}  # scenario -> mode switches of COLLAPSE (None: no trace)

    def get(self, scen, ctrl, metric):
        c = self.cells.get((scen, ctrl))
        if c is None or c.n == 0:
            return None
        v = c.mean[metric]
        return None if v is None or math.isnan(v) else v

    def ratio_check(self, scen, ctrl, metric, ref_scen, ratio):
        """metric(scen) <= ratio x metric(ref_scen) for ctrl."""
        v, ref = self.get(scen, ctrl, metric), self.get(ref_scen, ctrl, metric)
        if v is None or ref is None:
            return None, "%s %s: %s %s, %s %s -> n/a (missing runs)" % (
                ctrl, metric, scen, fmt(v), ref_scen, fmt(ref)), None
        ok = v <= ratio * ref
        r = v / ref if ref > 0 else (float("inf") if v > 0 else 0.0)
        return ok, "%s %s: %s %s vs %s %s: ratio %s, limit %s -> %s" % (
            ctrl, metric, scen, fmt(v), ref_scen, fmt(ref), fmt(r), fmt(ratio), mark(ok)), r

    def rms_claim(self, num, title, scen, ratio, const_name):
        checks = [self.ratio_check(scen, COLLAPSE, m, NONSINGULAR, ratio)
                  for m in ("rms_pos_err_mm", "rms_ori_err_deg")]
        v = and3([c[0] for c in checks])
        return {"num": num, "title": title,
                "statement": "%s's rms position and rms orientation error on %s are each at most "
                             "%s x its own on %s." % (COLLAPSE, scen, fmt(ratio), NONSINGULAR),
                "thresholds": ["%s = %s" % (const_name, fmt(ratio))],
                "lines": [c[1] for c in checks], "value": v,
                "short": "%s/%s ratio: pos %s, ori %s (limit %s)" % (
                    scen, NONSINGULAR, fmt(checks[0][2]), fmt(checks[1][2]), fmt(ratio))}

    def claim1(self):
        return self.rms_claim(1, "Feasible singular path (Section 7, A3/A4 vs A1/A2)",
                              WRIST_FEASIBLE, FEASIBLE_MAX_RMS_RATIO, "FEASIBLE_MAX_RMS_RATIO")

    def claim2(self):
        return self.rms_claim(2, "Elbow escape (Section 7.1, A7/A8 vs A1/A2)", ELBOW_ESCAPE,
                              ELBOW_MAX_RMS_RATIO, "ELBOW_MAX_RMS_RATIO")

    def claim3(self):
        s, c = WRIST_ESCAPE, COLLAPSE
        mx = self.get(s, c, "max_ori_err_deg")
        mx_ns = self.get(NONSINGULAR, c, "max_ori_err_deg")
        fo = self.get(s, c, "final_ori_err_deg")
        fp = self.get(s, c, "final_pos_err_mm")
        checks = []

        def add(ok_fn, text, *need):
            ok = None if any(x is None for x in need) else ok_fn()
            checks.append((ok, text + " -> " + (mark(ok) if ok is not None else "n/a (missing runs)")))

        add(lambda: mx >= WRIST_ESCAPE_MIN_MAX_ORI_RATIO * mx_ns,
            "large initial orientation error: %s max_ori_err_deg on %s %s >= %s x %s %s = %s" % (
                c, s, fmt(mx), fmt(WRIST_ESCAPE_MIN_MAX_ORI_RATIO), NONSINGULAR, fmt(mx_ns),
                fmt(None if mx_ns is None else WRIST_ESCAPE_MIN_MAX_ORI_RATIO * mx_ns)), mx, mx_ns)
        add(lambda: fo <= WRIST_ESCAPE_MAX_FINAL_ORI_DEG,
            "converges: final_ori_err_deg %s <= %s deg" % (fmt(fo), fmt(WRIST_ESCAPE_MAX_FINAL_ORI_DEG)),
            fo)
        add(lambda: fo <= WRIST_ESCAPE_MAX_FINAL_ORI_FRACTION * mx,
            "converges: final_ori_err_deg %s <= %s x max %s = %s" % (
                fmt(fo), fmt(WRIST_ESCAPE_MAX_FINAL_ORI_FRACTION), fmt(mx),
                fmt(None if mx is None else WRIST_ESCAPE_MAX_FINAL_ORI_FRACTION * mx)), fo, mx)
        add(lambda: fp <= WRIST_ESCAPE_MAX_FINAL_POS_MM,
            "converges: final_pos_err_mm %s <= %s mm" % (fmt(fp), fmt(WRIST_ESCAPE_MAX_FINAL_POS_MM)),
            fp)
        return {"num": 3, "title": "Wrist escape (Section 7.2, A5/A6)",
                "statement": "%s on %s has a large initial orientation error and then converges."
                             % (c, s),
                "thresholds": ["WRIST_ESCAPE_MIN_MAX_ORI_RATIO = %s" % fmt(WRIST_ESCAPE_MIN_MAX_ORI_RATIO),
                               "WRIST_ESCAPE_MAX_FINAL_ORI_DEG = %s" % fmt(WRIST_ESCAPE_MAX_FINAL_ORI_DEG),
                               "WRIST_ESCAPE_MAX_FINAL_ORI_FRACTION = %s" % fmt(WRIST_ESCAPE_MAX_FINAL_ORI_FRACTION),
                               "WRIST_ESCAPE_MAX_FINAL_POS_MM = %s" % fmt(WRIST_ESCAPE_MAX_FINAL_POS_MM)],
                "lines": [t for _, t in checks], "value": and3([ok for ok, _ in checks]),
                "short": "max ori %s deg (nonsingular %s), final ori %s deg, final pos %s mm"
                         % (fmt(mx), fmt(mx_ns), fmt(fo), fmt(fp))}

    def plain_fails_on(self, scen):
        """(True/False/None, text) for osc_plain on one singular scenario."""
        cell = self.cells.get((scen, PLAIN))
        if cell is None or cell.n == 0:
            return None, "%s: no evaluated %s run -> n/a (missing runs)" % (scen, PLAIN)
        n_fail = sum(1 for r in cell.evaluated if r["status"] in PLAIN_FAIL_STATUSES)
        st_ok = n_fail >= PLAIN_FAIL_STATUS_MIN_FRACTION * cell.n
        tr = self.get(scen, PLAIN, "peak_cmd_torque_ratio")
        tr_ok = None if tr is None else tr > PLAIN_TORQUE_RATIO_LIMIT
        e, e_rc = self.get(scen, PLAIN, "rms_pos_err_mm"), self.get(scen, COLLAPSE, "rms_pos_err_mm")
        e_ok = None if e is None or e_rc is None else e > PLAIN_RMS_POS_FACTOR * e_rc
        v = or3([st_ok, tr_ok, e_ok])
        statuses = ",".join(r["status"] for r in cell.evaluated)
        text = ("%s: status %s (%d of %d failure) -> %s; peak torque ratio %s > %s -> %s; "
                "rms pos %s mm > %s x %s %s mm -> %s; => %s" % (
                    scen, statuses, n_fail, cell.n, mark(st_ok), fmt(tr),
                    fmt(PLAIN_TORQUE_RATIO_LIMIT), mark(tr_ok), fmt(e), fmt(PLAIN_RMS_POS_FACTOR),
                    COLLAPSE, fmt(e_rc), mark(e_ok), mark(v)))
        return v, text

    def claim4(self):
        per = [(s,) + self.plain_fails_on(s) for s in SINGULAR_SCENARIOS]
        need = int(math.ceil(PLAIN_MIN_SCENARIO_FRACTION * len(SINGULAR_SCENARIOS)))
        n_true = sum(1 for _, v, _ in per if v is True)
        n_none = sum(1 for _, v, _ in per if v is None)
        wf = dict((s, v) for s, v, _ in per)[WRIST_FEASIBLE]
        if wf is False or n_true + n_none < need:
            v = False
        elif wf is True and n_true >= need:
            v = True
        else:
            v = None
        lines = [t for _, _, t in per]
        lines.append("holds on %d of %d singular scenarios (%d undecided); needed: %s and at least "
                     "%d" % (n_true, len(SINGULAR_SCENARIOS), n_none, WRIST_FEASIBLE, need))
        return {"num": 4, "title": "Plain OSC fails near singularity (Sections 1, 4)",
                "statement": "On each singular scenario %s ends with status %s, or exceeds the "
                             "torque limits (peak_cmd_torque_ratio > %s), or has rms position error > %s x "
                             "%s's; the claim holds if this is so on %s and on at least %d of the "
                             "%d singular scenarios (%s)." % (
                                 PLAIN, "/".join(PLAIN_FAIL_STATUSES), fmt(PLAIN_TORQUE_RATIO_LIMIT),
                                 fmt(PLAIN_RMS_POS_FACTOR), COLLAPSE, WRIST_FEASIBLE, need,
                                 len(SINGULAR_SCENARIOS), ", ".join(SINGULAR_SCENARIOS)),
                "thresholds": ["PLAIN_FAIL_STATUSES = %s" % "/".join(PLAIN_FAIL_STATUSES),
                               "PLAIN_FAIL_STATUS_MIN_FRACTION = %s (of evaluated repeats)"
                               % fmt(PLAIN_FAIL_STATUS_MIN_FRACTION),
                               "PLAIN_TORQUE_RATIO_LIMIT = %s" % fmt(PLAIN_TORQUE_RATIO_LIMIT),
                               "PLAIN_RMS_POS_FACTOR = %s" % fmt(PLAIN_RMS_POS_FACTOR),
                               "PLAIN_MIN_SCENARIO_FRACTION = %s" % fmt(PLAIN_MIN_SCENARIO_FRACTION)],
                "lines": lines, "value": v,
                "short": ", ".join("%s %s" % (sc, mark(x)) for sc, x, _ in per)}

    def claim5(self):
        lines, ratios = [], []
        known = 0.0    # sum over decided switching scenarios: 1 - f if blend lower, else -f
        unknown = 0    # scenarios whose contribution is undecided
        n_switch = 0   # scenarios where row_collapse is known to switch
        n_lower = 0
        n_rc = 0       # scenarios with an evaluated row_collapse run
        for s in self.scenarios:
            rs = self.get(s, COLLAPSE, "restarts")
            ts = self.get(s, COLLAPSE, "time_singular_s")
            if rs is None and ts is None:
                unknown += 1
                lines.append("%s: no evaluated %s run -> n/a (missing runs)" % (s, COLLAPSE))
                continue
            n_rc += 1
            ms = self.switches.get(s)
            # A switch is a change of the strategy's mode during the run (from its trace); a run
            # that starts collapsed and stays collapsed never switches. Without a trace, a
            # restart (leaving the singular region) is the evidence.
            sw = ms > 0 if ms is not None else (rs is not None and rs > 0)
            if not sw:
                lines.append("%s: %s does not switch (mode switches %s, restarts %s, time singular "
                             "%s s) -> not counted" % (s, COLLAPSE, fmt(ms), fmt(rs), fmt(ts)))
                continue
            n_switch += 1
            a, b = self.get(s, COLLAPSE, "peak_torque_rate_Nm_s"), self.get(s, BLEND, "peak_torque_rate_Nm_s")
            if a is None or b is None:
                unknown += 1
                lines.append("%s: %s switches (restarts %s, time singular %s s); peak torque rate %s "
                             "%s, %s %s -> n/a (missing runs)" % (s, COLLAPSE, fmt(rs), fmt(ts),
                                                                  COLLAPSE, fmt(a), BLEND, fmt(b)))
                continue
            lower = b < a
            n_lower += lower
            known += (1 - BLEND_MAJORITY_FRACTION) if lower else -BLEND_MAJORITY_FRACTION
            r = b / a if a > 0 else (float("inf") if b > 0 else 0.0)
            ratios.append("%s %s" % (s, fmt(r)))
            lines.append("%s: %s switches (restarts %s, time singular %s s); peak torque rate %s %s "
                         "N m/s, %s %s N m/s, ratio %s -> %s" % (
                             s, COLLAPSE, fmt(rs), fmt(ts), COLLAPSE, fmt(a), BLEND, fmt(b), fmt(r),
                             "lower" if lower else "not lower"))
        # Majority: n_lower > f x n_switch, i.e. sum over switching scenarios of (1 - f) if lower
        # else -f is > 0. Decided only if every way of filling in the undecided scenarios agrees
        # (an undecided one contributes between -f and 1 - f).
        f = BLEND_MAJORITY_FRACTION
        lo, hi = known - f * unknown, known + (1 - f) * unknown
        if lo > 0:
            v = True
        elif hi <= 0 and n_switch > 0:
            v = False
        else:
            v = None
        lines.append("%s lower on %d of %d switching scenarios (%d undecided); majority needed"
                     % (BLEND, n_lower, n_switch, unknown))
        out = {"num": 5, "title": "Switch jerk removed by blending (Section 8)",
               "statement": "On the scenarios where %s switches mode during the run (mode changes in its "
                            "trace; restarts > 0 where there is no trace), "
                            "%s has a lower peak_torque_rate_Nm_s than %s on the majority." % (
                                COLLAPSE, BLEND, COLLAPSE),
               "thresholds": ["BLEND_MAJORITY_FRACTION = %s (strictly more than this fraction)"
                              % fmt(BLEND_MAJORITY_FRACTION)],
               "lines": lines, "value": v,
               "short": "blend/row_collapse peak torque rate: " + (", ".join(ratios) or "-")}
        if v is None and unknown == 0 and n_switch == 0 and n_rc > 0:
            out["verdict"] = "not evaluated (%s does not switch on any scenario)" % COLLAPSE
        return out

    def all(self):
        out = [self.claim1(), self.claim2(), self.claim3(), self.claim4(), self.claim5()]
        for c in out:
            c.setdefault("verdict", verdict(c["value"]))
        return out


# ---------------------------------------------------------------------------------------------
# Figures
# ---------------------------------------------------------------------------------------------
def setup_matplotlib():
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcdefaults()
    matplotlib.rcParams.update({"font.size": 9, "axes.grid": True, "grid.alpha": 0.3,
                                "savefig.dpi": 100, "path.simplify": True,
                                "agg.path.chunksize": 10000})
    import matplotlib.pyplot as plt
    return plt


def snapshot_figures(fig_dir, scen):
    """[(t, file name)] of fig_dir/<scen>_t<T>.png, the arm at time T, sorted by time."""
    prefix = scen + "_t"
    out = []
    for f in (os.listdir(fig_dir) if os.path.isdir(fig_dir) else []):
        if f.startswith(prefix) and f.endswith(".png"):
            try:
                out.append((float(f[len(prefix):-4]), f))
            except ValueError:
                pass
    return sorted(out)


def savefig(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, format="png", metadata={"Software": None})
    os.replace(tmp, path)


def intervals(t, flag):
    """[(start, end)] of runs of flag == 1; a run ends at the next sample's time."""
    import numpy as np
    on = np.asarray(flag) > 0.5
    if not on.any():
        return []
    d = np.diff(np.concatenate(([0], on.astype(np.int8), [0])))
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.0
    out = []
    for a, b in zip(starts, ends):
        out.append((float(t[a]), float(t[b]) if b < len(t) else float(t[-1]) + dt))
    return out


def set_yscale(ax, arrays, decades=3.0):
    """Linear from 0; or, if the non-zero values span more than `decades` decades, log from the
    decade below their 1st percentile, with zeros clipped to the bottom edge."""
    import numpy as np
    vals = [np.abs(a[np.isfinite(a)]) for a in arrays if a is not None and a.size]
    vals = np.concatenate(vals) if vals else np.array([])
    pos = vals[vals > 0]
    if pos.size == 0:
        ax.set_ylim(0, 1)
        return "linear"
    lo, hi = float(np.percentile(pos, 1)), float(pos.max())
    if hi / lo > 10 ** decades:
        from matplotlib.ticker import LogLocator, NullFormatter
        ax.set_yscale("log", nonpositive="clip")
        ax.yaxis.set_minor_locator(LogLocator(base=10.0, subs=(2.0, 5.0)))
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.set_ylim(10 ** math.floor(math.log10(lo)), 10 ** math.ceil(math.log10(hi) + 1e-9))
        return "log"
    ax.set_ylim(0, hi * 1.08)
    return "linear"


def shade(ax, spans, label):
    for i, (a, b) in enumerate(spans):
        ax.axvspan(a, b, color="0.85", zorder=0, lw=0, label=label if i == 0 else None)


LINE_STYLE = {}


def line(ax, t, y, c, color, label):
    ax.plot(t, y, color=color, lw=1.0, label=label, **LINE_STYLE.get(c, {}))


def scenario_figures(plt, fig_dir, scen, info, ctrls, traces, colors, limits):
    import numpy as np
    have = [(c, traces[c]) for c in ctrls if traces.get(c) is not None]
    if not have:
        return [], None
    ref = COLLAPSE if any(c == COLLAPSE for c, _ in have) else have[0][0]
    ref_tr = dict(have)[ref]
    spans = intervals(ref_tr["t"], ref_tr["host_singular"])
    shade_label = "host singular region (%s)" % ref
    sub = info.get("description", "")
    rep = info.get("reproduces", "")
    title = scen + (" (paper %s)" % rep if rep and "(paper " not in sub else "")
    if sub:
        title += "\n" + "\n".join(textwrap.wrap(sub, 110))
    repeats = {c: tr.get("_repeat", 0) for c, tr in have}
    def lbl(c):
        return c if repeats[c] == 0 else "%s (repeat %d)" % (c, repeats[c])
    files = []

    # Tracking errors.
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(10.5, 6.8))
    fig.subplots_adjust(left=0.08, right=0.76, bottom=0.08, top=0.88, hspace=0.08)
    for ax, col, ylab in ((axes[0], "pos_err_mm", "position error (mm)"),
                          (axes[1], "ori_err_deg", "orientation error (deg)")):
        shade(ax, spans, shade_label)
        for c, tr in have:
            line(ax, tr["t"], tr[col], c, colors[c], lbl(c))
        set_yscale(ax, [tr[col] for _, tr in have])
        ax.set_ylabel(ylab)
    axes[1].set_xlabel("time (s)")
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    fig.suptitle(title, fontsize=10)
    name = "%s_errors.png" % safe_name(scen)
    savefig(fig, os.path.join(fig_dir, name))
    plt.close(fig)
    files.append(name)

    # Torque ratio and torque rate.
    lim = np.array(limits, dtype=float)
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(10.5, 6.8))
    fig.subplots_adjust(left=0.08, right=0.76, bottom=0.08, top=0.88, hspace=0.08)
    ratios, rates = [], []
    for c, tr in have:
        tau = np.vstack([tr["tau_cmd%d" % i] for i in range(1, 7)])
        ratio = np.max(np.abs(tau) / lim[:, None], axis=0)
        t = tr["t"]
        dt = np.diff(t)
        with np.errstate(divide="ignore", invalid="ignore"):
            rate = np.max(np.abs(np.diff(tau, axis=1)), axis=0) / dt
        rate[~(dt > 0)] = np.nan
        ratios.append((c, t, ratio))
        rates.append((c, t[1:], rate))
    shade(axes[0], spans, shade_label)
    for c, t, r in ratios:
        line(axes[0], t, r, c, colors[c], lbl(c))
    set_yscale(axes[0], [r for _, _, r in ratios] + [np.array([1.0])])
    axes[0].axhline(1.0, color="k", ls="--", lw=1.0, label="torque limit")
    axes[0].set_ylabel(r"max$_i$ |$\tau_{cmd,i}$| / $\tau_{max,i}$ (-)")
    shade(axes[1], spans, shade_label)
    for c, t, r in rates:
        line(axes[1], t, r, c, colors[c], lbl(c))
    set_yscale(axes[1], [r for _, _, r in rates])
    axes[1].set_ylabel(r"max$_i$ |d$\tau_{cmd,i}$/dt| (N m/s)")
    axes[1].set_xlabel("time (s)")
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    fig.suptitle(title, fontsize=10)
    name = "%s_torque.png" % safe_name(scen)
    savefig(fig, os.path.join(fig_dir, name))
    plt.close(fig)
    files.append(name)
    return files, ref


def overview_figure(plt, fig_dir, scenarios, ctrls, cells, timing_cells, colors):
    import numpy as np
    panels = [("rms_pos_err_mm", "rms position error (mm)"),
              ("rms_ori_err_deg", "rms orientation error (deg)"),
              ("peak_cmd_torque_ratio", "peak |tau_cmd| / tau_max (-)"),
              ("peak_torque_rate_Nm_s", "peak torque rate (N m/s)"),
              ("cycle_us_median", "median cycle time (us)")]
    fig, axs = plt.subplots(3, 2, figsize=(13, 11))
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.08, top=0.95, hspace=0.38, wspace=0.2)
    axs = axs.ravel()
    nc = max(1, len(ctrls))
    width = 0.8 / nc
    x = np.arange(len(scenarios))
    for ax, (metric, ylab) in zip(axs, panels):
        allv = []
        for j, c in enumerate(ctrls):
            vals, errs = [], []
            for s in scenarios:
                if metric == "cycle_us_median":
                    v, e = timing_cells.get((s, c), (None, None))
                else:
                    cell = cells.get((s, c))
                    v = cell.mean[metric] if cell and cell.n else None
                    e = cell.std[metric] if cell and cell.n else None
                vals.append(v)
                errs.append(e)
            xs = x - 0.4 + width * (j + 0.5)
            hv = [v if v is not None and math.isfinite(v) else np.nan for v in vals]
            he = [e if e is not None and math.isfinite(e) else np.nan for e in errs]
            allv += [v for v in hv if not np.isnan(v)]
            ax.bar(xs, hv, width, color=colors[c], label=c,
                   yerr=he if any(e > 0 for e in he) else None, capsize=2, error_kw={"lw": 0.8})
            for xi, v in zip(xs, hv):
                if np.isnan(v):
                    ax.text(xi, 0.0, "n/a", rotation=90, ha="center", va="bottom", fontsize=6,
                            transform=ax.get_xaxis_transform())
        pos = [v for v in allv if v > 0]
        if pos and max(pos) / min(pos) > 100:
            ax.set_yscale("log")
        if metric == "peak_cmd_torque_ratio":
            ax.axhline(1.0, color="k", ls="--", lw=1.0)
        ax.set_ylabel(ylab)
        ax.set_xticks(x)
        ax.set_xticklabels(scenarios, rotation=20, ha="right")
        ax.grid(True, axis="y", alpha=0.3)
        ax.grid(False, axis="x")
    handles, labels = axs[0].get_legend_handles_labels()
    axs[5].axis("off")
    axs[5].legend(handles, labels, loc="center", title="controller", fontsize=9)
    fig.suptitle("Overview: mean over repeats (error bars: sample std; cycle time: median)",
                 fontsize=10)
    name = "overview.png"
    savefig(fig, os.path.join(fig_dir, name))
    plt.close(fig)
    return name


# ---------------------------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------------------------
def build(d):
    warnings = []
    runs = load_summary(d)
    timing = load_timing(d)
    if timing is None:
        warnings.append("timing.csv not found: no timing table")
    bench = load_bench(d, warnings)
    limits = torque_limits(bench, warnings)

    b_scen = [s for s in bench.get("scenarios", []) if isinstance(s, dict) and "name" in s]
    b_ctrl = [c for c in bench.get("controllers", []) if isinstance(c, dict) and "label" in c]
    scen_info = {s["name"]: s for s in b_scen}
    ctrl_info = {c["label"]: c for c in b_ctrl}
    scenarios = ordered([s["name"] for s in b_scen], [r["scenario"] for r in runs])
    ctrls = ordered([c["label"] for c in b_ctrl], [r["controller"] for r in runs])

    groups = {}
    for r in runs:
        groups.setdefault((r["scenario"], r["controller"]), []).append(r)
    cells = {k: Cell(v) for k, v in groups.items()}
    max_runs = max((len(v) for v in groups.values()), default=0)
    repeats = bench.get("repeats") if isinstance(bench.get("repeats"), int) else max_runs
    multi = repeats > 1 or max_runs > 1

    tgroups = {}
    for t in timing or []:
        tgroups.setdefault((t["scenario"], t["controller"]), []).append(t)
    timing_cells = {}
    for k in sorted(tgroups):
        med = median([t["cycle_us_median"] for t in tgroups[k] if t["cycle_us_median"] is not None])
        timing_cells[k] = (med, None)

    switches = {}
    for s in scenarios:
        cell = cells.get((s, COLLAPSE))
        if cell is not None:
            switches[s] = mode_switches(d, s, COLLAPSE, [r["repeat"] for r in cell.runs])
    claims = Claims(cells, scenarios, switches).all()

    # Figures.
    fig_dir = os.path.join(d, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    plt = setup_matplotlib()
    colors = {}
    palette = plt.get_cmap("tab10").colors
    for i, c in enumerate(ctrls):
        colors[c] = palette[i % len(palette)]
    for i, c in enumerate(ctrls):   # odd controllers dashed, earlier ones on top: equal curves show
        LINE_STYLE[c] = {"ls": "-" if i % 2 == 0 else "--", "zorder": 3.0 - 0.01 * i}
    scen_figs = {}
    trace_notes = {}
    shade_ref = {}
    for s in scenarios:
        traces = {}
        for c in ctrls:
            cell = cells.get((s, c))
            if cell is None:
                continue
            for r in cell.runs:   # repeat 0, else the lowest repeat with a readable trace
                p = os.path.join(d, "runs", s, c, str(r["repeat"]), "trace.csv")
                tr = read_trace(p) if os.path.isfile(p) else None
                if tr is not None:
                    tr["_repeat"] = r["repeat"]
                    traces[c] = tr
                    break
        missing = [c for c in ctrls if (s, c) in cells and c not in traces]
        trace_notes[s] = missing
        scen_figs[s], shade_ref[s] = scenario_figures(plt, fig_dir, s, scen_info.get(s, {}), ctrls, traces,
                                        colors, limits)
    overview = overview_figure(plt, fig_dir, scenarios, ctrls, cells, timing_cells, colors)

    # report.md
    L = []
    name = bench.get("bench", os.path.basename(os.path.abspath(d)))
    L.append("# Benchmark report: %s" % name)
    L.append("")
    L.append("Reproduces and compares the experiments of *Singularity Handling on Puma in "
             "Operational Space Formulation* (Sections 7-8, figures A1-A8) across singularity-"
             "handling strategies. Generated by `scripts/report.py` from this folder's "
             "summary.csv, timing.csv, bench.json and runs/*/*/*/trace.csv.")
    L.append("")
    for w in warnings:
        L.append("> Warning: %s" % w)
        L.append("")
    L.append("## Conditions")
    L.append("")
    L.append("- bench: `%s`%s" % (name, " (file `%s`)" % bench["file"] if bench.get("file") else ""))
    L.append("- repeats: %d%s" % (repeats, " (tables show mean ± sample std over the evaluated "
                                  "repeats, n = evaluated/total runs; the claims use the means)"
                                  if multi else ""))
    if bench.get("conditions"):
        L.append("- conditions: %s" % str(bench["conditions"]).strip())
    L.append("- torque limits (N m): %s" % ", ".join(fmt(x) for x in limits))
    if isinstance(bench.get("wall_s"), (int, float)):
        L.append("- bench wall time: %s s" % fmt(float(bench["wall_s"])))
    n_crashed = sum(1 for r in runs if r["status"] == "crashed")
    L.append("- runs: %d (%d crashed)" % (len(runs), n_crashed))
    L.append("")
    if b_scen or scenarios:
        L.append("### Scenarios")
        L.append("")
        rows = []
        for s in scenarios:
            i = scen_info.get(s, {})
            imp = i.get("imperfections")
            rows.append([s, i.get("reproduces", "") or "-", i.get("description", ""),
                         json.dumps(imp, sort_keys=True) if imp else ""])
        L.append(md_table(["scenario", "paper figures", "description", "imperfections"], rows))
        L.append("")
    L.append("### Controllers")
    L.append("")
    rows = []
    for c in ctrls:
        i = ctrl_info.get(c)
        if i is None:   # from summary.csv
            r0 = next(r for r in runs if r["controller"] == c)
            i = {"strategy": r0["strategy"], "potentials": [p for p in r0["potentials"].split("+") if p]}
        pot = i.get("potentials") or []
        rows.append([c, i.get("strategy", ""), "+".join(pot) if pot else "-",
                     i.get("description", "")])
    L.append(md_table(["controller", "strategy", "potentials", "description"], rows))
    L.append("")
    L.append("## Overview")
    L.append("")
    L.append("![overview](figures/%s)" % overview)
    L.append("")

    L.append("## Results per scenario")
    L.append("")
    for s in scenarios:
        i = scen_info.get(s, {})
        L.append("### %s" % s)
        L.append("")
        if i.get("description"):
            L.append(i["description"] + (" (paper figures %s)" % i["reproduces"]
                                         if i.get("reproduces") and "(paper " not in i["description"]
                                         else ""))
            L.append("")
        header = ["controller"] + (["n"] if multi else []) + ["status"] + [h for _, h in TABLE_METRICS]
        rows = []
        for c in ctrls:
            cell = cells.get((s, c))
            if cell is None:
                continue
            row = [c] + (["%d/%d" % (cell.n, len(cell.runs))] if multi else []) + [cell.status_text()]
            row += [cell.cell_text(m, multi) for m, _ in TABLE_METRICS]
            rows.append(row)
        L.append(md_table(header, rows))
        L.append("")
        figs = scen_figs.get(s, [])
        if figs:
            note = "Repeat-0 traces"
            if trace_notes.get(s):
                note += "; no trace for %s" % ", ".join(trace_notes[s])
            L.append("%s; grey: host singular region (host_singular = 1) of the %s trace."
                     % (note, shade_ref[s]))
            L.append("")
            for f in figs:
                L.append("![%s](figures/%s)" % (f[:-4], f))
                L.append("")
        else:
            L.append("No trace available for this scenario.")
            L.append("")
        shots = snapshot_figures(fig_dir, s)
        if shots:   # written by `opspace bench` (opspace snapshot) when Xvfb and ImageMagick exist
            L.append("The arm (`opspace snapshot`, repeat 0 of the run with the scenario's own "
                     "strategy) at %s: the start and the first host-singular cycle (the middle of "
                     "the run if there is none or the run starts singular)." % ", ".join("t = %s s" % fmt(t) for t, _ in shots))
            L.append("")
            L.append(" ".join("![%s](figures/%s)" % (f[:-4], f) for _, f in shots))
            L.append("")

    L.append("## Timing")
    L.append("")
    if timing is None:
        L.append("timing.csv not found.")
        L.append("")
    else:
        L.append("Per controller over all its runs: median of cycle_us_median, max of cycle_us_p99, "
                 "max of heap_allocs_per_cycle, sum of wall_s.")
        L.append("")
        rows = []
        for c in ctrls:
            ts = [t for t in timing if t["controller"] == c and t["cycle_us_median"] is not None]
            if not ts:
                continue
            def vals(k):
                return [t[k] for t in ts if t[k] is not None]
            rows.append([c, str(len(ts)), fmt(median(vals("cycle_us_median"))),
                         fmt(max(vals("cycle_us_p99"), default=None)),
                         fmt(max(vals("heap_allocs_per_cycle"), default=None)),
                         fmt(sum(vals("wall_s")) if vals("wall_s") else None)])
        L.append(md_table(["controller", "runs", "cycle median (us)", "cycle p99 max (us)",
                           "heap allocs/cycle max", "wall (s)"], rows))
        L.append("")
        L.append("Median cycle time (us) per scenario (median over repeats):")
        L.append("")
        rows = []
        for s in scenarios:
            rows.append([s] + [fmt(timing_cells.get((s, c), (None, None))[0]) for c in ctrls])
        L.append(md_table(["scenario"] + ctrls, rows))
        L.append("")

    L.append("## Paper claims")
    L.append("")
    L.append("Each verdict is computed from this run's summary.csv (%s). A claim is \"not "
             "evaluated\" when the runs it needs are missing or crashed and the missing values "
             "could change the outcome." % ("means over the evaluated repeats"
                                            if multi else "one repeat"))
    L.append("")
    L.append(md_table(["#", "claim", "verdict"],
                      [[str(c["num"]), c["title"], "**%s**" % c["verdict"]] for c in claims]))
    L.append("")
    for c in claims:
        L.append("### Claim %d: %s" % (c["num"], c["title"]))
        L.append("")
        L.append(c["statement"])
        L.append("")
        L.append("Thresholds: %s" % "; ".join("`%s`" % t for t in c["thresholds"]))
        L.append("")
        for ln in c["lines"]:
            L.append("- %s" % ln)
        L.append("")
        L.append("Verdict: **%s**" % c["verdict"])
        L.append("")
    text = "\n".join(L).rstrip("\n") + "\n"
    path = os.path.join(d, "report.md")
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)

    # stdout
    hdr = ["scenario", "controller", "status", "rms pos mm", "rms ori deg", "torque ratio", "cycle us"]
    rows = []
    for s in scenarios:
        for c in ctrls:
            cell = cells.get((s, c))
            if cell is None:
                continue
            rows.append([s, c, cell.status_text(), fmt(cell.mean["rms_pos_err_mm"] if cell.n else None),
                         fmt(cell.mean["rms_ori_err_deg"] if cell.n else None),
                         fmt(cell.mean["peak_cmd_torque_ratio"] if cell.n else None),
                         fmt(timing_cells.get((s, c), (None, None))[0])])
    w = [max(len(str(x)) for x in col) for col in zip(hdr, *rows)]
    out = ["  ".join(str(x).ljust(n) for x, n in zip(r, w)).rstrip() for r in [hdr] + rows]
    for c in claims:
        out.append("claim %d (%s): %s [%s]" % (c["num"], c["title"], c["verdict"], c["short"]))
    for wmsg in warnings:
        out.append("warning: %s" % wmsg)
    out.append("wrote %s and %d figure(s) in %s" % (path, 1 + sum(len(v) for v in scen_figs.values()),
                                                  fig_dir))
    try:
        sys.stdout.write("\n".join(out) + "\n")
        sys.stdout.flush()
    except BrokenPipeError:   # e.g. piped into head
        pass
    return 0


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        sys.stderr.write("usage: report.py DIR\n")
        return 2
    d = argv[1]
    if not os.path.isdir(d):
        sys.stderr.write("report.py: error: %s is not a directory\n" % d)
        return 2
    try:
        return build(d)
    except InputError as e:
        sys.stderr.write("report.py: error: %s\n" % e)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
