"""pvpython with the PhysCamParaView plugin as `cmake --install` put it into
PHYSCAM_PARAVIEW_PREFIX (run by pvpython): the plugin in
lib/paraview-5.11/plugins/PhysCamParaView/, where ParaView looks for plugins,
loads from there; its Python package imports from the prefix on its own (it
finds the module's library by its run path, before any plugin is loaded),
and flies a camera."""
import os
import sys

prefix = os.environ["PHYSCAM_PARAVIEW_PREFIX"]
sys.path.insert(0, os.path.join(prefix, "lib", "python3", "dist-packages"))
from physcam_paraview import vtkInteractorStylePhysicalCamera  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkRenderer  # noqa: E402

style = vtkInteractorStylePhysicalCamera()
renderer = vtkRenderer()
style.SetDefaultRenderer(renderer)
style.GetParameters().SetCharacteristicLength(10.0)
assert style.Advance(0.0)
before = renderer.GetActiveCamera().GetPosition()
style.SetDrivingForce(0.0, 0.0, -1.0)
assert style.Advance(1.0)
assert renderer.GetActiveCamera().GetPosition() != before, "the camera flew"

from paraview.simple import LoadPlugin  # noqa: E402
plugin = os.path.join(prefix, "lib", "paraview-5.11", "plugins", "PhysCamParaView", "PhysCamParaView.so")
assert os.path.isfile(plugin), plugin
LoadPlugin(plugin, remote=False, ns=globals())
assert "PhysicalCameraField" in globals() and "PhysicalCameraVolumeField" in globals()
print("PhysCamParaView installed in", prefix)
