"""What every kind of claim shares: the verdict words, a failed run, a usable value."""

import math

from .stats import mean_ci

HOLDS, FAILS, INCONCLUSIVE = "holds", "does not hold", "inconclusive"
NOT_EVALUATED = "not evaluated"
FAILED_STATUSES = ("diverged", "failed", "crashed")


def failed(run):
    return run is None or run["status"] in FAILED_STATUSES


def value(run, metric):
    v = run.get(metric)
    return v if v is not None and math.isfinite(v) else None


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


def majority(n, n_pass):
    """Holds if every one of n passes (and n > 0), fails if a majority does not."""
    return HOLDS if n and n_pass == n else FAILS if n - n_pass > n / 2.0 else INCONCLUSIVE
