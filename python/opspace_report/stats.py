"""Means with 95 % Student t intervals, and the median."""

import math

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


def median(vals):
    v = sorted(vals)
    if not v:
        return None
    k = len(v) // 2
    return v[k] if len(v) % 2 else 0.5 * (v[k - 1] + v[k])
