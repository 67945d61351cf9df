"""The columns of a run's trace.csv that the figures draw."""

TRACE_COLUMNS = ("t", "pos_err_mm", "ori_err_deg", "host_singular") + \
    tuple("tau_cmd%d" % i for i in range(1, 7))


def read_trace(path):
    """Columns needed for the figures as numpy arrays, or None if unreadable."""
    import numpy as np
    try:
        with open(path, encoding="utf-8") as f:
            header = f.readline().strip().split(",")
        if any(c not in header for c in TRACE_COLUMNS):
            return None
        idx = [header.index(c) for c in TRACE_COLUMNS]
        try:   # fast path: numpy's C parser on the numeric columns only
            data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=idx, dtype=float, ndmin=2)
            cols = [data[:, k].copy() for k in range(len(idx))]
        except ValueError:   # e.g. a truncated last line: parse line by line, dropping bad lines
            cols = [np.array(c, dtype=float) for c in read_lines(path, len(header), idx)]
    except OSError:
        return None
    out = dict(zip(TRACE_COLUMNS, cols))
    if out["t"].size == 0:
        return None
    return out


def read_lines(path, n, idx):
    """The columns idx of the lines of n fields whose values all parse."""
    cols = [[] for _ in idx]
    with open(path, encoding="utf-8") as f:
        f.readline()
        for ln in f:
            r = ln.rstrip("\n").split(",")
            if len(r) != n:
                continue
            try:
                vals = [float(r[i]) for i in idx]
            except ValueError:
                continue
            for c, v in zip(cols, vals):
                c.append(v)
    return cols
