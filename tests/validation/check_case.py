"""Quick physical checks of a coarse, short dam-break run (default test run).
usage: check_case.py MODE OUT_DIR
  front   fluid conserved; the front moves downstream monotonically (to within
          one spacing, the front being a particle position) and advances
  zhou    fluid conserved; the surge reaches H2 (x = 2.228 m) before H1
          (x = 2.725 m); P1 is zero before the surge reaches the wall and
          positive after
  kleefsman  fluid conserved; H4 (in the reservoir) falls by more than two
          spacings; P1 (box face) is zero before the surge can reach the box
          and positive at the end
  columns the probe columns are exactly the list given after OUT_DIR"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsval  # noqa: E402

mode, out = sys.argv[1], sys.argv[2]
run = json.load(open(os.path.join(out, "run.json")))
assert run["status"] == "completed", run["status"]
assert run["fluid_particles_conserved"], "fluid particle count changed"
p = mpsval.read_csv(os.path.join(out, "probes.csv"))
l0 = run["parameters"]["case"]["spacing_m"]
if mode == "front":
    f = p["front_m"]
    assert np.diff(f).min() > -l0, "front moved upstream by %g m" % -np.diff(f).min()
    assert f[-1] > f[0] + 5 * l0, (f[0], f[-1])
    print("front ok: %.3f -> %.3f m" % (f[0], f[-1]))
elif mode == "zhou":
    t = p["t_s"]
    wet = 2 * l0
    t_h2 = t[np.argmax(p["H2_m"] > wet)]
    t_h1 = t[np.argmax(p["H1_m"] > wet)]
    assert (p["H2_m"] > wet).any() and (p["H1_m"] > wet).any(), "gauges never wetted"
    assert t_h2 < t_h1, "H1 wetted at %.3f s, before H2 at %.3f s" % (t_h1, t_h2)
    arrival = 2.02 / (2 * np.sqrt(9.81 * 0.6))  # Ritter front speed 2 sqrt(g H) over the 2.02 m reach
    before = t < 0.8 * arrival
    assert np.abs(p["P1_Pa"][before]).max() == 0.0, "P1 nonzero before the surge: %g Pa" % np.abs(p["P1_Pa"][before]).max()
    assert p["P1_Pa"][t > 1.5 * arrival].mean() > 0, "P1 not positive after impact"
    print("zhou ok: H2 wet at %.3f s, H1 at %.3f s, P1 onset %.3f s" % (t_h2, t_h1, t[np.argmax(p["P1_Pa"] > 0)]))
elif mode == "kleefsman":
    t = p["t_s"]
    assert p["H4_m"][-1] < p["H4_m"][0] - 2 * l0, "H4 did not fall: %.3f -> %.3f m" % (p["H4_m"][0], p["H4_m"][-1])
    # Ritter's front speed 2 sqrt(g H) over the 1.17 m from the column to the box.
    arrival = 1.17 / (2 * np.sqrt(9.81 * 0.55))
    before = t < 0.8 * arrival
    assert np.abs(p["P1_Pa"][before]).max() == 0.0, "P1 nonzero before the surge: %g Pa" % np.abs(p["P1_Pa"][before]).max()
    assert p["P1_Pa"][t > t[-1] - 0.05].mean() > 0, "P1 not positive at the end"
    print("kleefsman ok: H4 %.3f -> %.3f m, P1 onset %.3f s" % (p["H4_m"][0], p["H4_m"][-1], t[np.argmax(p["P1_Pa"] > 0)]))
elif mode == "columns":
    header = open(os.path.join(out, "probes.csv")).readline().strip().split(",")
    assert header == sys.argv[3:], header
    print("columns ok:", header)
