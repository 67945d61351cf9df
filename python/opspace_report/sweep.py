#!/usr/bin/python3
"""The report of a sweep: DIR/report.md and DIR/figures/ from DIR/results.sqlite and sweep.json.

The claims (labels, metrics, floors, factors, controllers) are the bench's `claims:` block and
are judged at every point of the sweep with the bench report's own criteria
(claims.py: paired repeats, 95 % Student t intervals). Per claim and controller:
each claim metric of the singular run against each axis (mean and 95 % interval over the
repeats, pooled over the other axes), a map of the fraction of points where the claim holds
over the first two axes, and a table of the neighbouring points where the verdict changes.
Usage: scripts/sweep_report.py DIR (or python3 -m opspace_report.sweep DIR)
"""

import json
import os
import sqlite3
import sys
from collections import defaultdict

from . import claims
from .criteria import FAILS, HOLDS, INCONCLUSIVE, failed
from .stats import mean_ci
from .text import fmt

VERDICT_VALUE = {HOLDS: 1.0, INCONCLUSIVE: 0.5, FAILS: 0.0}
INCOMPLETE = "incomplete"  # a point whose run or twin lacks repeats (a merge of a partial set)
MAX_CHANGES = 40  # rows of the verdict-change table per claim


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def load(d):
    with open(os.path.join(d, "sweep.json")) as f:
        meta = json.load(f)
    db = sqlite3.connect(os.path.join(d, "results.sqlite"))
    db.row_factory = sqlite3.Row
    runs = [dict(r) for r in db.execute("SELECT * FROM runs ORDER BY idx")]
    sweep = dict(db.execute("SELECT * FROM sweeps").fetchone())
    return meta, runs, sweep


def by_point(runs, axes):
    """{point: (axis values, {(scenario, controller): {repeat: run}})}; missing runs left out
    (a point of missing runs only has none)."""
    out = {}
    for r in runs:
        key = r["point"]
        if key not in out:
            out[key] = (tuple(r[a] for a in axes), defaultdict(dict))
        if r["status"] != "missing":
            out[key][1][(r["scenario"], r["controller"])][r["repeat"]] = r
    return out


def verdicts(specs, points, scenarios, controllers, columns, repeats):
    """{(claim id, controller): {axis values: verdict}}; INCOMPLETE where runs are missing."""
    out = defaultdict(dict)
    for _, (values, by) in sorted(points.items()):
        for res in claims.evaluate(specs, by, scenarios, controllers, columns):
            spec = res["spec"]
            for row in res["rows"]:
                c = row["controller"]
                full = all(len(by.get((s, c), {})) == repeats for s in (spec["scenario"], spec["twin"]))
                out[(spec["id"], c)][values] = row["verdict"] if full else INCOMPLETE
    return out


def metric_figure(plt, d, spec, axes, runs, controllers):
    """The claim's metrics of its singular run against each axis, per controller."""
    names = [m["name"] for m in spec["metrics"]]
    fig, grid = plt.subplots(len(names), len(axes), figsize=(4 * len(axes), 3 * len(names)),
                             squeeze=False)
    for i, m in enumerate(names):
        for j, a in enumerate(axes):
            ax = grid[i][j]
            for c in controllers:
                xs, ys, lo, hi = [], [], [], []
                for v in sorted({r[a] for r in runs if r[a] is not None}):
                    vals = [r[m] for r in runs if r["controller"] == c and r[a] == v
                            and r["scenario"] == spec["scenario"] and not failed(r)
                            and r[m] is not None]
                    ci = mean_ci(vals)
                    if ci is None or ci[0] is None:
                        continue
                    mean, low, high = ci
                    xs.append(v)
                    ys.append(mean)
                    lo.append(mean - (low if low is not None else mean))
                    hi.append((high if high is not None else mean) - mean)
                if xs:
                    ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=3, label=c)
            ax.set_xlabel(a)
            ax.set_ylabel(m)
            ax.grid(alpha=0.3)
    if grid[0][0].get_legend_handles_labels()[0]:
        grid[0][0].legend(fontsize=7)
    fig.suptitle("%s: %s (mean, 95 %% interval)" % (spec["id"], spec["scenario"]), fontsize=9)
    fig.tight_layout()
    name = "figures/%s_metrics.png" % spec["id"]
    fig.savefig(os.path.join(d, name), dpi=90)
    plt.close(fig)
    return name


def map_figure(plt, d, spec, axes, vmap, controllers):
    """Fraction of points (over the other axes) where the claim holds, over the first two axes."""
    if len(axes) < 2:
        return None
    xs = sorted({k[0] for c in controllers for k in vmap.get((spec["id"], c), {})})
    ys = sorted({k[1] for c in controllers for k in vmap.get((spec["id"], c), {})})
    fig, grid = plt.subplots(1, len(controllers), figsize=(3.5 * len(controllers), 3), squeeze=False)
    for j, c in enumerate(controllers):
        v = vmap.get((spec["id"], c), {})
        z = [[float("nan")] * len(xs) for _ in ys]
        for yi, y in enumerate(ys):
            for xi, x in enumerate(xs):
                cell = [VERDICT_VALUE[w] for k, w in v.items() if k[0] == x and k[1] == y
                        and w in VERDICT_VALUE]
                if cell:
                    z[yi][xi] = sum(cell) / len(cell)
        ax = grid[0][j]
        im = ax.imshow(z, origin="lower", vmin=0, vmax=1, cmap="RdYlGn", aspect="auto")
        ax.set_xticks(range(len(xs)), [fmt(x) for x in xs], fontsize=7)
        ax.set_yticks(range(len(ys)), [fmt(y) for y in ys], fontsize=7)
        ax.set_xlabel(axes[0])
        ax.set_ylabel(axes[1])
        ax.set_title(c, fontsize=8)
    fig.colorbar(im, ax=grid[0].tolist(), label="holds (1), inconclusive (0.5), not (0)")
    fig.suptitle("%s: where the claim holds" % spec["id"], fontsize=9)
    name = "figures/%s_map.png" % spec["id"]
    fig.savefig(os.path.join(d, name), dpi=90)
    plt.close(fig)
    return name


def changes(v, axes):
    """Neighbouring points (one axis one step apart) whose verdicts differ."""
    values = [sorted({k[i] for k in v}) for i in range(len(axes))]
    out = []
    for k, w in sorted(v.items()):
        for i, a in enumerate(axes):
            pos = values[i].index(k[i])
            if pos + 1 == len(values[i]):
                continue
            n = k[:i] + (values[i][pos + 1],) + k[i + 1:]
            if n in v and v[n] != w and w in VERDICT_VALUE and v[n] in VERDICT_VALUE:
                others = ", ".join("%s=%s" % (b, fmt(k[j])) for j, b in enumerate(axes) if j != i)
                out.append("| %s | %s -> %s | %s | %s -> %s |" % (
                    a, fmt(k[i]), fmt(n[i]), others or "-", w, v[n]))
    return out


def write_report(d):
    """d/report.md and d/figures/ of sweep folder d; returns the report's path."""
    meta, runs, sweep = load(d)
    axes = [a["column"] for a in meta["axes"]]
    os.makedirs(os.path.join(d, "figures"), exist_ok=True)
    # Claims of one scenario and its twin; kind "bound" (a list of scenarios) is not mapped yet.
    specs = [c for c in claims.claim_specs(meta) or [] if c["kind"] != "bound"]
    scenarios = set(meta["scenarios"])
    controllers = [c["label"] for c in meta["controllers"]]
    columns = set(runs[0].keys()) if runs else set()
    points = by_point(runs, axes)
    vmap = verdicts(specs, points, scenarios, set(controllers), columns, meta["repeats"])
    md = header_md(meta, sweep)
    plt = pyplot()
    for spec in specs:
        ctrls = [c for c in spec["controllers"] if c in controllers]
        if spec["scenario"] not in scenarios or not ctrls:
            continue
        md += claim_md(plt, d, spec, axes, runs, ctrls, vmap)
    path = os.path.join(d, "report.md")
    with open(path, "w") as f:
        f.write("\n".join(md) + "\n")
    return path


def header_md(meta, sweep):
    md = ["# Sweep %s" % meta["sweep"], "", meta.get("description", ""), ""]
    md.append("%d runs: %d done, %d failed, %d missing%s. opspace %s; merged on %s at %s." % (
        sweep["runs"], sweep["done"], sweep["failed"], sweep["missing"],
        "" if sweep["complete"] else " (INCOMPLETE: the verdicts below cover the runs done)",
        sweep["opspace_revision"], sweep["host"], sweep["date"]))
    return md + ["", "Axes: " + ", ".join("`%s` (%s)" % (a["path"], a["column"])
                                          for a in meta["axes"]),
                 "", "Repeats per point: %d (the same seeds at every point)." % meta["repeats"], ""]


def claim_md(plt, d, spec, axes, runs, ctrls, vmap):
    """One claim's section: verdict counts, its figures, where the verdict changes."""
    md = ["## %s" % spec["id"], "", spec["label"], ""]
    md.append("| controller | points where it holds | inconclusive | does not hold | "
              "incomplete |")
    md.append("|---|---|---|---|---|")
    for c in ctrls:
        v = list(vmap.get((spec["id"], c), {}).values())
        md.append("| %s | %d | %d | %d | %d |" % (
            c, v.count(HOLDS), v.count(INCONCLUSIVE), v.count(FAILS),
            len(v) - v.count(HOLDS) - v.count(INCONCLUSIVE) - v.count(FAILS)))
    md += ["", "![metrics](%s)" % metric_figure(plt, d, spec, axes, runs, ctrls), ""]
    m = map_figure(plt, d, spec, axes, vmap, ctrls)
    if m:
        md += ["![map](%s)" % m, ""]
    rows = [(c, r) for c in ctrls for r in changes(vmap.get((spec["id"], c), {}), axes)]
    md += ["Where the verdict changes (one axis one step, the others fixed):", ""]
    if rows:
        md += ["| controller | axis | from -> to | other axes | verdict |", "|---|---|---|---|---|"]
        md += ["| %s %s" % (c, r) for c, r in rows[:MAX_CHANGES]]
        if len(rows) > MAX_CHANGES:
            md.append("\n(%d more)" % (len(rows) - MAX_CHANGES))
    else:
        md.append("nowhere: the verdict is the same at every point.")
    md.append("")
    return md


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: sweep_report.py DIR\n")
        return 1
    print("report: %s" % write_report(argv[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
