"""Real X input into the real walkthrough window: xdotool's key events
(through the XTEST extension, as a keyboard gives them) under the test's X
server, the outcome read from what the program prints (its pose when the
window opens and each time the camera comes to rest, in full precision).

Every wait is on observable state (a line of the program's output, a window
that exists), with a deadline; no fixed sleep decides an outcome.

The expectation of a tap is the model's own: the parameters the program
used (saved with P, loaded here), a camera in the same pose, and a tap
given to the library's style through synthetic events. The real run may
differ from it only by where the press falls inside the fixed step (the
push is the same 0.05 s, shifted by a fraction of one 1/240 s step), which
moves the end point by far less than 1e-3 of the distance.
"""
import math
import os
import sys
import time

import pytest

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindowInteractor

from physcam import vtkInteractorStylePhysicalCamera, vtkPhysicalCameraParameters

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xwindow import WALKTHROUGH, Magellan, Program, turned, xdotool  # noqa: E402

def model_tap(parameters_file, start):
    """Where the library's style puts a camera in pose start after a tap of W,
    once it is at rest."""
    renderer = vtkRenderer()
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*start[0])
    camera.SetFocalPoint(*start[1])
    camera.SetViewUp(*start[2])
    style = vtkInteractorStylePhysicalCamera()
    style.SetAutoCharacteristicLength(False)
    style.SetDefaultRenderer(renderer)
    parameters = vtkPhysicalCameraParameters()
    assert parameters.Load(parameters_file)
    style.SetParameters(parameters)
    interactor = vtkRenderWindowInteractor()
    style.SetInteractor(interactor)
    assert style.Advance(0.0)
    for event in (vtkCommand.KeyPressEvent, vtkCommand.KeyReleaseEvent):
        interactor.SetKeySym("w")
        interactor.InvokeEvent(event)
    for _ in range(600):  # at most 60 s of coasting
        assert style.Advance(0.1)
        if style.IsAtRest():
            break
    assert style.IsAtRest()
    return camera.GetPosition()


def test_a_tap_moves_the_camera_by_the_minimal_push(folder):
    program = Program(folder)
    try:
        start = program.open_window()
        # The press and the release come a few milliseconds apart, between two frames.
        end = program.tap("w", start)
        xdotool("key", "p")
        program.wait_for("parameters saved to")
        program.escape()
    finally:
        program.close()
    moved = math.dist(start[0], end[0])
    expected = math.dist(start[0], model_tap(program.parameters, start))
    assert expected > 0.0
    print("tap: moved %.9f, the model %.9f" % (moved, expected))
    assert moved == pytest.approx(expected, rel=1e-3), (moved, expected)


def test_a_held_key_pushes_for_as_long_as_it_is_held(folder):
    program = Program(folder)
    try:
        start = program.open_window()
        # Held about 1 s: X's autorepeat sends release/press pairs meanwhile.
        xdotool("keydown", "w")
        time.sleep(1.0)
        xdotool("keyup", "w")
        end = program.wait_for_rest_away_from(start)
        xdotool("key", "p")
        program.wait_for("parameters saved to")
        program.escape()
    finally:
        program.close()
    moved = math.dist(start[0], end[0])
    tap = math.dist(start[0], model_tap(program.parameters, start))
    # A hold of about 1 s against a push of 0.05 s: far more than one tap
    # (walk: the speed saturates within about a second, so at least 4 taps' worth).
    print("hold: moved %.6f, a tap %.6f" % (moved, tap))
    assert moved > 4.0 * tap, (moved, tap)


SLOW_FRAMES_APP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "slow_frames_app.py")


def turn_in_slow_frames(folder, delay, act, stall=0.0):
    """The angle (degrees) that act(window) turns the slow-frames application
    whose frames take delay seconds, and its frame rate while moving. With
    stall, act begins while the application stalls that long."""
    command = [sys.executable, SLOW_FRAMES_APP, str(delay)] + ([str(stall)] if stall else [])
    program = Program(folder, command=command, name="slow-frames")
    try:
        start = program.open_window("PhysCam slow frames")
        if stall:
            program.wait_for("stalling")
        act(program.window)
        end = program.wait_for_rest_away_from(start, timeout=90.0)
        closed = program.escape("closed")
    finally:
        program.close()
    return turned(start, end), float(closed.split(",")[-1].split()[0])


def hold_left(window):
    xdotool("keydown", "Left")
    time.sleep(2.0)  # the user's hold, not a wait for the program
    xdotool("keyup", "Left")


def drag_right(window):
    """A left drag, 40 pixels to the right, held 1 s."""
    xdotool("mousemove", "--window", window, "160", "120")
    xdotool("mousedown", "1")
    xdotool("mousemove_relative", "--", "40", "0")
    time.sleep(1.0)  # the user's drag, not a wait for the program
    xdotool("mouseup", "1")


def light_and_slow(folder, act, what):
    """The turns act gives in the light scene and at about 3 frames a second
    (each frame 0.3 s slower), printed."""
    light, light_fps = turn_in_slow_frames(folder, 0.0, act)
    slow, slow_fps = turn_in_slow_frames(folder, 0.3, act)
    print("%s: %.2f degrees at %.0f fps, %.2f degrees at %.1f fps"
          % (what, light, light_fps, slow, slow_fps))
    assert slow_fps < 5.0, "the slow run was not slow"
    return light, slow


# A drag as well: the button's press and release and the pointer's motion
# keep the X server's times, so a slow frame neither lengthens nor shortens
# it. Within 2%: the drag's own length, timed by this test, varies by up to
# 20 ms of its second on a loaded machine; taken at the times the events
# were handled, a drag at 3 fps is off by up to a frame (0.3 s).
def test_a_drag_turns_the_same_at_a_slow_frame_rate(folder):
    light, slow = light_and_slow(folder, drag_right, "a 1 s drag")
    assert light > 5.0
    assert slow == pytest.approx(light, rel=0.02), (light, slow)


# A hold is a hold at any frame rate: the same 2 s of Left turn the camera by
# the same angle at full speed and at about 3 frames a second, within 5%
# (the hold itself, timed by this test, varies by a few milliseconds; key
# events queued behind a slow frame keep the X server's times).
def test_a_hold_turns_the_same_at_a_slow_frame_rate(folder):
    light, slow = light_and_slow(folder, hold_left, "2 s of Left")
    assert light > 10.0
    assert slow == pytest.approx(light, rel=0.05), (light, slow)


def turn_on_the_volume(folder):
    """The angle a 2 s hold of Left turns the walkthrough on the phantom
    volume in a large window, held from the moment the window opens (its
    first frames take seconds here: the key events wait behind them)."""
    volume = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data",
                          "phantom.vti")
    program = Program(folder, command=[WALKTHROUGH, "--size", "1200x900", "--quit-after", "120",
                                       volume])
    try:
        start = program.open_window(timeout=120.0)
        hold_left(program.window)
        end = program.wait_for_rest_away_from(start, timeout=120.0)
        closed = program.escape()
    finally:
        program.close()
    return turned(start, end), closed


# The same on the volume: the hold counts from its press also when the press
# waits behind the window's first, slow frames and the camera starts from rest.
def test_a_hold_turns_the_same_on_the_volume(folder):
    light, _ = turn_in_slow_frames(folder, 0.0, hold_left)
    volume, closed = turn_on_the_volume(folder)
    print("2 s of Left: %.2f degrees in the light scene, %.2f on the volume (%s)"
          % (light, volume, closed.split("(")[-1].split(")")[0]))
    assert volume == pytest.approx(light, rel=0.05), (light, volume)


# Input first: a hold given while the application stalls for 7 s waits in X's
# queue, press, autorepeat and release, and the interactor hands the events
# out one at a time with a look at its timers after each. A step taken
# between them would run the whole stall on the press alone (the release
# still queued) and turn the camera for 5 s (the longest catch-up) instead of
# 2 s: some 290 degrees, which the angle between the view directions (at most
# 180) shows as about 70. A step between an autorepeat release and its press
# would count the key up until the next frame. The step waits for the queue
# to be handled, and the hold turns as in the light scene, within the same 5%.
def test_a_hold_given_during_a_stall_turns_as_in_the_light_scene(folder):
    light, _ = turn_in_slow_frames(folder, 0.0, hold_left)
    stalled, _ = turn_in_slow_frames(folder, 0.0, hold_left, stall=7.0)
    print("2 s of Left: %.2f degrees in the light scene, %.2f given during a 7 s stall"
          % (light, stalled))
    assert stalled == pytest.approx(light, rel=0.05), (light, stalled)


def turn_by_the_device(folder, delay, stall=0.0):
    """The angle (degrees) a 1 s twist of a serial Magellan (about its
    vertical axis) turns the slow-frames application whose frames take delay
    seconds, and its frame rate while moving. With stall, the twist begins
    while the application stalls that long."""
    link = os.path.join(folder, "magellan")
    magellan = Magellan(link)
    command = [sys.executable, SLOW_FRAMES_APP, str(delay)] + ([str(stall)] if stall else []) + \
        ["--serial", link]
    program = Program(folder, command=command, name="slow-frames")
    try:
        start = program.open_window("PhysCam slow frames")
        program.wait_for("device: Magellan")
        if stall:
            program.wait_for("stalling")
        magellan.push([0, 0, 0, 0, 300, 0], 1.0)
        end = program.wait_for_rest_away_from(start, timeout=90.0)
        closed = program.escape("closed")
    finally:
        program.close()
        magellan.close()
    return turned(start, end), float(closed.split(",")[-1].split()[0])


# A stall longer than the longest catch-up (5 s): the steps after it cover its
# first 5 s, and the rest of it is dropped from the clock. A twist given at
# its start counts, as a key's hold does: the device's reports of those
# first 5 s are the steps' (had the steps taken the stall's last 5 s, this
# twist, over before them, would not turn the camera at all).
def test_a_device_twist_given_during_a_stall_turns_as_in_the_light_scene(folder):
    light, _ = turn_by_the_device(folder, 0.0)
    stalled, _ = turn_by_the_device(folder, 0.0, stall=7.0)
    print("a 1 s twist: %.2f degrees in the light scene, %.2f given during a 7 s stall"
          % (light, stalled))
    assert stalled == pytest.approx(light, rel=0.05), (light, stalled)


# A device's push counts for as long as it lasted at any frame rate, as a
# key's does: its reports keep the times they were read at, and each step,
# taken late after a slow frame, gets the report of its own time. Sampled as
# the frames come instead (each late step given the newest report), the twist
# counts from the wrong times, up to a frame (0.3 s of its 1 s) a side: here
# 77 degrees against 45. Within 5%: the twist's own length, timed by this
# test's player, varies by a report (16 ms) or two.
def test_a_device_push_turns_the_same_at_a_slow_frame_rate(folder):
    light, light_fps = turn_by_the_device(folder, 0.0)
    slow, slow_fps = turn_by_the_device(folder, 0.3)
    print("a 1 s twist: %.2f degrees at %.0f fps, %.2f degrees at %.1f fps"
          % (light, light_fps, slow, slow_fps))
    assert slow_fps < 5.0, "the slow run was not slow"
    assert light > 10.0
    assert slow == pytest.approx(light, rel=0.05), (light, slow)
