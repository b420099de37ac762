#!/usr/bin/python3
"""Put the physical camera into an existing VTK application.

    /usr/bin/python3 physical_camera.py              # a window: W/A/S/D, arrows, H for help
    /usr/bin/python3 physical_camera.py out.png      # no window: push, coast, write a PNG

The application below is an ordinary VTK pipeline; the three lines marked
PhysCam are all it takes to fly it with the physical camera.
"""
import os
import shutil
import sys

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderWindow,
    vtkRenderWindowInteractor,
    vtkRenderer,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkInteractionStyle  # noqa: F401  (default interactor styles)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text of the help overlay)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the render window)

from physcam import vtkInteractorStylePhysicalCamera


def build_scene():
    """An existing application's scene: a few spheres on a row."""
    renderer = vtkRenderer()
    for i in range(5):
        sphere = vtkSphereSource()
        sphere.SetCenter(0.0, 0.0, -3.0 * i)
        sphere.SetThetaResolution(32)
        sphere.SetPhiResolution(32)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(sphere.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.9 - 0.15 * i, 0.4, 0.2 + 0.15 * i)
        renderer.AddActor(actor)
    renderer.GetActiveCamera().SetPosition(0.0, 1.0, 8.0)
    renderer.GetActiveCamera().SetFocalPoint(0.0, 0.0, -6.0)
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetSize(640, 480)
    window.SetWindowName("PhysCam: the physical camera in a VTK application")
    window.AddRenderer(renderer)
    return renderer, window


def ensure_display(argv):
    """Debian's VTK renders through X only, also off screen: without a display,
    run again under a virtual one (xvfb-run), or say so and stop."""
    if os.environ.get("DISPLAY"):
        return
    xvfb = shutil.which("xvfb-run")
    if xvfb and not os.environ.get("PHYSCAM_UNDER_XVFB"):
        os.environ["PHYSCAM_UNDER_XVFB"] = "1"
        os.execv(xvfb, [xvfb, "-a", sys.executable] + argv)
    sys.exit("physical_camera.py: rendering needs an X display, also off screen; without a "
             "screen run it under a virtual one: xvfb-run -a /usr/bin/python3 "
             "physical_camera.py OUT.png (Debian: apt-get install xvfb)")


def main(argv):
    ensure_display(argv)
    renderer, window = build_scene()

    style = vtkInteractorStylePhysicalCamera()  # PhysCam
    style.SetDefaultRenderer(renderer)  # PhysCam
    style.GetParameters().ApplyPreset("explore")  # PhysCam: pick a metaphor

    if len(argv) > 1 or not os.environ.get("DISPLAY"):
        # No window: push forward for 1 s, let go, coast 2 s, save the view.
        output = argv[1] if len(argv) > 1 else "physical_camera.png"
        window.SetOffScreenRendering(1)
        style.Advance(0.0)
        push = style.GetParameters().GetMaximumForce()
        style.SetDrivingForce(0.0, 0.0, -push)
        style.Advance(1.0)
        style.SetDrivingForce(0.0, 0.0, 0.0)
        style.Advance(2.0)
        window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        writer = vtkPNGWriter()
        writer.SetFileName(output)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        print("camera at %.3f %.3f %.3f, view written to %s"
              % (*renderer.GetActiveCamera().GetPosition(), output))
        return 0

    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.SetInteractorStyle(style)  # the style drives the camera from here on
    style.SetHelpVisible(True)
    interactor.Initialize()
    window.Render()
    interactor.Start()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
