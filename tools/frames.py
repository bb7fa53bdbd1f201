"""Reading an mps frame series (frames.pvd + frames_NNNNNN.vtu) from Python
with meshio: the frame times and, per frame, positions [m], pressure [Pa] and
particle kind (0 fluid, 1 wall, 2 dummy)."""
import os
import xml.etree.ElementTree as ET

import meshio


def series(pvd):
    """[(time_s, vtu_path)] in the order the .pvd lists them."""
    root = ET.parse(pvd).getroot()
    folder = os.path.dirname(os.path.abspath(pvd))
    return [(float(d.get("timestep")), os.path.join(folder, d.get("file")))
            for d in root.findall("./Collection/DataSet")]


def nearest(pvd, t):
    """The (time, path) of the frame closest to t [s]."""
    return min(series(pvd), key=lambda f: abs(f[0] - t))


def read(vtu):
    """(points (N, 3) [m], pressure (N,) [Pa], kind (N,)) of one frame."""
    m = meshio.read(vtu)
    return m.points, m.point_data["pressure_Pa"].reshape(-1), m.point_data["kind"].reshape(-1)


def spacing(pvd):
    """l0 [m] from the run.json beside the .pvd (None if there is none)."""
    path = os.path.join(os.path.dirname(os.path.abspath(pvd)), "run.json")
    if not os.path.exists(path):
        return None
    import json
    return json.load(open(path))["parameters"]["case"]["spacing_m"]


def marker_area(ax, fig, l0, xrange):
    """Scatter marker area [pt^2] that draws a particle about l0 wide."""
    if not l0:
        return 1.0
    width_in = ax.get_position().width * fig.get_figwidth()
    return max(0.2, (0.9 * l0 / xrange * width_in * 72) ** 2)
