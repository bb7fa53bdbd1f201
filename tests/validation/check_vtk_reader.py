"""Opens an mps frame series with VTK's own XML reader (the one ParaView
uses; Debian python3-vtk9): every frame listed in the .pvd reads, with the
point count of run.json, the arrays with their units in the names, finite
pressure, and the .pvd times increasing at the frame interval.
usage: check_vtk_reader.py OUT_DIR FRAME_INTERVAL_S"""
import json
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

out, interval = sys.argv[1], float(sys.argv[2])
run = json.load(open(os.path.join(out, "run.json")))
sets = ET.parse(os.path.join(out, "frames.pvd")).getroot().findall("./Collection/DataSet")
times = np.array([float(d.get("timestep")) for d in sets])
assert len(sets) == run["vtu_frames"] >= 2, (len(sets), run["vtu_frames"])
assert (np.diff(times) > 0).all(), times
steps = np.diff(times)
assert np.all(steps >= interval * (1 - 1e-9)) and np.all(steps < interval + 2 * run["last_dt_s"]), steps
expected = {"velocity_m_s": 3, "pressure_Pa": 1, "number_density_ratio": 1, "kind": 1, "id": 1}
for d in sets:
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(os.path.join(out, d.get("file")))
    r.Update()
    grid = r.GetOutput()
    assert grid.GetNumberOfPoints() == run["particles"]["total"], grid.GetNumberOfPoints()
    pd = grid.GetPointData()
    names = {pd.GetArrayName(k): pd.GetArray(k).GetNumberOfComponents() for k in range(pd.GetNumberOfArrays())}
    assert names == expected, names
    p = vtk_to_numpy(pd.GetArray("pressure_Pa"))
    kind = vtk_to_numpy(pd.GetArray("kind"))
    assert np.isfinite(p).all() and (kind == 0).sum() == run["particles"]["fluid"]
print("VTK XML reader: %d frames of %d points, arrays %s, t = %s s" % (
    len(sets), run["particles"]["total"], sorted(expected), ", ".join("%g" % t for t in times)))
