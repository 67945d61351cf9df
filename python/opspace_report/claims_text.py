"""The claims in words: report.md's claims section, stdout's verdict lines, and the verdicts of
a second engine beside this bench's."""

from .criteria import NOT_EVALUATED
from .text import fmt, fmt_ci, md_table


def numbers_text(spec, row):
    """The numbers behind one verdict (claims table's last column)."""
    if row["verdict"] == NOT_EVALUATED:
        return "missing: " + ", ".join(row["missing"])
    kind_text = {"bound": bound_text, "goal": goal_text}.get(spec["kind"], twin_text)
    text = kind_text(spec, row)
    if row.get("seeds_differ"):
        text += " (WARNING: the run and its twin have different seeds in repeats %s: not paired)" \
                % row["seeds_differ"]
    return text


def bound_text(spec, row):
    return "; ".join(
        "%s: %d of %d counted repeats within (%d runs; worst %s) -> %s" % (
            p["scenario"], p["n_pass"], p["n"], p["of"],
            ", ".join("%s %s (max %s)" % (n, fmt(w), fmt(float(m["max"])))
                      for (n, w), m in zip(p["worst"].items(), spec["metrics"])),
            p["verdict"])
        for p in row["bound"])


def goal_text(_spec, row):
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
    return "; ".join(parts)


def twin_text(_spec, row):
    return "; ".join(
        "%s: run %s, twin %s, d %s over %d pairs%s -> %s" % (
            m["name"], fmt_ci(m["run"]), fmt_ci(m["twin"]), fmt_ci(m["d"]), m["n"],
            (", failed or missing: run repeats %s" % m["bad_run"] if m["bad_run"] else "")
            + (", twin repeats %s" % m["bad_twin"] if m["bad_twin"] else ""), m["verdict"])
        for m in row["metrics"])


def markdown(results):
    """The claims section: the table first, then per claim the paired differences."""
    rows = [[res["spec"]["id"], row["controller"], "**%s**" % row["verdict"],
             numbers_text(res["spec"], row)] for res in results for row in res["rows"]]
    L = [md_table(["claim", "controller", "verdict", "numbers (mean [95 % CI])"], rows), ""]
    for res in results:
        L += claim_section(res)
    return L


def claim_section(res):
    """One claim: what the bench file says of it, and the paired ranking of its controllers."""
    s = res["spec"]
    L = ["### %s" % s["id"], ""]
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


def engine_comparison(results, engine, other_results, other_engine):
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
