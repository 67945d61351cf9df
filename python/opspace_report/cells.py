"""The inputs gathered for the report: every run, grouped into cells (all repeats of one
scenario x controller), the claims judged, the conditions of the runs."""

import math

from . import claims
from .conditions import run_conditions
from .inputs import InputError, column_labels, load_bench, load_summary, load_timing, ordered, \
    torque_limits
from .stats import mean_ci, median
from .text import fmt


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


def collect(d, shown_columns=()):
    """Everything report.md says, from bench folder d. shown_columns: the metrics the tables
    show; those the bench lacks are named in a warning."""
    x = {"warnings": []}
    w = x["warnings"]
    x["bench"] = bench = load_bench(d)
    x["runs"], x["metrics"] = load_summary(d, bench)
    absent = [c for c in shown_columns if c not in x["metrics"]]
    if absent:
        w.append("summary.csv has no column(s) %s (written by a newer opspace): the claims "
                 "and tables that need them say so" % ", ".join(absent))
    x["labels"] = column_labels(bench)
    x["timing"] = load_timing(d)
    if x["timing"] is None:
        w.append("timing.csv not found: no timing table")
    x["limits"] = torque_limits(bench, w)
    collect_names(x)
    collect_cells(x)
    try:
        x["specs"] = claims.claim_specs(bench)
    except ValueError as e:
        raise InputError(str(e))
    x["results"] = None if x["specs"] is None else claims.evaluate(
        x["specs"], by_repeat(x["runs"]), set(x["scenarios"]), set(x["ctrls"]), set(x["metrics"]))
    x["twins"] = twins_of(x["specs"])
    x["conditions"] = run_conditions(d, x["scenarios"], x["ctrls"], w)
    return x


def collect_names(x):
    """Scenarios and controllers in bench.json order (extras of summary.csv follow, sorted)."""
    bench, runs = x["bench"], x["runs"]
    b_scen = [s for s in bench.get("scenarios", []) if isinstance(s, dict) and "name" in s]
    b_ctrl = [c for c in bench.get("controllers", []) if isinstance(c, dict) and "label" in c]
    x["scen_info"] = {s["name"]: s for s in b_scen}
    x["ctrl_info"] = {c["label"]: c for c in b_ctrl}
    x["scenarios"] = ordered([s["name"] for s in b_scen], [r["scenario"] for r in runs])
    x["ctrls"] = ordered([c["label"] for c in b_ctrl], [r["controller"] for r in runs])


def collect_cells(x):
    """The cells of the runs and the median cycle time of each (scenario, controller)."""
    groups = {}
    for r in x["runs"]:
        groups.setdefault((r["scenario"], r["controller"]), []).append(r)
    x["cells"] = {k: Cell(v, x["metrics"]) for k, v in groups.items()}
    max_runs = max((len(v) for v in groups.values()), default=0)
    repeats = x["bench"].get("repeats")
    x["repeats"] = repeats if isinstance(repeats, int) else max_runs
    x["multi"] = x["repeats"] > 1 or max_runs > 1
    tgroups = {}
    for t in x["timing"] or []:
        tgroups.setdefault((t["scenario"], t["controller"]), []).append(t)
    x["timing_cells"] = {k: (median([t["cycle_us_median"] for t in tgroups[k]
                                     if t["cycle_us_median"] is not None]), None)
                         for k in sorted(tgroups)}
