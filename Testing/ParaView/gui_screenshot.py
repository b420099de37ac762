"""Documentation/PARAVIEW.md's screenshot of the plugin in ParaView's GUI (run under Xvfb with
the same environment as test_gui.py): the wavelet's contours, the view flown
into them with W held, the PhysCam toolbar showing the preset and the device.

  xvfb-run -a -s "-screen 0 1400x900x24" /usr/bin/python3 Testing/ParaView/gui_screenshot.py OUT.png
"""
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_gui import ParaView, focused_view, home_without_welcome, screenshot  # noqa: E402
from xwindow import find_window, xdotool  # noqa: E402

SCENE = """
import os
from paraview.simple import (ColorBy, Contour, GetActiveViewOrCreate, GetDisplayProperties,
                             Render, ResetCamera, Show, Wavelet)
wavelet = Wavelet()
contours = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[120.0, 180.0, 240.0],
                   ComputeScalars=1)
view = GetActiveViewOrCreate("RenderView")
display = Show(contours, view)
ColorBy(display, ("POINTS", "RTData"))
display.Opacity = 0.6
ResetCamera()
Render()
with open(os.environ["PHYSCAM_SCENE_READY"], "w") as ready:
    ready.write("ready")
"""

folder = tempfile.mkdtemp()
paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")), SCENE)
try:
    paraview.wait_for("started enabled 1")
    window = find_window("ParaView 5", visible=True)
    xdotool("windowsize", "--sync", window, "1400", "900")
    # Laid out again: the view reports its new place.
    paraview.wait_for("view", where=lambda line: "hidden" not in line and int(line.split()[4]) > 600)
    focused_view(paraview)
    paraview.wait_for_quiet()
    paraview.skip()
    xdotool("keydown", "w")
    paraview.wait_for("moving")
    time.sleep(3.5)  # the input itself: the key held
    xdotool("keyup", "w")
    paraview.wait_for("rest", timeout=120.0)
    screenshot(sys.argv[1])
finally:
    paraview.close()
