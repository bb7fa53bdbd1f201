"""Reads an example's VTU frames and PVD series back with meshio (a real VTK
reader, not ours) and checks them against run.json: point count, fields, times.
usage: check_vtu.py OUT_DIR"""
import json
import os
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np

out = sys.argv[1]
run = json.load(open(os.path.join(out, "run.json")))
total = run["particles"]["total"]
series = ET.parse(os.path.join(out, "frames.pvd")).getroot()
frames = series.findall("./Collection/DataSet")
assert len(frames) == run["vtu_frames"] >= 2, (len(frames), run["vtu_frames"])
times = [float(f.get("timestep")) for f in frames]
assert times == sorted(times) and times[0] == 0.0, times
for f in frames:
    m = meshio.read(os.path.join(out, f.get("file")))
    assert m.points.shape == (total, 3), m.points.shape
    kind = m.point_data["kind"].ravel()
    assert (kind == 0).sum() == run["particles"]["fluid"]
    assert (kind == 1).sum() == run["particles"]["wall"]
    p = m.point_data["pressure_Pa"].ravel()
    assert np.all(np.isfinite(p)) and p.min() >= 0.0
    assert m.point_data["velocity_m_s"].shape == (total, 3)
    ids = np.sort(m.point_data["id"].ravel())
    assert np.array_equal(ids, np.arange(total)), "ids are not a permutation of 0..N-1"
# The last frame of a hydrostatic run has a positive pressure at the bed.
bed = (kind == 0) & (m.points[:, 1] < run["parameters"]["case"]["spacing_m"])
assert p[bed].mean() > 0.5 * 1000 * 9.81 * run["case_parameters"]["depth_m"], p[bed].mean()
leftovers = [n for n in os.listdir(out) if n.endswith(".part")]
assert not leftovers, leftovers
print("vtu ok: %d frames of %d points" % (len(frames), total))
