"""A VTK application flown with the physical camera whose frames can be made
slow: each render waits DELAY seconds first (as a volume renders at 2-6 fps
in software; the machines here render the shipped volume at 24-40 fps, so
the test makes the slowness itself). It prints its pose when the window
opens and each time the camera comes to rest, and closes on Escape.

    /usr/bin/python3 slow_frames_app.py DELAY
"""
import sys
import time

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderWindow,
    vtkRenderWindowInteractor,
    vtkRenderer,
)
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingFreeType  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from physcam import vtkInteractorStylePhysicalCamera


def say(what, camera):
    p, f, u = camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp()
    print("slow-frames: %s: position %r %r %r focal %r %r %r up %r %r %r"
          % (what, *p, *f, *u), flush=True)


def main():
    delay = float(sys.argv[1])
    renderer = vtkRenderer()
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(48)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    renderer.GetActiveCamera().SetPosition(0.0, 0.0, 5.0)
    window = vtkRenderWindow()
    window.SetSize(320, 240)
    window.SetWindowName("PhysCam slow frames")
    window.AddRenderer(renderer)
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    style = vtkInteractorStylePhysicalCamera()
    style.SetDefaultRenderer(renderer)
    style.GetParameters().ApplyPreset("velocity")
    interactor.SetInteractorStyle(style)
    frames = []

    def slow(caller, event):
        frames.append(time.monotonic())
        time.sleep(delay)

    window.AddObserver(vtkCommand.StartEvent, slow)
    style.AddObserver(vtkCommand.EndInteractionEvent,
                      lambda caller, event: say("at rest", renderer.GetActiveCamera()))
    interactor.Initialize()
    window.Render()
    say("window open", renderer.GetActiveCamera())
    interactor.Start()
    gaps = [b - a for a, b in zip(frames, frames[1:]) if b - a < 2.0]
    print("slow-frames: closed, %d frames, %.1f fps while moving"
          % (len(frames), len(gaps) / sum(gaps) if gaps else 0.0), flush=True)


if __name__ == "__main__":
    main()
