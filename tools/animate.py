"""An animation of a run's frames, particles coloured by pressure (matplotlib;
GIF through Pillow, or MP4 through ffmpeg when the name ends in .mp4).
usage: /usr/bin/python3 tools/animate.py OUT/frames.pvd movie.gif [--fps 10] [--pmax PA]"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.animation as animation  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frames  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("pvd")
ap.add_argument("movie")
ap.add_argument("--fps", type=int, default=10)
ap.add_argument("--pmax", type=float, default=None, help="top of the colour scale [Pa]")
a = ap.parse_args()

series = frames.series(a.pvd)
if not series:
    sys.exit("no frames listed in %s (run with --vtu-every)" % a.pvd)
x0, p0, k0 = frames.read(series[0][1])
pmax = a.pmax or max(1.0, float(np.percentile(frames.read(series[len(series) // 2][1])[1], 99)))
fig, ax = plt.subplots(figsize=(8, 4))
lo, hi = x0[:, :2].min(axis=0), x0[:, :2].max(axis=0)
ax.set_xlim(lo[0], hi[0])
ax.set_ylim(lo[1], hi[1] + 0.2 * (hi[1] - lo[1]))
ax.set_aspect("equal")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
area = frames.marker_area(ax, fig, frames.spacing(a.pvd), hi[0] - lo[0])
sc = ax.scatter(x0[:, 0], x0[:, 1], s=area, c=p0, cmap="viridis", vmin=0, vmax=pmax, linewidths=0)
fig.colorbar(sc, ax=ax, label="pressure [Pa]")
title = ax.set_title("")


def update(k):
    t, f = series[k]
    x, p, kind = frames.read(f)
    sc.set_offsets(x[:, :2])
    sc.set_array(np.where(kind == 0, p, np.nan))
    title.set_text("t = %.3f s" % t)
    return sc, title


anim = animation.FuncAnimation(fig, update, frames=len(series), blit=False)
writer = animation.FFMpegWriter(fps=a.fps) if a.movie.endswith(".mp4") else animation.PillowWriter(fps=a.fps)
anim.save(a.movie, writer=writer)
print("wrote %s: %d frames, t = %.3f to %.3f s" % (a.movie, len(series), series[0][0], series[-1][0]))
