#!/usr/bin/python3
"""The physical camera in a vedo viewer.

    /usr/bin/python3 vedo_physical_camera.py            # vedo's own keys off (as advised)
    /usr/bin/python3 vedo_physical_camera.py --vedo-keys  # vedo's keys on beside PhysCam's

vedo binds keys of its own on the interactor (w wireframe, space and q
quit, a changes the interactor style, F1 exits Python). PhysCam's style
takes its own keys first, so they reach only the camera; vedo's other keys
still work. To have the camera's keys alone, turn vedo's off before the
Plotter is made:

    vedo.settings.enable_default_keyboard_callbacks = False

What the window does is printed: its pose when it opens and each time the
camera comes to rest, and how the mesh is drawn when it closes (Escape).
"""
import sys

import vedo
from vtkmodules.vtkCommonCore import vtkCommand

from physcam import vtkInteractorStylePhysicalCamera


def say(what, camera):
    p, f, u = camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp()
    print("vedo-physcam: %s: position %r %r %r focal %r %r %r up %r %r %r"
          % (what, *p, *f, *u), flush=True)


def main(argv):
    vedo.settings.enable_default_keyboard_callbacks = "--vedo-keys" in argv
    plotter = vedo.Plotter(size=(480, 300), title="PhysCam in vedo")
    mesh = vedo.Sphere(r=1.0, res=48).c("orange")
    plotter.show(mesh, interactive=False)

    style = vtkInteractorStylePhysicalCamera()  # PhysCam
    style.SetDefaultRenderer(plotter.renderer)  # PhysCam
    plotter.interactor.SetInteractorStyle(style)  # PhysCam
    style.GetParameters().ApplyPreset("velocity")

    camera = plotter.renderer.GetActiveCamera()
    style.AddObserver(vtkCommand.EndInteractionEvent, lambda caller, event: say("at rest", camera))
    say("window open", camera)
    plotter.interactive()
    drawn = "wireframe" if mesh.GetProperty().GetRepresentation() == 1 else "surface"
    kind = plotter.interactor.GetInteractorStyle().GetClassName()
    print("vedo-physcam: closed, the mesh drawn as %s, style %s" % (drawn, kind), flush=True)
    plotter.close()


if __name__ == "__main__":
    main(sys.argv[1:])
