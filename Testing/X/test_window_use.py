"""The walkthrough's window used as a user uses it, with real X input
(xdotool, through XTEST) under the test's own X server: every key of the
style's table tapped and held, the mouse dragged and its wheel turned,
coasting and the brake, the walkthrough's own keys (H, C, P, O, V), the
presets 1...0, Escape, the CPU it takes at rest with and without a 6-DOF
device (a serial Magellan played through a pseudo-terminal). Outcomes come
from what the program prints (its pose at each rest, in full precision, and
what its status line says), from the files it writes and from its
screenshot; every wait is on such output, with a deadline.
"""
import json
import math
import os
import shutil
import sys
import time

import pytest

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from physcam import vtkPhysicalCameraParameters

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xwindow import (  # noqa: E402
    Magellan, Program, cpu_share_over, direction, dot, png_rows, pose, turned, xdotool)


def walkthrough(folder, *args):
    return Program(folder, *args)


def hold(key, seconds):
    xdotool("keydown", key)
    time.sleep(seconds)  # the user's hold, not a wait for the program
    xdotool("keyup", key)


def moved(a, b):
    return math.dist(a[0], b[0])


def rolled(a, b):
    _, ua, _ = direction(a)
    _, ub, _ = direction(b)
    return math.degrees(math.acos(max(-1.0, min(1.0, dot(ua, ub)))))


# What each key does, in the frame of the pose it starts from: (key, what
# moves, the vector of the start frame the motion goes along).
TRANSLATIONS = [("w", "forward"), ("s", "back"), ("a", "left"), ("d", "right"),
                ("r", "up"), ("f", "down")]
ROTATIONS = [("Left", "yaw left"), ("Right", "yaw right"), ("Up", "pitch up"),
             ("Down", "pitch down"), ("q", "roll left"), ("e", "roll right")]


def along(start, what):
    d, u, right = direction(start)
    return {
        "forward": d, "back": [-v for v in d], "left": [-v for v in right], "right": right,
        "up": u, "down": [-v for v in u]}[what]


def check_translation(start, end, what):
    step = [b - a for a, b in zip(start[0], end[0])]
    length = math.hypot(*step)
    assert length > 0.0, "%s: the camera did not move" % what
    # Along the key's axis, within the model's rounding (no other push).
    assert dot(step, along(start, what)) > 0.999 * length, (what, step)
    return length


def check_rotation(start, end, what):
    d0, u0, right0 = direction(start)
    d1, u1, _ = direction(end)
    assert moved(start, end) < 1e-9, "%s moved the camera's position" % what
    if what.startswith("yaw"):
        side = dot(d1, right0)
        angle = turned(start, end)
        assert (side < 0.0) == (what == "yaw left") and abs(dot(u1, u0) - 1.0) < 1e-9, what
    elif what.startswith("pitch"):
        side = dot(d1, u0)
        angle = turned(start, end)
        assert (side > 0.0) == (what == "pitch up"), what
    else:
        side = dot(u1, right0)
        angle = rolled(start, end)
        assert (side < 0.0) == (what == "roll left") and abs(dot(d1, d0) - 1.0) < 1e-9, what
    assert angle > 0.0, "%s: the camera did not turn" % what
    return angle


# Each key of the README's table, tapped and then held: a tap moves the
# camera along the key's own axis, a hold of 0.4 s much further (8 times the
# 0.05 s of a tap's minimal push: at least 3 times as far once friction
# has its share).
def test_every_key_tapped_and_held(folder):
    program = walkthrough(folder, "--preset", "velocity")
    try:
        at = program.open_window()
        report = []
        for key, what in TRANSLATIONS + ROTATIONS:
            check = check_translation if (key, what) in TRANSLATIONS else check_rotation
            tapped = program.tap(key, at)
            tap = check(at, tapped, what)
            hold(key, 0.4)
            held = program.wait_for_rest_away_from(tapped)
            far = check(tapped, held, what)
            report.append("%-5s %-10s tap %.4f, hold %.4f" % (key, what, tap, far))
            assert far > 3.0 * tap, (key, tap, far)
            at = held
        print("\n".join(report))
        program.escape()
    finally:
        program.close()


# Shift triples the push: the same tap goes further with Shift held.
def test_shift_pushes_harder(folder):
    program = walkthrough(folder, "--preset", "velocity")
    try:
        start = program.open_window()
        plain_end = program.tap("w", start)
        shifted_end = program.tap("shift+w", plain_end)
        program.escape()
    finally:
        program.close()
    plain = check_translation(start, plain_end, "forward")
    shifted = check_translation(plain_end, shifted_end, "forward")
    print("tap %.5f, with Shift %.5f" % (plain, shifted))
    assert shifted > 2.0 * plain, (plain, shifted)


def hide_sliders(program):
    # The sliders are on by default; the mouse tests drag in the view.
    xdotool("key", "v")


def drag(window, button, dx, dy, seconds=0.5):
    xdotool("mousemove", "--window", window, "240", "150")
    xdotool("mousedown", str(button))
    xdotool("mousemove_relative", "--", str(dx), str(dy))
    time.sleep(seconds)  # the user's drag, not a wait for the program
    xdotool("mouseup", str(button))


# The mouse: left drag turns, right drag pushes, middle drag pans, the
# wheel gives a short push.
def test_mouse_drags_and_wheel(folder):
    # Without the viscosity field, so that forward and back are symmetric.
    program = walkthrough(folder, "--preset", "velocity", "--no-field")
    try:
        at = program.open_window()
        window = program.window
        parameters = saved(program)
        hide_sliders(program)
        drag(window, 1, 60, 0)  # left drag to the right: turns right
        turned_right = program.wait_for_rest_away_from(at)
        angle = check_rotation(at, turned_right, "yaw right")
        drag(window, 3, 0, -60)  # right drag up: forward
        pushed = program.wait_for_rest_away_from(turned_right)
        forward = check_translation(turned_right, pushed, "forward")
        drag(window, 2, 60, 0)  # middle drag to the right: pans right
        panned = program.wait_for_rest_away_from(pushed)
        right = check_translation(pushed, panned, "right")
        xdotool("click", "4")  # the wheel forward: a short push forward
        wheeled = program.wait_for_rest_away_from(panned)
        wheel = check_translation(panned, wheeled, "forward")
        xdotool("click", "5")  # and back
        back = check_translation(wheeled, program.wait_for_rest_away_from(wheeled), "back")
        program.escape()
    finally:
        program.close()
    print("drags: turn %.2f degrees, forward %.4f, pan %.4f; wheel %.4f forward, %.4f back"
          % (angle, forward, right, wheel, back))
    # The same pulse either way, on the style's clock, whenever the frames
    # come; the two ends may differ only by where each coast was found at
    # rest: below 1e-4 L/s, which friction would have carried on by at most
    # that speed times the time constant m / k.
    length = parameters["characteristicLength"]
    tau = parameters["mass"] / parameters["viscousFriction"][2]
    assert abs(back - wheel) <= 2.0 * 1e-4 * length * tau, (wheel, back)


def coast(folder, brake):
    """Distance from the start to the rest after a push, in the
    flying-vehicle metaphor (little friction: the camera coasts for
    seconds), and how long after the release the rest came, with or without
    the brake (Space) held while it coasts."""
    program = walkthrough(folder, "--preset", "flying-vehicle")
    try:
        start = program.open_window()
        hold("w", 0.3)
        released = time.monotonic()
        if brake:
            xdotool("keydown", "space")
        end = program.wait_for_rest_away_from(start, timeout=90.0)
        coasted = time.monotonic() - released
        if brake:
            xdotool("keyup", "space")
        program.escape()
    finally:
        program.close()
    return check_translation(start, end, "forward"), coasted


# Coasting after a release, then rest; the brake shortens it.
def test_coasting_comes_to_rest_and_the_brake_shortens_it(folder):
    free, free_time = coast(folder, brake=False)
    braked, braked_time = coast(folder, brake=True)
    print("coasting: %.3f in %.1f s; braking: %.3f in %.1f s"
          % (free, free_time, braked, braked_time))
    # The model, for 0.3 s of W: 0.72 further in 4.7 s coasting, 0.09 in 0.6 s braking.
    assert free_time > 1.0, "the camera did not coast"
    assert braked < 0.8 * free, (free, braked)
    assert braked_time < free_time, (free_time, braked_time)


def bright_pixels(png, x0, y0, x1, y1):
    """Pixels brighter than 230 in all channels in a box (x right, y down from the top)."""
    return pixels(png, x0, y0, x1, y1, lambda p: min(p[:3]) > 230)


def red(pixel):
    """The contact tag's red (the HUD's touching colour)."""
    return pixel[0] > 150 and pixel[1] < 100 and pixel[2] < 100


def pixels(png, x0, y0, x1, y1, keep):
    """Pixels of a box (x right, y down from the top) for which keep(rgb) holds."""
    rows = png_rows(png)
    return sum(1 for y in range(y0, y1) for x in range(x0, x1) if keep(rows[y][x]))


# H hides and shows the help overlay: told on standard output and seen in
# the window's last frame.
def test_help_key(folder):
    shots = []
    for presses in (0, 1, 2):
        shot = os.path.join(folder, "help-%d.png" % presses)
        program = walkthrough(folder, "--screenshot", shot)
        try:
            program.open_window()
            assert "physcam-walkthrough: help shown" in program.seen  # at the first frame
            for k in range(presses):
                xdotool("key", "h")
                program.wait_for("help hidden" if k % 2 == 0 else "help shown")
            program.escape()
        finally:
            program.close()
        # The help is drawn from (10, 10) at the bottom left, white on dark.
        shots.append(bright_pixels(shot, 10, 300 - 150, 470, 300 - 12))
    print("bright pixels in the help's corner: shown %d, hidden %d, shown again %d" % tuple(shots))
    assert shots[0] > 500 and shots[2] > 500
    assert shots[1] < 0.2 * shots[0]


def keyframes(path):
    """The keyframe lines of a camera path file (after its header line)."""
    with open(path) as f:
        lines = [line for line in f if line.strip() and not line.startswith("#")]
    assert lines[0].startswith("physcam-camera-path"), lines[:1]
    return lines[1:]


def polyline(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


# C starts recording the camera path and C again exports it: also when the
# camera did not move meanwhile (a one-pose path, which once crashed).
def test_camera_path_twice_with_and_without_moving(folder):
    program = walkthrough(folder)
    try:
        start = program.open_window()
        xdotool("key", "c")
        program.wait_for("recording the camera path")
        xdotool("key", "c")
        still = program.wait_for("camera path:")
        still_path = polyline(os.path.join(folder, "camera-path.vtp"))
        still_keys = keyframes(os.path.join(folder, "camera-path.txt"))
        xdotool("key", "c")
        program.wait_for("recording the camera path")
        hold("w", 0.6)
        program.wait_for_rest_away_from(start)
        xdotool("key", "c")
        walked = program.wait_for("camera path:")
        walked_path = polyline(os.path.join(folder, "camera-path.vtp"))
        walked_keys = keyframes(os.path.join(folder, "camera-path.txt"))
        program.escape()
    finally:
        program.close()
    print(still)
    print(walked)
    assert "1 keyframes" in still and len(still_keys) == 1
    assert still_path.GetNumberOfPoints() == 1 and still_path.GetNumberOfLines() == 0
    assert len(walked_keys) >= 2 and walked_path.GetNumberOfPoints() >= 2
    assert walked_path.GetNumberOfLines() == 1
    assert walked_path.GetCell(0).GetNumberOfPoints() == walked_path.GetNumberOfPoints()


def without_file_names(parameters):
    """Parameters as saved, without the names of the field files (named
    after the parameter file)."""
    for field in parameters.get("fields", []):
        field.pop("file", None)
    return parameters


def saved(program):
    xdotool("key", "p")
    program.wait_for("parameters saved to")
    with open(program.parameters) as f:
        return without_file_names(json.load(f))


def preset_as_saved(base_file, name, folder):
    """What the walkthrough saves after the preset name: the parameters it
    saved before (its characteristic length among them) with the preset applied."""
    parameters = vtkPhysicalCameraParameters()
    assert parameters.Load(base_file)
    assert parameters.ApplyPreset(name)
    out = os.path.join(folder, "expected-%s.json" % name)
    assert parameters.Save(out)
    with open(out) as f:
        return without_file_names(json.load(f))


# The presets on keys 1...0, and P and O: each key gives its preset (as
# saved by P), O loads what P saved, a file edited meanwhile included.
def test_presets_and_saving_and_loading(folder):
    program = walkthrough(folder)
    try:
        program.open_window()
        walk = saved(program)
        base = os.path.join(folder, "walk.json")
        shutil.copy(program.parameters, base)
        for index, key in enumerate("1234567890"):
            name = vtkPhysicalCameraParameters.GetPresetName(index)
            xdotool("key", key)
            assert saved(program) == preset_as_saved(base, name, folder), (key, name)
        # The user puts the walk parameters back in the file; O loads them.
        shutil.copy(base, program.parameters)
        xdotool("key", "o")
        program.wait_for("parameters loaded from")
        assert saved(program) == walk
        # A broken file: O keeps the parameters and says so.
        with open(program.parameters, "w") as f:
            f.write("{ not json")
        xdotool("key", "o")
        program.wait_for("could not load")
        assert saved(program) == walk
        program.escape()
    finally:
        program.close()


# B binds the parameters to the file opened: opening it again restores them
# and says so; a preset chosen on the command line wins, and says so; a
# binding that is no parameter file is said and changes nothing.
def test_parameters_bound_to_the_file_opened(folder, monkeypatch):
    from vtkmodules.vtkFiltersSources import vtkCubeSource
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    monkeypatch.setenv("PHYSCAM_BINDING_DIR", os.path.join(folder, "bindings"))
    scene = os.path.join(folder, "box.vtp")
    cube = vtkCubeSource()
    cube.SetXLength(8.0)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(cube.GetOutputPort())
    writer.SetFileName(scene)
    assert writer.Write() == 1

    program = walkthrough(folder, scene)
    try:
        program.open_window()
        velocity = saved(program)
        xdotool("key", "9")  # inspect
        xdotool("key", "b")
        program.wait_for("parameters bound to box.vtp")
        inspect = saved(program)
        assert inspect != velocity
        program.escape()
    finally:
        program.close()

    program = walkthrough(folder, scene)
    try:
        program.wait_for("restored the camera parameters bound to '%s'" % scene)
        program.open_window()
        assert saved(program) == inspect
        program.escape()
    finally:
        program.close()

    program = walkthrough(folder, scene, "--preset", "velocity")
    try:
        program.wait_for("kept the preset you chose")
        program.open_window()
        assert saved(program) == velocity
        program.escape()
    finally:
        program.close()

    binding = vtkPhysicalCameraParameters()
    path = binding.GetBindingFile(scene)
    with open(path, "w") as f:
        f.write("{ not json")
    program = walkthrough(folder, scene)
    try:
        line = program.wait_for("the parameters bound to '%s' were refused" % scene)
        assert path in line and "kept the preset" in line
        program.open_window()
        assert saved(program) == velocity
        program.escape()
    finally:
        program.close()


# The device's panel: its pages of sliders after the parameters' (Page Down).
# A click on the left end of the switch of tz turns that axis off: a push
# right and forward then moves the camera right only; a click on its right
# end turns it on again, and the same push moves it forward too. Each
# change takes effect at the next step.
def test_the_devices_axes_are_switched_in_its_panel(folder):
    link = os.path.join(folder, "magellan")
    magellan = Magellan(link)
    program = walkthrough(folder, "--serial", link)
    try:
        start = program.open_window()
        program.wait_for("device: Magellan")
        for _ in range(6):
            xdotool("key", "Next")
        program.wait_for("sliders 7 of 8: the device's axes on and off")
        width, height = 480, 300  # the window's size (Program's --size)
        row = 2  # tx, ty, tz
        y = str(int((1.0 - (0.86 - 0.1 * row)) * height))

        def click(fraction):
            xdotool("mousemove", "--window", program.window, str(int(fraction * width)), y)
            xdotool("click", "1")

        def moved_by_the_push(since):
            """The rest after a push, and the rest before it (the body may
            settle on its legs by a micrometre first)."""
            at = program.wait_for_rest_away_from(since)
            while moved(since, at) < 0.01:
                since, at = at, program.wait_for_rest_away_from(at)
            return since, at

        click(0.765)
        program.wait_for("tz  off")
        magellan.push([200, 0, -300, 0, 0, 0], 0.3)  # right and forward
        start, right = moved_by_the_push(start)
        check_translation(start, right, "right")
        click(0.965)
        program.wait_for("tz  on")
        magellan.push([200, 0, -300, 0, 0, 0], 0.3)
        right, both = moved_by_the_push(right)
        step = [b - a for a, b in zip(right[0], both[0])]
        assert dot(step, along(right, "forward")) > 0.5 * math.hypot(*step), step
        assert dot(step, along(right, "right")) > 0.2 * math.hypot(*step), step
        program.escape()
    finally:
        program.close()
        magellan.close()


# A valuator on a pair of the device's buttons and one on the wheel: a press
# of the Magellan's button 5 nudges the brake up by a twentieth of its four
# decades (a factor of 10^0.2), of button 4 down; a notch of the wheel
# forward nudges the threshold velocity up, and pushes nothing. Names that
# are no valuators are refused, naming them all.
def test_valuators_on_the_devices_buttons_and_the_wheel(folder):
    link = os.path.join(folder, "magellan")
    magellan = Magellan(link)
    program = walkthrough(folder, "--serial", link, "--button-valuator", "brake:4:5",
                          "--wheel-valuator", "threshold velocity")
    try:
        start = program.open_window()
        program.wait_for("device: Magellan")
        before = saved(program)
        magellan.press(1 << 4, 0.2)  # button 5
        factor = 10.0 ** 0.2
        deadline = time.monotonic() + 30.0
        while True:
            after = saved(program)
            if after["brakeMultiplier"] != before["brakeMultiplier"]:
                break
            assert time.monotonic() < deadline, "button 5 did not nudge the brake"
            time.sleep(0.1)
        assert math.isclose(after["brakeMultiplier"], before["brakeMultiplier"] * factor,
                            rel_tol=1e-9), (before["brakeMultiplier"], after["brakeMultiplier"])
        xdotool("mousemove", "--window", program.window, "120", "150")
        xdotool("click", "4")  # the wheel forward
        deadline = time.monotonic() + 30.0
        while True:
            wheeled = saved(program)
            if wheeled["thresholdVelocity"] != after["thresholdVelocity"]:
                break
            assert time.monotonic() < deadline, "the wheel did not nudge the threshold velocity"
            time.sleep(0.1)
        if after["thresholdVelocity"][0] > 0.0:
            assert math.isclose(wheeled["thresholdVelocity"][0],
                                after["thresholdVelocity"][0] * factor, rel_tol=1e-9)
        # No push: the camera never leaves where it stood.
        with pytest.raises(AssertionError, match="no 'at rest'"):
            program.wait_for_rest_away_from(start, timeout=2.0)
        program.escape()
    finally:
        program.close()
        magellan.close()
    for args, told in ((["--button-valuator", "colour:1:2"], "--button-valuator takes NAME:DOWN:UP"),
                       (["--button-valuator", "brake:3:3"], "--button-valuator takes"),
                       (["--wheel-valuator", "colour"], "--wheel-valuator takes a valuator")):
        refused = walkthrough(folder, *args)
        try:
            line = refused.wait_for(told)
            assert "threshold velocity" in line, line
            assert refused.process.wait(timeout=30) != 0
        finally:
            refused.close()


# Escape closes the window at once, with the usual exit line.
def test_escape_closes(folder):
    program = walkthrough(folder)
    try:
        program.open_window()
        closed = program.escape()
    finally:
        program.close()
    assert "frames rendered" in closed


# At rest the program sleeps: below 0.5% of a core, after the camera has
# moved and come to rest, without a device and with one (a Magellan on a
# pseudo-terminal that reports nothing while untouched). A touch of the
# device at rest still moves the camera at once: its reader wakes the
# window's event loop (three short pushes, each of which would most likely
# be missed entirely by a poll once a second).
@pytest.mark.parametrize("device", [False, True], ids=["no-device", "magellan"])
def test_cpu_at_rest(folder, device):
    magellan = None
    args = []
    if device:
        link = os.path.join(folder, "magellan")
        magellan = Magellan(link)
        args = ["--serial", link]
    program = walkthrough(folder, *args)
    try:
        start = program.open_window()
        if device:
            program.wait_for("device: Magellan")
        at = program.tap("w", start)
        time.sleep(1.5)  # the device's poll slows down a second after its last report
        share = cpu_share_over(program.process.pid, 6.0)
        print("CPU at rest (%s): %.2f%% of a core" % ("Magellan" if device else "no device",
                                                      100.0 * share))
        assert share < 0.005, share
        if device:
            for _ in range(3):
                magellan.push([0, 0, -300, 0, 0, 0], 0.15)  # pushed forward
                end = program.wait_for_rest_away_from(at)
                check_translation(at, end, "forward")
                at = end
        program.escape()
    finally:
        program.close()
        if magellan:
            magellan.close()


# Home: back to the first view, at rest (a tap from there goes where the
# first tap went); F1 toggles the help as H does.
def test_home_and_f1(folder):
    program = walkthrough(folder, "--preset", "velocity")
    try:
        start = program.open_window()
        first = program.tap("w", start)
        hold("Left", 0.3)
        hold("w", 0.5)
        away = program.wait_for_rest_away_from(first)
        xdotool("key", "Home")
        again = program.tap("w", away)
        xdotool("key", "F1")
        program.wait_for("help hidden")
        xdotool("key", "F1")
        program.wait_for("help shown")
        program.escape()
    finally:
        program.close()
    tap = check_translation(start, first, "forward")
    assert moved(start, away) > 3.0 * tap
    # From the first view, the same tap: the same end, to the model's rounding
    # and where the press falls inside a step (1e-3 of the distance).
    assert math.dist(again[0], first[0]) < 1e-3 * tap, (again, first)
    assert turned(again, first) < 1e-6


# The body in the window, on the walk preset of the building: held D (right)
# from the entrance, the camera walks into the corridor's east wall (its face
# at x = 1.3) and stays there, its centre the body's radius (0.25 m) away:
# x = 1.05. The face is a plane, whose distance the field holds exactly, so
# the rest is there to the contact's rounding. The eye stays 1.7 m up.
# The HUD's contact tag (about x 285-340, 36-54 px below the top of the 480 x 300
# window) is red while the body rests against the wall, and absent before
# the camera moves (it is grey then, or hidden: no red there).
def test_a_wall_stops_the_walk(folder):
    before = os.path.join(folder, "before.png")
    against = os.path.join(folder, "against.png")
    program = walkthrough(folder, "--screenshot", before)
    try:
        program.open_window()
        program.escape()
    finally:
        program.close()
    program = walkthrough(folder, "--screenshot", against)
    try:
        start = program.open_window()
        assert start[0] == [0.0, 1.7, -0.8], start
        hold("d", 2.5)
        end = program.wait_for_rest_away_from(start)
        program.escape()
    finally:
        program.close()
    print("against the wall at x = %.9f (y %.9f)" % (end[0][0], end[0][1]))
    assert abs(end[0][0] - 1.05) < 1e-5, end
    assert abs(end[0][1] - 1.7) < 1e-6, end
    assert abs(end[0][2] - start[0][2]) < 0.05, "the push went along x only"
    tag_before = pixels(before, 285, 34, 340, 56, red)
    tag_against = pixels(against, 285, 34, 340, 56, red)
    print("red pixels in the contact tag: before %d, against the wall %d" % (tag_before, tag_against))
    assert tag_before == 0
    assert tag_against > 100


# A file of the user's gets a body too: a 2 m cube seen from 10 m, explore
# preset (a body without gravity, radius 0.25·L/25 for L the scene's diagonal),
# and W held toward it: the camera stops the radius away from its face.
def test_a_file_collides_with_its_own_geometry(folder):
    from vtkmodules.vtkFiltersSources import vtkCubeSource
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    cube = vtkCubeSource()
    cube.SetXLength(2.0)
    cube.SetYLength(2.0)
    cube.SetZLength(2.0)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(folder, "cube.vtp"))
    writer.SetInputConnection(cube.GetOutputPort())
    assert writer.Write() == 1
    program = walkthrough(folder, "--preset", "explore", "--no-field", "cube.vtp")
    try:
        start = program.open_window()
        d, _, _ = direction(start)
        hold("w", 6.0)
        end = program.wait_for_rest_away_from(start, timeout=120.0)
        program.escape()
    finally:
        program.close()
    # The explore preset's radius: 0.25·L/25, L the cube's diagonal (2·sqrt 3).
    radius = 0.25 * 2.0 * math.sqrt(3.0) / 25.0
    # The distance from the eye to the cube (its nearest point).
    gap = math.sqrt(sum(max(abs(c) - 1.0, 0.0) ** 2 for c in end[0]))
    print("stopped %.6f from the cube (radius %.6f); moved %.3f" % (gap, radius, moved(start, end)))
    assert moved(start, end) > 1.0, "the camera flew toward the cube"
    assert abs(gap - radius) < 1e-3 * radius, (gap, radius, end)


# A round room of the user's (a closed cylinder of 128 sides, 2 m in radius,
# 2.5 m high), the explore preset's ball (no gravity, radius 0.25·L/25 for L
# the room's diagonal) started inside it 1.2 m off its axis, and W held: the
# push along -z brings the ball onto the wall 38° round from the point that
# faces the push, and the wall, curving into the slide, turns it along its
# curve instead of stopping it. So it slides round past that point, carried
# by its speed against the push, and rests on the wall (its centre the radius
# from the nearest face, the contact tag red) at the eye's height it started
# at. A slide that lost its speed at each turn of the wall would stop near
# where it first met it.
def test_a_round_rooms_wall_is_followed_round(folder):
    from vtkmodules.vtkFiltersCore import vtkImplicitPolyDataDistance
    from vtkmodules.vtkFiltersSources import vtkCylinderSource
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    room = vtkCylinderSource()
    room.SetRadius(2.0)
    room.SetHeight(2.5)
    room.SetResolution(128)
    room.SetCenter(0.0, 1.25, 0.0)
    room.Update()
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(folder, "room.vtp"))
    writer.SetInputConnection(room.GetOutputPort())
    assert writer.Write() == 1
    shot = os.path.join(folder, "round.png")
    program = walkthrough(folder, "--preset", "explore", "--no-field", "--inside", "1.2,1.25,0",
                          "--screenshot", shot, "room.vtp")
    try:
        start = program.open_window()
        assert start[0] == [1.2, 1.25, 0.0], start
        d, _, _ = direction(start)
        assert max(abs(a - b) for a, b in zip(d, [0.0, 0.0, -1.0])) < 1e-9, d
        hold("w", 4.0)
        end = program.wait_for_rest_away_from(start, timeout=120.0)
        program.escape()
    finally:
        program.close()
    radius = 0.25 * math.sqrt(4.0 ** 2 + 2.5 ** 2 + 4.0 ** 2) / 25.0
    distance = vtkImplicitPolyDataDistance()
    distance.SetInput(room.GetOutput())
    gap = abs(distance.EvaluateFunction(end[0]))
    x, y, z = end[0]
    first = math.degrees(math.asin(1.2 / (2.0 - radius)))
    at = math.degrees(math.atan2(x, -z))
    tag = pixels(shot, 285, 34, 340, 56, red)
    print("met the wall %.1f° round from the point facing the push, rested %.1f° round "
          "(%.3f m from the axis, %.6f from the wall, radius %.6f), y %.9f; red pixels in the "
          "contact tag %d" % (first, at, math.hypot(x, z), gap, radius, y, tag))
    assert at < -20.0, "the slide went round past the point facing the push"
    assert abs(gap - radius) < 1e-3 * radius, (gap, radius, end)
    assert abs(y - 1.25) < 1e-6, end
    assert tag > 20


# Inside a volume's cavity: the phantom's left ventricle (dark: below the
# iso-value 30, where the brain is 51), with --inside and a body that fits
# there. W held, then D: the body goes forward until a wall stops it, then
# slides along the walls; where it comes to rest the phantom's value at the
# eye is below 30 (it did not leave the cavity) and the contact tag is red.
def test_the_body_stays_in_a_volumes_cavity(folder):
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkProbeFilter
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    volume = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data",
                          "phantom.vti")
    shot = os.path.join(folder, "inside.png")
    # Without the slices: the HUD's contact tag is looked at, at 480 x 300.
    program = walkthrough(folder, "--inside", "22,1,1", "--iso", "30", "--no-slices",
                          "--screenshot", shot, volume)
    try:
        start = program.open_window(timeout=120.0)
        assert start[0] == [22.0, 1.0, 1.0], start
        hold("w", 3.0)
        hold("d", 3.0)
        end = program.wait_for_rest_away_from(start, timeout=120.0)
        program.escape()
    finally:
        program.close()
    reader = vtkXMLImageDataReader()
    reader.SetFileName(volume)
    reader.Update()
    at = vtkPoints()
    at.InsertNextPoint(end[0])
    probe = vtkPolyData()
    probe.SetPoints(at)
    sample = vtkProbeFilter()
    sample.SetInputData(probe)
    sample.SetSourceData(reader.GetOutput())
    sample.Update()
    value = sample.GetOutput().GetPointData().GetScalars().GetTuple1(0)
    # The contact tag's box: the HUD draws it at fixed pixels, whatever the
    # window's size (x 285 to 340, y 34 to 56 from the top).
    tag = pixels(shot, 285, 34, 340, 56, red)
    print("rested at %s, moved %.2f, the phantom's value there %.1f; red pixels in the "
          "contact tag %d" % (end[0], moved(start, end), value, tag))
    assert moved(start, end) > 2.0, "the pushes moved the camera"
    assert value < 30.0, "the eye is still in the dark cavity"
    assert tag > 20


def test_the_volumes_views_switch_and_a_click_on_a_slice_moves_the_camera(folder):
    """Inside the phantom's cavity (22,1,1: free up to x = 31, the wall's
    values 50 from x = 36 on, along +x in the axial plane): I walks the view
    surface -> volume -> both -> surface, each said, and the 3D view's pixels
    change with it (the walls lit from the eye, then the volume's
    rendering); on the axial slice (+x to the right, +y up, at the reported
    pixels per millimetre) a click 14 mm to the right of the camera's
    marker, in the wall, is refused, and one 4 mm to the right, in the
    cavity, sets the camera there, to within a pixel's millimetres; the
    sliders are in the 3D view beside the slices, and take a click; L hides
    the slices and shows them again."""
    volume = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data",
                          "phantom.vti")
    program = Program(folder, command=[
        os.environ["PHYSCAM_WALKTHROUGH"], "--size", "960x600", "--quit-after", "120",
        "--inside", "22,1,1", "--iso", "30", volume])
    try:
        start = program.open_window(timeout=120.0)
        words = program.wait_for("slices").split()
        axial = [float(v) for v in words[words.index("axial") + 1:words.index("axial") + 4]]
        x, y, scale = axial
        assert scale > 0.8, axial  # about a pixel a millimetre at 960 x 600
        window = program.window
        shots = []
        for said in ("view: volume", "view: both", "view: surface"):
            xdotool("mousemove", "--window", window, "300", "300")
            xdotool("key", "Print")
            shots.append(program.wait_for("screenshot").split()[-1])
            xdotool("key", "i")
            program.wait_for(said)
        # The view's centre in the surface view and in the volume view.
        rows = [png_rows(os.path.join(folder, shot)) for shot in shots[:2]]
        centre = [sum(sum(p) for row in r[250:350] for p in row[286:386]) / (100 * 100 * 3) for r in rows]
        print("the 3D view's centre: surface %.1f, volume %.1f" % tuple(centre))
        assert abs(centre[0] - centre[1]) > 5.0, centre
        # In the wall: refused, the camera where it was.
        xdotool("mousemove", "--window", window, str(round(x + 14 * scale)), str(round(y)), "click", "1")
        program.wait_for("the camera stays")
        # In the cavity: the camera there.
        xdotool("mousemove", "--window", window, str(round(x + 4 * scale)), str(round(y)), "click", "1")
        program.wait_for("camera set to")
        clicked = pose(program.wait_for("clicked"))
        print("clicked: the camera at %s" % clicked[0])
        assert abs(clicked[0][0] - 26.0) <= 1.5 / scale, clicked
        assert abs(clicked[0][1] - 1.0) <= 1.5 / scale, clicked
        assert clicked[1][0] - clicked[0][0] == pytest.approx(start[1][0] - start[0][0]), "looking the same way"
        # The sliders stay in the 3D view beside the slices (its 70% of the
        # window): the device panel's switch of tz, at its left end there
        # (0.765 of the view's width), turns that axis off.
        for _ in range(6):
            xdotool("key", "Next")
        program.wait_for("sliders 7 of 8: the device's axes on and off")
        xdotool("mousemove", "--window", window, str(int(0.765 * 0.7 * 960)),
                str(int((1.0 - (0.86 - 0.1 * 2)) * 600)), "click", "1")
        program.wait_for("tz  off")
        xdotool("key", "l")
        program.wait_for("slices hidden")
        xdotool("key", "l")
        program.wait_for("slices shown")
        program.escape()
    finally:
        program.close()
