"""The wrapped API of physcam, from Python (Debian's /usr/bin/python3 and python3-vtk9)."""
import json
import math
import os
import tempfile

import pytest

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersSources import vtkCubeSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer

import physcam
from physcam import vtkInteractorStylePhysicalCamera, vtkPhysicalCameraParameters


class Errors:
    """Collects the ErrorEvent messages of a VTK object."""

    def __init__(self, obj):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, message):
            self.messages.append(message)

        self._callback = on_error
        obj.AddObserver(vtkCommand.ErrorEvent, on_error)

    @property
    def last(self):
        return self.messages[-1] if self.messages else ""


def make_scene():
    """A 10 x 4 x 4 box and a camera at z = 20 looking at it; the style on it."""
    renderer = vtkRenderer()
    box = vtkCubeSource()
    box.SetXLength(10.0)
    box.SetYLength(4.0)
    box.SetZLength(4.0)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(box.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.0, 0.0, 20.0)
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    style = vtkInteractorStylePhysicalCamera()
    style.SetDefaultRenderer(renderer)
    return renderer, style


def viscous_distance(force, mass, friction, t):
    """Distance from rest under m dv/dt = F - k v: (F/k)(t - tau (1 - exp(-t/tau)))."""
    tau = mass / friction
    return force / friction * (t - tau * (1.0 - math.exp(-t / tau)))


def test_package_exports_the_classes():
    assert set(physcam.__all__) == {
        "vtkInteractorStylePhysicalCamera",
        "vtkPhysicalCameraController",
        "vtkPhysicalCameraParameters",
        "vtkPhysCamBoundarySurface",
        "vtkPhysCamCameraPath",
        "vtkPhysCamEndoscopicView",
        "vtkPhysCamSliceViews",
        "vtkProximityField",
        "vtkSpaceballDevice",
        "vtkVolumeProximityField",
    }
    assert vtkInteractorStylePhysicalCamera().IsA("vtkInteractorStyle")


def test_advance_drives_the_camera():
    renderer, style = make_scene()
    style.SetDrivingForce(0.0, 0.0, -4.0)
    assert style.Advance(1.0)
    x = renderer.GetActiveCamera().GetPosition()
    # The default "velocity" preset: m = 1 kg, k = 8 N s/m.
    assert x[2] == pytest.approx(20.0 - viscous_distance(4.0, 1.0, 8.0, 1.0), abs=1e-12)
    assert x[0] == 0.0 and x[1] == 0.0
    v = [0.0, 0.0, 0.0]
    style.GetLinearVelocity(v)
    assert v[2] == pytest.approx(-0.5 * (1.0 - math.exp(-8.0)), abs=1e-12)
    assert style.GetKineticEnergy() == pytest.approx(0.5 * v[2] ** 2)
    assert style.GetPotentialEnergy() == 0.0
    assert style.GetStepCount() == 240
    assert not style.GetTranslationStatic(2)
    style.ResetState()
    assert style.GetKineticEnergy() == 0.0


def test_the_controller_carries_a_light_a_prop_and_orbits_without_a_window():
    """A host with no interactor (a notebook, a server) drives the controller itself."""
    from vtkmodules.vtkRenderingCore import vtkLight

    renderer, style = make_scene()
    controller = physcam.vtkPhysicalCameraController()
    controller.SetDefaultRenderer(renderer)
    errors = Errors(controller)
    camera = renderer.GetActiveCamera()
    assert controller.Advance(0.0)
    eye = camera.GetPosition()

    # A light carried forward: the camera looks down -z, so W's push goes to -z.
    light = vtkLight()
    light.SetPositional(True)
    light.SetPosition(0.0, 3.0, 10.0)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    renderer.AddLight(light)
    assert controller.SetTargetToLight(light)
    assert controller.GetTargetName() == "light"
    controller.SetDrivingForce(0.0, 0.0, -4.0)
    assert controller.Advance(1.0)
    assert light.GetPosition()[2] == pytest.approx(10.0 - viscous_distance(4.0, 1.0, 8.0, 1.0), abs=1e-10)
    assert light.GetFocalPoint()[2] == pytest.approx(-viscous_distance(4.0, 1.0, 8.0, 1.0), abs=1e-10)
    assert camera.GetPosition() == eye

    # A prop turned about its centre by a yaw torque: its centre stays.
    actor = renderer.GetActors().GetLastActor()
    centre = actor.GetCenter()
    controller.SetDrivingForce(0.0, 0.0, 0.0)
    assert controller.SetTargetToProp(actor)
    controller.SetDrivingTorque(0.0, 1.0, 0.0)
    assert controller.Advance(0.5)
    assert actor.GetOrientation()[1] == pytest.approx(math.degrees(viscous_distance(1.0, 1.0, 8.0, 0.5)), abs=1e-8)
    assert actor.GetCenter() == pytest.approx(centre, abs=1e-9)

    # The orbit about a pivot keeps its distance from the eye.
    controller.SetDrivingTorque(0.0, 0.0, 0.0)
    assert controller.SetOrbitPivot(1.0, 0.0, 0.0)
    controller.SetTargetToOrbit()
    controller.SetDrivingTorque(0.5, 0.5, 0.0)
    assert controller.Advance(1.0)
    eye = camera.GetPosition()
    assert math.dist(eye, (1.0, 0.0, 0.0)) == pytest.approx(math.dist((0.0, 0.0, 20.0), (1.0, 0.0, 0.0)), rel=1e-9)

    # Refusals raise an error event and keep the target.
    assert not controller.SetOrbitPivot(float("nan"), 0.0, 0.0)
    assert "SetOrbitPivot" in errors.last
    headlight = vtkLight()
    headlight.SetLightTypeToHeadlight()
    assert not controller.SetTargetToLight(headlight)
    assert "headlight" in errors.last
    assert controller.GetTarget() == physcam.vtkPhysicalCameraController.TARGET_ORBIT
    assert style.GetController().IsA("vtkPhysicalCameraController")


def test_schedules_give_the_same_camera_bit_for_bit():
    def run(frames):
        renderer, style = make_scene()
        style.GetParameters().ApplyPreset("explore")
        style.SetDrivingForce(0.2, 0.0, -1.0)
        style.SetDrivingTorque(0.0, 0.1, 0.0)
        for dt in frames:
            style.Advance(dt)
        camera = renderer.GetActiveCamera()
        return camera.GetPosition() + camera.GetFocalPoint() + camera.GetViewUp()

    reference = run([1.5])
    assert run([1.0 / 30.0] * 45) == reference
    assert run([1.0 / 60.0] * 90) == reference
    assert run([1.0 / 144.0] * 216) == reference


def test_a_schedule_edited_in_python_plays_saves_and_loads():
    """A tour from velocity control to inspect, a lighter camera on the way,
    edited from Python: it plays with the flight, the same at any frame
    schedule, and the parameter file keeps it."""
    def run(frames, parameters_file=None):
        renderer, style = make_scene()
        params = style.GetParameters()
        if parameters_file:
            assert params.Load(parameters_file)
        else:
            params.ApplyPreset("velocity")
            assert params.AddSchedulePreset(0.0, "velocity")
            assert params.AddScheduleValue(0.75, "Mass", 0.2)
            assert params.AddScheduleAxisValue(0.75, "ViscousFriction", (0.5, 0.5, 2.0))
            assert params.AddSchedulePreset(1.5, "inspect")
        style.Advance(0.0)
        controller = style.GetController()
        assert controller.PlaySchedule()
        style.SetDrivingForce(0.2, 0.0, -1.0)
        for dt in frames:
            style.Advance(dt)
        assert not controller.GetSchedulePlaying()
        assert params.GetMetaphorName() == "schedule"
        camera = renderer.GetActiveCamera()
        return params, camera.GetPosition() + camera.GetFocalPoint() + camera.GetViewUp()

    params, reference = run([2.0])
    assert params.GetNumberOfScheduleKeys() == 3
    assert [params.GetScheduleKeyTime(i) for i in range(3)] == [0.0, 0.75, 1.5]
    assert params.GetScheduleDuration() == 1.5
    assert run([1.0 / 60.0] * 120)[1] == reference
    path = os.path.join(tempfile.mkdtemp(), "tour.json")
    assert params.Save(path)
    saved = json.load(open(path))
    assert [key["time"] for key in saved["schedule"]] == [0.0, 0.75, 1.5]
    assert saved["schedule"][1]["values"]["Mass"] == 0.2
    loaded, again = run([1.0 / 30.0] * 60, path)
    assert again == reference
    # The blend at a chosen time: the mass half way between the start's
    # and 0.2 kg, in log space, at 0.375 s.
    start = vtkPhysicalCameraParameters()
    start.SetCharacteristicLength(loaded.GetCharacteristicLength())
    start.ApplyPreset("velocity")
    out = vtkPhysicalCameraParameters()
    assert loaded.EvaluateSchedule(0.375, out)
    assert math.isclose(out.GetMass(), math.sqrt(start.GetMass() * 0.2), rel_tol=1e-12)
    errors = Errors(loaded)
    assert not loaded.AddScheduleValue(-1.0, "Mass", 1.0)
    assert not loaded.AddScheduleValue(1.0, "Colour", 1.0)
    assert "Colour" in errors.messages[-1]
    assert loaded.GetNumberOfScheduleKeys() == 3


def test_parameters_and_presets():
    p = vtkPhysicalCameraParameters()
    errors = Errors(p)
    p.SetMass(2.0)
    assert p.GetMass() == 2.0
    p.SetViscousFriction(1.0, 2.0, 3.0)
    assert p.GetViscousFriction() == (1.0, 2.0, 3.0)
    p.SetRotationLock(1, True)
    assert p.GetRotationLock(1)
    p.SetWorldUp(0.0, 0.0, 2.0)
    assert p.GetWorldUp() == (0.0, 0.0, 1.0)
    for i in range(vtkPhysicalCameraParameters.GetNumberOfPresets()):
        name = vtkPhysicalCameraParameters.GetPresetName(i)
        assert p.ApplyPreset(name), name
        assert p.GetMetaphorName() == name
        assert p.GetWorldUp() == (0.0, 0.0, 1.0)
    assert p.BlendPresets("explore", "inspect", 0.5)
    assert p.GetMetaphorName() == "explore+inspect@0.5"
    assert errors.messages == []


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda p: p.SetMass(float("nan")), ["SetMass", "nan"]),
        (lambda p: p.SetMass(0.0), ["SetMass", "= 0"]),
        (lambda p: p.SetMass(-1.0), ["SetMass", "-1"]),
        (lambda p: p.SetViscousFriction(0.0, -1.0, 0.0), ["ViscousFriction[y]", "-1"]),
        (lambda p: p.SetThresholdForce(float("inf"), 0.0, 0.0), ["ThresholdForce[x]", "inf"]),
        (lambda p: p.SetStaticStiffness(0.0, 0.0, -2.0), ["StaticStiffness[z]", "-2"]),
        (lambda p: p.SetThresholdAngularVelocity(-1.0, 0.0, 0.0), ["ThresholdAngularVelocity[x]"]),
        (lambda p: p.SetTimeStep(1.0), ["SetTimeStep", "TimeStep"]),
        (lambda p: p.SetWorldUp(0.0, 0.0, 0.0), ["SetWorldUp"]),
        (lambda p: p.SetTranslationLock(5, True), ["SetTranslationLock", "axis = 5"]),
        (lambda p: p.ApplyPreset("hover"), ["ApplyPreset", "hover"]),
        (lambda p: p.SetBrakeMultiplier(0.1), ["SetBrakeMultiplier", "0.1"]),
    ],
)
def test_refused_values_raise_an_error_event_and_keep_the_previous(call, words):
    p = vtkPhysicalCameraParameters()
    p.ApplyPreset("walk")
    before = (p.GetMass(), p.GetViscousFriction(), p.GetTimeStep(), p.GetMetaphorName(), p.GetMTime())
    errors = Errors(p)
    call(p)
    assert len(errors.messages) == 1
    for w in words:
        assert w in errors.last, errors.last
    after = (p.GetMass(), p.GetViscousFriction(), p.GetTimeStep(), p.GetMetaphorName(), p.GetMTime())
    assert after == before


def test_style_refuses_bad_input():
    renderer, style = make_scene()
    errors = Errors(style)
    assert not style.Advance(float("nan"))
    assert "Advance" in errors.last
    assert not style.Advance(-1.0)
    style.SetDrivingForce(float("nan"), 0.0, 0.0)
    assert "SetDrivingForce" in errors.last
    force = [1.0, 1.0, 1.0]
    style.GetDrivingForce(force)
    assert force == [0.0, 0.0, 0.0]
    lonely = vtkInteractorStylePhysicalCamera()
    lonely_errors = Errors(lonely)
    assert not lonely.Advance(0.1)
    assert "no renderer" in lonely_errors.last


def test_parameter_file_round_trip_and_bad_files():
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "camera.json")
        p = vtkPhysicalCameraParameters()
        p.ApplyPreset("dolly")
        p.SetThresholdForce(0.1, 1.0 / 3.0, 0.0)
        assert p.Save(path)
        with open(path) as f:
            data = json.load(f)
        assert data["format"] == "physcam-parameters"
        assert data["thresholdForce"][1] == 1.0 / 3.0
        q = vtkPhysicalCameraParameters()
        assert q.Load(path)
        assert q.GetThresholdForce() == p.GetThresholdForce()
        assert q.GetKeepHeight()

        del data["mass"]
        with open(path, "w") as f:
            json.dump(data, f)
        r = vtkPhysicalCameraParameters()
        r.SetMass(5.0)
        errors = Errors(r)
        assert not r.Load(path)
        assert "camera.json" in errors.last and "'mass'" in errors.last
        assert r.GetMass() == 5.0


def make_field(value, name="Viscosity"):
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkCommonDataModel import vtkImageData

    image = vtkImageData()
    image.SetOrigin(-50.0, -50.0, -50.0)
    image.SetSpacing(50.0, 50.0, 50.0)
    image.SetDimensions(3, 3, 3)
    values = vtkFloatArray()
    values.SetName(name)
    values.SetNumberOfValues(27)
    values.Fill(value)
    image.GetPointData().AddArray(values)
    return image


def test_viscosity_field_slows_the_coast():
    """A push F for T from rest travels F T / c in all; the field multiplies c."""

    def coast(field):
        renderer, style = make_scene()
        p = style.GetParameters()
        p.SetMass(2.0)
        p.SetViscousFriction(0.5, 0.5, 0.5)
        if field is not None:
            assert style.SetViscosityField(field, "Viscosity")
        style.SetDrivingForce(0.0, 0.0, -3.0)
        style.Advance(1.0)
        style.SetDrivingForce(0.0, 0.0, 0.0)
        style.Advance(200.0)
        return 20.0 - renderer.GetActiveCamera().GetPosition()[2]

    assert coast(None) == pytest.approx(3.0 / 0.5, abs=1e-9)
    assert coast(make_field(4.0)) == pytest.approx(3.0 / (4.0 * 0.5), abs=1e-9)


def test_refused_fields_keep_the_previous_one():
    renderer, style = make_scene()
    errors = Errors(style)
    good = make_field(2.0)
    assert style.SetViscosityField(good, "Viscosity")
    assert not style.SetViscosityField(good, "Missing")
    assert "no point-data array 'Missing'" in errors.last
    assert not style.SetViscosityField(make_field(-1.0), "Viscosity")
    assert "finite and >= 0" in errors.last
    assert style.GetViscosityField() is good
    style.SetViscosityFieldMode(vtkPhysicalCameraParameters.FIELD_ABSOLUTE)
    assert style.GetViscosityFieldMode() == vtkPhysicalCameraParameters.FIELD_ABSOLUTE
    assert style.SetViscosityField(None, None)
    assert style.GetViscosityField() is None


def test_proximity_field_from_a_renderer():
    renderer, style = make_scene()
    field = physcam.vtkProximityField()
    field.SetRenderer(renderer)
    field.SetDimensions(24, 12, 12)
    field.Update()
    image = field.GetOutput()
    assert image.GetNumberOfPoints() == 24 * 12 * 12
    low, high = image.GetPointData().GetArray("Viscosity").GetRange()
    assert low >= 1.0 and high > 5.0
    assert style.SetViscosityField(image, "Viscosity")
    style.SetDrivingForce(0.0, 0.0, -1.0)
    assert style.Advance(0.5)
    assert style.GetViscosityFieldValue() >= 1.0


def test_spaceball_device_replays_a_session_into_the_style():
    """A recorded session (the text format) drives the camera through the device."""
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "session.txt")
        with open(path, "w") as f:
            f.write("physcam-session 1\n")
            f.write("0 0 0 -1 0 0 0 0\n")  # full push forward from the start
            f.write("0.5 0 0 0 0 0 0 0\n")  # released after half a second
        renderer, style = make_scene()
        device = physcam.vtkSpaceballDevice()
        device.SetReplayFile(path)
        assert device.Open()
        assert device.IsConnected()
        assert "replay of" in device.GetDeviceName()
        style.AddInputSource(device)
        # The style samples the device; the device's own 3Dconnexion events
        # are not counted a second time.
        assert style.GetNumberOfInputSources() == 1 and style.GetInputSource(0) is device
        assert device.GetEmitsTDxEvents() and device.GetNumberOfSamplers() == 1
        style.Advance(2.0)
        # Velocity preset (m = 1, k = 8): the push F = MaximumForce for 0.5 s,
        # then the coast; total distance F·T/k once at rest, here to e^-12.
        force = style.GetParameters().GetMaximumForce()
        travelled = 20.0 - renderer.GetActiveCamera().GetPosition()[2]
        assert travelled == pytest.approx(force * 0.5 / 8.0, rel=1e-4)
        style.RemoveInputSource(device)
        assert style.GetTDxInput() and style.GetNumberOfInputSources() == 0
        assert device.GetNumberOfSamplers() == 0


def test_spaceball_device_refuses_bad_settings():
    device = physcam.vtkSpaceballDevice()
    errors = Errors(device)
    device.SetDeadZone(2.0)
    assert "SetDeadZone" in errors.last
    device.SetSensitivity(9, 1.0)
    assert "SetSensitivity" in errors.last
    style = physcam.vtkInteractorStylePhysicalCamera()
    style_errors = Errors(style)
    style.SetButtonAction(0, 99)
    assert "SetButtonAction" in style_errors.last
    assert style.GetButtonAction(0) == style.ACTION_BRAKE
    assert device.GetDeadZone() == pytest.approx(0.03)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "bad.txt")
        with open(path, "w") as f:
            f.write("physcam-session 1\n0 0 0 9 0 0 0 0\n")
        device.SetReplayFile(path)
        assert not device.Open()
        assert "line 2" in errors.last and "bad.txt" in errors.last


def test_failures_say_why_as_a_string():
    """Load, Save and Open give their reason as a value too (GetLastError), the
    same text as their error, and "" after a call that succeeded."""
    with tempfile.TemporaryDirectory() as folder:
        parameters = vtkPhysicalCameraParameters()
        errors = Errors(parameters)
        missing = os.path.join(folder, "missing.json")
        assert not parameters.Load(missing)
        assert "missing.json" in parameters.GetLastError()
        assert parameters.GetLastError() in errors.last
        assert not parameters.Save(folder)  # a folder is no parameter file
        assert parameters.GetLastError() != ""
        good = os.path.join(folder, "good.json")
        assert parameters.Save(good)
        assert parameters.GetLastError() == ""
        assert parameters.Load(good) and parameters.GetLastError() == ""

        device = physcam.vtkSpaceballDevice()
        Errors(device)
        device.SetSerialPort(os.path.join(folder, "no-such-port"))
        assert not device.Open()
        assert "no-such-port" in device.GetLastError()
        device.Close()
        session = os.path.join(folder, "session.txt")
        with open(session, "w") as f:
            f.write("physcam-session 1\n0 0 0 0 0 0 0 0\n")
        device.SetReplayFile(session)
        assert device.Open() and device.GetLastError() == ""
        device.Close()


def test_the_body_stops_at_the_scene_and_says_so():
    # Velocity control at 3 m/s (F = k v) toward the box's face z = 2 with a
    # body of radius 1: it stops with its centre at z = 3, exactly (the face
    # is a plane, which the trilinear field holds exactly), and says so.
    renderer, style = make_scene()
    assert style.Advance(0.0)
    parameters = style.GetParameters()
    parameters.SetCollisionRadius(1.0)
    assert parameters.GetCollisionRadius() == 1.0
    style.SetCollideWithScene(True)
    contacts = []
    style.AddObserver(vtkInteractorStylePhysicalCamera.ContactEvent, lambda *a: contacts.append(1))
    style.SetDrivingForce(0.0, 0.0, -3.0 * parameters.GetViscousFriction()[2])
    assert style.Advance(10.0)
    assert renderer.GetActiveCamera().GetPosition()[2] == pytest.approx(3.0, abs=1e-5)
    assert style.GetInContact()
    assert len(contacts) == 1
    normal = [0.0, 0.0, 0.0]
    style.GetContactNormal(normal)
    assert normal[2] == pytest.approx(1.0, abs=1e-6)
    # The walk preset stands on legs: a body, gravity, the eye and step heights.
    assert parameters.ApplyPreset("walk")
    assert parameters.GetGravity() > 0.0
    assert 0.0 < parameters.GetStepHeight() < parameters.GetEyeHeight()
    errors = Errors(parameters)
    parameters.SetStepHeight(2.0 * parameters.GetEyeHeight())
    assert "StepHeight" in errors.last and "EyeHeight" in errors.last


def test_volume_field_from_python():
    # A ball of radius 6 (values 6 - |x|, visible above 0) in a 25³ image of
    # spacing 0.5: the signed distance is -6 at its centre and |x| - 6
    # outside, within the iso-surface's sag (0.5²/(8·6) per edge, twice: 0.011).
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from physcam import vtkVolumeProximityField

    image = vtkImageData()
    image.SetDimensions(25, 25, 25)
    image.SetSpacing(0.5, 0.5, 0.5)
    image.SetOrigin(-6.0, -6.0, -6.0)
    values = vtkDoubleArray()
    values.SetNumberOfValues(image.GetNumberOfPoints())
    for n in range(image.GetNumberOfPoints()):
        x = image.GetPoint(n)
        values.SetValue(n, 6.0 - math.sqrt(sum(c * c for c in x)) + 1e-9)
    image.GetPointData().SetScalars(values)
    field = vtkVolumeProximityField()
    field.SetInputData(image)
    field.SetIsoValue(0.0)
    field.Update()
    distance = field.GetOutput().GetPointData().GetArray("Distance")
    centre = field.GetOutput().FindPoint(0.0, 0.0, 0.0)
    assert distance.GetTuple1(centre) == pytest.approx(-6.0, abs=0.012)
    corner = field.GetOutput().FindPoint(-6.0, -6.0, -6.0)
    assert distance.GetTuple1(corner) == pytest.approx(6.0 * math.sqrt(3.0) - 6.0, abs=0.012)
    errors = Errors(field)
    field.SetIsoValue(100.0)
    field.Update()
    assert "outside the data's range" in errors.last


def test_a_flight_recorded_as_a_camera_path_is_written_read_and_played_back(tmp_path):
    """From Python: a flight's poses recorded after each Advance, written as
    the walkthrough's camera-path.vtp and read back bit for bit, played back
    at a pose's own time; a NaN pose refused by name."""
    from physcam import vtkPhysCamCameraPath
    renderer, style = make_scene()
    camera = renderer.GetActiveCamera()
    path = vtkPhysCamCameraPath()
    style.SetDrivingForce(0.0, 0.0, -1.0)
    for n in range(20):
        assert style.Advance(0.05)
        assert path.Record(0.05 * (n + 1), camera), path.GetLastError()
    name = str(tmp_path / "camera-path.vtp")
    assert path.WriteFile(name), path.GetLastError()
    read = vtkPhysCamCameraPath()
    assert read.ReadFile(name), read.GetLastError()
    assert read.GetNumberOfPoses() == 20
    for i in range(20):
        a, b = [0.0] * 3, [0.0] * 3
        path.GetPosition(i, a)
        read.GetPosition(i, b)
        assert a == b and path.GetTime(i) == read.GetTime(i)
    from vtkmodules.vtkRenderingCore import vtkCamera
    other = vtkCamera()
    assert read.Interpolate(read.GetTime(7), other)
    expected = [0.0] * 3
    read.GetPosition(7, expected)
    assert list(other.GetPosition()) == expected
    assert not path.AddPose(2.0, [float("nan"), 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0], 30.0)
    assert "pose 21" in path.GetLastError() and "not a finite number" in path.GetLastError()


def test_the_walls_of_a_volumes_cavity_from_python():
    """From Python: a spherical cavity's field, its walls as a surface within
    a tenth of a voxel of the sphere (radius 6, h = 1: the sag h^2/(8R) is
    0.02, three times over 0.06), and the endoscopic view's modes."""
    import math
    from physcam import vtkPhysCamBoundarySurface, vtkPhysCamEndoscopicView, vtkVolumeProximityField
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    image = vtkImageData()
    image.SetDimensions(17, 17, 17)
    image.SetOrigin(-8.0, -8.0, -8.0)
    values = vtkDoubleArray()
    values.SetName("density")
    for n in range(image.GetNumberOfPoints()):
        values.InsertNextValue(math.dist(image.GetPoint(n), (0.0, 0.0, 0.0)) - 6.0)
    image.GetPointData().SetScalars(values)
    field = vtkVolumeProximityField()
    field.SetInputData(image)
    field.SetIsoValue(0.0)
    walls = vtkPhysCamBoundarySurface()
    walls.SetInputConnection(field.GetOutputPort())
    walls.Update()
    surface = walls.GetOutput()
    inner = [surface.GetPoint(i) for i in range(surface.GetNumberOfPoints())
             if math.dist(surface.GetPoint(i), (0.0, 0.0, 0.0)) < 7.5]
    assert len(inner) > 200
    assert max(abs(math.dist(p, (0.0, 0.0, 0.0)) - 6.0) for p in inner) < 0.1
    view = vtkPhysCamEndoscopicView()
    assert view.SetField(field.GetOutput())
    assert vtkPhysCamEndoscopicView.GetModeFromName("both") == vtkPhysCamEndoscopicView.BOTH
    view.SetMode(vtkPhysCamEndoscopicView.SURFACE)
    assert view.GetActor().GetVisibility()
