"""Martin & Moyce (1952) from Python: the collapse of a water column 2a high
on a dry bed, the surge front Z = front/a against T = t sqrt(2 g / a),
plotted with the measurements (matplotlib) and written as CSV.
usage: PYTHONPATH=build/release/python /usr/bin/python3 examples/python/martin_moyce.py
       [--dx M] [--end-time S] [--out DIR]"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import mps  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--dx", type=float, default=0.05715 / 20, help="particle spacing l0 [m]")
ap.add_argument("--end-time", type=float, default=0.3, help="simulated time [s]")
ap.add_argument("--out", default="out/martin_moyce_python", help="output folder")
ap.add_argument("--scheme", default="wc-mps", choices=mps.schemes, help="pressure scheme")
args = ap.parse_args()

a, g = 0.05715, 9.81  # column width [m], gravity [m/s^2]
dam = mps.DamBreak(tank_length=8 * a, tank_height=3 * a, column_length=a, column_height=2 * a)
p = mps.Parameters(args.scheme)
p.spacing = args.dx
sim = mps.Solver(dam, p)
rows = []
sim.every(0.002, lambda s: rows.append((s.time, mps.surge_front(s))))
sim.run_until(args.end_time)  # Ctrl-C stops it cleanly (KeyboardInterrupt)
os.makedirs(args.out, exist_ok=True)
with open(os.path.join(args.out, "front.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["t_s", "front_m", "T", "Z"])
    for t, x in rows:
        w.writerow([t, x, t * math.sqrt(2 * g / a), x / a])

data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "validation",
                    "martin_moyce_1952_n2_2_front.csv")
with open(data) as f:
    ref = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot([t * math.sqrt(2 * g / a) for t, _ in rows], [x / a for _, x in rows], label="mps (Python, %s), l0 = %.4g m" % (args.scheme, args.dx))
ax.plot([float(r["T"]) for r in ref], [float(r["Z"]) for r in ref], "ko", label="Martin & Moyce (1952)")
ax.set_xlabel("T = t sqrt(2 g / a)")
ax.set_ylabel("Z = front / a")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(args.out, "front.png"), dpi=110)
print("%d steps, front at %.4f m after %.3f s; wrote %s/front.csv and front.png" % (sim.steps, rows[-1][1], sim.time,
                                                                                   args.out))
