"""The report of an `opspace bench` folder (report.md, figures/) and of an `opspace sweep` folder.

Modules: inputs (summary.csv with its columns from bench.json's "metrics", timing.csv,
bench.json), traces, conditions (what each run's config compensates), cells (repeats of one
scenario x controller, the collected inputs), claims and goal (the criteria), claims_text,
figures and overview (the PNGs), markdown (report.md and stdout), sweep (the sweep report),
stats and text (the t interval, one float format, Markdown tables).
Entry points: scripts/report.py (python3 -m opspace_report) and scripts/sweep_report.py.
"""
