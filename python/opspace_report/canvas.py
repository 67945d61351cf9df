"""Matplotlib set up for reproducible PNGs (Agg, fixed rc, no varying metadata)."""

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
