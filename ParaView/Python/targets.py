"""The physical camera's targets for ParaView's own objects, from pvpython or
the Python shell, built-in or on a pvserver.

    from paraview.simple import AddLight, GetActiveView, GetDisplayProperties
    from physcam_paraview.targets import ProxyTargets
    targets = ProxyTargets(GetActiveView())
    targets.set_target_to_light(AddLight(view=GetActiveView()))   # a Light Inspector light
    targets.controller.SetDrivingForce(0.0, 0.0, -1.0)
    targets.advance(0.5)                                         # its Position and FocalPoint move

A vtkPhysicalCameraController moves the view's camera (its client-side
renderer), or a stand-in that it carries for the proxy chosen, whose pose is
written to the proxy's properties after every advance, so that it works
wherever the proxy's objects are (the server renders them):

- a light of the Light Inspector in scene coordinates: Position and
  FocalPoint (a light in camera coordinates moves with the camera and is
  refused, as the controller refuses a camera light);
- the light kit's key light: its direction about the camera, the view's
  KeyLightElevation and KeyLightAzimuth (torques turn it);
- a representation: Position and Orientation, turned about the centre of its
  data's bounds (its Origin and Scale stay as they are);
- an orbit about the view's center of rotation.
"""
import math

from physcam_paraview.vtkPhysCamInteractor import vtkPhysicalCameraController
from vtkmodules.vtkFiltersSources import vtkCubeSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper


def _eye_frame(camera):
    """The camera's right, up and back (toward the viewer) in world."""
    d = camera.GetDirectionOfProjection()
    up = camera.GetViewUp()
    right = [d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2], d[0] * up[1] - d[1] * up[0]]
    n = math.sqrt(sum(v * v for v in right))
    right = [v / n for v in right]
    back = [-v for v in d]
    up = [back[1] * right[2] - back[2] * right[1], back[2] * right[0] - back[0] * right[2],
          back[0] * right[1] - back[1] * right[0]]
    return right, up, back


def key_light_direction(camera, elevation, azimuth):
    """vtkLight.SetDirectionAngle's direction in world (the light kit's)."""
    e, a = math.radians(elevation), math.radians(azimuth)
    c = (math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a))
    right, up, back = _eye_frame(camera)
    return [c[0] * r + c[1] * u + c[2] * b for r, u, b in zip(right, up, back)]


def key_light_angles(camera, d):
    """Elevation and azimuth (degrees) of a direction d about the camera."""
    right, up, back = _eye_frame(camera)
    x, y, z = (sum(p * q for p, q in zip(d, axis)) for axis in (right, up, back))
    return math.degrees(math.atan2(y, math.hypot(x, z))), math.degrees(math.atan2(x, z))


class ProxyTargets:
    """The controller, its target among a view's proxies, and the stand-in it carries."""

    def __init__(self, view, controller=None):
        self.view = view
        self.controller = controller or vtkPhysicalCameraController()
        self.controller.SetDefaultRenderer(view.GetRenderer())
        self.proxy = None
        self.stand_in = None
        self.key_light = False

    def _let_go(self):
        if isinstance(self.stand_in, vtkActor):
            self.view.GetRenderer().RemoveActor(self.stand_in)
        self.proxy = None
        self.stand_in = None
        self.key_light = False

    def set_target_to_camera(self):
        self._let_go()
        self.controller.SetTargetToCamera()

    def set_target_to_orbit(self):
        """About the view's center of rotation (its CenterOfRotation property)."""
        self._let_go()
        if not self.controller.SetOrbitPivot(*self.view.CenterOfRotation):
            raise ValueError("the view's center of rotation %s cannot be a pivot (see the error)"
                             % (list(self.view.CenterOfRotation),))
        self.controller.SetTargetToOrbit()

    def set_target_to_light(self, light):
        """A light proxy of the view (AddLight, the Light Inspector)."""
        if light is None or "Position" not in light.ListProperties():
            raise ValueError("not a light proxy: %r" % (light,))
        if light.Coords != "Scene":
            raise ValueError("the light is in %s coordinates: it moves with the camera; "
                             "set its Coords to 'Scene' to carry it" % light.Coords)
        stand_in = vtkLight()
        stand_in.SetLightTypeToSceneLight()
        stand_in.SetPositional(light.Type != "Directional")
        stand_in.SetPosition(*light.Position)
        stand_in.SetFocalPoint(*light.FocalPoint)
        if not self.controller.SetTargetToLight(stand_in):
            raise ValueError("the controller refused the light (see its error)")
        self._let_go()
        self.proxy, self.stand_in = light, stand_in

    def set_target_to_key_light(self):
        """The light kit's key light of the view (its UseLight on): a stand-in a
        unit from the focal point along its direction, whose turn is written as
        the view's KeyLightElevation and KeyLightAzimuth."""
        if not self.view.UseLight:
            raise ValueError("the view's light kit is off (UseLight): no key light to turn")
        camera = self.view.GetRenderer().GetActiveCamera()
        d = key_light_direction(camera, self.view.KeyLightElevation, self.view.KeyLightAzimuth)
        focal = camera.GetFocalPoint()
        stand_in = vtkLight()
        stand_in.SetLightTypeToSceneLight()
        stand_in.SetPosition(*[f + v for f, v in zip(focal, d)])
        stand_in.SetFocalPoint(*focal)
        if not self.controller.SetTargetToLight(stand_in):
            raise ValueError("the controller refused the key light (see its error)")
        self._let_go()
        self.proxy, self.stand_in, self.key_light = self.view, stand_in, True

    def set_target_to_representation(self, representation):
        """A representation of the view (GetDisplayProperties): its data is turned
        about the centre of its bounds."""
        names = representation.ListProperties() if representation is not None else []
        if "Position" not in names or "Orientation" not in names:
            raise ValueError("not a representation with a Position and an Orientation: %r"
                             % (representation,))
        bounds = representation.Input.GetDataInformation().GetBounds()
        if not bounds[0] <= bounds[1]:
            raise ValueError("the representation's data has no bounds (nothing to carry)")
        # The stand-in: the data's bounding box, posed as the representation
        # is, in the client's renderer and not shown.
        box = vtkCubeSource()
        box.SetBounds(bounds)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(box.GetOutputPort())
        stand_in = vtkActor()
        stand_in.SetMapper(mapper)
        stand_in.SetOrigin(*representation.Origin)
        stand_in.SetScale(*representation.Scale)
        stand_in.SetOrientation(*representation.Orientation)
        stand_in.SetPosition(*representation.Position)
        stand_in.VisibilityOff()
        self.view.GetRenderer().AddActor(stand_in)
        if not self.controller.SetTargetToProp(stand_in):
            self.view.GetRenderer().RemoveActor(stand_in)
            raise ValueError("the controller refused the representation (see its error)")
        self._let_go()
        self.proxy, self.stand_in = representation, stand_in

    def advance(self, seconds):
        """Advance the controller, then write the stand-in's pose to the proxy."""
        if not self.controller.Advance(seconds):
            return False
        if self.key_light:
            d = [p - f for p, f in zip(self.stand_in.GetPosition(), self.stand_in.GetFocalPoint())]
            camera = self.view.GetRenderer().GetActiveCamera()
            self.view.KeyLightElevation, self.view.KeyLightAzimuth = key_light_angles(camera, d)
        elif isinstance(self.stand_in, vtkLight):
            self.proxy.Position = list(self.stand_in.GetPosition())
            self.proxy.FocalPoint = list(self.stand_in.GetFocalPoint())
        elif isinstance(self.stand_in, vtkActor):
            self.proxy.Position = list(self.stand_in.GetPosition())
            self.proxy.Orientation = list(self.stand_in.GetOrientation())
        return True
