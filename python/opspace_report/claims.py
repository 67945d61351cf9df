"""The paper claims of a bench, judged from paired repeats (the bench and the sweep report).

Every claim's label, scenario, twin, metrics, floors, factor and controllers come from the bench
file's `claims:` block (written to bench.json by `opspace bench`); nothing of a claim lives here.
The criteria (docs/benchmark-claims.md):

  twin          per repeat r (the run and its twin share the seed):
                d_r = e_r - max(factor * e_twin_r, floor) for each of the claim's metrics.
                A metric holds if the upper 95 % bound of mean d is below 0, does not hold if the
                lower bound is above 0, and is inconclusive otherwise (Student t interval,
                mean +- t(0.975, n-1) s / sqrt(n)). The claim holds if every metric holds, does
                not hold if one does not. A diverged, failed or crashed repeat of either run (or a
                missing value) counts against it: the claim does not hold.
  exceeds_twin  the same d_r for a claim that the control FAILS: a metric holds if the lower
                bound is above 0, does not if the upper bound is below 0; the claim holds if one
                metric holds, does not if every one does not. A failed singular run counts for
                it; a failed twin leaves the pair undecided.
  goal          a repeat passes when the run reached the goal (under the goal floors from
                time_to_goal_s to its end) with each final error under its floor, whatever the
                transient, by its paired deadline. Lateness L = time_to_goal_s - reference_end_s
                (after the end of the reference in use); the run's own allowance is settle_s =
                goal_deadline_s - reference_end_s (goal.hpp, the run status's). The deadline is
                the later of its own (goal_reached = 1) and the twin's measured one:
                L_r <= max(settle_s, factor * L_twin_r), d_r = L_r - max(factor L_twin_r, settle_s)
                in the form of kind twin. A twin that ran to its end without reaching the goal
                gives no finite L_twin: its lateness exceeds the time its run had left, so the
                deadline is the end of the run (the run passes if it reached the goal at all). A
                failed singular repeat fails; a failed twin fails the pair unless the run met its
                own deadline. Holds if every repeat passes, does not hold if a majority fails,
                inconclusive otherwise.
  bound         a metric under a maximum on every listed scenario (no twin): per scenario, a
                repeat passes when each metric is at most its max; a failed repeat fails; a null
                value (e.g. peak_exit_torque_ratio of a run with no re-anchor) is not counted. A
                scenario holds if every counted repeat passes (and one is counted), does not hold
                if a majority of its counted repeats fail, is inconclusive otherwise; the claim
                holds if every scenario holds, does not hold if one does not.
"""

from .criteria import (FAILS, HOLDS, INCONCLUSIVE, NOT_EVALUATED, ci_of, combine, failed,
                       majority, value)
from .goal import GOAL_COLUMNS, eval_goal
from .stats import mean_ci

KINDS = ("twin", "exceeds_twin", "goal", "bound")


def claim_specs(bench):
    """The claims of bench.json, checked; None when the bench has none. Raises ValueError."""
    cl = bench.get("claims")
    if cl is None or cl == []:
        return None
    if not isinstance(cl, list):
        raise ValueError("bench.json: claims is not a list")
    for i, c in enumerate(cl):
        check_spec("bench.json: claims[%d]" % i, c)
    return list(cl)


def check_spec(where, c):
    """Raises ValueError naming what a claim of the bench file lacks."""
    if not isinstance(c, dict):
        raise ValueError("%s is not an object" % where)
    if c.get("kind") not in KINDS:
        raise ValueError("%s: kind '%s', expected one of %s" % (where, c.get("kind"), ", ".join(KINDS)))
    bound = c["kind"] == "bound"
    keys = (("id", "label", "kind", "scenarios", "metrics", "controllers") if bound else
            ("id", "label", "kind", "scenario", "twin", "metrics", "factor", "controllers"))
    for k in keys:
        if k not in c:
            raise ValueError("%s lacks '%s'" % (where, k))
    limit = "max" if bound else "floor"
    ms = c["metrics"]
    if (not isinstance(ms, list) or not ms
            or not all(isinstance(m, dict) and isinstance(m.get("name"), str)
                       and isinstance(m.get(limit), (int, float)) for m in ms)):
        raise ValueError("%s: metrics must be a list of {name, %s}" % (where, limit))
    if bound and (not isinstance(c["scenarios"], list) or not c["scenarios"]):
        raise ValueError("%s: scenarios must be a non-empty list" % where)
    if (not bound and not isinstance(c["factor"], (int, float))) or not isinstance(c["controllers"], list):
        raise ValueError("%s: factor must be a number and controllers a list" % where)


def scenarios_of(spec):
    """The scenarios a claim reads: its scenario and twin, or (kind bound) its list."""
    return list(spec["scenarios"]) if spec["kind"] == "bound" else [spec["scenario"], spec["twin"]]


def missing_labels(spec, ctrl, by, scenarios, controllers, columns):
    """What a claim needs for this controller that the bench does not have, named."""
    miss = []
    for s in scenarios_of(spec):
        if s not in scenarios:
            miss.append("scenario '%s'" % s)
    if ctrl not in controllers:
        miss.append("controller '%s'" % ctrl)
    need = [m["name"] for m in spec["metrics"]] + (list(GOAL_COLUMNS) if spec["kind"] == "goal" else [])
    for m in need:
        if m not in columns:
            miss.append("summary.csv column '%s'" % m)
    if not miss:
        for s in scenarios_of(spec):
            if not by.get((s, ctrl)):
                miss.append("runs of scenario '%s' with controller '%s'" % (s, ctrl))
    return miss


def paired_d(spec, metric, floor, S, T):
    """[(repeat, d)] and the repeats that count against (failed run or twin, missing value),
    the failed singular repeats and the failed twin repeats, separately."""
    ds, bad_run, bad_twin = [], [], []
    for r in sorted(set(S) | set(T)):
        a, b = S.get(r), T.get(r)
        if failed(a) or value(a, metric) is None:
            bad_run.append(r)
            continue
        if failed(b) or value(b, metric) is None:
            bad_twin.append(r)
            continue
        ds.append((r, value(a, metric) - max(spec["factor"] * value(b, metric), floor)))
    return ds, bad_run, bad_twin


def metric_verdict(kind, ci, n_bad_run, n_bad_twin):
    if kind == "twin":
        if n_bad_run or n_bad_twin:
            return FAILS
    else:   # exceeds_twin
        if n_bad_run:
            return HOLDS
        if n_bad_twin:
            return INCONCLUSIVE
    if ci is None or ci[1] is None:
        return INCONCLUSIVE
    if kind == "twin":
        return HOLDS if ci[2] < 0 else FAILS if ci[1] > 0 else INCONCLUSIVE
    return HOLDS if ci[1] > 0 else FAILS if ci[2] < 0 else INCONCLUSIVE


def eval_twin(spec, S, T):
    metrics, verdicts = [], []
    for m in spec["metrics"]:
        name, floor = m["name"], float(m["floor"])
        ds, bad_run, bad_twin = paired_d(spec, name, floor, S, T)
        ci = mean_ci([d for _, d in ds])
        v = metric_verdict(spec["kind"], ci, len(bad_run), len(bad_twin))
        verdicts.append(v)
        metrics.append({"name": name, "floor": floor, "run": ci_of(S, name), "twin": ci_of(T, name),
                        "d": ci, "n": len(ds), "bad_run": bad_run, "bad_twin": bad_twin,
                        "verdict": v})
    return combine(spec["kind"], verdicts), metrics


def eval_bound(spec, by, ctrl):
    """Per scenario: repeats counted, passing, failing; the verdicts combined (one fails: fails)."""
    per, verdicts = [], []
    for s in spec["scenarios"]:
        runs = by[(s, ctrl)]
        n = n_pass = 0
        worst = {m["name"]: None for m in spec["metrics"]}
        for r in sorted(runs):
            run = runs[r]
            if failed(run):
                n += 1
                continue
            vals = [(m["name"], value(run, m["name"]), float(m["max"])) for m in spec["metrics"]]
            if any(v is None for _, v, _ in vals):
                continue   # not applicable in this run (e.g. no re-anchor)
            n += 1
            n_pass += all(v <= mx for _, v, mx in vals)
            for name, v, _ in vals:
                worst[name] = v if worst[name] is None else max(worst[name], v)
        v = majority(n, n_pass)
        verdicts.append(v)
        per.append({"scenario": s, "n": n, "n_pass": n_pass, "of": len(runs), "worst": worst,
                    "verdict": v})
    return combine("bound", verdicts), per


def evaluate(specs, by, scenarios, controllers, columns):
    """[claim result]: per claim, per controller, a verdict and the numbers behind it."""
    out = []
    for spec in specs:
        rows = [evaluate_row(spec, c, by, scenarios, controllers, columns)
                for c in spec["controllers"]]
        ok = [r["controller"] for r in rows if r["verdict"] != NOT_EVALUATED]
        out.append({"spec": spec, "rows": rows, "ranking": ranking(spec, by, ok),
                    "ranking_ref": ok[0] if ok else None})
    return out


def evaluate_row(spec, c, by, scenarios, controllers, columns):
    """One claim for one controller: its verdict and the numbers behind it."""
    miss = missing_labels(spec, c, by, scenarios, controllers, columns)
    if miss:
        return {"controller": c, "verdict": NOT_EVALUATED, "missing": miss}
    if spec["kind"] == "bound":
        v, per = eval_bound(spec, by, c)
        return {"controller": c, "verdict": v, "bound": per}
    S, T = by[(spec["scenario"], c)], by[(spec["twin"], c)]
    seeds_differ = [r for r in S if r in T and S[r]["seed"] != T[r]["seed"]]
    if spec["kind"] == "goal":
        v, info = eval_goal(spec, S, T)
        return {"controller": c, "verdict": v, "goal": info, "seeds_differ": seeds_differ}
    v, metrics = eval_twin(spec, S, T)
    return {"controller": c, "verdict": v, "metrics": metrics, "seeds_differ": seeds_differ}


def ranking(spec, by, ctrls):
    """Paired differences (same seed) of each controller's metric against the claim's first
    evaluated controller, on the singular scenario: [(metric, controller, ci, word)]."""
    if len(ctrls) < 2 or spec["kind"] in ("goal", "bound"):
        return []
    ref, out = ctrls[0], []
    R = by[(spec["scenario"], ref)]
    for m in spec["metrics"]:
        name = m["name"]
        for c in ctrls[1:]:
            C = by[(spec["scenario"], c)]
            diffs = [value(C[r], name) - value(R[r], name) for r in sorted(C) if r in R
                     and not failed(C[r]) and not failed(R[r])
                     and value(C[r], name) is not None and value(R[r], name) is not None]
            ci = mean_ci(diffs)
            if ci is None or ci[1] is None:
                word = "undecided"
            else:
                word = ("lower than %s" % ref if ci[2] < 0 else "higher than %s" % ref if ci[1] > 0
                        else "no difference at 95 %")
            out.append((name, c, ci, word))
    return out
