"""Martin & Moyce (1952) dam break. Two modes:
  quick OUT_DIR             a coarse, short run: fluid conserved, front moving
                            downstream monotonically, column height falling.
  validate OUT_DIR N2 MAXZ  errors of Z (mean absolute relative, over the
                            table's T range) and of H (over tau in [0.5, 3])
                            against the tables; Z error must stay below MAXZ."""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsval  # noqa: E402

mode, out = sys.argv[1], sys.argv[2]
run = json.load(open(os.path.join(out, "run.json")))
p = mpsval.read_csv(os.path.join(out, "probes.csv"))
assert run["status"] == "completed", run["status"]
assert run["fluid_particles_conserved"], "fluid particle count changed"
if mode == "quick":
    front = p["front_m"]
    # Monotone to within one particle spacing: the front is a particle position.
    l0 = run["parameters"]["case"]["spacing_m"]
    drops = np.diff(front)
    assert drops.min() > -l0, "front moved upstream by %g m" % -drops.min()
    assert front[-1] > front[0] + 5 * l0, (front[0], front[-1])
    assert p["column_height_m"][-1] < 0.9 * p["column_height_m"][0]
    print("quick ok: front %.4f -> %.4f m, height %.4f -> %.4f m" %
          (front[0], front[-1], p["column_height_m"][0], p["column_height_m"][-1]))
else:
    n2, max_z = int(sys.argv[3]), float(sys.argv[4])
    ez, eh = mpsval.martin_moyce_errors(p, n2)
    print("Martin & Moyce n2=%d, l0=%g m: Z error %.4f, H error %.4f, %d particles, %d steps, %.1f s wall" %
          (n2, run["parameters"]["case"]["spacing_m"], ez, eh, run["particles"]["total"], run["steps"], run["wall_time_s"]))
    assert ez < max_z, "Z error %.4f above the bound %.4f" % (ez, max_z)
