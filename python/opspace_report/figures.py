"""The figures of each scenario (errors, torque) against time, from the runs' traces."""

import math
import multiprocessing
import os
import signal
import textwrap

from .canvas import finish, set_log_y, setup_matplotlib
from .overview import overview_figure
from .text import safe_name
from .traces import read_trace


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
        set_log_y(ax)
        ax.set_ylim(10 ** math.floor(math.log10(lo)), 10 ** math.ceil(math.log10(hi) + 1e-9))
        return "log"
    ax.set_ylim(0, hi * 1.08)
    return "linear"


def shade(ax, spans, label):
    for i, (a, b) in enumerate(spans):
        ax.axvspan(a, b, color="0.85", zorder=0, lw=0, label=label if i == 0 else None)


def line(ax, t, y, style, label):
    ax.plot(t, y, color=style["color"], lw=1.0, label=label, ls=style["ls"], zorder=style["zorder"])


def line_styles(plt, ctrls):
    """controller -> colour, line style (odd controllers dashed) and zorder (earlier on top)."""
    palette = plt.get_cmap("tab10").colors
    return {c: {"color": palette[i % len(palette)], "ls": "-" if i % 2 == 0 else "--",
                "zorder": 3.0 - 0.01 * i} for i, c in enumerate(ctrls)}


class ScenarioPlot:
    """What the figures of one scenario share: the traces (controller order), the host singular
    region of the reference controller's trace, the title, the legend labels; with a twin, its
    traces (drawn beside)."""

    def __init__(self, scen, info, traces, styles, twin):
        self.scen, self.styles = scen, styles
        self.have = [(c, traces[c]) for c in styles if traces.get(c) is not None]
        if not self.have:
            return
        ref = "row_collapse" if any(c == "row_collapse" for c, _ in self.have) else self.have[0][0]
        self.ref = ref
        self.spans = intervals(dict(self.have)[ref]["t"], dict(self.have)[ref]["host_singular"])
        self.shade_label = "host singular region (%s)" % ref
        sub = info.get("description", "")
        rep = info.get("reproduces", "")
        self.title = scen + (" (paper %s)" % rep if rep and "(paper " not in sub else "")
        if sub:
            self.title += "\n" + "\n".join(textwrap.wrap(sub, 110))
        self.repeats = {c: tr.get("_repeat", 0) for c, tr in self.have}
        self.twin = None
        if twin:
            thave = [(c, twin[1][c]) for c in styles if twin[1].get(c) is not None]
            self.repeats.update({c: min(self.repeats.get(c, 0), tr.get("_repeat", 0))
                                 for c, tr in thave})
            tspans = intervals(dict(thave)[ref]["t"], dict(thave)[ref]["host_singular"]) \
                if ref in dict(thave) else []
            self.twin = (thave, tspans, twin[0]) if thave else None

    def label(self, c):
        return c if self.repeats[c] == 0 else "%s (repeat %d)" % (c, self.repeats[c])

    def lines(self, ax, curves):
        """curves: [(controller, t, y)] on ax, over the shaded singular region."""
        shade(ax, self.spans, self.shade_label)
        for c, t, y in curves:
            line(ax, t, y, self.styles[c], self.label(c))


def error_figure(plt, fig_dir, p):
    """Position and orientation error against time; with a twin, its runs in a second column
    beside the singular ones, on the same axes scales."""
    ncol = 2 if p.twin else 1
    fig, axes = plt.subplots(2, ncol, sharex=True, sharey="row", figsize=(10.5 + 5.0 * (ncol - 1), 6.8),
                             squeeze=False)
    fig.subplots_adjust(left=0.08 / ncol, right=1 - 0.24 / (1 + 0.5 * (ncol - 1)), bottom=0.08,
                        top=0.88, hspace=0.08, wspace=0.05)
    columns = [(p.have, p.spans, p.scen)] + ([p.twin] if p.twin else [])
    for row, (col, ylab) in enumerate((("pos_err_mm", "position error (mm)"),
                                       ("ori_err_deg", "orientation error (deg)"))):
        for k, (runs, sp, name) in enumerate(columns):
            ax = axes[row][k]
            shade(ax, sp, p.shade_label)
            for c, tr in runs:
                line(ax, tr["t"], tr[col], p.styles[c], p.label(c))
            if row == 0 and ncol > 1:
                ax.set_title(name + (" (twin)" if k else ""), fontsize=9)
            if k == 0:
                ax.set_ylabel(ylab)
        set_yscale(axes[row][0], [tr[col] for runs, _, _ in columns for _, tr in runs])
    for k in range(ncol):
        axes[1][k].set_xlabel("time (s)")
    axes[0][ncol - 1].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    return finish(plt, fig, p.title, os.path.join(fig_dir, "%s_errors.png" % safe_name(p.scen)))


def torque_curves(p, limits):
    """[(controller, t, max_i |tau_i| / tau_max,i)], [(controller, t, max_i |d tau_i / dt|)]."""
    import numpy as np
    lim = np.array(limits, dtype=float)
    ratios, rates = [], []
    for c, tr in p.have:
        tau = np.vstack([tr["tau_cmd%d" % i] for i in range(1, 7)])
        ratio = np.max(np.abs(tau) / lim[:, None], axis=0)
        t = tr["t"]
        dt = np.diff(t)
        with np.errstate(divide="ignore", invalid="ignore"):
            rate = np.max(np.abs(np.diff(tau, axis=1)), axis=0) / dt
        rate[~(dt > 0)] = np.nan
        ratios.append((c, t, ratio))
        rates.append((c, t[1:], rate))
    return ratios, rates


def torque_figure(plt, fig_dir, p, limits):
    """Torque ratio and torque rate against time."""
    import numpy as np
    ratios, rates = torque_curves(p, limits)
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(10.5, 6.8))
    fig.subplots_adjust(left=0.08, right=0.76, bottom=0.08, top=0.88, hspace=0.08)
    p.lines(axes[0], ratios)
    set_yscale(axes[0], [r for _, _, r in ratios] + [np.array([1.0])])
    axes[0].axhline(1.0, color="k", ls="--", lw=1.0, label="torque limit")
    axes[0].set_ylabel(r"max$_i$ |$\tau_{cmd,i}$| / $\tau_{max,i}$ (-)")
    p.lines(axes[1], rates)
    set_yscale(axes[1], [r for _, _, r in rates])
    axes[1].set_ylabel(r"max$_i$ |d$\tau_{cmd,i}$/dt| (N m/s)")
    axes[1].set_xlabel("time (s)")
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    return finish(plt, fig, p.title, os.path.join(fig_dir, "%s_torque.png" % safe_name(p.scen)))


def scenario_figures(plt, fig_dir, p, limits):
    """The files of scenario plot p and its shading's reference controller ([], None: no trace)."""
    if not p.have:
        return [], None
    return [error_figure(plt, fig_dir, p), torque_figure(plt, fig_dir, p, limits)], p.ref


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


# What the scenario workers read (set before the pool forks, inherited, never pickled).
_JOB = {}


def _draw_scenario(s):
    """(figure files, shading reference, controllers without a trace) of scenario s."""
    d, x, styles = _JOB["d"], _JOB["x"], _JOB["styles"]
    traces = first_traces(d, x, s)
    notes = [c for c in x["ctrls"] if (s, c) in x["cells"] and c not in traces]
    t = x["twins"].get(s)
    twin = (t, first_traces(d, x, t)) if t in x["scenarios"] else None
    p = ScenarioPlot(s, x["scen_info"].get(s, {}), traces, styles, twin)
    figs, ref = scenario_figures(_JOB["plt"], _JOB["fig_dir"], p, x["limits"])
    return figs, ref, notes


def _draw(job):
    """Scenario job's figures (_draw_scenario), or for None the overview figure's file."""
    if job is not None:
        return _draw_scenario(job)
    x, styles = _JOB["x"], _JOB["styles"]
    return overview_figure(_JOB["plt"], _JOB["fig_dir"], x["scenarios"], x["cells"],
                           x["timing_cells"], {c: st["color"] for c, st in styles.items()})


_STOP_SIGNALS = (signal.SIGTERM, signal.SIGHUP)


def _worker_init():
    """A worker leaves stopping to the report: Ctrl-C reaches the whole group, and the report
    then terminates the pool; a terminated worker dies at once."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for sig in _STOP_SIGNALS:
        signal.signal(sig, signal.SIG_DFL)


def _exit_on_signal(sig, _frame):
    raise SystemExit(128 + sig)   # unwinds through the pool, which terminates its workers


def _map_jobs(jobs):
    """_draw over jobs, in forked workers (one per core, at most one per job): each figure is
    drawn alone, so the files do not depend on the worker count. A SIGTERM or SIGHUP to the
    report (what `opspace bench` forwards) stops the workers with it."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    workers = min(len(jobs), cores or 1)
    if workers < 2 or "fork" not in multiprocessing.get_all_start_methods():
        return [_draw(j) for j in jobs]
    previous = {sig: signal.signal(sig, _exit_on_signal) for sig in _STOP_SIGNALS}
    try:
        with multiprocessing.get_context("fork").Pool(workers, _worker_init) as pool:
            return pool.map(_draw, jobs, chunksize=1)
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def make_figures(d, x):
    """figures/ of bench folder d; sets x's scen_figs, shade_ref, trace_notes, overview, fig_dir."""
    fig_dir = os.path.join(d, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    plt = setup_matplotlib()
    styles = line_styles(plt, x["ctrls"])
    twin_names = set(x["twins"].values())
    # A twin is drawn beside its singular scenario, not on its own.
    scenarios = [s for s in x["scenarios"] if not (s in twin_names and s not in x["twins"])]
    _JOB.update(d=d, x=x, styles=styles, plt=plt, fig_dir=fig_dir)
    try:  # the overview (the longest to draw) first, beside the scenarios
        overview, *drawn = _map_jobs([None] + scenarios)
    finally:
        _JOB.clear()
    x["scen_figs"], x["shade_ref"], x["trace_notes"] = {}, {}, {}
    for s, (figs, ref, notes) in zip(scenarios, drawn):
        x["scen_figs"][s], x["shade_ref"][s], x["trace_notes"][s] = figs, ref, notes
    x["overview"] = overview
    x["fig_dir"] = fig_dir
