"""One scripted flight of the physical camera, for both builds of PhysCam: the
library's (Debian's VTK 9.1, /usr/bin/python3) and the ParaView plugin's
(ParaView's VTK 9.2, pvpython). The same model, so the same pose, bit for bit."""


def fly(style_class, renderer):
    style = style_class()
    style.SetDefaultRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1.0, 2.0, 30.0)
    camera.SetFocalPoint(0.5, 0.0, 0.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    parameters = style.GetParameters()
    parameters.SetCharacteristicLength(20.0)
    assert parameters.ApplyPreset("flying-vehicle")
    assert style.Advance(0.0)
    # Forward, right and down, turning: 2 s; then coasting to rest: 3 s.
    style.SetDrivingForce(0.3, -0.2, -1.0)
    style.SetDrivingTorque(0.1, 0.4, 0.0)
    assert style.Advance(2.0)
    style.SetDrivingForce(0.0, 0.0, 0.0)
    style.SetDrivingTorque(0.0, 0.0, 0.0)
    assert style.Advance(3.0)
    return camera.GetPosition() + camera.GetFocalPoint() + camera.GetViewUp()


if __name__ == "__main__":
    # The library's flight: its pose in hexadecimal floats.
    from physcam import vtkInteractorStylePhysicalCamera
    from vtkmodules.vtkRenderingCore import vtkRenderer
    print(" ".join(v.hex() for v in fly(vtkInteractorStylePhysicalCamera, vtkRenderer())))
