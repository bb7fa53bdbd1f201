"""Particles coloured by pressure at chosen times, one PNG (matplotlib).
usage: /usr/bin/python3 tools/snapshots.py OUT/frames.pvd snapshots.png --times 0.4 0.8 1.2 [--pmax PA]
Fluid particles are coloured by pressure [Pa]; wall and dummy particles grey."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frames  # noqa: E402


def snapshots(pvd, png, times, pmax=None, title=""):
    chosen = [frames.nearest(pvd, t) for t in times]
    data = [frames.read(f) for _, f in chosen]
    if pmax is None:
        pmax = max(float(np.percentile(p[k == 0], 99)) if (k == 0).any() else 1.0 for _, p, k in data) or 1.0
    cols = min(3, len(times))
    rows = (len(times) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 2.6 * rows), squeeze=False)
    l0 = frames.spacing(pvd)
    for ax, (t, _), (x, p, k) in zip(axes.flat, chosen, data):
        solid = k != 0
        ax.set_aspect("equal")
        ax.set_xlim(x[:, 0].min(), x[:, 0].max())
        area = frames.marker_area(ax, fig, l0, x[:, 0].max() - x[:, 0].min())
        ax.scatter(x[solid, 0], x[solid, 1], s=area, c="0.8", linewidths=0)
        sc = ax.scatter(x[~solid, 0], x[~solid, 1], s=area, c=p[~solid], cmap="viridis", vmin=0, vmax=pmax,
                        linewidths=0)
        ax.set_title("t = %.3f s" % t, fontsize=9)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    for ax in list(axes.flat)[len(times):]:
        ax.axis("off")
    fig.colorbar(sc, ax=axes, shrink=0.8, label="pressure [Pa]")
    if title:
        fig.suptitle(title)
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return [t for t, _ in chosen]


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pvd")
    ap.add_argument("png")
    ap.add_argument("--times", type=float, nargs="+", required=True, help="[s]")
    ap.add_argument("--pmax", type=float, default=None, help="top of the colour scale [Pa]")
    a = ap.parse_args()
    got = snapshots(a.pvd, a.png, a.times, a.pmax)
    print("wrote %s (frames at t = %s s)" % (a.png, ", ".join("%.3f" % t for t in got)))
