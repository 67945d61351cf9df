"""The paper claims of a bench, judged from paired repeats (used by scripts/report.py).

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

import math

HOLDS, FAILS, INCONCLUSIVE = "holds", "does not hold", "inconclusive"
NOT_EVALUATED = "not evaluated"
FAILED_STATUSES = ("diverged", "failed", "crashed")
KINDS = ("twin", "exceeds_twin", "goal", "bound")
# Columns a goal claim reads besides its metrics.
GOAL_COLUMNS = ("goal_reached", "time_to_goal_s", "reference_end_s", "goal_deadline_s")
TIME_EPS = 1e-9   # s: times are multiples of the control period

# Two-sided 95 % quantiles t(0.975, df) of Student's t (standard tables); between the listed
# degrees of freedom, linear in 1/df (error below 1e-3 in t).
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
        9: 2.262, 10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120,
        17: 2.110, 18: 2.101, 19: 2.093, 20: 2.086, 21: 2.080, 22: 2.074, 23: 2.069, 24: 2.064,
        25: 2.060, 26: 2.056, 27: 2.052, 28: 2.048, 29: 2.045, 30: 2.042, 40: 2.021, 60: 2.000,
        120: 1.980}
T975_INF = 1.960


def t975(df):
    if df < 1:
        raise ValueError("t quantile needs df >= 1")
    if df in T975:
        return T975[df]
    keys = sorted(T975)
    if df > keys[-1]:
        lo, hi, tlo, thi = keys[-1], math.inf, T975[keys[-1]], T975_INF
    else:
        lo = max(k for k in keys if k < df)
        hi = min(k for k in keys if k > df)
        tlo, thi = T975[lo], T975[hi]
    x, xlo, xhi = 1.0 / df, 1.0 / lo, (0.0 if hi == math.inf else 1.0 / hi)
    return thi + (tlo - thi) * (x - xhi) / (xlo - xhi)


def mean_ci(vals):
    """(mean, low, high) of the 95 % t interval; low = high = None for fewer than 2 values;
    None for none."""
    n = len(vals)
    if n == 0:
        return None
    mu = sum(vals) / n
    if n < 2:
        return (mu, None, None)
    sd = math.sqrt(sum((v - mu) ** 2 for v in vals) / (n - 1))
    h = t975(n - 1) * sd / math.sqrt(n)
    return (mu, mu - h, mu + h)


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


def fmt_ci(ci):
    if ci is None:
        return "n/a"
    mu, lo, hi = ci
    if lo is None:
        return "%s (n = 1, no interval)" % fmt(mu)
    return "%s [%s, %s]" % (fmt(mu), fmt(lo), fmt(hi))


def failed(run):
    return run is None or run["status"] in FAILED_STATUSES


def value(run, metric):
    v = run.get(metric)
    return v if v is not None and math.isfinite(v) else None


# ---------------------------------------------------------------------------------------------
# The claims block
# ---------------------------------------------------------------------------------------------
def claim_specs(bench):
    """The claims of bench.json, checked; None when the bench has none. Raises ValueError."""
    cl = bench.get("claims")
    if cl is None or cl == []:
        return None
    if not isinstance(cl, list):
        raise ValueError("bench.json: claims is not a list")
    out = []
    for i, c in enumerate(cl):
        where = "bench.json: claims[%d]" % i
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
        out.append(c)
    return out


def scenarios_of(spec):
    """The scenarios a claim reads: its scenario and twin, or (kind bound) its list."""
    return list(spec["scenarios"]) if spec["kind"] == "bound" else [spec["scenario"], spec["twin"]]


# ---------------------------------------------------------------------------------------------
# Evaluation
# ---------------------------------------------------------------------------------------------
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


def combine(kind, verdicts):
    if kind == "exceeds_twin":
        if HOLDS in verdicts:
            return HOLDS
        return FAILS if all(v == FAILS for v in verdicts) else INCONCLUSIVE
    if FAILS in verdicts:
        return FAILS
    return HOLDS if all(v == HOLDS for v in verdicts) else INCONCLUSIVE


def ci_of(runs, metric):
    return mean_ci([value(r, metric) for r in runs.values()
                    if not failed(r) and value(r, metric) is not None])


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


def finals_under(spec, run):
    return all(value(run, m["name"]) is not None and value(run, m["name"]) < float(m["floor"])
               for m in spec["metrics"])


def goal_passes(spec, run):
    """The run met its own deadline (goal_reached: reference end + settle_s), finals under floors."""
    return not failed(run) and value(run, "goal_reached") == 1 and finals_under(spec, run)


def reached_at_all(spec, run):
    """Under the goal floors from some time to the end of the run, finals under floors."""
    return (not failed(run) and value(run, "time_to_goal_s") is not None
            and value(run, "reference_end_s") is not None and finals_under(spec, run))


def lateness(run):
    return value(run, "time_to_goal_s") - value(run, "reference_end_s")


def goal_pair(spec, a, b):
    """One paired repeat of a goal claim: (passes, allowance in s after the reference end or None,
    why). a: the singular run, b: its twin (None when missing)."""
    if failed(a):
        return False, None, "run failed"
    if goal_passes(spec, a):
        return True, None, "own deadline"
    if not reached_at_all(spec, a):
        return False, None, "not reached"
    if failed(b):
        return False, None, "twin failed"
    if not reached_at_all(spec, b):
        return True, math.inf, "twin never reached: deadline the run's end"
    settle = value(a, "goal_deadline_s") - value(a, "reference_end_s")
    allowance = max(settle, float(spec["factor"]) * lateness(b))
    ok = lateness(a) <= allowance + TIME_EPS
    return ok, allowance, "twin's deadline" if ok else "later than the twin's deadline"


def eval_goal(spec, S, T):
    pairs = {r: goal_pair(spec, S[r], T.get(r)) for r in sorted(S)}
    n = len(pairs)
    n_pass = sum(1 for p in pairs.values() if p[0])
    v = HOLDS if n and n_pass == n else FAILS if n - n_pass > n / 2.0 else INCONCLUSIVE
    late = lambda runs: mean_ci([lateness(r) for r in runs.values() if reached_at_all(spec, r)])
    finite = [p[1] for p in pairs.values() if p[1] is not None and math.isfinite(p[1])]
    info = {"n": n, "n_pass": n_pass, "twin_n": len(T),
            "n_own": sum(1 for p in pairs.values() if p[2] == "own deadline"),
            "n_twin_never": sum(1 for p in pairs.values() if p[1] == math.inf),
            "twin_pass": sum(1 for r in T.values() if goal_passes(spec, r)),
            "n_failed": sum(1 for r in S.values() if failed(r)),
            "fails": [(r, p[2]) for r, p in pairs.items() if not p[0]],
            "time_to_goal": ci_of(S, "time_to_goal_s"), "twin_time_to_goal": ci_of(T, "time_to_goal_s"),
            "lateness": late(S), "twin_lateness": late(T), "allowance": mean_ci(finite),
            "finals": [(m["name"], float(m["floor"]), ci_of(S, m["name"]), ci_of(T, m["name"]))
                       for m in spec["metrics"]]}
    return v, info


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
        v = HOLDS if n and n_pass == n else FAILS if n - n_pass > n / 2.0 else INCONCLUSIVE
        verdicts.append(v)
        per.append({"scenario": s, "n": n, "n_pass": n_pass, "of": len(runs), "worst": worst,
                    "verdict": v})
    return combine("bound", verdicts), per


def evaluate(specs, by, scenarios, controllers, columns):
    """[claim result]: per claim, per controller, a verdict and the numbers behind it."""
    out = []
    for spec in specs:
        rows = []
        for c in spec["controllers"]:
            miss = missing_labels(spec, c, by, scenarios, controllers, columns)
            if miss:
                rows.append({"controller": c, "verdict": NOT_EVALUATED, "missing": miss})
                continue
            if spec["kind"] == "bound":
                v, per = eval_bound(spec, by, c)
                rows.append({"controller": c, "verdict": v, "bound": per})
                continue
            S, T = by[(spec["scenario"], c)], by[(spec["twin"], c)]
            seeds_differ = [r for r in S if r in T and S[r]["seed"] != T[r]["seed"]]
            if spec["kind"] == "goal":
                v, info = eval_goal(spec, S, T)
                rows.append({"controller": c, "verdict": v, "goal": info, "seeds_differ": seeds_differ})
            else:
                v, metrics = eval_twin(spec, S, T)
                rows.append({"controller": c, "verdict": v, "metrics": metrics,
                             "seeds_differ": seeds_differ})
        ok = [r["controller"] for r in rows if r["verdict"] != NOT_EVALUATED]
        out.append({"spec": spec, "rows": rows, "ranking": ranking(spec, by, ok),
                    "ranking_ref": ok[0] if ok else None})
    return out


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


# ---------------------------------------------------------------------------------------------
# Markdown
# ---------------------------------------------------------------------------------------------
def numbers_text(spec, row):
    if row["verdict"] == NOT_EVALUATED:
        return "missing: " + ", ".join(row["missing"])
    if spec["kind"] == "bound":
        text = "; ".join(
            "%s: %d of %d counted repeats within (%d runs; worst %s) -> %s" % (
                p["scenario"], p["n_pass"], p["n"], p["of"],
                ", ".join("%s %s (max %s)" % (n, fmt(w), fmt(float(m["max"])))
                          for (n, w), m in zip(p["worst"].items(), spec["metrics"])),
                p["verdict"])
            for p in row["bound"])
    elif spec["kind"] == "goal":
        g = row["goal"]
        parts = ["%d of %d repeats reach the goal with final errors under the floors by their "
                 "deadline (%d by their own, reference end + settle_s; %d failed)"
                 % (g["n_pass"], g["n"], g["n_own"], g["n_failed"]),
                 "time to goal %s s" % fmt_ci(g["time_to_goal"]),
                 "after the reference end %s s, twin %s s, paired allowance %s s%s" % (
                     fmt_ci(g["lateness"]), fmt_ci(g["twin_lateness"]), fmt_ci(g["allowance"]),
                     "; %d pairs with a twin that never reached it (deadline: the run's end)"
                     % g["n_twin_never"] if g["n_twin_never"] else "")]
        parts += ["%s %s (floor %s)" % (n, fmt_ci(ci), fmt(f)) for n, f, ci, _ in g["finals"]]
        parts.append("twin: %d of %d by its own deadline, time to goal %s s" % (
            g["twin_pass"], g["twin_n"], fmt_ci(g["twin_time_to_goal"])))
        if g["fails"]:
            parts.append("failing repeats: %s" % ", ".join("%d (%s)" % f for f in g["fails"]))
        text = "; ".join(parts)
    else:
        text = "; ".join(
            "%s: run %s, twin %s, d %s over %d pairs%s -> %s" % (
                m["name"], fmt_ci(m["run"]), fmt_ci(m["twin"]), fmt_ci(m["d"]), m["n"],
                (", failed or missing: run repeats %s" % m["bad_run"] if m["bad_run"] else "")
                + (", twin repeats %s" % m["bad_twin"] if m["bad_twin"] else ""), m["verdict"])
            for m in row["metrics"])
    if row.get("seeds_differ"):
        text += " (WARNING: the run and its twin have different seeds in repeats %s: not paired)" \
                % row["seeds_differ"]
    return text


def markdown(results, md_table):
    """The claims section: the table first, then per claim the paired differences."""
    L = []
    rows = []
    for res in results:
        s = res["spec"]
        for row in res["rows"]:
            rows.append([s["id"], row["controller"], "**%s**" % row["verdict"], numbers_text(s, row)])
    L.append(md_table(["claim", "controller", "verdict", "numbers (mean [95 % CI])"], rows))
    L.append("")
    for res in results:
        s = res["spec"]
        L.append("### %s" % s["id"])
        L.append("")
        if s["kind"] == "bound":
            L.append("%s. Scenarios %s, kind `bound`, maxima %s." % (
                s["label"], ", ".join("`%s`" % x for x in s["scenarios"]),
                ", ".join("%s %s" % (m["name"], fmt(float(m["max"]))) for m in s["metrics"])))
        else:
            L.append("%s. Scenario `%s`, twin `%s`, kind `%s`, factor %s, floors %s." % (
                s["label"], s["scenario"], s["twin"], s["kind"], fmt(float(s["factor"])),
                ", ".join("%s %s" % (m["name"], fmt(float(m["floor"]))) for m in s["metrics"])))
        L.append("")
        if res["ranking"]:
            L.append("Paired differences on `%s` (same seed), controller minus %s:"
                     % (s["scenario"], res["ranking_ref"]))
            L.append("")
            L.append(md_table(["metric", "controller", "mean difference [95 % CI]", "reading"],
                              [[n, c, fmt_ci(ci), w] for n, c, ci, w in res["ranking"]]))
            L.append("")
    return L


def summary_lines(results):
    out = []
    for res in results:
        for row in res["rows"]:
            out.append("claim %s, %s: %s" % (res["spec"]["id"], row["controller"], row["verdict"]))
    return out


# ---------------------------------------------------------------------------------------------
# Second engine (report.py DIR --second-engine DIR2)
# ---------------------------------------------------------------------------------------------
def engine_comparison(results, engine, other_results, other_engine, md_table):
    """Each claim's verdict in this bench beside a second bench of the same file in another
    plant engine; a verdict that differs is flagged: a claim that holds in one simulator only is
    suspect. Returns (markdown lines, [differing (claim, controller)])."""
    other = {(res["spec"]["id"], row["controller"]): row["verdict"]
             for res in other_results or [] for row in res["rows"]}
    rows, differ = [], []
    for res in results or []:
        for row in res["rows"]:
            key = (res["spec"]["id"], row["controller"])
            v2 = other.get(key, NOT_EVALUATED)
            flag = "" if v2 == row["verdict"] else "**DIFFERS**"
            if flag:
                differ.append(key)
            rows.append([key[0], key[1], row["verdict"], v2, flag])
    L = ["## Claims in a second engine", "",
         "The same claims judged from a second bench folder whose runs used plant engine `%s` "
         "(this folder: `%s`; docs/mujoco-plant.md). %d of %d verdicts differ." % (
             other_engine, engine, len(differ), len(rows)), ""]
    L.append(md_table(["claim", "controller", "verdict (%s)" % engine, "verdict (%s)" % other_engine,
                       "differs"], rows))
    L.append("")
    return L, differ
