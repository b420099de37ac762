"""pvpython with the PhysCamParaView plugin (run by pvpython, not pytest): the
plugin loads; its physical camera flies a render view's camera over a
wavelet source; the pose is the library's for the same inputs, bit for bit
(the library's flight runs in /usr/bin/python3 with Debian's VTK); bad input
is refused with the library's errors and nothing crashes."""
import os
import subprocess
import sys

from paraview.simple import GetActiveView, LoadPlugin, Render, Show, Wavelet

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from flight import fly  # noqa: E402

plugin = os.environ["PHYSCAM_PARAVIEW_PLUGIN"]
LoadPlugin(plugin, remote=False, ns=globals())
from physcam_paraview import vtkInteractorStylePhysicalCamera, vtkPhysicalCameraParameters  # noqa: E402

# The plugin's module is ParaView's VTK's (9.2), not Debian's (9.1).
from vtkmodules.vtkCommonCore import vtkVersion  # noqa: E402
assert vtkVersion.GetVTKMajorVersion() == 9 and vtkVersion.GetVTKMinorVersion() == 2, \
    vtkVersion.GetVTKVersion()

source = Wavelet()
Show(source)
view = GetActiveView()
Render()
pose = fly(vtkInteractorStylePhysicalCamera, view.GetRenderer())
Render()
# The view's own camera is the one that flew.
camera = view.GetActiveCamera()
assert tuple(camera.GetPosition()) == pose[0:3], (camera.GetPosition(), pose)

library = subprocess.run(
    ["/usr/bin/python3", os.path.join(HERE, "flight.py")],
    env=dict(os.environ, PYTHONPATH=os.environ["PHYSCAM_LIBRARY_PYTHONPATH"]),
    capture_output=True, text=True, check=True)
expected = [float.fromhex(v) for v in library.stdout.split()]
print("pvpython:", pose)
print("library: ", tuple(expected))
assert list(pose) == expected, "the same model gives the same pose, bit for bit"
assert abs(pose[2] - 30.0) > 1.0, "the camera flew"

# Refused, with the library's errors; the parameters unchanged.
parameters = vtkPhysicalCameraParameters()
mass = parameters.GetMass()
parameters.SetMass(float("nan"))
assert parameters.GetMass() == mass
assert not parameters.Load(os.path.join(HERE, "no-such-parameters.json"))
assert not parameters.ApplyPreset("warp")
print("PhysCamParaView in pvpython: the same flight as the library, bit for bit")
