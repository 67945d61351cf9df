"""The overview figure: per scenario and controller, bars of the means over repeats."""

import math
import os

from .canvas import finish, set_log_y

PANELS = (("rms_pos_err_mm", "rms position error (mm)"),
          ("rms_ori_err_deg", "rms orientation error (deg)"),
          ("peak_cmd_torque_ratio", "peak |tau_cmd| / tau_max (-)"),
          ("peak_torque_rate_Nm_s", "peak torque rate (N m/s)"),
          ("cycle_us_median", "median cycle time (us)"))


def overview_figure(plt, fig_dir, scenarios, cells, timing_cells, colors):
    """figures/overview.png; colors: controller -> colour, in controller order."""
    import numpy as np
    fig, axs = plt.subplots(3, 2, figsize=(13, 11))
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.08, top=0.95, hspace=0.38, wspace=0.2)
    axs = axs.ravel()
    for ax, (metric, ylab) in zip(axs, PANELS):
        allv = []
        for j, c in enumerate(colors):
            vals = [bar_value(metric, cells, timing_cells, s, c) for s in scenarios]
            allv += bars(ax, j, len(colors), vals, colors[c], c)
        pos = [v for v in allv if v > 0]
        if pos and max(pos) / min(pos) > 100:
            set_log_y(ax)
        if metric == "peak_cmd_torque_ratio":
            ax.axhline(1.0, color="k", ls="--", lw=1.0)
        ax.set_ylabel(ylab)
        ax.set_xticks(np.arange(len(scenarios)))
        ax.set_xticklabels(scenarios, rotation=20, ha="right")
        ax.grid(True, axis="y", alpha=0.3)
        ax.grid(False, axis="x")
    handles, labels = axs[0].get_legend_handles_labels()
    axs[5].axis("off")
    axs[5].legend(handles, labels, loc="center", title="controller", fontsize=9)
    return finish(plt, fig, "Overview: mean over repeats (error bars: 95 % t interval; cycle "
                  "time: median)", os.path.join(fig_dir, "overview.png"))


def bar_value(metric, cells, timing_cells, s, c):
    """(mean, 95 % half-width or None) of one bar; (None, None) without runs."""
    if metric == "cycle_us_median":
        return timing_cells.get((s, c), (None, None))
    cell = cells.get((s, c))
    v = cell.mean[metric] if cell and cell.n else None
    ci = cell.ci.get(metric) if cell and cell.n else None
    return v, (ci[2] - ci[0] if ci and ci[1] is not None else None)


def bars(ax, j, nc, vals, color, label):
    """The bars of controller j of nc over the scenarios, "n/a" where no value; returns the
    finite values drawn."""
    import numpy as np
    width = 0.8 / max(1, nc)
    xs = np.arange(len(vals)) - 0.4 + width * (j + 0.5)
    hv = [v if v is not None and math.isfinite(v) else np.nan for v, _ in vals]
    he = [e if e is not None and math.isfinite(e) else np.nan for _, e in vals]
    ax.bar(xs, hv, width, color=color, label=label,
           yerr=he if any(e > 0 for e in he) else None, capsize=2, error_kw={"lw": 0.8})
    for xi, v in zip(xs, hv):
        if np.isnan(v):
            ax.text(xi, 0.0, "n/a", rotation=90, ha="center", va="bottom", fontsize=6,
                    transform=ax.get_xaxis_transform())
    return [v for v in hv if not np.isnan(v)]
