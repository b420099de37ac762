#!/usr/bin/python3
"""The walkthrough in Python: the built-in building with the physical camera.

    /usr/bin/python3 walkthrough.py                      # a window (H: keys, V: sliders)
    /usr/bin/python3 walkthrough.py --headless OUT       # replay the tour, frames into OUT
    /usr/bin/python3 walkthrough.py --headless OUT --replay SESSION --frame-rate 2 --sliders

What physcam-walkthrough does for the building, in Python with the physcam
package: the building and its viscosity field from Data/, the walk preset,
a 6-DOF device when one is found, the status line with the regime of each
axis, sliders for the main parameters, P / O to save / load the parameters,
T and the device's third button to move a flashlight, the atrium's sculpture
or the scene about the point under the pointer instead of the camera, and
off screen a recorded session replayed into PNG frames. Run it with
Debian's /usr/bin/python3 (python3-vtk9) and the physcam package on
PYTHONPATH (build/lib/python3.11/site-packages, or the installed one).
"""
import argparse
import math
import os
import sys

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader
from vtkmodules.vtkInteractionWidgets import vtkSliderRepresentation2D, vtkSliderWidget
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkCellPicker,
    vtkPolyDataMapper,
    vtkRenderWindow,
    vtkRenderWindowInteractor,
    vtkRenderer,
    vtkTextActor,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkInteractionStyle  # noqa: F401  (default interactor styles)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the render window)

# The building's sculpture and walls, as the web view has them.
from physcam.web.scene import (SCULPTURE_BOX, OrbitPreset, building_collision, make_flashlight,
                               place_flashlight, regime_tags, split_cells)
from physcam import (
    vtkInteractorStylePhysicalCamera,
    vtkPhysicalCameraController,
    vtkSpaceballDevice,
)

HERE = os.path.dirname(os.path.abspath(__file__))
DATA_CANDIDATES = [
    os.environ.get("PHYSCAM_DATA_DIR", ""),
    # Examples/Python -> Data in the source tree; share/physcam/Examples/Python
    # -> share/physcam/Data when installed.
    os.path.join(HERE, "..", "..", "Data"),
]

# The sliders: name, unit, getter and setter of the parameters (per-axis ones
# move all three axes together), and whether the left end means "none".
SLIDERS = [
    ("mass", "kg", "Mass", False),
    ("viscous friction", "N s/m", "ViscousFriction", False),
    ("threshold force", "N", "ThresholdForce", True),
    ("stiffness", "N/m", "StaticStiffness", True),
    ("moment of inertia", "kg m2", "Inertia", False),
    ("rotational friction", "N m s", "AngularViscousFriction", False),
    ("threshold torque", "N m", "ThresholdTorque", True),
    ("rotational stiffness", "N m/rad", "AngularStaticStiffness", True),
]
DECADES = 4.0


def find_data():
    for folder in DATA_CANDIDATES:
        if folder and os.path.isfile(os.path.join(folder, "building.vtp")):
            return os.path.abspath(folder)
    sys.exit("walkthrough.py: the built-in building is not found; set PHYSCAM_DATA_DIR to the Data folder")


def load_building(data, renderer):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(data, "building.vtp"))
    reader.Update()
    if reader.GetOutput().GetNumberOfCells() == 0:
        sys.exit("walkthrough.py: cannot read %s" % reader.GetFileName())
    # The sculpture is an actor of its own, which the controller can carry.
    actors = []
    for part in split_cells(reader.GetOutput(), SCULPTURE_BOX):
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(part)
        mapper.SetScalarModeToUseCellData()
        mapper.SetColorModeToDirectScalars()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetAmbient(0.4)
        actor.GetProperty().SetDiffuse(0.7)
        renderer.AddActor(actor)
        actors.append(actor)
    field = vtkXMLImageDataReader()
    field.SetFileName(os.path.join(data, "building-viscosity.vti"))
    field.Update()
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.0, 1.7, -0.8)  # inside the front door, at eye height
    camera.SetFocalPoint(0.0, 1.7, -5.8)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetViewAngle(65.0)
    # The body's walls and floors, as the web view has them.
    return field.GetOutput(), building_collision(reader.GetOutputPort()), actors[1]


class Targets:
    """What the controller moves besides the camera, in the order T and the
    device's third button walk them: a flashlight (off until it is first
    taken, then in the hand, lighting ahead), the sculpture, the orbit about
    the point under the pointer (the centre of the view without one), with
    the orbit preset while it lasts (the walk's body would fight it)."""

    def __init__(self, renderer, style, sculpture, tell):
        self.renderer = renderer
        self.style = style
        self.tell = tell
        self.name = "camera"
        self.flashlight = make_flashlight(renderer)
        self.taken = False
        self.orbit_preset = OrbitPreset()
        controller = style.GetController()
        controller.AddTargetToCycle(self.flashlight)
        controller.AddTargetToCycle(sculpture)
        style.SetButtonAction(2, vtkInteractorStylePhysicalCamera.ACTION_NEXT_TARGET)
        controller.AddObserver(vtkPhysicalCameraController.TargetChangedEvent, self.changed)

    def changed(self, controller, event):
        target = controller.GetTarget()
        self.orbit_preset.follow(self.style.GetParameters(), target == vtkPhysicalCameraController.TARGET_ORBIT)
        if target == vtkPhysicalCameraController.TARGET_LIGHT:
            self.take_flashlight()
            self.name = "flashlight"
        elif target == vtkPhysicalCameraController.TARGET_PROP:
            self.name = "sculpture"
        elif target == vtkPhysicalCameraController.TARGET_ORBIT:
            self.pivot_under_cursor(controller)
            self.name = "orbit"
        else:
            self.name = "camera"
        self.tell("target " + self.name)

    def take_flashlight(self):
        if self.taken:
            return
        # In the hand, 30 cm right of and 35 cm below the eye, lighting 5 m ahead.
        self.taken = True
        place_flashlight(self.flashlight, self.renderer.GetActiveCamera(),
                         self.style.GetParameters().GetCharacteristicLength())

    def pivot_under_cursor(self, controller):
        width, height = self.renderer.GetRenderWindow().GetSize()
        x, y = width // 2, height // 2
        interactor = self.style.GetInteractor()
        if interactor is not None and interactor.GetInitialized():
            x, y = interactor.GetEventPosition()
        picker = vtkCellPicker()
        picker.SetTolerance(0.0005)
        if not (picker.Pick(x, y, 0.0, self.renderer) and controller.SetOrbitPivot(*picker.GetPickPosition())):
            controller.ClearOrbitPivot()


class Hud:
    """The status line, the regimes and the sliders."""

    def __init__(self, renderer, style, frame_rate=0.0):
        self.style = style
        self.frame_rate = frame_rate
        self.status = vtkTextActor()
        self.status.GetTextProperty().SetFontSize(17)
        self.status.GetTextProperty().SetColor(1.0, 1.0, 0.88)
        self.status.GetTextProperty().SetShadow(1)
        renderer.AddViewProp(self.status)
        self.sliders = []
        self.targets = None  # the Targets, to name what moves

    def place(self, height):
        self.status.SetPosition(10, height - 30)

    def update(self):
        p = self.style.GetParameters()
        v = [0.0, 0.0, 0.0]
        w = [0.0, 0.0, 0.0]
        self.style.GetLinearVelocity(v)
        self.style.GetAngularVelocity(w)
        speed = math.sqrt(sum(x * x for x in v))
        turn = math.degrees(math.sqrt(sum(x * x for x in w)))
        tags = regime_tags(self.style.GetController())
        text = "%s   %.2f m/s   %.0f deg/s   viscosity x%.2f   regimes %s" % (
            p.GetMetaphorName(), speed, turn, self.style.GetViscosityFieldValue(), tags)
        if self.frame_rate > 0:
            text += "   %.0f fps" % self.frame_rate
        if self.targets is not None and self.targets.name != "camera":
            text = "moving: %s   %s" % (self.targets.name, text)
        self.status.SetInput(text)
        for slider in self.sliders:
            slider.follow()


class Slider:
    """A logarithmic valuator over four decades around the starting value."""

    def __init__(self, interactor, renderer, parameters, index, spec):
        self.parameters = parameters
        self.name, self.unit, self.attribute, self.zero_means_none = spec
        self.centre = math.log10(max(self.value(), 1e-3)) if self.value() > 0 else 0.0
        rep = vtkSliderRepresentation2D()
        rep.SetMinimumValue(0.0)
        rep.SetMaximumValue(1.0)
        rep.GetPoint1Coordinate().SetCoordinateSystemToNormalizedDisplay()
        rep.GetPoint2Coordinate().SetCoordinateSystemToNormalizedDisplay()
        y = 0.86 - 0.1 * index
        rep.GetPoint1Coordinate().SetValue(0.76, y)
        rep.GetPoint2Coordinate().SetValue(0.97, y)
        rep.SetShowSliderLabel(False)
        rep.SetTitleHeight(0.022)
        rep.SetSliderWidth(0.03)
        rep.SetTubeWidth(0.008)
        self.rep = rep
        self.widget = vtkSliderWidget()
        self.widget.SetInteractor(interactor)
        self.widget.SetRepresentation(rep)
        self.widget.SetCurrentRenderer(renderer)
        self.widget.SetAnimationModeToJump()
        self.widget.AddObserver(vtkCommand.InteractionEvent, self.moved)
        self.widget.EnabledOn()
        self.shown = None
        self.follow()

    def values(self):
        getter = getattr(self.parameters, "Get" + self.attribute)
        if self.attribute == "Mass":
            return [getter()] * 3
        out = [0.0, 0.0, 0.0]
        getter(out)
        return out

    def value(self):
        return max(self.values())

    def moved(self, caller, event):
        position = self.rep.GetValue()
        if self.zero_means_none and position < 0.02:
            target = 0.0
        else:
            target = 10.0 ** (self.centre + (position - 0.5) * DECADES)
        old = self.values()
        largest = max(old)
        new = [x * target / largest if largest > 0 else target for x in old]
        setter = getattr(self.parameters, "Set" + self.attribute)
        if self.attribute == "Mass":
            setter(new[0])
        else:
            setter(new[0], new[1], new[2])  # a refused value keeps the old one
        self.follow()

    def follow(self):
        value = self.value()
        if value == self.shown:
            return
        if value > 0:
            log = math.log10(value)
            if abs(log - self.centre) > 0.5 * DECADES:
                self.centre = log
            self.rep.SetValue((log - self.centre) / DECADES + 0.5)
        else:
            self.rep.SetValue(0.0)
        label = "%.3g %s" % (value, self.unit) if value > 0 else "none"
        self.rep.SetTitleText("%s  %s" % (self.name, label))
        self.shown = value


def write_frame(window, path):
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        sys.exit("walkthrough.py: cannot write %s" % path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--headless", metavar="OUT", help="replay a session and write frames into OUT")
    parser.add_argument("--replay", metavar="SESSION", help="the session (default: the building tour)")
    parser.add_argument("--frame-rate", type=float, default=10.0, help="frames per simulated second")
    parser.add_argument("--size", default="960x600", help="window size WxH")
    parser.add_argument("--sliders", action="store_true", help="show the sliders in headless frames too")
    parser.add_argument("--parameters", default="physcam-parameters.json",
                        help="the file P saves to and O loads from")
    args = parser.parse_args()
    try:
        width, height = (int(x) for x in args.size.split("x"))
    except ValueError:
        parser.error("--size takes WxH, for example 960x600")
    if not 1.0 <= args.frame_rate <= 60.0:
        parser.error("--frame-rate takes a number from 1 to 60")
    if not os.environ.get("DISPLAY"):
        sys.exit("walkthrough.py: rendering needs an X display; run it under xvfb-run -a")

    data = find_data()
    renderer = vtkRenderer()
    renderer.SetBackground(0.56, 0.66, 0.8)
    field, collision, sculpture = load_building(data, renderer)
    window = vtkRenderWindow()
    window.SetSize(width, height)
    window.SetWindowName("PhysCam walkthrough (Python)")
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)

    # The physical camera: walking in a 25 m building, slowed near furniture,
    # stopped by its walls, carried up its stairs.
    style = vtkInteractorStylePhysicalCamera()
    style.SetDefaultRenderer(renderer)
    style.SetAutoCharacteristicLength(False)
    parameters = style.GetParameters()
    parameters.SetCharacteristicLength(25.0)
    parameters.ApplyPreset("walk")
    if not style.SetCollisionField(collision, "Distance"):
        sys.exit("walkthrough.py: the collision field was refused")
    style.Advance(0.0)
    if not style.SetViscosityField(field, "Viscosity"):
        sys.exit("walkthrough.py: the viscosity field was refused")

    targets = Targets(renderer, style, sculpture, lambda message: print("walkthrough.py: " + message))
    device = vtkSpaceballDevice()
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    hud = Hud(renderer, style, args.frame_rate if args.headless else 0.0)
    hud.targets = targets
    hud.place(height)

    if args.headless:
        window.SetOffScreenRendering(1)
        session = args.replay or os.path.join(data, "sessions", "building-tour.txt")
        device.SetReplayFile(session)
        if not device.Open():
            sys.exit("walkthrough.py: the session %s was refused" % session)
        style.AddInputSource(device)
        if args.sliders:
            hud.sliders = [Slider(interactor, renderer, parameters, i, spec)
                           for i, spec in enumerate(SLIDERS)]
        os.makedirs(args.headless, exist_ok=True)
        frames = int(math.floor((device.GetReplayDuration() + 3.0) * args.frame_rate + 1e-9)) + 1
        for frame in range(frames):
            if frame:
                style.Advance(1.0 / args.frame_rate)
            hud.update()
            write_frame(window, os.path.join(args.headless, "frame-%04d.png" % frame))
        x = renderer.GetActiveCamera().GetPosition()
        print("walkthrough.py: %d frames in %s (camera at %.2f %.2f %.2f)" % (
            frames, args.headless, x[0], x[1], x[2]))
        return

    interactor.SetInteractorStyle(style)
    hud.sliders = [Slider(interactor, renderer, parameters, i, spec) for i, spec in enumerate(SLIDERS)]
    style.SetHelpVisible(True)

    def on_key(caller, event):
        key = caller.GetKeySym().lower()
        if key == "v":
            for slider in hud.sliders:
                slider.widget.SetEnabled(0 if slider.widget.GetEnabled() else 1)
        elif key == "p":
            print("parameters saved to %s" % args.parameters if parameters.Save(args.parameters)
                  else "could not save %s" % args.parameters)
        elif key == "o":
            print("parameters loaded from %s" % args.parameters if parameters.Load(args.parameters)
                  else "could not load %s; kept the parameters" % args.parameters)

    interactor.AddObserver(vtkCommand.KeyPressEvent, on_key)
    renderer.AddObserver(vtkCommand.StartEvent, lambda caller, event: hud.update())
    style.AddInputSource(device)
    if not device.Open():  # the first 6-DOF device found, now or when plugged in
        print("no 6-DOF device for now (keys and mouse fly the camera; a device plugged in "
              "later is found)")
    interactor.Initialize()
    window.Render()
    interactor.Start()


if __name__ == "__main__":
    main()
