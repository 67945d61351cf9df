"""One float format for every number shown, and Markdown tables."""

import math
import re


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


def md_cell(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def md_table(header, rows):
    out = ["| " + " | ".join(md_cell(h) for h in header) + " |",
           "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(md_cell(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def safe_name(s):
    return re.sub(r"[^A-Za-z0-9_.-]", "_", s)
