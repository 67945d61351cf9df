"""report.md's text, and the compact table printed on stdout."""

import os

from . import claims_text
from .conditions import compensation_lines
from .figures import snapshot_figures
from .stats import median
from .text import fmt, md_table

# The metrics each scenario's table shows, in order (headers: their bench.json labels); those
# a bench lacks are left out (and named in a warning).
TABLE_COLUMNS = ("rms_pos_err_mm", "max_pos_err_mm", "final_pos_err_mm", "rms_ori_err_deg",
                 "max_ori_err_deg", "final_ori_err_deg", "win_rms_pos_err_ref_mm",
                 "win_rms_ori_err_ref_deg", "time_to_goal_s", "peak_cmd_torque_ratio",
                 "peak_exit_torque_ratio", "saturated_fraction", "peak_torque_rate_Nm_s",
                 "peak_joint_speed_rad_s", "time_singular_s", "unreachable_mm", "restarts")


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
    L += claims_text.markdown(x["results"])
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
    cols = [(m, x["labels"][m]) for m in TABLE_COLUMNS if m in x["metrics"]]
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
        out += claims_text.summary_lines(x["results"])
    out += ["claim %s, %s: verdict differs in the second engine" % k
            for k in x.get("engine_differ", [])]
    out += ["warning: %s" % m for m in x["warnings"]]
    n_figs = 1 + sum(len(v) for v in x["scen_figs"].values() if v)
    out.append("wrote %s and %d figure(s) in %s" % (path, n_figs, x["fig_dir"]))
    return "\n".join(out) + "\n"
