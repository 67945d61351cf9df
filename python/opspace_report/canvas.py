"""Matplotlib set up for reproducible PNGs (Agg, fixed rc, no varying metadata)."""

import math
import os


def setup_matplotlib():
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcdefaults()
    matplotlib.rcParams.update({"font.size": 9, "axes.grid": True, "grid.alpha": 0.3,
                                "savefig.dpi": 100, "path.simplify": True,
                                "agg.path.chunksize": 10000})
    import matplotlib.pyplot as plt
    return plt


def savefig(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, format="png", metadata={"Software": None})
    os.replace(tmp, path)


def finish(plt, fig, title, path):
    """Titles, writes and closes fig; returns the file's name."""
    fig.suptitle(title, fontsize=10)
    savefig(fig, path)
    plt.close(fig)
    return os.path.basename(path)


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def power_of_ten_label(v, _pos=None):
    """"10³", "10⁻²": a log axis's major tick label in plain text (matplotlib's own is mathtext,
    whose parser took about a tenth of each figure's time); "" between powers."""
    if not v > 0:
        return ""
    k = round(math.log10(v))
    return "10" + str(k).translate(_SUPERSCRIPT) if math.isclose(v, 10.0 ** k) else ""


def set_log_y(ax):
    """A log y axis (values <= 0 clipped to its bottom) whose major labels are plain text
    (power_of_ten_label), with unlabelled minor ticks at 2 and 5 of each decade (matplotlib's
    2..9, each a tick object to make and draw, took a third of the overview's time)."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
    ax.set_yscale("log", nonpositive="clip")
    ax.yaxis.set_major_formatter(FuncFormatter(power_of_ten_label))
    ax.yaxis.set_minor_locator(LogLocator(base=10.0, subs=(2.0, 5.0)))
    ax.yaxis.set_minor_formatter(NullFormatter())
