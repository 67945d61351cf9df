"""Report for a benchmark folder written by `opspace bench`.

Usage: python3 scripts/report.py DIR [--second-engine DIR2] [--start-on-input]
       (or python3 -m opspace_report)

Reads DIR/summary.csv (its columns as DIR/bench.json's "metrics" lists them), DIR/timing.csv,
DIR/bench.json, DIR/runs/<scenario>/<controller>/<repeat>/trace.csv and config.yaml; with
--second-engine, DIR2's summary.csv and bench.json too (the same bench file run in another plant
engine: its claim verdicts beside DIR's, differences flagged); writes DIR/report.md and
DIR/figures/*.png, and prints a compact table and the claim verdicts to stdout. The claims
(labels, scenarios, twins, metrics, floors, factors, controllers) come from the bench file's
`claims:` block via bench.json; their criteria are in claims.py. The output depends only on the
inputs: scenarios and controllers are taken in bench.json order (extras found only in
summary.csv follow, sorted), floats have a fixed format, figures use the Agg backend and carry
no varying metadata.

With --start-on-input (what `opspace bench` passes), it loads its libraries first and then
waits for a line "go" on stdin before it reads DIR: the bench starts it as its runs end, so that
the libraries load while it writes the tables. End of input without "go" ends it, writing
nothing.

Exit codes: 0 written (or not asked to), 2 unusable input (one line on stderr).
"""

import os
import sys

from . import claims_text
from .cells import collect
from .canvas import setup_matplotlib
from .figures import make_figures
from .inputs import InputError
from .markdown import TABLE_COLUMNS, report_text, stdout_text


def second_engine(x, d2):
    """The claims of bench folder d2 (another engine) beside x's, in x["engine_md"]."""
    x2 = collect(d2)
    if x2["bench"].get("file") != x["bench"].get("file"):
        x["warnings"].append("--second-engine %s is a bench of another file (%s)"
                             % (d2, x2["bench"].get("file")))
    x["engine_md"], x["engine_differ"] = claims_text.engine_comparison(
        x["results"], x["bench"].get("engine", "?"), x2["results"],
        x2["bench"].get("engine", "?"))


def build(d, d2=None):
    x = collect(d, TABLE_COLUMNS)
    if d2 is not None:
        second_engine(x, d2)
    make_figures(d, x)
    text = report_text(d, x)
    path = os.path.join(d, "report.md")
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)
    try:
        sys.stdout.write(stdout_text(x, path))
        sys.stdout.flush()
    except BrokenPipeError:   # e.g. piped into head
        pass
    return 0


def wait_for_go():
    """Loads what the figures need, then reads stdin's first line: whether it is "go". A Ctrl-C
    meanwhile (it reaches the bench's whole group; the bench stops too) ends it quietly."""
    try:
        setup_matplotlib()
        import numpy  # noqa: F401 (loaded now, used by the figures)
        return sys.stdin.readline().strip() == "go"
    except KeyboardInterrupt:
        sys.exit(130)


def main(argv):
    args = argv[1:]
    start_on_input = "--start-on-input" in args
    args = [a for a in args if a != "--start-on-input"]
    d2 = None
    if len(args) == 3 and args[1] == "--second-engine":
        d2 = args.pop()
        args.pop()
    if len(args) != 1 or args[0] in ("-h", "--help"):
        sys.stderr.write("usage: report.py DIR [--second-engine DIR2] [--start-on-input]\n")
        return 2
    d = args[0]
    for p in [d] + ([d2] if d2 is not None else []):
        if not os.path.isdir(p):
            sys.stderr.write("report.py: error: %s is not a directory\n" % p)
            return 2
    if start_on_input and not wait_for_go():
        return 0
    try:
        return build(d, d2)
    except InputError as e:
        sys.stderr.write("report.py: error: %s\n" % e)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
