"""pvpython with the PhysCamParaView plugin (run by pvpython, not pytest): the
controller's targets among ParaView's own objects (physcam_paraview.targets),
in the built-in session and on a pvserver. A light of the Light Inspector is
carried by a force, the light kit's key light turned by a torque, a
representation pushed and turned by a torque, the view orbits its center of
rotation; the values are read back from the proxies (a
light's PositionInfo, from the server's light itself), and they are the
analytic ones of PHYSICS.md: from rest under a constant force F with mass m
and viscous friction k the distance after t is (F/k)(t - tau (1 - e^(-t/tau)))
with tau = m/k, and the same for an angle under a torque. The default
velocity preset has m = 1 kg and k = 8 N s/m, I = 1 kg m^2 and 8 N m s/rad
for rotation, and no static friction."""
import math
import os
import sys

from paraview import servermanager
from paraview.simple import (AddLight, Cone, Connect, Disconnect, GetActiveView, GetDisplayProperties,
                             LoadPlugin, Render, Show)

PLUGIN = os.environ["PHYSCAM_PARAVIEW_PLUGIN"]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pvservers import pvserver  # noqa: E402
LoadPlugin(PLUGIN, remote=False, ns=globals())
from physcam_paraview.targets import ProxyTargets  # noqa: E402


def viscous(force, t, mass=1.0, friction=8.0):
    tau = mass / friction
    return force / friction * (t - tau * (1.0 - math.exp(-t / tau)))


def close(a, b, tolerance=1e-9):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


def fly_targets(where):
    """Light, representation and orbit in the active session; returns what was read back."""
    cone = Cone(Resolution=24)
    Show(cone)
    view = GetActiveView()
    view.CameraPosition = [0.0, 0.0, 6.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CenterOfRotation = [0.0, 0.0, 0.0]
    Render()
    targets = ProxyTargets(view)
    controller = targets.controller
    camera = view.GetRenderer().GetActiveCamera()
    assert controller.Advance(0.0)
    eye = camera.GetPosition()

    # A Light Inspector light, in scene coordinates: a push of 2 N forward
    # (the view's -z) for 1 s carries it and its focal point 0.2 m or so.
    light = AddLight(view=view)
    light.Coords = "Scene"
    light.Type = "Positional"
    light.Position = [1.0, 1.0, 4.0]
    light.FocalPoint = [0.0, 0.0, 0.0]
    targets.set_target_to_light(light)
    controller.SetDrivingForce(0.0, 0.0, -2.0)
    assert targets.advance(1.0)
    controller.SetDrivingForce(0.0, 0.0, 0.0)
    Render()
    d = viscous(2.0, 1.0)
    assert close(light.Position, [1.0, 1.0, 4.0 - d]), light.Position
    assert close(light.FocalPoint, [0.0, 0.0, -d]), light.FocalPoint
    light.UpdatePropertyInformation()
    assert close(light.GetPropertyValue("PositionInfo"), [1.0, 1.0, 4.0 - d], 1e-6), \
        light.GetPropertyValue("PositionInfo")
    assert camera.GetPosition() == eye, "the camera stays"

    # The light kit's key light: a yaw torque of 1 N m for 0.5 s, then its
    # coast, turns its direction about the view's up by the analytic angle:
    # its azimuth about the camera grows by it, its elevation stays.
    elevation, azimuth = view.KeyLightElevation, view.KeyLightAzimuth
    targets.set_target_to_key_light()
    controller.SetDrivingTorque(0.0, 1.0, 0.0)
    assert targets.advance(0.5)
    controller.SetDrivingTorque(0.0, 0.0, 0.0)
    assert targets.advance(3.0)
    Render()
    w = 1.0 / 8.0 * (1.0 - math.exp(-0.5 * 8.0))
    yaw = math.degrees(viscous(1.0, 0.5) + w * (1.0 / 8.0) * (1.0 - math.exp(-3.0 * 8.0)))
    assert abs(view.KeyLightAzimuth - (azimuth + yaw)) < 1e-6, (view.KeyLightAzimuth, azimuth, yaw)
    assert abs(view.KeyLightElevation - elevation) < 1e-9, view.KeyLightElevation
    assert camera.GetPosition() == eye, "the camera stays"

    # The cone's representation: a torque of 1 N m about the view's up for
    # 0.5 s turns it about its data's centre; then a push right moves it.
    representation = GetDisplayProperties(cone, view=view)
    targets.set_target_to_representation(representation)
    controller.SetDrivingTorque(0.0, 1.0, 0.0)
    assert targets.advance(0.5)
    controller.SetDrivingTorque(0.0, 0.0, 0.0)
    assert targets.advance(3.0)  # it coasts to rest
    turned = representation.Orientation[1]
    # The coast after the release adds w tau (1 - e^(-3/tau)), w the angular
    # velocity at the release, (T/c)(1 - e^(-t/tau)), with tau = I/c = 1/8 s.
    w = 1.0 / 8.0 * (1.0 - math.exp(-0.5 * 8.0))
    at_rest = math.degrees(viscous(1.0, 0.5) + w * (1.0 / 8.0) * (1.0 - math.exp(-3.0 * 8.0)))
    assert abs(turned - at_rest) < 1e-6, (turned, at_rest)
    controller.SetDrivingForce(1.0, 0.0, 0.0)
    assert targets.advance(1.0)
    controller.SetDrivingForce(0.0, 0.0, 0.0)
    Render()
    x = representation.Position
    assert abs(x[0] - viscous(1.0, 1.0)) < 1e-9 and abs(x[1]) < 1e-9 and abs(x[2]) < 1e-9, x

    # The orbit about the view's center of rotation: the eye keeps its distance.
    targets.set_target_to_orbit()
    distance = math.dist(camera.GetPosition(), (0.0, 0.0, 0.0))
    controller.SetDrivingTorque(0.0, 2.0, 0.0)
    assert targets.advance(1.0)
    controller.SetDrivingTorque(0.0, 0.0, 0.0)
    Render()
    assert abs(math.dist(camera.GetPosition(), (0.0, 0.0, 0.0)) - distance) < 1e-9 * distance
    assert math.dist(camera.GetPosition(), eye) > 0.5, "it orbited"
    assert abs(view.CameraPosition[0] - camera.GetPosition()[0]) < 1e-9, "the view's camera"

    # Refused: a light that moves with the camera, and what is no proxy of either.
    camera_light = AddLight(view=view)
    camera_light.Coords = "Camera"
    for bad in (lambda: targets.set_target_to_light(camera_light),
                lambda: targets.set_target_to_light(None),
                lambda: targets.set_target_to_representation(light)):
        try:
            bad()
        except ValueError as refused:
            print("refused:", refused)
        else:
            raise AssertionError("accepted")
    print("%s: light at %s, the key light at azimuth %.6f, the cone turned %.6f degrees and moved to %s, "
          "the view orbited" % (where, light.GetPropertyValue("PositionInfo"), view.KeyLightAzimuth, turned,
                               list(representation.Position)))


fly_targets("built-in")


with pvserver() as port:
    Disconnect()
    Connect("localhost", port)
    LoadPlugin(PLUGIN, remote=True, ns=globals())
    assert servermanager.ActiveConnection.IsRemote()
    fly_targets("pvserver")
    Disconnect()
print("PhysCamParaView targets: a light, a representation and the orbit, built-in and on pvserver")
