"""The PhysCamParaView plugin in ParaView's GUI, with real X input (xdotool under
Xvfb): the keys in the render view drive its camera through the physical
model, as long as they are held; the toolbar turns it off and chooses the
preset, and ParaView's settings keep both; the timer stops at rest; the
panel, the fields, client-server, and ParaView moving the camera (a drag, a
camera link, camera undo). The devices are in test_gui_devices.py. What the
plugin does is read from the lines it reports (PHYSCAM_PARAVIEW_REPORT) and
from screenshots; every wait is on such a line, with a deadline.

Run by /usr/bin/python3 (pytest) with the library's physcam on the path, for
the reference flights; ParaView itself is the GUI binary, with the plugin on
PV_PLUGIN_PATH."""
import json
import math
import os
import socket
import stat
import subprocess
import sys
import time

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "X"))
from xwindow import busy_cores, cpu_share_over, find_window, key_repeat, xdotool  # noqa: E402

PLUGIN_DIR = os.environ.get("PHYSCAM_PARAVIEW_PLUGIN_DIR", "")
PARAVIEW_PYTHON = os.environ.get("PHYSCAM_PARAVIEW_PYTHON", "")
# The plugin's Python package (physcam_paraview), for the GUI's Python.
PLUGIN_PYTHON = os.environ.get("PHYSCAM_PARAVIEW_PLUGIN_PYTHON", "")

# The scene, and a file that says it is there (the script runs in ParaView's
# Python after the GUI and, in client-server mode, the connection are up).
SCENE = """
import os
from paraview.simple import GetActiveViewOrCreate, ResetCamera, Render, Show, Sphere
sphere = Sphere(Radius=2.0, ThetaResolution=32, PhiResolution=32)
Show(sphere)
GetActiveViewOrCreate("RenderView")
ResetCamera()
Render()
with open(os.environ["PHYSCAM_SCENE_READY"], "w") as ready:
    ready.write("ready")
"""


def paraview_environment(home, report=None, python=None):
    path = PARAVIEW_PYTHON + (":" + python if python else "")
    env = dict(os.environ, HOME=home, PV_PLUGIN_PATH=PLUGIN_DIR, PYTHONPATH=path,
               XDG_RUNTIME_DIR=home)
    if report:
        env["PHYSCAM_PARAVIEW_REPORT"] = report
    return env


class ParaView:
    """ParaView's GUI with the plugin, on a home folder of its own (its
    settings), and the plugin's report read line by line."""

    def __init__(self, folder, home, scene=SCENE, arguments=(), python=None, environment=None):
        self.report = os.path.join(folder, "report.txt")
        self.read = 0
        self.seen = []
        # scene None: no script (ParaView takes none beside --state).
        script = os.path.join(folder, "scene.py")
        if scene is not None:
            with open(script, "w") as f:
                f.write(scene)
        self.ready = os.path.join(folder, "scene-ready")
        self.log = open(os.path.join(folder, "paraview.log"), "w")
        self.process = subprocess.Popen(["paraview", *arguments,
                                         *(["--script=" + script] if scene is not None else [])],
                                        env=dict(paraview_environment(home, self.report, python),
                                                 PHYSCAM_SCENE_READY=self.ready, **(environment or {})),
                                        stdout=self.log, stderr=subprocess.STDOUT)

    def wait_for_scene(self, timeout=120.0):
        end = time.monotonic() + timeout
        while not os.path.exists(self.ready):
            assert self.process.poll() is None, "ParaView ended before its scene was up"
            assert time.monotonic() < end, "ParaView's scene script did not finish"
            time.sleep(0.05)

    def lines(self):
        if not os.path.exists(self.report):
            return []
        with open(self.report) as f:
            return f.read().splitlines()

    def wait_for(self, prefix, timeout=60.0, where=lambda line: True):
        """The next reported line (after those already read) that starts with prefix."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            lines = self.lines()
            while self.read < len(lines):
                line = lines[self.read]
                self.read += 1
                self.seen.append(line)
                if line.startswith(prefix) and where(line):
                    return line
            if self.process.poll() is not None:
                break
            time.sleep(0.05)
        raise AssertionError("no '%s' within %.0f s; the plugin said:\n%s"
                             % (prefix, timeout, "\n".join(self.seen)))

    def wait_for_quiet(self, timeout=60.0):
        """Until the camera is at rest: every "moving" reported so far has its "rest"."""
        end = time.monotonic() + timeout
        while True:
            lines = self.lines()
            moving = sum(1 for l in lines if l.startswith("moving"))
            rest = sum(1 for l in lines if l.startswith("rest"))
            if moving == rest:
                return
            assert time.monotonic() < end, "the camera did not come to rest:\n" + "\n".join(lines)
            time.sleep(0.05)

    def skip(self):
        """Lines reported so far are not waited for (what came before an action)."""
        lines = self.lines()
        self.seen.extend(lines[self.read:])
        self.read = len(lines)

    def last(self, prefix, timeout=60.0, where=lambda line: True):
        """The latest reported line so far that starts with prefix (a place
        on the screen: the last one reported is where it is now)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            found = [l for l in self.lines() if l.startswith(prefix) and where(l)]
            if found:
                return found[-1]
            time.sleep(0.05)
        raise AssertionError("no '%s' within %.0f s" % (prefix, timeout))

    def close(self):
        self.process.terminate()
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self.log.close()


def fields(line):
    """The numbers of a reported line by name: position, focal, up (three each), length."""
    words = line.split()
    out = {}
    for name, count in (("position", 3), ("focal", 3), ("up", 3), ("length", 1)):
        if name in words:
            i = words.index(name)
            out[name] = [float(v) for v in words[i + 1:i + 1 + count]]
    if "preset" in words:
        out["preset"] = words[words.index("preset") + 1]
    return out


def box(line):
    """x, y, width, height of a reported place."""
    return [int(v) for v in line.split()[1:5]]


def home_without_welcome(path, physcam=None):
    """A home whose ParaView settings skip the modal welcome dialog (it would
    take the keys), with the plugin's settings physcam (a dict) if given."""
    settings = os.path.join(path, ".config", "ParaView")
    os.makedirs(settings, exist_ok=True)
    with open(os.path.join(settings, "ParaView5.11.0.ini"), "w") as f:
        f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
        if physcam:
            f.write("[PhysCam]\n" + "".join("%s=%s\n" % kv for kv in physcam.items()))
    return path


def screenshot(path=None):
    """The screen (the X display's root window), saved to path when given."""
    from PIL import ImageGrab
    image = ImageGrab.grab(xdisplay=os.environ["DISPLAY"])
    if path:
        image.save(path)
    return image


def sphere_pixels(image, view):
    """The sphere's pixels in the view: bright (its surface is near white, the
    background a dark blue-grey)."""
    x, y, w, h = view
    crop = image.crop((x, y, x + w, y + h)).convert("L")
    return sum(1 for v in crop.getdata() if v > 150)


def focused_view(paraview, button="1"):
    """The render view, laid out, drawn and with the keyboard focus (a click
    in it: ParaView's own click does not move the camera)."""
    paraview.wait_for_scene()
    # Laid out: not Qt's default size of a widget not yet shown (640 x 480).
    view = box(paraview.last("view", where=lambda l: "hidden" not in l and box(l)[2:] != [640, 480]))
    window = find_window("ParaView 5", visible=True)
    xdotool("windowfocus", "--sync", window)
    # Drawn: the sphere's pixels are there (polled, with a deadline).
    end = time.monotonic() + 60.0
    while sphere_pixels(screenshot(), view) == 0:
        assert time.monotonic() < end, "the view never showed the sphere"
        time.sleep(0.2)
    xdotool("mousemove", str(view[0] + view[2] // 2), str(view[1] + view[3] // 2), "click", button)
    return view


def fly_forward(paraview, view, seconds, click="1"):
    """W held for seconds in the view (clicked first, with button click, unless
    None), from a camera at rest: the pose when the motion started, the pose
    at its rest, and how long the model had the key held (the plugin's own
    press and release times, on the clock its steps count on).

    xdotool presses, sleeps and releases in one process, so the key is down
    in X for at least `seconds` and at most that process's run, however slow
    the machine is to start it. The plugin's hold lies there, give or take the
    keys' way in: 0.1 s for the press (ParaView idle), 0.1 s for a release
    queued behind a frame being drawn. A release taken at X's first
    auto-repeat (0.66 s) would fall well short."""
    if click:
        xdotool("mousemove", *centre(view), "click", click)
    paraview.wait_for_quiet()
    paraview.skip()
    began = time.monotonic()
    xdotool("keydown", "w", "sleep", "%.3f" % seconds, "keyup", "w")
    run = time.monotonic() - began
    start = fields(paraview.wait_for("moving"))
    pressed = float(paraview.wait_for("key W press").split()[3])
    released = float(paraview.wait_for("key W release").split()[3])
    held = released - pressed
    print("W held %.3f s by the plugin's clock, %.3f s asked, xdotool ran %.3f s" % (held, seconds, run))
    assert seconds - 0.1 <= held <= run + 0.1, (held, seconds, run)
    rest = fields(paraview.wait_for("rest", timeout=120.0))
    return start, rest, held


def tap_w(paraview):
    """A tap of W (xdotool's press and release, milliseconds apart) from a
    camera at rest: the poses when the motion started and at its rest."""
    paraview.skip()
    xdotool("key", "--delay", "0", "w")
    return fields(paraview.wait_for("moving")), fields(paraview.wait_for("rest", timeout=120.0))


def bracket(start, preset, held, friction_factor=None):
    """Where the library's model comes to rest for the plugin's hold: its
    steps (TimeStep, 1/240 s) take a key's share of the step the release
    falls in, the reference's whole steps of full push. The same push, laid
    out a little differently over the last step: when the hold is within a
    hair of a whole number of steps, the reference's step more gives the
    same push and can go a hair less far (1e-6 relative seen). So the
    plugin's distance lies between the reference's for two steps less and
    two steps more (a step's push is 0.3% of the distance here)."""
    from physcam import vtkPhysicalCameraParameters
    step = 2.0 * vtkPhysicalCameraParameters().GetTimeStep()
    length = start["length"][0]
    near = reference_rest(start, length, preset, max(0.0, held - step), friction_factor)
    far = reference_rest(start, length, preset, held + step, friction_factor)
    return start["position"][2] - near[2], start["position"][2] - far[2]


def reference_rest(start, length, preset, held, friction_factor=None):
    """Where the library's model comes to rest from the pose start after W
    (full push along -z of the camera) held for `held` seconds: the same
    model, parameters and steps as the plugin's."""
    from physcam import vtkInteractorStylePhysicalCamera
    from vtkmodules.vtkRenderingCore import vtkRenderer
    renderer = vtkRenderer()
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*start["position"])
    camera.SetFocalPoint(*start["focal"])
    camera.SetViewUp(*start["up"])
    style = vtkInteractorStylePhysicalCamera()
    style.AutoCharacteristicLengthOff()
    style.SetDefaultRenderer(renderer)
    parameters = style.GetParameters()
    parameters.SetCharacteristicLength(length)
    assert parameters.ApplyPreset(preset)
    if friction_factor is not None:
        # As the panel's slider at its right end: two decades up, the axes'
        # ratios kept (PhysCamSliders.h's Apply).
        v = [0.0, 0.0, 0.0]
        parameters.GetAxisParameter("ViscousFriction", v)
        largest = max(v)
        target = 10.0 ** (math.log10(largest) + (1.0 - 0.5) * 4.0)
        parameters.SetAxisParameter("ViscousFriction", [x * (target / largest) for x in v])
    assert style.Advance(0.0)
    style.SetDeviceInput([0.0, 0.0, -1.0, 0.0, 0.0, 0.0])
    assert style.Advance(held)
    style.SetDeviceInput([0.0] * 6)
    for _ in range(6000):
        assert style.Advance(0.01)
        if style.IsAtRest():
            break
    return camera.GetPosition()


@pytest.fixture
def folder(tmp_path):
    assert os.path.isdir(PLUGIN_DIR), "PHYSCAM_PARAVIEW_PLUGIN_DIR is not the plugin's folder"
    assert os.environ.get("DISPLAY"), "no X display (the suite runs this under Xvfb)"
    return str(tmp_path)


def test_a_held_key_flies_the_view_for_as_long_as_it_is_held(folder):
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        paraview.wait_for_quiet()
        before = screenshot(os.path.join(folder, "before.png"))
        # Held 1.5 s: longer than X's auto-repeat delay (0.66 s), so that
        # repeats come; they are not presses or releases of their own.
        start, rest, held = fly_forward(paraview, view, 1.5, click=None)
        after = screenshot(os.path.join(folder, "after.png"))
    finally:
        paraview.close()
    # The characteristic length is the diagonal of the data's bounds: the
    # sphere's, [-2, 2] on each axis (its points reach the poles on z and,
    # with 32 steps of longitude, ±2 on x and ±2·cos(π/32)... on y: within 1%).
    assert abs(start["length"][0] - 4.0 * math.sqrt(3.0)) < 0.01 * 4.0 * math.sqrt(3.0), start
    # Straight ahead: ParaView's reset camera looks down -z at the sphere, and
    # W pushes along the view direction only.
    moved = [b - a for a, b in zip(start["position"], rest["position"])]
    assert abs(moved[0]) < 1e-9 and abs(moved[1]) < 1e-9, moved
    assert moved[2] < 0.0, moved
    assert rest["up"] == start["up"], (start, rest)
    # As far as the library's model goes for the time the model had the key
    # held (fly_forward checks that hold against X's), to two steps.
    low, high = bracket(start, start["preset"], held)
    travelled = -moved[2]
    print("travelled %.4f within [%.4f, %.4f], held %.3f s" % (travelled, low, high, held))
    assert low <= travelled <= high, (travelled, low, high, held)
    # The screenshots: nearer, the sphere covers more of the view.
    assert sphere_pixels(after, view) > 1.2 * sphere_pixels(before, view), \
        (sphere_pixels(before, view), sphere_pixels(after, view))


def test_a_key_held_through_fast_repeats_is_one_press_and_one_release(folder):
    """X repeats a held key as a release and a press with one time stamp;
    Qt calls such a release a repeat only when it finds the press right
    behind it in its queue, which on a busy machine it may not have read yet.
    Here X repeats every 4 ms from 40 ms on (some 360 pairs in a hold of
    1.5 s) while two busy loops load the machine: the plugin still takes one
    press and one release, as far apart as X's own, and the flight goes as
    far as the library's model goes for that hold."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        paraview.wait_for_quiet()
        with key_repeat(40, 4), busy_cores(2):
            start, rest, held = fly_forward(paraview, view, 1.5, click=None)
        keys = [l for l in paraview.seen if l.startswith("key W")]
    finally:
        paraview.close()
    print("\n".join(keys))
    assert [k.split()[2] for k in keys] == ["press", "release"], keys
    low, high = bracket(start, start["preset"], held)
    travelled = start["position"][2] - rest["position"][2]
    print("travelled %.4f within [%.4f, %.4f], held %.3f s" % (travelled, low, high, held))
    assert low <= travelled <= high, (travelled, low, high, held)


def test_the_keys_paraview_binds_to_its_selection_modes_fly_the_view(folder):
    """ParaView's view frame binds S, D and F (with G and B) to its selection
    modes; in the view they are the plugin's keys: back, right and down.
    In the velocity preset (key 1, every axis free: flying-vehicle locks the
    sideways ones), each held 0.3 s moves the camera along its own axis only
    (ParaView's reset camera looks down -z with +y up: back is +z, right +x,
    down -y)."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    moves = {}
    try:
        paraview.wait_for("started enabled 1")
        focused_view(paraview)
        paraview.wait_for_quiet()
        xdotool("key", "1")
        paraview.wait_for("preset velocity")
        for key, axis, sign in (("s", 2, 1.0), ("d", 0, 1.0), ("f", 1, -1.0)):
            paraview.wait_for_quiet()
            paraview.skip()
            xdotool("keydown", key, "sleep", "0.3", "keyup", key)
            start = fields(paraview.wait_for("moving"))
            paraview.wait_for("key %s press" % key.upper())
            rest = fields(paraview.wait_for("rest", timeout=120.0))
            moves[key] = ([b - a for a, b in zip(start["position"], rest["position"])], axis, sign)
    finally:
        paraview.close()
    for key, (moved, axis, sign) in moves.items():
        print("%s moved the camera by %s" % (key.upper(), moved))
        assert sign * moved[axis] > 0.1, (key, moved)
        assert all(abs(moved[a]) < 1e-9 for a in range(3) if a != axis), (key, moved)


def test_a_stall_beyond_five_seconds_steps_its_first_five_and_skips_the_rest(folder):
    """ParaView stopped for 7 s (SIGSTOP: its event loop does not run, as in
    a long filter or a server that does not answer) while S is held: the
    steps catch up the stall's first 5 s, as the library's style does, and
    the rest of it is skipped, what the keys did in it with it. S pushes
    back, away from the sphere: nothing is in the way. The flight goes as
    far as the library's model goes for the hold less what was skipped (the
    model is the same along +z as along -z), and short of the whole hold."""
    import signal
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        focused_view(paraview)
        paraview.wait_for_quiet()
        paraview.skip()
        xdotool("keydown", "s")
        try:
            start = fields(paraview.wait_for("moving"))
            pressed = float(paraview.wait_for("key S press").split()[3])
            paraview.process.send_signal(signal.SIGSTOP)
            try:
                time.sleep(7.0)  # the stall itself: ParaView does not run
            finally:
                paraview.process.send_signal(signal.SIGCONT)
            stall = paraview.wait_for("stall").split()
        finally:
            xdotool("keyup", "s")
        released = float(paraview.wait_for("key S release").split()[3])
        rest = fields(paraview.wait_for("rest", timeout=120.0))
    finally:
        paraview.close()
    # "stall T s: its first 5.000 s stepped, K s skipped"
    whole, stepped, skipped = float(stall[1]), float(stall[5]), float(stall[8])
    print("stall %.3f s, %.3f s stepped, %.3f s skipped; S held %.3f s" % (whole, stepped, skipped, released - pressed))
    assert stepped == 5.0 and 6.5 < whole < 20.0, stall
    assert abs(whole - stepped - skipped) < 2e-3, stall
    held = released - pressed - skipped
    low, high = bracket(start, start["preset"], held)
    travelled = rest["position"][2] - start["position"][2]
    print("travelled %.4f within [%.4f, %.4f] for %.3f s of hold stepped" % (travelled, low, high, held))
    assert low <= travelled <= high, (travelled, low, high, held)
    # Had the whole stall been stepped, the flight would be that much longer.
    whole_low, _ = bracket(start, start["preset"], released - pressed)
    assert travelled < whole_low, (travelled, whole_low)


def test_a_tap_gives_the_minimal_push(folder):
    """A tap of W (xdotool's press and release, milliseconds apart) pushes
    for the style's minimal push, 0.05 s from the press (KeyTimeline's
    MinimumPress): as far as the library's model goes for a push of 0.05 s.
    The motion's steps start at the press, so the whole push counts; it falls
    across the steps a little differently from the reference's whole steps
    (the same held time, at most a step's share moved between neighbours):
    within 1%."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        focused_view(paraview)
        paraview.wait_for_quiet()
        start, rest = tap_w(paraview)
    finally:
        paraview.close()
    travelled = start["position"][2] - rest["position"][2]
    minimal = start["position"][2] - reference_rest(start, start["length"][0], start["preset"], 0.05)[2]
    print("a tap: %.5f, the library's push of 0.05 s: %.5f" % (travelled, minimal))
    assert abs(travelled - minimal) <= 0.01 * minimal, (travelled, minimal)


def numbers_after(line, *words_before):
    """The three numbers after the words words_before of a reported line."""
    words = line.split()
    for i in range(len(words) - len(words_before)):
        if tuple(words[i:i + len(words_before)]) == words_before:
            at = i + len(words_before)
            return [float(v) for v in words[at:at + 3]]
    raise AssertionError("no %r in %r" % (" ".join(words_before), line))


def test_the_target_key_walks_what_moves(folder):
    """T walks the targets (camera, light, representation, orbit): with no
    Light Inspector light the light is the light kit's key light, which a yaw
    turns (its azimuth about the camera grows, its elevation stays, the
    camera stays); W carries the active source's representation (its
    Position moves along the view, the camera stays where it was), and the
    orbit about the view's center of rotation turns the camera round it at
    its distance."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        focused_view(paraview)
        paraview.wait_for_quiet()
        paraview.skip()
        xdotool("key", "t")
        key = paraview.wait_for("target light (the light kit's key light)")
        elevation, azimuth = (float(v) for v in key.split()[-3::2])
        paraview.skip()
        xdotool("key", "--delay", "300", "Left")
        paraview.wait_for("moving")
        turned_line = paraview.wait_for("rest", timeout=120.0)
        turned = fields(turned_line)
        now_elevation, now_azimuth = (float(v) for v in turned_line.split()[-3::2])
        print("the key light turned from azimuth %.4f to %.4f (elevation %.6f, %.6f)"
              % (azimuth, now_azimuth, elevation, now_elevation))
        assert now_azimuth > azimuth + 1.0, (azimuth, now_azimuth)
        assert abs(now_elevation - elevation) < 1e-9, (elevation, now_elevation)
        paraview.skip()
        xdotool("key", "t")
        carried = paraview.wait_for("target representation")
        before = numbers_after(carried, "carried", "at")
        start, rest = tap_w(paraview)
        rest_line = paraview.last("rest")
        after = numbers_after(rest_line, "carried", "at")
        assert rest["position"] == start["position"] == turned["position"], "the camera stays"
        forward = [f - p for f, p in zip(start["focal"], start["position"])]
        step = [a - b for a, b in zip(after, before)]
        length = math.sqrt(sum(v * v for v in step))
        along = sum(a * b for a, b in zip(step, forward)) / math.sqrt(sum(v * v for v in forward))
        print("the representation carried %.4g along the view (of %.4g)" % (along, length))
        assert length > 0.0 and along > 0.999 * length, (step, forward)
        paraview.skip()
        xdotool("key", "t")
        pivot = numbers_after(paraview.wait_for("target orbit"), "orbit", "about")
        distance = math.dist(start["position"], pivot)
        paraview.skip()
        xdotool("key", "--delay", "300", "Left")
        paraview.wait_for("moving")
        orbited = fields(paraview.wait_for("rest", timeout=120.0))
        print("orbited from %s to %s about %s" % (start["position"], orbited["position"], pivot))
        assert math.dist(orbited["position"], start["position"]) > 1e-3 * distance
        assert abs(math.dist(orbited["position"], pivot) - distance) < 1e-9 * distance
        xdotool("key", "t")
        paraview.wait_for("target camera")
    finally:
        paraview.close()


def test_the_toolbar_turns_it_off_and_the_settings_keep_it(folder):
    home = home_without_welcome(os.path.join(folder, "home"))
    paraview = ParaView(folder, home)
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        # A preset by its key: 3 is the third of the library's presets.
        from physcam import vtkPhysicalCameraParameters
        xdotool("key", "3")
        third = vtkPhysicalCameraParameters.GetPresetName(2)
        paraview.wait_for("preset " + third)
        paraview.wait_for("rest")  # a new preset may move the camera, to rest again
        # Off, from the toolbar's button.
        enable = box(paraview.last("toolbar enable", where=lambda l: "enable hidden" not in l)[len("toolbar"):])
        xdotool("mousemove", str(enable[0] + enable[2] // 2), str(enable[1] + enable[3] // 2),
                "click", "1")
        paraview.wait_for("enabled 0")
        # Off: W reaches ParaView (which does nothing with it), not the model.
        xdotool("mousemove", str(view[0] + view[2] // 2), str(view[1] + view[3] // 2), "click", "1")
        xdotool("key", "--delay", "200", "w")
        xdotool("key", "2")
        # Nothing moved: the next line reported, after an "on" again, is that "on".
        xdotool("mousemove", str(enable[0] + enable[2] // 2), str(enable[1] + enable[3] // 2),
                "click", "1")
        line = paraview.wait_for("", where=lambda l: not l.startswith(("toolbar", "view", "panel")))
        assert line == "enabled 1", paraview.seen
        # At rest the timer is stopped: ParaView's process is idle (the
        # issue's figure: under 0.5% of a core). The redraws of the click
        # itself may still be under way on a busy machine: of three
        # consecutive windows of 2 s, one is idle (a running timer, 60 frames
        # a second, would leave none idle).
        shares = []
        for _ in range(3):
            shares.append(cpu_share_over(paraview.process.pid, 2.0))
            if shares[-1] < 0.005:
                break
        print("ParaView at rest: %s%% of a core" % ", ".join("%.2f" % (100.0 * v) for v in shares))
        assert min(shares) < 0.005, shares
        xdotool("mousemove", str(enable[0] + enable[2] // 2), str(enable[1] + enable[3] // 2),
                "click", "1")
        paraview.wait_for("enabled 0")
    finally:
        paraview.close()
    # ParaView's settings kept both: the next ParaView starts off, with that preset.
    again = os.path.join(folder, "again")
    os.makedirs(again)
    paraview = ParaView(again, home)
    try:
        line = paraview.wait_for("started")
        assert line == "started enabled 0 preset " + third, line
    finally:
        paraview.close()


def test_client_server_the_view_flies_with_the_server_rendering(folder):
    """With a pvserver rendering (the remote render threshold at 0: the
    client's renderer holds no geometry), the keys still fly the view, and
    the characteristic length is the data's, from its information."""
    home = home_without_welcome(os.path.join(folder, "home"))
    with socket.socket() as s:
        s.bind(("localhost", 0))
        port = s.getsockname()[1]
    # Its output to a file (a pipe nobody reads would fill and block it).
    server_log = os.path.join(folder, "pvserver.log")
    with open(server_log, "w") as log:
        server = subprocess.Popen(["pvserver", "--server-port=%d" % port],
                                  env=paraview_environment(home), stdout=log,
                                  stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 60.0
        while "Accepting connection" not in open(server_log).read():
            assert server.poll() is None and time.monotonic() < deadline, \
                "pvserver did not start listening"
            time.sleep(0.05)
        scene = ("from paraview.simple import GetSettingsProxy\n"
                 "GetSettingsProxy('RenderViewSettings').RemoteRenderThreshold = 0.0\n" + SCENE)
        paraview = ParaView(folder, home, scene, ["--server-url=cs://localhost:%d" % port])
        try:
            paraview.wait_for("started enabled 1")
            view = focused_view(paraview)
            start, rest, _ = fly_forward(paraview, view, 0.5, click=None)
            words = paraview.seen[-1].split() if paraview.seen[-1].startswith("rest") else []
            frames = int(words[words.index("frames") + 1])
            seconds = float(words[words.index("seconds") + 1])
            # At rest, once the still frame of the pose is drawn, nothing is
            # drawn: the server only answers ParaView's own polls (the memory
            # shown in the status bar), a few milliseconds a second, where
            # drawing 20 frames a second takes most of a core.
            paraview.wait_for("still frame")
            server_idle = cpu_share_over(server.pid, 4.0)
            print("client-server: %d frames in %.2f s of motion (%.1f a second); the server at "
                  "rest: %.2f%% of a core" % (frames, seconds, frames / seconds, 100.0 * server_idle))
            assert server_idle < 0.02, server_idle
            assert frames > 0
        finally:
            paraview.close()
    finally:
        server.terminate()
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()
    assert abs(start["length"][0] - 4.0 * math.sqrt(3.0)) < 0.01 * 4.0 * math.sqrt(3.0), start
    assert rest["position"][2] < start["position"][2], (start, rest)


def type_into(box, text):
    """A click into the field at box, all of its text replaced by text, and Return."""
    xdotool("mousemove", *centre(box), "click", "1")
    xdotool("key", "ctrl+a")
    xdotool("type", "--delay", "10", text)
    xdotool("key", "Return")


def places(line):
    """The named boxes of a reported "panel ..." line (those that show: a
    control on the page not shown, or scrolled away, is "NAME hidden")."""
    words = line.split()[1:]
    boxes = {}
    i = 0
    while i < len(words):
        if words[i + 1] == "hidden":
            i += 2
            continue
        boxes[words[i]] = [int(v) for v in words[i + 1:i + 5]]
        i += 5
    return boxes


def centre(b):
    return str(b[0] + b[2] // 2), str(b[1] + b[3] // 2)


def focused_window():
    return subprocess.run(["xdotool", "getwindowfocus"], check=True, timeout=30,
                          capture_output=True, text=True).stdout.strip()


def through_file_dialog(paraview, button, path, told, title=None, place=None, after="panel"):
    """A click on the panel's button (where it is now; or at place), then the
    path typed into the file dialog it opens (of that title), once the dialog
    has the keyboard focus (its window, not ParaView's); the line the plugin
    then reports, which starts with told."""
    # The dialog of this click, found by its title (the one before it may
    # still be closing, and without a window manager the focus does not go
    # back to ParaView's window in between), and the keyboard's: polled with
    # a deadline.
    title = title or "%s the physical camera's parameters" % ("Save" if button == "save" else "Load")
    xdotool("mousemove", *centre(place or places(paraview.last("panel"))[button]), "click", "1")
    end = time.monotonic() + 60.0
    while True:
        found = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", title],
                               timeout=30, capture_output=True, text=True).stdout.split()
        if found and focused_window() in found:
            break
        assert time.monotonic() < end, "no dialog '%s' took the focus (%s has it)" % (title, focused_window())
        time.sleep(0.05)
    dialog = focused_window()
    # Typed twice, the second time over all of the first: the first keys may
    # come before the dialog's file name field takes them.
    xdotool("type", "--delay", "10", path)
    xdotool("key", "ctrl+a")
    xdotool("type", "--delay", "10", path)
    # Return accepts; a completion list the field opened takes a Return for
    # itself: Return again until the plugin tells the outcome.
    for _ in range(4):
        xdotool("key", "Return")
        try:
            outcome = paraview.wait_for(told, timeout=5.0)
        except AssertionError:
            continue
        # The panel's places once its message is laid out (the plugin tells
        # them after every message): the next click goes where they are now.
        if after:
            paraview.wait_for(after)
        return outcome
    raise AssertionError("the file dialog did not give '%s' (the focus on %s); the plugin said:\n%s"
                         % (told, "the dialog still" if focused_window() == dialog else "another window",
                            "\n".join(paraview.seen[-12:])))


def test_the_panel_sets_the_parameters_and_saves_and_loads_them(folder):
    """The panel's slider of viscous friction moved to its right end (End):
    two decades more friction, and W then goes as far as the library's model
    with that friction goes. Saved through the file dialog, loaded back after
    the slider went down again: the parameters are the saved ones; a file that
    is no parameter file is refused, naming it, and changes nothing."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    saved, again, after_bad = (os.path.join(folder, n) for n in ("saved.json", "again.json", "after-bad.json"))
    bad = os.path.join(folder, "not-parameters.json")
    with open(bad, "w") as f:
        f.write("{ this is not json")
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        paraview.wait_for_quiet()
        panel = places(paraview.last("panel"))
        settled = len(paraview.lines())
        # The handle is in the middle (the scale is centred on the value): a
        # click there focuses the slider without moving it; End moves it to the right end.
        paraview.skip()
        xdotool("mousemove", *centre(panel["slider1"]), "click", "1")
        xdotool("key", "End")
        line = paraview.wait_for("slider 1 viscous friction")
        # Back into the view, and W held 1 s.
        start, rest, held = fly_forward(paraview, view, 1.0)
        through_file_dialog(paraview, "save", saved, "saved " + saved)
        # The slider down again (its scale centred on the new value once the
        # camera stopped), then the saved file loaded, and saved again.
        paraview.last("panel")
        xdotool("mousemove", *centre(panel["slider1"]), "click", "1")
        xdotool("key", "Home")
        paraview.wait_for("slider 1 viscous friction")
        through_file_dialog(paraview, "load", saved, "loaded " + saved)
        through_file_dialog(paraview, "save", again, "saved " + again)
        # Not a parameter file: refused, naming it; the parameters as they were.
        refusal = through_file_dialog(paraview, "load", bad, "not loaded")
        assert bad in refusal, refusal
        through_file_dialog(paraview, "save", after_bad, "saved " + after_bad)
        reported = paraview.lines()
    finally:
        paraview.close()
    # The messages (a refusal is longer than a path) never moved the controls:
    # every place told after the first is the first, and each message is one
    # report line (the refusal's reason, of several lines, read as one).
    controls = [n for n in panel if n in ("save", "load") or n.startswith("slider")]
    assert {"save", "load", "slider1"} <= set(controls), panel
    told = [places(l) for l in reported[settled:] if l.startswith("panel ")]
    assert told, "no place was told after the first"
    moved = [(n, p[n], panel[n]) for p in told for n in controls if n in p and p[n] != panel[n]]
    assert not moved, moved
    refused = [l for l in reported if l.startswith("not loaded")]
    assert len(refused) == 1 and "is not valid JSON" in refused[0] and "Line 1, Column 3" in refused[0], refused
    # Two decades of friction: the slider's title says 100 times the preset's.
    shown = float(line.split()[4])
    with open(saved) as f:
        document = json.load(f)
    text = json.dumps(document)
    assert "ViscousFriction" in text, text[:400]
    # The flight: as the library's model with that friction, for the time held.
    travelled = start["position"][2] - rest["position"][2]
    low, high = bracket(start, start["preset"], held, 100.0)
    free, _ = bracket(start, start["preset"], held)
    print("with the friction at %g: travelled %.4f within [%.4f, %.4f] (without: %.4f), held %.3f s"
          % (shown, travelled, low, high, free, held))
    assert low <= travelled <= high, (travelled, low, high, held)
    assert travelled < 0.5 * free
    # Loaded back: the same parameters as saved; the refused file changed nothing.
    with open(again) as f:
        assert json.load(f) == document
    with open(after_bad) as f:
        assert json.load(f) == document


def choose_field(paraview, entry):
    """The toolbar's field menu opened and entry chosen (by the keyboard, from
    the menu's top): the menu's entries."""
    field = places(paraview.last("toolbar", where=lambda l: " field " in l)
                   .replace("toolbar ", "panel ", 1))["field"]
    paraview.skip()
    xdotool("mousemove", *centre(field), "click", "1")
    entries = paraview.wait_for("field menu")[len("field menu "):].split(" | ")
    assert entry in entries, entries
    for _ in range(entries.index(entry) + 1):
        xdotool("key", "Down")
    xdotool("key", "Return")
    return entries


def test_the_field_menu_takes_a_pipeline_image_as_the_viscosity_field(folder):
    """The toolbar's field menu lists the point arrays of the pipeline's 3D
    images: the wavelet's RTData (values 37 to 277 around the sphere) as the
    viscosity field makes W go a fraction of the way; a field of negative
    values is refused, saying why, and the one in use stays; "no field" gives
    the free flight back, as far as the library's model goes."""
    scene = SCENE.replace('Show(sphere)\n', 'Show(sphere)\nfrom paraview.simple import Calculator, Wavelet\n'
                          'wavelet = Wavelet()\nwavelet.UpdatePipeline()\n'
                          'negative = Calculator(Input=wavelet, Function="-RTData", ResultArrayName="Negative")\n'
                          'negative.UpdatePipeline()\n')
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")), scene)

    def fly(view, seconds):
        start, rest, held = fly_forward(paraview, view, seconds)
        return start, start["position"][2] - rest["position"][2], held

    def choose(entry):
        return choose_field(paraview, entry)

    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        paraview.wait_for_quiet()
        entries = choose("Wavelet1 RTData")
        paraview.wait_for("field Wavelet1 RTData")
        _, slowed, _ = fly(view, 1.0)
        # A field the model refuses (negative viscosities): told, and the one
        # in use stays.
        choose("Calculator1 Negative")
        refusal = paraview.wait_for("field refused Calculator1 Negative")
        _, still, _ = fly(view, 1.0)
        choose("no field")
        paraview.wait_for("field none")
        start, free, held = fly(view, 1.0)
    finally:
        paraview.close()
    # Only the 3D images' arrays: the sphere (a polygonal surface) has none there.
    assert sorted(entries) == sorted(["no field", "Wavelet1 RTData", "Calculator1 RTData",
                                      "Calculator1 Negative"]), entries
    assert "values must be finite and >= 0" in refusal and "the previous field is kept" in refusal, refusal
    assert 0.0 < still < 0.2 * free, (still, free)
    low, high = bracket(start, start["preset"], held)
    print("W for 1 s: %.4f in the field, %.4f without it, within [%.4f, %.4f], held %.3f s"
          % (slowed, free, low, high, held))
    assert low <= free <= high, (free, low, high, held)
    assert 0.0 < slowed < 0.2 * free


def mapped_bytes(pid):
    """The address space the process maps now (VmSize), bytes."""
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmSize:"):
                return int(line.split()[1]) * 1024
    raise AssertionError("no VmSize for process %d" % pid)


def test_a_field_larger_than_the_client_can_hold_is_refused_and_the_one_in_use_stays(folder):
    """The client's memory is ParaView's address-space limit (ulimit -v), set
    on the running ParaView: 150 MiB beyond what it maps. A 256³ wavelet
    (16.7 million points, 64 MiB of RTData) needs three copies of its image
    and the model's float field, 256 MiB: refused before it is fetched,
    naming its size and what is available, and the field in use (the small
    wavelet's) stays: W still goes a fraction of the free flight. With the
    limit lifted, the same image is taken."""
    import resource
    scene = SCENE.replace('Show(sphere)\n', 'Show(sphere)\nfrom paraview.simple import Wavelet\n'
                          'small = Wavelet()\nsmall.UpdatePipeline()\n'
                          'large = Wavelet(WholeExtent=[-128, 127, -128, 127, -128, 127])\n'
                          'large.UpdatePipeline()\n')
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")), scene)
    pid = paraview.process.pid
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        paraview.wait_for_quiet()
        choose_field(paraview, "Wavelet1 RTData")
        paraview.wait_for("field Wavelet1 RTData")
        limit = mapped_bytes(pid) + 150 * 1024 * 1024
        resource.prlimit(pid, resource.RLIMIT_AS, (limit, resource.RLIM_INFINITY))
        try:
            choose_field(paraview, "Wavelet2 RTData")
            refusal = paraview.wait_for("field refused Wavelet2 RTData")
        finally:
            resource.prlimit(pid, resource.RLIMIT_AS, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))
        start, rest, held = fly_forward(paraview, view, 1.0)
        choose_field(paraview, "Wavelet2 RTData")
        taken = paraview.wait_for("field ", where=lambda l: "Wavelet2" in l)
    finally:
        paraview.close()
    print(refusal)
    assert "16777216 points" in refusal and "needs 256" in refusal and "available" in refusal, refusal
    assert "the previous field is kept" in refusal, refusal
    # The small wavelet's field still slows the flight (its values 37 to 277
    # around the sphere's view: a fraction of the free flight).
    travelled = start["position"][2] - rest["position"][2]
    free, _ = bracket(start, start["preset"], held)
    print("W for 1 s with the field kept: %.4f, free: %.4f" % (travelled, free))
    assert 0.0 < travelled < 0.2 * free, (travelled, free)
    assert taken == "field Wavelet2 RTData", taken


def test_paraview_turning_the_camera_during_a_flight_is_kept(folder):
    """W held, and meanwhile ParaView's own mouse binding (left drag: rotate)
    turns the camera: the plugin leaves the mouse to ParaView, sees the camera
    moved, stops its motion there and goes on from there: after the drag, W
    flies along the new view direction."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        # Focused with the middle button: a left click there just before the
        # left drag would make its press a double click.
        view = focused_view(paraview, button="2")
        paraview.wait_for_quiet()
        paraview.skip()
        x, y = centre(view)
        xdotool("mousemove", x, y)
        xdotool("keydown", "w")
        start = fields(paraview.wait_for("moving"))
        xdotool("mousedown", "1")
        for _ in range(12):
            xdotool("mousemove_relative", "--", "8", "0")
        xdotool("mouseup", "1")
        paraview.wait_for("camera moved by ParaView")
        time.sleep(1.0)  # the input itself: the key held on after the drag
        xdotool("keyup", "w")
        rest_line = paraview.wait_for("rest", timeout=120.0)
    finally:
        paraview.close()
    # The last pose ParaView set before the rest, and the rest.
    turns = [l for l in paraview.seen if l.startswith("camera moved by ParaView")]
    last = fields(turns[-1])
    rest = fields(rest_line)

    def unit(v):
        n = math.sqrt(sum(c * c for c in v))
        return [c / n for c in v]

    before = unit([f - p for f, p in zip(start["focal"], start["position"])])
    after = unit([f - p for f, p in zip(rest["focal"], rest["position"])])
    turned = math.degrees(math.acos(max(-1.0, min(1.0, sum(a * b for a, b in zip(before, after))))))
    flown = unit([r - p for r, p in zip(rest["position"], last["position"])])
    along = sum(a * b for a, b in zip(flown, after))
    print("ParaView turned the view %.1f degrees; then W flew along it (cos %.5f)" % (turned, along))
    assert turned > 5.0, (start, rest)
    assert along > 0.999, (last, rest)


def test_paraviews_camera_undo_takes_the_flight_back_and_the_next_flies_from_there(folder):
    """A flight of the plugin is one interaction on ParaView's camera undo
    stack (the plugin starts and ends it on the view's interactor): Edit >
    Camera Undo (Ctrl+B, a key the plugin leaves to ParaView) takes the view
    back to where the flight began, the sphere as small as before, and the
    next push flies from there."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        paraview.wait_for_quiet()
        before = sphere_pixels(screenshot(), view)
        start, rest, _ = fly_forward(paraview, view, 0.5, click=None)
        paraview.wait_for("still frame")
        flown = sphere_pixels(screenshot(), view)
        xdotool("key", "ctrl+b")
        # Undone: polled on the screen (ParaView tells nothing), with a deadline.
        end = time.monotonic() + 30.0
        while True:
            undone = sphere_pixels(screenshot(), view)
            if abs(undone - before) <= 0.02 * before:
                break
            assert time.monotonic() < end, (before, flown, undone)
            time.sleep(0.2)
        again, after = tap_w(paraview)
    finally:
        paraview.close()
    scale = math.dist(start["position"], start["focal"])
    print("sphere pixels %d before, %d flown, %d undone; the flight went from z %.4f to %.4f, "
          "the next began at %.4f" % (before, flown, undone, start["position"][2],
                                      rest["position"][2], again["position"][2]))
    # Flown about 1.1 of the 13.4 units to the sphere's centre: its area on
    # the screen grows as the square of the distance's ratio, about 1.18.
    assert flown > 1.1 * before, (before, flown)
    assert rest["position"][2] < start["position"][2] - 0.1, (start, rest)
    for key in ("position", "focal", "up"):
        assert math.dist(again[key], start[key]) < 1e-6 * scale, (key, start, again)
    assert after["position"][2] < again["position"][2], (again, after)


# Two render views side by side, the sphere in both, their cameras linked
# (ParaView's camera link), the first one active.
LINKED_SCENE = """
import os
from paraview.simple import (AddCameraLink, AssignViewToLayout, CreateView, GetActiveViewOrCreate,
                             GetLayout, ResetCamera, Render, SetActiveView, Show, Sphere)
sphere = Sphere(Radius=2.0, ThetaResolution=32, PhiResolution=32)
first = GetActiveViewOrCreate("RenderView")
Show(sphere, first)
layout = GetLayout(first)
layout.SplitHorizontal(0, 0.5)
second = CreateView("RenderView")
AssignViewToLayout(view=second, layout=layout, hint=2)
Show(sphere, second)
AddCameraLink(first, second, "flight")
SetActiveView(first)
ResetCamera(first)
Render(first)
Render(second)
with open(os.environ["PHYSCAM_SCENE_READY"], "w") as ready:
    ready.write("ready")
"""


def test_a_camera_link_carries_the_flight_and_its_other_view_moves_the_flight(folder):
    """Two views with linked cameras. W flies the first: the link carries
    the flight to the second (the same sphere, as large in both). Then W held
    again, and the mouse wheel over the second view (not clicked: the first
    keeps the keys) zooms it: the link moves the first view's camera, the
    plugin sees ParaView move it and flies on from there, so the zoom is
    kept: the flight and the zoom together go further than the hold alone
    could, and the two views still show the same."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")), scene=LINKED_SCENE)
    try:
        paraview.wait_for("started enabled 1")
        paraview.wait_for_scene()
        # The first view laid out beside the second (narrower than half the
        # screen), polled with a deadline; the second is as wide, to its right
        # beyond the splitter (a margin for it on either side).
        end = time.monotonic() + 60.0
        while box(paraview.last("view", where=lambda l: "hidden" not in l))[2] >= 640:
            assert time.monotonic() < end, "the views were never split:\n" + "\n".join(paraview.lines())
            time.sleep(0.1)
        view = focused_view(paraview)
        # Roughly where the second view is (to the right, beyond the splitter):
        # its own place is read at the end, when a click makes it active.
        guess = [view[0] + view[2] + 12, view[1], view[2] - 24, view[3]]
        paraview.wait_for_quiet()
        shots = {"before": screenshot()}
        start, rest, held = fly_forward(paraview, view, 1.0, click=None)
        paraview.wait_for("still frame")
        shots["flown"] = screenshot()
        # Again, with the wheel over the second view meanwhile.
        paraview.wait_for_quiet()
        paraview.skip()
        xdotool("mousemove", *centre(view))
        xdotool("keydown", "w")
        again = fields(paraview.wait_for("moving"))
        xdotool("mousemove", *centre(guess))
        xdotool("click", "--repeat", "2", "--delay", "60", "4")
        moved = fields(paraview.wait_for("camera moved by ParaView"))
        time.sleep(0.5)  # W held on after the zoom
        xdotool("keyup", "w")
        zoomed = fields(paraview.wait_for("rest", timeout=120.0))
        paraview.wait_for("still frame")
        shots["zoomed"] = screenshot()
        # The second view's place: a middle click (ParaView pans on a drag
        # only) makes it the active view, which the plugin reports.
        paraview.skip()
        xdotool("click", "2")
        second = box(paraview.wait_for("view", where=lambda l: "hidden" not in l and box(l)[0] > view[0]))
    finally:
        paraview.close()
    assert second[2:] == view[2:], (view, second)
    pixels = {k: [sphere_pixels(image, v) for v in (view, second)] for k, image in shots.items()}
    print("sphere pixels (first view, second view): %r" % pixels)
    before, flown, both = pixels["before"], pixels["flown"], pixels["zoomed"]
    # Flown about 2.2 of the 25.3 units to the sphere's centre (the views are
    # narrow, the reset camera far): its area grows about 1.2-fold.
    assert flown[0] > 1.1 * before[0], (before, flown)
    assert abs(flown[1] - flown[0]) <= 0.01 * flown[0], flown
    low, high = bracket(start, start["preset"], held)
    assert low <= start["position"][2] - rest["position"][2] <= high, (start, rest, low, high)
    # The second flight: W held about as long, plus the zoom (the wheel
    # dollies toward the focal point, here along minus z as W flies).
    travelled = again["position"][2] - zoomed["position"][2]
    print("the link moved the first view to z %.4f; with the zoom the flight went %.4f "
          "(a hold of %.3f s alone: at most %.4f)" % (moved["position"][2], travelled, held, high))
    assert moved["position"][2] < again["position"][2], (again, moved)
    assert travelled > 1.5 * high, (travelled, high)
    assert abs(both[1] - both[0]) <= 0.01 * both[0], both


# The sphere, and a camera animation of 40 frames that turns the view a
# quarter round the sphere (from the reset camera on +z to the same distance
# on +x, looking at the centre), ready to be played.
ANIMATED_SCENE = SCENE.replace("Render()\n", """Render()
from paraview.simple import CameraKeyFrame, GetAnimationScene, GetCameraTrack
view = GetActiveViewOrCreate("RenderView")
distance = view.CameraPosition[2]
track = GetCameraTrack(view=view)
track.Mode = "Interpolate Camera"
first = CameraKeyFrame(KeyTime=0.0, Position=list(view.CameraPosition),
                       FocalPoint=[0.0, 0.0, 0.0], ViewUp=[0.0, 1.0, 0.0])
last = CameraKeyFrame(KeyTime=1.0, Position=[distance, 0.0, 0.0],
                      FocalPoint=[0.0, 0.0, 0.0], ViewUp=[0.0, 1.0, 0.0])
track.KeyFrames = [first, last]
scene = GetAnimationScene()
scene.PlayMode = "Sequence"
scene.NumberOfFrames = 40
""", 1)


def test_an_animation_that_moves_the_camera_during_a_flight_is_followed(folder):
    """W held, and meanwhile ParaView's Play (a click on its button; the
    keys stay in the view) plays a camera animation that turns the view a
    quarter round the sphere: the plugin sees ParaView move the camera at its
    frames, lets it, and once the animation is over, W flies on along the
    animation's last view direction (+x to the centre: minus x)."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")), scene=ANIMATED_SCENE)
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        play = places(paraview.last("paraview controls", where=lambda l: "actionVCRPlay hidden" not in l)
                      .replace("paraview controls ", "panel ", 1))["actionVCRPlay"]
        paraview.wait_for_quiet()
        paraview.skip()
        xdotool("mousemove", *centre(view))
        xdotool("keydown", "w")
        start = fields(paraview.wait_for("moving"))
        xdotool("mousemove", *centre(play), "click", "1")
        distance = start["position"][2]
        end = [distance, 0.0, 0.0]
        # Played out: the animation's last frame seen by the plugin (ParaView
        # moving the camera there), with a deadline; then W held on.
        paraview.wait_for("camera moved by ParaView", timeout=120.0,
                          where=lambda l: math.dist(fields(l)["position"], end) < 1e-6 * distance)
        time.sleep(1.0)  # the input itself: W held on after the animation
        xdotool("keyup", "w")
        rest = fields(paraview.wait_for("rest", timeout=120.0))
    finally:
        paraview.close()
    moves = [fields(l) for l in paraview.seen if l.startswith("camera moved by ParaView")]
    last = moves[-1]
    print("ParaView moved the camera %d times; its last pose %r; at rest %r"
          % (len(moves), last["position"], rest["position"]))
    assert len(moves) >= 3, moves
    # The animation's end: on +x at the reset camera's distance, to 1e-6.
    assert math.dist(last["position"], [distance, 0.0, 0.0]) < 1e-6 * distance, last
    # Then W flew along minus x from there: forward, and nowhere else.
    assert rest["position"][0] < last["position"][0] - 0.01, (last, rest)
    assert abs(rest["position"][1]) < 1e-6 * distance and abs(rest["position"][2]) < 1e-6 * distance, rest


def test_a_key_released_elsewhere_ends_its_push(folder):
    """W held in the view, then the toolbar's field menu opened (it takes the
    keyboard): the release of W goes to the menu, and still ends the push
    (the camera comes to rest; had it been missed, W would push for ever)."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        paraview.wait_for_quiet()
        field = places(paraview.last("toolbar", where=lambda l: " field " in l)
                       .replace("toolbar ", "panel ", 1))["field"]
        paraview.skip()
        xdotool("mousemove", *centre(view))
        xdotool("keydown", "w")
        start = fields(paraview.wait_for("moving"))
        xdotool("mousemove", *centre(field), "click", "1")
        paraview.wait_for("field menu")
        xdotool("keyup", "w")
        rest = fields(paraview.wait_for("rest", timeout=120.0))
        xdotool("key", "Escape")
    finally:
        paraview.close()
    assert rest["position"][2] < start["position"][2], (start, rest)


def test_the_gui_python_scripts_the_plugins_model(folder):
    """ParaView's Python in the GUI (the scene script runs in the Python
    shell's interpreter) finds the plugin's model with
    vtkInteractorStylePhysicalCamera.GetApplicationStyle() and scripts it:
    a preset, a force, Advance, save. The view's camera flies as the
    library's model does for the same inputs, bit for bit (the same model)."""
    saved = os.path.join(folder, "scripted.json")
    script = SCENE.replace('with open(os.environ["PHYSCAM_SCENE_READY"], "w") as ready:\n',
                           SCRIPTED.format(saved=saved) +
                           'with open(os.environ["PHYSCAM_SCENE_READY"], "w") as ready:\n'
                           '    ready.write(scripted)\n', 1)
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")), script,
                        python=PLUGIN_PYTHON)
    try:
        paraview.wait_for_scene()
        with open(paraview.ready) as f:
            result = f.read().split("ready")[0].split()
    finally:
        paraview.close()
    assert result[0] == "scripted", result
    start = [float.fromhex(v) for v in result[1:10]]
    flown = [float.fromhex(v) for v in result[10:19]]
    # The library's model from the same pose, preset, length and inputs.
    from physcam import vtkInteractorStylePhysicalCamera
    from vtkmodules.vtkRenderingCore import vtkRenderer
    renderer = vtkRenderer()
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*start[0:3])
    camera.SetFocalPoint(*start[3:6])
    camera.SetViewUp(*start[6:9])
    style = vtkInteractorStylePhysicalCamera()
    style.AutoCharacteristicLengthOff()
    style.SetDefaultRenderer(renderer)
    style.GetParameters().SetCharacteristicLength(float.fromhex(result[19]))
    assert style.GetParameters().ApplyPreset("walk")
    style.ResetState()
    assert style.Advance(0.0)
    style.SetDrivingForce(0.0, 0.0, -1.0)
    assert style.Advance(1.5)
    library = list(camera.GetPosition()) + list(camera.GetFocalPoint()) + list(camera.GetViewUp())
    assert flown == library, (flown, library)
    assert flown[2] < start[2], (start, flown)
    with open(saved) as f:
        assert json.load(f)["format"] == "physcam-parameters"


# What the GUI's Python does with the plugin's model (inserted into SCENE).
SCRIPTED = """
from physcam_paraview import vtkInteractorStylePhysicalCamera
style = vtkInteractorStylePhysicalCamera.GetApplicationStyle()
camera = GetActiveViewOrCreate("RenderView").GetActiveCamera()
pose = lambda: list(camera.GetPosition()) + list(camera.GetFocalPoint()) + list(camera.GetViewUp())
start = pose()
length = style.GetParameters().GetCharacteristicLength()
style.GetParameters().ApplyPreset("walk")
style.ResetState()
style.Advance(0.0)
style.SetDrivingForce(0.0, 0.0, -1.0)
style.Advance(1.5)
style.SetDrivingForce(0.0, 0.0, 0.0)
Render()
style.GetParameters().Save({saved!r})
scripted = "scripted " + " ".join(v.hex() for v in start + pose()) + " " + length.hex() + " "
"""


def test_settings_that_cannot_be_written_are_told_once_and_the_users_file_is_kept(folder):
    """ParaView's settings folder taken by a file of the user's (so no
    settings file can be written there): the plugin, which writes each choice
    at once (the preset chosen at start among them), says once that the
    settings cannot be written and that the choices last only this session;
    it starts and runs its scene, and the user's file is untouched."""
    home = os.path.join(folder, "home")
    os.makedirs(os.path.join(home, ".config"))
    users = os.path.join(home, ".config", "ParaView")
    with open(users, "w") as f:
        f.write("the user's own file\n")
    paraview = ParaView(folder, home)
    try:
        told = paraview.wait_for("the settings cannot be written")
        paraview.wait_for("started enabled 1")
        paraview.wait_for_scene()
    finally:
        paraview.close()
    refusals = [l for l in paraview.lines() if l.startswith("the settings cannot be written")]
    print(told)
    assert len(refusals) == 1, refusals
    assert "ParaView5.11.0.ini (not writable)" in told and "only this session" in told, told
    with open(users) as f:
        assert f.read() == "the user's own file\n"


def test_a_report_file_that_is_a_fifo_is_refused_without_a_hang(folder):
    """PHYSCAM_PARAVIEW_REPORT naming a FIFO that nobody reads: the plugin
    opens it without blocking, refuses it once with why (in ParaView's
    messages), and ParaView goes on (its scene script runs and ends)."""
    fifo = os.path.join(folder, "report.txt")
    os.mkfifo(fifo)
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        assert paraview.report == fifo
        paraview.wait_for_scene(timeout=60.0)
        assert paraview.process.poll() is None
        end = time.monotonic() + 30.0
        while True:
            with open(os.path.join(folder, "paraview.log")) as f:
                log = f.read()
            if "PHYSCAM_PARAVIEW_REPORT" in log or time.monotonic() > end:
                break
            time.sleep(0.05)
    finally:
        paraview.close()
    refusals = [l for l in log.splitlines() if "PHYSCAM_PARAVIEW_REPORT" in l]
    # Told once (then no more reports are tried), naming the file and why: no
    # reader at the other end of the FIFO (ENXIO).
    assert len(refusals) == 1, log
    assert fifo in refusals[0] and "is refused" in refusals[0], refusals
    assert "No such device or address" in refusals[0], refusals
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


STATE_SCENE = SCENE.replace("Render()\n", "Render()\nfrom paraview.simple import SaveState\n"
                            "SaveState(os.environ['PHYSCAM_STATE'])\n")
def test_parameters_bound_to_a_state_file_are_restored_when_it_is_loaded(folder):
    """A parameter set bound to a state file (the inspect preset with a mass
    of 0.125 kg) comes back when ParaView loads that state, and the plugin
    says so; the panel's Bind button binds the parameters in use to the state
    loaded; a binding that is no parameter file is said, and nothing changes."""
    from physcam import vtkPhysicalCameraParameters
    state = os.path.join(folder, "sphere.pvsm")
    bindings = os.path.join(folder, "bindings")
    home = home_without_welcome(os.path.join(folder, "home"))
    first = os.path.join(folder, "first")
    os.makedirs(first)
    paraview = ParaView(first, home, scene=STATE_SCENE, environment={"PHYSCAM_STATE": state})
    try:
        paraview.wait_for_scene()
    finally:
        paraview.close()
    assert os.path.exists(state)
    bound = vtkPhysicalCameraParameters()
    bound.SetBindingFolder(bindings)
    assert bound.ApplyPreset("inspect")
    bound.SetMass(0.125)
    assert bound.BindToFile(state)
    binding = bound.GetBindingFile(state)

    second = os.path.join(folder, "second")
    os.makedirs(second)
    paraview = ParaView(second, home, scene=None, arguments=["--state=" + state],
                        environment={"PHYSCAM_BINDING_DIR": bindings})
    try:
        paraview.wait_for("parameters restored: those bound to " + state, timeout=120.0)
        # The panel's Bind: the parameters in use, to the state loaded.
        paraview.wait_for_quiet()
        os.remove(binding)
        xdotool("mousemove", *centre(places(paraview.last("panel"))["bind"]), "click", "1")
        paraview.wait_for("parameters bound to " + state + ": loading it restores them")
        again = vtkPhysicalCameraParameters()
        again.SetBindingFolder(bindings)
        assert again.RestoreBoundTo(state) == vtkPhysicalCameraParameters.RESTORED
        assert again.GetMass() == 0.125, again.GetMass()
    finally:
        paraview.close()

    with open(binding, "w") as f:
        f.write("{ not json")
    third = os.path.join(folder, "third")
    os.makedirs(third)
    paraview = ParaView(third, home, scene=None, arguments=["--state=" + state],
                        environment={"PHYSCAM_BINDING_DIR": bindings})
    try:
        line = paraview.wait_for("parameters bound to " + state + " refused", timeout=120.0)
        assert binding in line and "kept the parameters" in line, line
    finally:
        paraview.close()


def dialog_with_focus(title, timeout=60.0):
    """Until a window of this title is shown and has the keyboard focus (polled, with a deadline)."""
    end = time.monotonic() + timeout
    while True:
        found = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "^%s$" % title],
                               timeout=30, capture_output=True, text=True).stdout.split()
        if found and focused_window() in found:
            return found
        assert time.monotonic() < end, "no window '%s' took the focus" % title
        time.sleep(0.05)


def test_a_flight_recorded_from_the_toolbar_is_a_camera_track_that_plays_back(folder):
    """The toolbar's Record, W held for a second in the view, Record again:
    the flight is the view's camera track in the Animation View. Its first
    and last keyframes, read back from ParaView's proxies, are the poses
    flown at those times (to 1e-9 relative: a normalized key time times the
    scene's span rounds, the values are copied). ParaView's "First Frame"
    button then plays the track from its start: ParaView puts the view back
    on the first pose flown, where the next motion starts (W pressed again:
    the plugin's "moving" is the pose a motion starts from). ParaView's own
    File > Save Animation (its file dialog, then its options' OK) writes the
    track's frames: as many as the plugin said the scene has, 30 a second of
    the flight, the first and the last different (the camera moved)."""
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        view = focused_view(paraview)
        bar = places(paraview.last("toolbar enable", where=lambda l: "record hidden" not in l))
        controls = places(paraview.last("paraview controls",
                                        where=lambda l: "actionVCRFirstFrame hidden" not in l)
                          .replace("paraview controls ", "panel ", 1))
        paraview.wait_for_quiet()
        xdotool("mousemove", *centre(bar["record"]), "click", "1")
        paraview.wait_for("recording the flight")
        fly_forward(paraview, view, 1.0)
        xdotool("mousemove", *centre(bar["record"]), "click", "1")
        told = paraview.wait_for("camera track")
        first = paraview.wait_for("track keyframe 0 ").split()
        last = paraview.wait_for("track keyframe ").split()
        xdotool("mousemove", *centre(controls["actionVCRFirstFrame"]), "click", "1")
        xdotool("mousemove", *centre(view), "click", "1")
        paraview.skip()
        xdotool("keydown", "w", "sleep", "0.3", "keyup", "w")
        played = fields(paraview.wait_for("moving", timeout=60.0))
        paraview.wait_for_quiet()
        # Save Animation, from ParaView's File menu (Alt+F, then its mnemonic A).
        movie = os.path.join(folder, "movie.png")
        xdotool("key", "alt+f")
        xdotool("key", "a")
        dialog_with_focus("Save Animation")
        xdotool("type", "--delay", "10", movie)
        xdotool("key", "Return")
        dialog_with_focus("Save Animation Options")
        xdotool("key", "Return")
        frames = int(told.split("(")[1].split()[0])
        end = time.monotonic() + 180.0
        while len([f for f in os.listdir(folder) if f.startswith("movie.")]) < frames:
            assert time.monotonic() < end, "Save Animation wrote %d of %d frames" % (
                len([f for f in os.listdir(folder) if f.startswith("movie.")]), frames)
            time.sleep(0.2)
        written = sorted(f for f in os.listdir(folder) if f.startswith("movie."))
    finally:
        paraview.close()
    print("Save Animation: %d frames, %s ... %s" % (len(written), written[0], written[-1]))
    assert len(written) == frames, (len(written), frames)
    with open(os.path.join(folder, written[0]), "rb") as a, open(os.path.join(folder, written[-1]), "rb") as b:
        assert a.read() != b.read(), "the frames show the flight"
    print(told)
    count = int(told.split()[2])
    assert count >= 10, told  # a second of steps at the view's frame rate
    for line in (first, last):
        # track keyframe K time T flown T' key 9 values pose 9 values
        time_key, time_flown = float(line[4]), float(line[6])
        key = [float(v) for v in line[8:17]]
        pose = [float(v) for v in line[18:27]]
        assert abs(time_key - time_flown) <= 1e-9 * max(1.0, abs(time_flown)), line
        scale = max(abs(v) for v in pose)
        assert all(abs(a - b) <= 1e-9 * scale for a, b in zip(key, pose)), (key, pose)
    assert int(last[2]) == count - 1
    end = [float(v) for v in first[18:27]]
    flown = played["position"] + played["focal"] + played["up"]
    scale = max(abs(v) for v in end)
    assert all(abs(a - b) <= 1e-9 * scale for a, b in zip(flown, end)), (flown, end)


def test_a_camera_path_file_loaded_from_the_toolbar_is_the_views_camera_track(folder):
    """The toolbar's Load Path, through its file dialog: a path file with a
    NaN pose is refused by name (its line), and a good one, written by the
    library, becomes the view's camera track, its first and last keyframes
    the file's poses at their times."""
    from physcam import vtkPhysCamCameraPath
    good = os.path.join(folder, "flown.vtp")
    path = vtkPhysCamCameraPath()
    for n in range(40):
        assert path.AddPose(0.25 * n, [0.1 * n, 0.0, 12.0 - 0.2 * n], [0.1 * n, 0.0, 0.0],
                            [0.0, 1.0, 0.0], 30.0)
    assert path.WriteFile(good)
    bad = os.path.join(folder, "bad.txt")
    with open(bad, "w") as f:
        f.write("physcam-camera-path 1\n0 0 0 9 0 0 0 0 1 0 30\n1 0 nan 9 0 0 0 0 1 0 30\n")
    paraview = ParaView(folder, home_without_welcome(os.path.join(folder, "home")))
    try:
        paraview.wait_for("started enabled 1")
        focused_view(paraview)
        bar = places(paraview.last("toolbar enable", where=lambda l: "loadpath hidden" not in l))
        title = "Load a camera path into the Animation View"
        refused = through_file_dialog(paraview, "loadpath", bad, "no camera track", title=title,
                                      place=bar["loadpath"], after=None)
        told = through_file_dialog(paraview, "loadpath", good, "camera track", title=title,
                                   place=bar["loadpath"], after=None)
        first = paraview.wait_for("track keyframe 0 ").split()
        last = paraview.wait_for("track keyframe ").split()
    finally:
        paraview.close()
    print(refused)
    print(told)
    assert "bad.txt' line 3: a value is not a finite number" in refused, refused
    assert told.startswith("camera track: 40 keyframes of the 40 poses of flown.vtp over 9.75 s"), told
    for line, i in ((first, 0), (last, 39)):
        assert float(line[4]) == pytest.approx(0.25 * i, rel=1e-12, abs=1e-12), line
        key = [float(v) for v in line[8:17]]
        assert key == pytest.approx([0.1 * i, 0.0, 12.0 - 0.2 * i, 0.1 * i, 0.0, 0.0, 0.0, 1.0, 0.0],
                                    rel=1e-12, abs=1e-12), line
