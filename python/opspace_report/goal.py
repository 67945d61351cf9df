"""Claims of kind goal: the run reaches the goal by its paired deadline (see claims.py)."""

import math

from .criteria import ci_of, failed, majority, value
from .stats import mean_ci

# Columns a goal claim reads besides its metrics.
GOAL_COLUMNS = ("goal_reached", "time_to_goal_s", "reference_end_s", "goal_deadline_s")
TIME_EPS = 1e-9   # s: times are multiples of the control period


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
    v = majority(n, n_pass)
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
