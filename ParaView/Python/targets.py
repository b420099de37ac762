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
- a representation: Position and Orientation, turned about the centre of its
  data's bounds (its Origin and Scale stay as they are);
- an orbit about the view's center of rotation.
"""
from physcam_paraview.vtkPhysCamInteractor import vtkPhysicalCameraController
from vtkmodules.vtkFiltersSources import vtkCubeSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper


class ProxyTargets:
    """The controller, its target among a view's proxies, and the stand-in it carries."""

    def __init__(self, view, controller=None):
        self.view = view
        self.controller = controller or vtkPhysicalCameraController()
        self.controller.SetDefaultRenderer(view.GetRenderer())
        self.proxy = None
        self.stand_in = None

    def _let_go(self):
        if isinstance(self.stand_in, vtkActor):
            self.view.GetRenderer().RemoveActor(self.stand_in)
        self.proxy = None
        self.stand_in = None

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
        if isinstance(self.stand_in, vtkLight):
            self.proxy.Position = list(self.stand_in.GetPosition())
            self.proxy.FocalPoint = list(self.stand_in.GetFocalPoint())
        elif isinstance(self.stand_in, vtkActor):
            self.proxy.Position = list(self.stand_in.GetPosition())
            self.proxy.Orientation = list(self.stand_in.GetOrientation())
        return True
