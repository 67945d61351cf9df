#!/usr/bin/python3
"""Report for a benchmark folder written by `opspace bench`.

Usage: python3 scripts/report.py DIR [--second-engine DIR2]

Reads DIR/summary.csv, DIR/timing.csv, DIR/bench.json, DIR/runs/<scenario>/<controller>/<repeat>/
trace.csv and config.yaml; with --second-engine, DIR2's summary.csv and bench.json too (the same
bench file run in another plant engine: its claim verdicts beside DIR's, differences flagged);
writes DIR/report.md and DIR/figures/*.png, and prints a compact table
and the claim verdicts to stdout. The claims (labels, scenarios, twins, metrics, floors, factors,
controllers) come from the bench file's `claims:` block via bench.json; their criteria are in
scripts/report_claims.py. The output depends only on the inputs: scenarios and controllers are
taken in bench.json order (extras found only in summary.csv follow, sorted), floats have a fixed
format, figures use the Agg backend and carry no varying metadata.

Exit codes: 0 written, 2 unusable input (one line on stderr).
"""

import csv
import json
import math
import os
import re
import sys
import textwrap

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_claims  # noqa: E402  (beside this file)
from report_claims import fmt, mean_ci  # noqa: E402  (fmt: one float format for both)

DEFAULT_TORQUE_LIMITS_NM = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]

SUMMARY_COLUMNS = ["scenario", "controller", "strategy", "potentials", "repeat", "seed", "status",
                   "failed_plugin", "rms_pos_err_mm", "max_pos_err_mm", "final_pos_err_mm",
                   "rms_ori_err_deg", "max_ori_err_deg", "final_ori_err_deg",
                   "peak_cmd_torque_ratio", "saturated_fraction", "peak_torque_rate_Nm_s",
                   "peak_joint_speed_rad_s", "time_singular_s", "restarts", "cycles"]
# Written by newer `opspace run`s (docs/scenario-config.md); read when present, warned when not.
OPTIONAL_COLUMNS = ["rms_pos_err_ref_mm", "max_pos_err_ref_mm", "rms_ori_err_ref_deg",
                    "max_ori_err_ref_deg", "win_start_s", "win_end_s", "win_rms_pos_err_mm",
                    "win_max_pos_err_mm", "win_rms_ori_err_deg", "win_max_ori_err_deg",
                    "win_rms_pos_err_ref_mm", "win_max_pos_err_ref_mm", "win_rms_ori_err_ref_deg",
                    "win_max_ori_err_ref_deg", "time_to_goal_s", "goal_reached",
                    "reference_end_s", "goal_deadline_s", "peak_exit_torque_ratio",
                    "unreachable_mm"]
OPTIONAL_TEXT_COLUMNS = ["flags"]
METRICS = SUMMARY_COLUMNS[8:] + OPTIONAL_COLUMNS
TIMING_COLUMNS = ["scenario", "controller", "repeat", "cycle_us_median", "cycle_us_p99",
                  "heap_allocs_per_cycle", "wall_s"]
TABLE_METRICS = [  # (column, header); optional columns are left out when absent
    ("rms_pos_err_mm", "rms pos (mm)"), ("max_pos_err_mm", "max pos (mm)"),
    ("final_pos_err_mm", "final pos (mm)"), ("rms_ori_err_deg", "rms ori (deg)"),
    ("max_ori_err_deg", "max ori (deg)"), ("final_ori_err_deg", "final ori (deg)"),
    ("win_rms_pos_err_ref_mm", "window rms pos vs ref (mm)"),
    ("win_rms_ori_err_ref_deg", "window rms ori vs ref (deg)"),
    ("time_to_goal_s", "time to goal (s)"),
    ("peak_cmd_torque_ratio", "peak torque ratio"),
    ("peak_exit_torque_ratio", "peak exit torque ratio"), ("saturated_fraction", "saturated fraction"),
    ("peak_torque_rate_Nm_s", "peak torque rate (N m/s)"),
    ("peak_joint_speed_rad_s", "peak joint speed (rad/s)"), ("time_singular_s", "time singular (s)"),
    ("unreachable_mm", "unreachable need (mm)"), ("restarts", "restarts")]
class InputError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Formatting
# ---------------------------------------------------------------------------------------------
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


def read_csv(path, columns, optional=()):
    """Rows of a CSV file as dicts of the required `columns` and the `optional` ones present;
    returns (rows, the optional columns found)."""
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
            found = [c for c in optional if c in header]
            want = list(columns) + found
            idx = [header.index(c) for c in want]
            rows = []
            for rec in reader:
                if not rec or all(not x.strip() for x in rec):
                    continue
                rec = rec + [""] * (len(header) - len(rec))
                rows.append({c: rec[i].strip() for c, i in zip(want, idx)})
            return rows, found
    except OSError as e:
        raise InputError("cannot read %s: %s" % (path, e.strerror or e))


def parse_int(s, default=0):
    try:
        return int(float(s))
    except (TypeError, ValueError):
        return default


def load_summary(d, warnings):
    """(runs, the metric columns present)."""
    path = os.path.join(d, "summary.csv")
    if not os.path.isfile(path):
        raise InputError("%s not found" % path)
    rows, found = read_csv(path, SUMMARY_COLUMNS, OPTIONAL_COLUMNS + OPTIONAL_TEXT_COLUMNS)
    absent = [c for c in OPTIONAL_COLUMNS + OPTIONAL_TEXT_COLUMNS if c not in found]
    if absent:
        warnings.append("summary.csv has no column(s) %s (written by a newer opspace): the claims "
                        "and tables that need them say so" % ", ".join(absent))
    metrics = SUMMARY_COLUMNS[8:] + [c for c in OPTIONAL_COLUMNS if c in found]
    runs = []
    for r in rows:
        run = {"scenario": r["scenario"], "controller": r["controller"],
               "strategy": r["strategy"], "potentials": r["potentials"],
               "repeat": parse_int(r["repeat"]), "seed": r["seed"], "status": r["status"] or "?",
               "failed_plugin": r["failed_plugin"], "flags": r.get("flags", "")}
        for m in metrics:
            run[m] = parse_float(r[m])
        runs.append(run)
    return runs, metrics


def load_timing(d):
    path = os.path.join(d, "timing.csv")
    if not os.path.isfile(path):
        return None
    out = []
    for r in read_csv(path, TIMING_COLUMNS)[0]:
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
    """All repeats of one (scenario, controller): means with 95 % t intervals."""

    def __init__(self, runs, metrics):
        self.runs = sorted(runs, key=lambda r: r["repeat"])
        self.evaluated = [r for r in self.runs
                          if r["status"] != "crashed" and r["rms_pos_err_mm"] is not None]
        self.n = len(self.evaluated)
        self.mean, self.ci = {}, {}
        for m in metrics:
            vals = [r[m] for r in self.evaluated if r.get(m) is not None]
            if vals and not all(math.isfinite(v) for v in vals):
                self.mean[m], self.ci[m] = float("nan"), None
                continue
            ci = mean_ci(vals)
            self.mean[m] = ci[0] if ci else None
            self.ci[m] = ci

    def status_text(self):
        counts = {}
        for r in self.runs:
            fp = r["failed_plugin"]
            if fp.startswith(r["status"]):   # crashed runs: "crashed (signal 11)" is in this field
                s = fp
            else:
                s = (r["flags"] or r["status"]) + (" (%s)" % fp if fp else "")
            counts[s] = counts.get(s, 0) + 1
        if len(self.runs) == 1:
            return next(iter(counts))
        return ", ".join("%d %s" % (counts[s], s) for s in sorted(counts))

    def cell_text(self, m, multi):
        mu, ci = self.mean.get(m), self.ci.get(m)
        if mu is None:
            return "n/a"
        if multi and ci is not None and ci[1] is not None:
            return "%s ± %s" % (fmt(mu), fmt(ci[2] - mu))
        return fmt(mu)


def median(vals):
    v = sorted(vals)
    if not v:
        return None
    k = len(v) // 2
    return v[k] if len(v) % 2 else 0.5 * (v[k - 1] + v[k])


def by_repeat(runs):
    """(scenario, controller) -> {repeat: run}."""
    out = {}
    for r in runs:
        out.setdefault((r["scenario"], r["controller"]), {})[r["repeat"]] = r
    return out


def twins_of(specs):
    """scenario -> its twin, from the claims."""
    out = {}
    for s in specs or []:
        if "twin" in s:   # a bound claim has none
            out.setdefault(s["scenario"], s["twin"])
    return out


# ---------------------------------------------------------------------------------------------
# Conditions: what the runs' configs say is compensated (the config.yaml of each run and the
# `base:` files it names; a top-level block of a file replaces the base's, as in the loader)
# ---------------------------------------------------------------------------------------------
def merged_config(path, depth=0):
    import yaml
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f) or {}
    if not isinstance(doc, dict):
        return {}
    base = doc.get("base")
    if isinstance(base, str) and depth < 20:
        merged = merged_config(os.path.join(os.path.dirname(path), base), depth + 1)
        merged.update({k: v for k, v in doc.items() if k != "base"})
        return merged
    return doc


def run_conditions(d, scenarios, ctrls, warnings):
    """scenario -> (friction compensation, imperfections dict) of its first run's config."""
    out = {}
    for s in scenarios:
        for c in ctrls:
            p = os.path.join(d, "runs", s, c, "0", "config.yaml")
            if not os.path.isfile(p):
                continue
            try:
                cfg = merged_config(p)
            except Exception as e:   # noqa: BLE001  (missing base file, no PyYAML, bad YAML)
                warnings.append("cannot read the conditions of %s: %s" % (p, str(e).splitlines()[0]))
                break
            ctl = cfg.get("control") if isinstance(cfg.get("control"), dict) else {}
            imp = cfg.get("imperfections") if isinstance(cfg.get("imperfections"), dict) else {}
            out[s] = (str(ctl.get("friction_compensation", "none")), imp)
            break
    return out


def compensation_lines(conds):
    """What the controller compensates and what it does not, per group of scenarios alike."""
    groups = {}
    for s, (comp, imp) in conds.items():
        groups.setdefault((comp, json.dumps(imp, sort_keys=True)), []).append(s)
    L = []
    for (comp, imp_text), scen in sorted(groups.items(), key=lambda kv: kv[1][0]):
        imp = json.loads(imp_text)
        fr, st = bool(imp.get("plant_friction")), bool(imp.get("plant_stiction"))
        err = imp.get("model_friction_error_pct", 0)
        if comp == "model":
            f = ("friction COMPENSATED from the controller's model (viscous + Coulomb, %s %% "
                 "seeded coefficient error)" % fmt(float(err)))
        else:
            f = "friction NOT compensated" if fr else "no plant friction, none compensated"
        parts = ["plant friction %s" % ("on" if fr else "off"), f,
                 "stiction (breakaway) %s" % ("on, never compensated (the model has none)" if st else "off"),
                 "inertia, Coriolis and gravity compensated from the model with %s %% mass and %s %% "
                 "inertia error" % (fmt(float(imp.get("model_mass_error_pct", 0))),
                                    fmt(float(imp.get("model_inertia_error_pct", 0)))),
                 "q quantum %s rad, q noise %s rad, q' %s" % (
                     fmt(float(imp.get("q_quantum_rad", 0))), fmt(float(imp.get("q_noise_std_rad", 0))),
                     "from differenced encoder counts (filtered)"
                     if imp.get("qd_estimator") == "encoder_difference"
                     else "true speed + %s rad/s noise" % fmt(float(imp.get("qd_noise_std_rad_s", 0))))]
        L.append("- %s: %s." % (", ".join(scen), "; ".join(parts)))
    return L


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


def error_figure(plt, fig_dir, scen, title, have, colors, lbl, spans, shade_label, twin):
    """Position and orientation error against time; with a twin, its runs in a second column
    beside the singular ones, on the same axes scales."""
    ncol = 2 if twin else 1
    fig, axes = plt.subplots(2, ncol, sharex=True, sharey="row", figsize=(10.5 + 5.0 * (ncol - 1), 6.8),
                             squeeze=False)
    fig.subplots_adjust(left=0.08 / ncol, right=1 - 0.24 / (1 + 0.5 * (ncol - 1)), bottom=0.08,
                        top=0.88, hspace=0.08, wspace=0.05)
    columns = [(have, spans, scen)] + ([(twin[0], twin[1], twin[2])] if twin else [])
    for row, (col, ylab) in enumerate((("pos_err_mm", "position error (mm)"),
                                       ("ori_err_deg", "orientation error (deg)"))):
        for k, (runs, sp, name) in enumerate(columns):
            ax = axes[row][k]
            shade(ax, sp, shade_label)
            for c, tr in runs:
                line(ax, tr["t"], tr[col], c, colors[c], lbl(c))
            if row == 0 and ncol > 1:
                ax.set_title(name + (" (twin)" if k else ""), fontsize=9)
            if k == 0:
                ax.set_ylabel(ylab)
        set_yscale(axes[row][0], [tr[col] for runs, _, _ in columns for _, tr in runs])
    for k in range(ncol):
        axes[1][k].set_xlabel("time (s)")
    axes[0][ncol - 1].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    fig.suptitle(title, fontsize=10)
    name = "%s_errors.png" % safe_name(scen)
    savefig(fig, os.path.join(fig_dir, name))
    plt.close(fig)
    return name


def scenario_figures(plt, fig_dir, scen, info, ctrls, traces, colors, limits, twin=None):
    """twin: (name, traces) of the scenario's nonsingular twin, drawn beside it."""
    import numpy as np
    have = [(c, traces[c]) for c in ctrls if traces.get(c) is not None]
    if not have:
        return [], None
    ref = "row_collapse" if any(c == "row_collapse" for c, _ in have) else have[0][0]
    ref_tr = dict(have)[ref]
    spans = intervals(ref_tr["t"], ref_tr["host_singular"])
    shade_label = "host singular region (%s)" % ref
    sub = info.get("description", "")
    rep = info.get("reproduces", "")
    title = scen + (" (paper %s)" % rep if rep and "(paper " not in sub else "")
    if sub:
        title += "\n" + "\n".join(textwrap.wrap(sub, 110))
    repeats = {c: tr.get("_repeat", 0) for c, tr in have}
    if twin:
        thave = [(c, twin[1][c]) for c in ctrls if twin[1].get(c) is not None]
        repeats.update({c: min(repeats.get(c, 0), tr.get("_repeat", 0)) for c, tr in thave})
        tspans = intervals(dict(thave)[ref]["t"], dict(thave)[ref]["host_singular"]) \
            if ref in dict(thave) else []
        twin = (thave, tspans, twin[0]) if thave else None

    def lbl(c):
        return c if repeats[c] == 0 else "%s (repeat %d)" % (c, repeats[c])
    files = [error_figure(plt, fig_dir, scen, title, have, colors, lbl, spans, shade_label, twin)]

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
                    ci = cell.ci.get(metric) if cell and cell.n else None
                    e = ci[2] - ci[0] if ci and ci[1] is not None else None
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
    fig.suptitle("Overview: mean over repeats (error bars: 95 % t interval; cycle time: median)",
                 fontsize=10)
    name = "overview.png"
    savefig(fig, os.path.join(fig_dir, name))
    plt.close(fig)
    return name

# ---------------------------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------------------------
def load_inputs(d):
    x = {"warnings": []}
    w = x["warnings"]
    x["runs"], x["metrics"] = load_summary(d, w)
    x["timing"] = load_timing(d)
    if x["timing"] is None:
        w.append("timing.csv not found: no timing table")
    x["bench"] = bench = load_bench(d, w)
    x["limits"] = torque_limits(bench, w)
    b_scen = [s for s in bench.get("scenarios", []) if isinstance(s, dict) and "name" in s]
    b_ctrl = [c for c in bench.get("controllers", []) if isinstance(c, dict) and "label" in c]
    x["scen_info"] = {s["name"]: s for s in b_scen}
    x["ctrl_info"] = {c["label"]: c for c in b_ctrl}
    runs = x["runs"]
    x["scenarios"] = ordered([s["name"] for s in b_scen], [r["scenario"] for r in runs])
    x["ctrls"] = ordered([c["label"] for c in b_ctrl], [r["controller"] for r in runs])
    groups = {}
    for r in runs:
        groups.setdefault((r["scenario"], r["controller"]), []).append(r)
    x["cells"] = {k: Cell(v, x["metrics"]) for k, v in groups.items()}
    max_runs = max((len(v) for v in groups.values()), default=0)
    x["repeats"] = bench.get("repeats") if isinstance(bench.get("repeats"), int) else max_runs
    x["multi"] = x["repeats"] > 1 or max_runs > 1
    tgroups = {}
    for t in x["timing"] or []:
        tgroups.setdefault((t["scenario"], t["controller"]), []).append(t)
    x["timing_cells"] = {k: (median([t["cycle_us_median"] for t in tgroups[k]
                                     if t["cycle_us_median"] is not None]), None)
                         for k in sorted(tgroups)}
    try:
        x["specs"] = report_claims.claim_specs(bench)
    except ValueError as e:
        raise InputError(str(e))
    x["results"] = None if x["specs"] is None else report_claims.evaluate(
        x["specs"], by_repeat(runs), set(x["scenarios"]), set(x["ctrls"]), set(x["metrics"]))
    x["twins"] = twins_of(x["specs"])
    x["conditions"] = run_conditions(d, x["scenarios"], x["ctrls"], w)
    return x


def first_traces(d, x, s):
    """controller -> the trace of its lowest repeat with a readable one."""
    traces = {}
    for c in x["ctrls"]:
        cell = x["cells"].get((s, c))
        for r in (cell.runs if cell else []):
            p = os.path.join(d, "runs", s, c, str(r["repeat"]), "trace.csv")
            tr = read_trace(p) if os.path.isfile(p) else None
            if tr is not None:
                tr["_repeat"] = r["repeat"]
                traces[c] = tr
                break
    return traces


def make_figures(d, x):
    fig_dir = os.path.join(d, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    plt = setup_matplotlib()
    palette = plt.get_cmap("tab10").colors
    colors = {c: palette[i % len(palette)] for i, c in enumerate(x["ctrls"])}
    for i, c in enumerate(x["ctrls"]):   # odd controllers dashed, earlier ones on top
        LINE_STYLE[c] = {"ls": "-" if i % 2 == 0 else "--", "zorder": 3.0 - 0.01 * i}
    twin_names = set(x["twins"].values())
    x["scen_figs"], x["shade_ref"], x["trace_notes"] = {}, {}, {}
    for s in x["scenarios"]:
        if s in twin_names and s not in x["twins"]:
            continue   # drawn beside its singular scenario
        traces = first_traces(d, x, s)
        x["trace_notes"][s] = [c for c in x["ctrls"] if (s, c) in x["cells"] and c not in traces]
        t = x["twins"].get(s)
        twin = (t, first_traces(d, x, t)) if t in x["scenarios"] else None
        x["scen_figs"][s], x["shade_ref"][s] = scenario_figures(
            plt, fig_dir, s, x["scen_info"].get(s, {}), x["ctrls"], traces, colors, x["limits"], twin)
    x["overview"] = overview_figure(plt, fig_dir, x["scenarios"], x["ctrls"], x["cells"],
                                    x["timing_cells"], colors)
    x["fig_dir"] = fig_dir


def md_claims(x):
    L = ["## Claims", ""]
    if x["results"] is None:
        L += ["This bench file has no `claims:` block: no claim is judged.", ""]
        return L
    L.append("Each claim is judged per controller from paired repeats (the singular run and its "
             "nonsingular twin share the seed of each repeat), with the labels, metrics, floors "
             "and factors of the bench file's `claims:` block. Kind `twin`: d_r = e_r - "
             "max(factor x e_twin_r, floor); the claim holds if the upper 95 % bound of mean d "
             "(Student t interval, mean ± t(0.975, n-1) s/sqrt(n)) is below 0 for every metric, "
             "does not hold if the lower bound is above 0 for one, and is inconclusive otherwise; "
             "a diverged, failed or crashed repeat counts against it. Kind `exceeds_twin` (the "
             "control fails): the opposite sense. Kind `goal`: a repeat passes if the run "
             "reaches the goal with its final errors under the floors, whatever the transient, "
             "by its paired deadline: its own (end of the reference in use + settle_s, the run "
             "status's) or, if later, the one its twin measured under the same conditions: "
             "time after the reference end at most max(settle_s, factor x the twin's); a twin "
             "that never reaches the goal makes the deadline the run's end. Holds if every repeat "
             "passes, does not hold if a majority does not. Kind `bound`: a metric at most its "
             "maximum in every counted repeat of each listed scenario (a null value, e.g. no "
             "re-anchor, is not counted). The floors and the factor are choices, not derived "
             "(quantisation alone gives about 0.1 mm and 0.02 deg).")
    L.append("")
    L += report_claims.markdown(x["results"], md_table)
    L += md_unreachable(x)
    return L


def md_unreachable(x):
    """The runs whose path asked for a sense no motion can take at a lock (flag unreachable)."""
    if "unreachable_mm" not in x["metrics"]:
        return []
    rows = []
    for (s, c), cell in sorted(x["cells"].items()):
        hit = [r for r in cell.runs if "unreachable" in (r.get("flags") or "").split("+")]
        if hit:
            rows.append([s, c, "%d of %d" % (len(hit), len(cell.runs)),
                         fmt(max(r["unreachable_mm"] for r in hit))])
    L = ["### Unreachable senses", ""]
    if not rows:
        return L + ["No run's path asked for a motion along a lost direction in a sense the arm "
                    "cannot take at that lock (head lock toward z0, elbow lock outward at the "
                    "stretch or inward at the fold; `unreachable_mm` at most the goal floor).", ""]
    L.append("These runs' paths asked, at a lock, for motion in a sense no motion can take (head "
             "lock toward z0, elbow lock outward at the stretch or inward at the fold; flag "
             "`unreachable`): the escapes give it no drive, so the goal cannot be reached that way.")
    L.append("")
    L.append(md_table(["scenario", "controller", "repeats flagged", "max unreachable_mm"], rows))
    L.append("")
    return L


def md_conditions(x):
    bench = x["bench"]
    name = bench.get("bench", "?")
    L = ["## Conditions", ""]
    L.append("- bench: `%s`%s" % (name, " (file `%s`)" % bench["file"] if bench.get("file") else ""))
    L.append("- repeats: %d%s" % (x["repeats"], " (tables show mean ± half-width of the 95 % t "
                                  "interval over the evaluated repeats, n = evaluated/total runs)"
                                  if x["multi"] else ""))
    if bench.get("conditions"):
        L.append("- conditions: %s" % str(bench["conditions"]).strip())
    L.append("- torque limits (N m): %s" % ", ".join(fmt(v) for v in x["limits"]))
    if isinstance(bench.get("wall_s"), (int, float)):
        L.append("- bench wall time: %s s" % fmt(float(bench["wall_s"])))
    n_crashed = sum(1 for r in x["runs"] if r["status"] == "crashed")
    L.append("- runs: %d (%d crashed)" % (len(x["runs"]), n_crashed))
    L += ["", "### What is compensated and what is not", ""]
    L.append("The controller compensates what its own model holds; friction compensation, where "
             "on, is an assumption of this benchmark: the paper does not say how its platform "
             "treated friction. From each scenario's run config:")
    L.append("")
    L += compensation_lines(x["conditions"]) or ["- (no run config found)"]
    L.append("")
    return L + md_inventory(x)


def md_inventory(x):
    L = ["### Scenarios", ""]
    rows = []
    for s in x["scenarios"]:
        i = x["scen_info"].get(s, {})
        tw = x["twins"].get(s, "")
        rows.append([s, i.get("reproduces", "") or "-", i.get("description", ""), tw or "-"])
    L += [md_table(["scenario", "paper figures", "description", "twin"], rows), ""]
    L += ["### Controllers", ""]
    rows = []
    for c in x["ctrls"]:
        i = x["ctrl_info"].get(c)
        if i is None:   # from summary.csv
            r0 = next(r for r in x["runs"] if r["controller"] == c)
            i = {"strategy": r0["strategy"], "potentials": [p for p in r0["potentials"].split("+") if p]}
        pot = i.get("potentials") or []
        rows.append([c, i.get("strategy", ""), "+".join(pot) if pot else "-", i.get("description", "")])
    L += [md_table(["controller", "strategy", "potentials", "description"], rows), ""]
    return L


def md_scenario(x, s):
    i = x["scen_info"].get(s, {})
    L = ["### %s" % s, ""]
    if i.get("description"):
        L += [i["description"] + (" (paper figures %s)" % i["reproduces"]
                                  if i.get("reproduces") and "(paper " not in i["description"] else ""), ""]
    cols = [(m, h) for m, h in TABLE_METRICS if m in x["metrics"]]
    header = ["controller"] + (["n"] if x["multi"] else []) + ["status"] + [h for _, h in cols]
    rows = []
    for c in x["ctrls"]:
        cell = x["cells"].get((s, c))
        if cell is None:
            continue
        row = [c] + (["%d/%d" % (cell.n, len(cell.runs))] if x["multi"] else []) + [cell.status_text()]
        rows.append(row + [cell.cell_text(m, x["multi"]) for m, _ in cols])
    L += [md_table(header, rows), ""]
    return L + md_scenario_figures(x, s)


def md_scenario_figures(x, s):
    L = []
    figs = x["scen_figs"].get(s)
    if figs is None:   # a twin: drawn beside its singular scenario
        owner = [k for k, v in x["twins"].items() if v == s]
        return ["Drawn beside %s in its figures." % ", ".join(owner), ""] if owner else []
    if figs:
        note = "Repeat-0 traces"
        if x["trace_notes"].get(s):
            note += "; no trace for %s" % ", ".join(x["trace_notes"][s])
        if x["twins"].get(s):
            note += "; right column of the error figure: the twin `%s`" % x["twins"][s]
        L += ["%s; grey: host singular region (host_singular = 1) of the %s trace."
              % (note, x["shade_ref"][s]), ""]
        for f in figs:
            L += ["![%s](figures/%s)" % (f[:-4], f), ""]
    else:
        L += ["No trace available for this scenario.", ""]
    shots = snapshot_figures(x["fig_dir"], s)
    if shots:   # written by `opspace bench` (opspace snapshot) when Xvfb and ImageMagick exist
        L += ["The arm (`opspace snapshot`, repeat 0 of the run with the scenario's own strategy) "
              "at %s: the start and the first host-singular cycle (the middle of the run if there "
              "is none or the run starts singular)." % ", ".join("t = %s s" % fmt(t) for t, _ in shots),
              "", " ".join("![%s](figures/%s)" % (f[:-4], f) for _, f in shots), ""]
    return L


def md_timing(x):
    L = ["## Timing", ""]
    timing = x["timing"]
    if timing is None:
        return L + ["timing.csv not found.", ""]
    L += ["Per controller over all its runs: median of cycle_us_median, max of cycle_us_p99, "
          "max of heap_allocs_per_cycle, sum of wall_s.", ""]
    rows = []
    for c in x["ctrls"]:
        ts = [t for t in timing if t["controller"] == c and t["cycle_us_median"] is not None]
        if not ts:
            continue

        def vals(k):
            return [t[k] for t in ts if t[k] is not None]
        rows.append([c, str(len(ts)), fmt(median(vals("cycle_us_median"))),
                     fmt(max(vals("cycle_us_p99"), default=None)),
                     fmt(max(vals("heap_allocs_per_cycle"), default=None)),
                     fmt(sum(vals("wall_s")) if vals("wall_s") else None)])
    L += [md_table(["controller", "runs", "cycle median (us)", "cycle p99 max (us)",
                    "heap allocs/cycle max", "wall (s)"], rows), ""]
    L += ["Median cycle time (us) per scenario (median over repeats):", ""]
    rows = [[s] + [fmt(x["timing_cells"].get((s, c), (None, None))[0]) for c in x["ctrls"]]
            for s in x["scenarios"]]
    return L + [md_table(["scenario"] + x["ctrls"], rows), ""]


def report_text(d, x):
    name = x["bench"].get("bench", os.path.basename(os.path.abspath(d)))
    L = ["# Benchmark report: %s" % name, ""]
    L += ["Reproduces and compares the experiments of *Singularity Handling on Puma in "
          "Operational Space Formulation* (Sections 7-8, figures A1-A8) across singularity-"
          "handling strategies, each singular scenario against its nonsingular twin. Generated by "
          "`scripts/report.py` from this folder's summary.csv, timing.csv, bench.json and "
          "runs/*/*/*/{trace.csv,config.yaml}.", ""]
    for w in x["warnings"]:
        L += ["> Warning: %s" % w, ""]
    L += md_claims(x) + x.get("engine_md", []) + md_conditions(x)
    L += ["## Overview", "", "![overview](figures/%s)" % x["overview"], "", "## Results per scenario", ""]
    for s in x["scenarios"]:
        L += md_scenario(x, s)
    L += md_timing(x)
    return "\n".join(L).rstrip("\n") + "\n"


def stdout_text(x, path):
    hdr = ["scenario", "controller", "status", "rms pos mm", "rms ori deg", "torque ratio", "cycle us"]
    rows = []
    for s in x["scenarios"]:
        for c in x["ctrls"]:
            cell = x["cells"].get((s, c))
            if cell is None:
                continue
            rows.append([s, c, cell.status_text(), fmt(cell.mean["rms_pos_err_mm"] if cell.n else None),
                         fmt(cell.mean["rms_ori_err_deg"] if cell.n else None),
                         fmt(cell.mean["peak_cmd_torque_ratio"] if cell.n else None),
                         fmt(x["timing_cells"].get((s, c), (None, None))[0])])
    w = [max(len(str(v)) for v in col) for col in zip(hdr, *rows)]
    out = ["  ".join(str(v).ljust(n) for v, n in zip(r, w)).rstrip() for r in [hdr] + rows]
    if x["results"] is None:
        out.append("claims: none in this bench file")
    else:
        out += report_claims.summary_lines(x["results"])
    out += ["claim %s, %s: verdict differs in the second engine" % k
            for k in x.get("engine_differ", [])]
    out += ["warning: %s" % m for m in x["warnings"]]
    n_figs = 1 + sum(len(v) for v in x["scen_figs"].values() if v)
    out.append("wrote %s and %d figure(s) in %s" % (path, n_figs, x["fig_dir"]))
    return "\n".join(out) + "\n"


def second_engine(x, d2):
    """The claims of bench folder d2 (another engine) beside x's, in x["engine_md"]."""
    x2 = load_inputs(d2)
    if x2["bench"].get("file") != x["bench"].get("file"):
        x["warnings"].append("--second-engine %s is a bench of another file (%s)"
                             % (d2, x2["bench"].get("file")))
    x["engine_md"], x["engine_differ"] = report_claims.engine_comparison(
        x["results"], x["bench"].get("engine", "?"), x2["results"],
        x2["bench"].get("engine", "?"), md_table)


def build(d, d2=None):
    x = load_inputs(d)
    if d2 is not None:
        second_engine(x, d2)
    make_figures(d, x)
    text = report_text(d, x)
    path = os.path.join(d, "report.md")
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)
    try:
        sys.stdout.write(stdout_text(x, path))
        sys.stdout.flush()
    except BrokenPipeError:   # e.g. piped into head
        pass
    return 0


def main(argv):
    args = argv[1:]
    d2 = None
    if len(args) == 3 and args[1] == "--second-engine":
        d2 = args.pop()
        args.pop()
    if len(args) != 1 or args[0] in ("-h", "--help"):
        sys.stderr.write("usage: report.py DIR [--second-engine DIR2]\n")
        return 2
    d = args[0]
    for p in [d] + ([d2] if d2 is not None else []):
        if not os.path.isdir(p):
            sys.stderr.write("report.py: error: %s is not a directory\n" % p)
            return 2
    try:
        return build(d, d2)
    except InputError as e:
        sys.stderr.write("report.py: error: %s\n" % e)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
