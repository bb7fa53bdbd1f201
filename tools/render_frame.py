"""Renders one frame of an mps run in ParaView, particles coloured by
pressure, to a PNG. Run it with ParaView's own Python (Debian: paraview,
python3-paraview; Debian's build needs an X display, so on a server prefix
xvfb-run -a):
  pvbatch tools/render_frame.py OUT/frames.pvd frame.png [TIME_S]
TIME_S picks the frame (default: the last); the image is 1600 x 800 pixels."""
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, PVDReader, ResetCamera,  # noqa: F401
                             SaveScreenshot, Show)

pvd, png = sys.argv[1], sys.argv[2]
reader = PVDReader(FileName=pvd)
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
t = float(sys.argv[3]) if len(sys.argv) > 3 else times[-1]
t = min(times, key=lambda s: abs(s - t))
view = CreateView("RenderView")
view.ViewSize = [1600, 800]
view.ViewTime = t
view.OrientationAxesVisibility = 0
view.InteractionMode = "2D"
display = Show(reader, view)
display.SetRepresentationType("Points")
display.PointSize = 3
ColorBy(display, ("POINTS", "pressure_Pa"))
display.RescaleTransferFunctionToDataRange(True, False)
display.SetScalarBarVisibility(view, True)
GetColorTransferFunction("pressure_Pa").ApplyPreset("Viridis (matplotlib)", True)
ResetCamera(view)
SaveScreenshot(png, view, ImageResolution=[1600, 800])
print("wrote %s (t = %g s)" % (png, t))
