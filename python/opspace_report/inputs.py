"""The bench folder's tables: summary.csv (its columns as bench.json's "metrics" lists them),
timing.csv and bench.json."""

import csv
import json
import os

DEFAULT_TORQUE_LIMITS_NM = (97.6, 186.4, 89.4, 24.2, 20.1, 21.3)
# The columns the report reads by name to tell runs apart (the rest are metrics).
IDENTITY_COLUMNS = ("scenario", "controller", "strategy", "potentials", "repeat", "seed",
                    "status", "failed_plugin")
COLUMN_TYPES = ("text", "int", "real", "bool")
TIMING_COLUMNS = ("scenario", "controller", "repeat", "cycle_us_median", "cycle_us_p99",
                  "heap_allocs_per_cycle", "wall_s")


class InputError(Exception):
    pass


def parse_float(s):
    s = s.strip()
    if s == "":
        return None
    try:
        return float(s)
    except ValueError:
        return None


def parse_int(s, default=0):
    try:
        return int(float(s))
    except (TypeError, ValueError):
        return default


def read_csv(path, columns, named_by=""):
    """Rows of a CSV file as dicts of `columns`, each of which the header must have (named_by:
    where the error says they are named)."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise InputError("%s is empty" % path)
            header = [h.strip() for h in header]
            missing = [c for c in columns if c not in header]
            if missing:
                raise InputError("%s lacks column(s) %s%s" % (path, ",".join(missing), named_by))
            idx = [header.index(c) for c in columns]
            rows = []
            for rec in reader:
                if not rec or all(not x.strip() for x in rec):
                    continue
                rec = rec + [""] * (len(header) - len(rec))
                rows.append({c: rec[i].strip() for c, i in zip(columns, idx)})
            return rows
    except OSError as e:
        raise InputError("cannot read %s: %s" % (path, e.strerror or e))


def load_bench(d):
    path = os.path.join(d, "bench.json")
    if not os.path.isfile(path):
        raise InputError("%s not found (it names the summary.csv columns in \"metrics\")" % path)
    try:
        with open(path, encoding="utf-8") as f:
            b = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError("cannot parse %s: %s" % (path, e))
    if not isinstance(b, dict):
        raise InputError("%s is not a JSON object" % path)
    return b


def summary_columns(d, bench):
    """[(name, type)] of summary.csv, in column order, from bench.json's "metrics" entry:
    [{name, unit, type, label, description}]."""
    where = "%s: \"metrics\"" % os.path.join(d, "bench.json")
    ms = bench.get("metrics")
    if ms is None:
        raise InputError("%s: no \"metrics\" entry (the summary.csv columns), expected a list of "
                         "{name, unit, type, label, description}" % os.path.join(d, "bench.json"))
    if not isinstance(ms, list):
        raise InputError("%s: expected a list, got %s" % (where, type(ms).__name__))
    for i, m in enumerate(ms):
        if (not isinstance(m, dict) or not isinstance(m.get("name"), str)
                or m.get("type") not in COLUMN_TYPES or not isinstance(m.get("label"), str)):
            raise InputError("%s[%d]: expected {name, unit, type (%s), label, description}, got %s"
                             % (where, i, "|".join(COLUMN_TYPES), json.dumps(m)))
    names = [m["name"] for m in ms]
    missing = [c for c in IDENTITY_COLUMNS if c not in names]
    if missing:
        raise InputError("%s: expected an entry for each of %s (the columns that tell runs apart), "
                         "got none for %s" % (where, ", ".join(IDENTITY_COLUMNS), ", ".join(missing)))
    return [(m["name"], m["type"]) for m in ms]


def column_labels(bench):
    """column -> its short table header, from bench.json's "metrics"."""
    return {m["name"]: m["label"] for m in bench.get("metrics") or []}


def load_summary(d, bench):
    """(runs, the metric columns): every column bench.json's "metrics" names but the identity
    ones; numbers (None when empty) for int, real and bool, text for text."""
    path = os.path.join(d, "summary.csv")
    if not os.path.isfile(path):
        raise InputError("%s not found" % path)
    columns = summary_columns(d, bench)
    rows = read_csv(path, [c for c, _ in columns], " named in bench.json's \"metrics\"")
    metrics = [c for c, t in columns if t != "text" and c not in IDENTITY_COLUMNS]
    texts = [c for c, t in columns if t == "text" and c not in IDENTITY_COLUMNS]
    runs = []
    for r in rows:
        run = {"scenario": r["scenario"], "controller": r["controller"],
               "strategy": r["strategy"], "potentials": r["potentials"],
               "repeat": parse_int(r["repeat"]), "seed": r["seed"], "status": r["status"] or "?",
               "failed_plugin": r["failed_plugin"], "flags": ""}
        run.update({c: r[c] for c in texts})
        run.update({m: parse_float(r[m]) for m in metrics})
        runs.append(run)
    return runs, metrics


def load_timing(d):
    path = os.path.join(d, "timing.csv")
    if not os.path.isfile(path):
        return None
    out = []
    for r in read_csv(path, TIMING_COLUMNS):
        t = {"scenario": r["scenario"], "controller": r["controller"],
             "repeat": parse_int(r["repeat"])}
        for m in TIMING_COLUMNS[3:]:
            t[m] = parse_float(r[m])
        out.append(t)
    return out


def torque_limits(bench, warnings):
    lim = bench.get("torque_limits_Nm")
    if (isinstance(lim, list) and len(lim) == 6
            and all(isinstance(x, (int, float)) and x > 0 for x in lim)):
        return [float(x) for x in lim]
    warnings.append("bench.json has no valid torque_limits_Nm: using the PUMA 560 defaults %s"
                    % list(DEFAULT_TORQUE_LIMITS_NM))
    return list(DEFAULT_TORQUE_LIMITS_NM)


def ordered(from_bench, found):
    seen, out = set(), []
    for n in from_bench:
        if n not in seen:
            seen.add(n)
            out.append(n)
    out += sorted(n for n in set(found) if n not in seen)
    return out
