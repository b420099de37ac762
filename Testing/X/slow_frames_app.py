"""A VTK application flown with the physical camera whose frames can be made
slow: each render waits DELAY seconds first (as a volume renders at 2-6 fps
in software; the machines here render the shipped volume at 24-40 fps, so
the test makes the slowness itself). It prints its pose when the window
opens and each time the camera comes to rest, and closes on Escape.

    /usr/bin/python3 slow_frames_app.py DELAY [STALL] [--serial PORT]

With STALL, the application stalls for STALL seconds just after the window
opens (it prints "stalling" first: input given then waits in X's queue), and
its observer of the start of motion works for 20 ms (as an application that
switches to a lighter rendering when motion starts), so that the interactor
looks at its timers while queued input is still being handed out.

With --serial, a Spaceball or Magellan on PORT drives the camera too (the
application prints "device: NAME" when it is found).
"""
import sys
import time

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_INT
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

from physcam import vtkInteractorStylePhysicalCamera, vtkSpaceballDevice


def say(what, camera):
    p, f, u = camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp()
    print("slow-frames: %s: position %r %r %r focal %r %r %r up %r %r %r"
          % (what, *p, *f, *u), flush=True)


def main():
    args = sys.argv[1:]
    port = None
    if "--serial" in args:
        at = args.index("--serial")
        port = args[at + 1]
        del args[at:at + 2]
    delay = float(args[0])
    stall = float(args[1]) if len(args) > 1 else 0.0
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
    device = None
    if port:
        device = vtkSpaceballDevice()
        device.SetSerialPort(port)
        device.AddObserver(vtkSpaceballDevice.DeviceConnectedEvent,
                           lambda caller, event: print("slow-frames: device: %s"
                                                       % caller.GetDeviceName(), flush=True))
        style.AddInputSource(device)
    frames = []

    def slow(caller, event):
        frames.append(time.monotonic())
        time.sleep(delay)

    window.AddObserver(vtkCommand.StartEvent, slow)
    style.AddObserver(vtkCommand.EndInteractionEvent,
                      lambda caller, event: say("at rest", renderer.GetActiveCamera()))
    interactor.Initialize()
    if device and not device.Open():
        print("slow-frames: the device did not open: %s" % device.GetLastMessage(), flush=True)
    window.Render()
    say("window open", renderer.GetActiveCamera())
    if stall > 0.0:
        style.AddObserver(vtkCommand.StartInteractionEvent,
                          lambda caller, event: time.sleep(0.02))

        @calldata_type(VTK_INT)
        def stalled(caller, event, timer_id):
            if timer_id == stall_timer:
                print("slow-frames: stalling", flush=True)
                time.sleep(stall)

        interactor.AddObserver(vtkCommand.TimerEvent, stalled)
        stall_timer = interactor.CreateOneShotTimer(100)
    interactor.Start()
    gaps = [b - a for a, b in zip(frames, frames[1:]) if b - a < 2.0]
    print("slow-frames: closed, %d frames, %.1f fps while moving"
          % (len(frames), len(gaps) / sum(gaps) if gaps else 0.0), flush=True)


if __name__ == "__main__":
    main()
