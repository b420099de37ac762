"""The walkthrough's targets with real X input (xdotool under the test's own X
server): T walks the cycle (the camera, the flashlight, the sculpture, the
orbit about the point under the pointer); W then carries the flashlight,
whose lit region moves on the screenshot while the camera stays; the orbit
keeps the picked point where it was on the screen. Outcomes come from what
the program prints (its poses and its targets' at each rest, in full
precision) and from its screenshots; every wait is on such output.
"""
import math
import os
import sys
import time

from vtkmodules.vtkRenderingCore import vtkCamera

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xwindow import Program, direction, dot, png_rows, pose, turned, xdotool  # noqa: E402

WIDTH, HEIGHT = 480, 300


def hold(key, seconds):
    xdotool("keydown", key)
    time.sleep(seconds)  # the user's hold, not a wait for the program
    xdotool("keyup", key)


def numbers_after(line, word, count=3):
    words = line.split()
    at = words.index(word)
    return [float(w.strip("()")) for w in words[at + 1:at + 1 + count]]


def lit(shot, dark, top=110):
    """The pixels the flashlight brightened: brighter by more than 40 (summed
    over the channels) than the same view without it, below the HUD's rows."""
    return {(x, y) for y in range(top, len(shot)) for x in range(len(shot[0]))
            if sum(shot[y][x]) - sum(dark[y][x]) > 40}


def centroid(pixels):
    return (sum(p[0] for p in pixels) / len(pixels), sum(p[1] for p in pixels) / len(pixels))


def screenshot(program, folder):
    """The Print key: the window now, as the program wrote it."""
    xdotool("key", "Print")
    line = program.wait_for("screenshot")
    return png_rows(os.path.join(folder, line.split()[-1]))


# T takes the flashlight; W carries it towards the corridor's wall it lights
# (the camera stays where it is), and the lit region moves on the screen:
# the cone's footprint on the wall shrinks round the light's axis as the
# light comes nearer. The screenshots are of one run, so the view without
# the light is the same view.
def test_w_carries_the_flashlight_and_its_light_moves(folder):
    # The user's own files, and a link, where Print writes: never written over.
    users = os.path.join(folder, "physcam-screenshot-001.png")
    with open(users, "w") as f:
        f.write("the user's")
    os.symlink(os.path.join(folder, "elsewhere.png"), os.path.join(folder, "physcam-screenshot-002.png"))
    program = Program(folder)
    try:
        start = program.open_window()
        xdotool("key", "h")
        program.wait_for("help hidden")
        hold("Left", 1.9)  # about 80 degrees: the corridor's west wall, a metre or two away
        facing = program.wait_for_rest_away_from(start)
        dark = screenshot(program, folder)
        assert program.seen[-1].endswith("physcam-screenshot-003.png"), program.seen[-1]
        xdotool("key", "t")
        program.wait_for("target flashlight")
        lamp = numbers_after(program.wait_for("flashlight:"), "position")
        taken = screenshot(program, folder)
        hold("w", 0.6)
        rest = program.wait_for("at rest")
        carried_to = numbers_after(program.wait_for("flashlight:"), "position")
        carried = screenshot(program, folder)
        program.escape()
    finally:
        program.close()
    with open(users) as f:
        assert f.read() == "the user's"
    assert not os.path.exists(os.path.join(folder, "elsewhere.png")), "nothing through the link"
    # W pushes the light along the view, the camera stays (its legs settle
    # the eye by nanometres at the first steps; the push went to the light).
    d, _, _ = direction(facing)
    step = [b - a for a, b in zip(lamp, carried_to)]
    length = math.hypot(*step)
    assert length > 0.2, step
    assert dot(step, d) > 0.99 * length, (step, d)
    assert math.dist(numbers_after(rest, "position"), facing[0]) < 1e-6, rest
    a, b = lit(taken, dark), lit(carried, dark)
    print("lit pixels: taken %d at %s, carried %d at %s" % (
        len(a), centroid(a) if a else None, len(b), centroid(b) if b else None))
    assert len(a) > 500 and len(b) > 100, (len(a), len(b))
    overlap = len(a & b) / len(a | b)
    print("overlap of the lit regions: %.2f" % overlap)
    assert overlap < 0.7, "the lit region did not move"


def project(pose, point):
    """A point on the window's screen (x right, y down from the top) with the
    walkthrough's camera (65 degrees), in pixels."""
    camera = vtkCamera()
    camera.SetPosition(*pose[0])
    camera.SetFocalPoint(*pose[1])
    camera.SetViewUp(*pose[2])
    camera.SetViewAngle(65.0)
    m = camera.GetCompositeProjectionTransformMatrix(WIDTH / HEIGHT, -1.0, 1.0)
    h = [sum(m.GetElement(i, j) * v for j, v in enumerate(list(point) + [1.0])) for i in range(4)]
    ndc = [h[0] / h[3], h[1] / h[3]]
    return ((ndc[0] + 1.0) * 0.5 * WIDTH, HEIGHT - (ndc[1] + 1.0) * 0.5 * HEIGHT)


# T three times reaches the orbit, about the point under the pointer: the
# pivot is that point on the screen, and a held yaw turns the view about it
# while it stays there (within half a pixel) at the same distance.
def test_the_orbit_keeps_the_picked_point_on_screen(folder):
    program = Program(folder)
    try:
        start = program.open_window()
        xdotool("mousemove", "--window", program.window, "300", "170")
        for target in ("flashlight", "sculpture"):
            xdotool("key", "t")
            program.wait_for("target " + target)
        xdotool("key", "t")
        pivot = numbers_after(program.wait_for("target orbit"), "pivot")
        # The camera at rest about it (the walk's legs may still have been
        # settling the eye when the orbit was taken: a translation, which an
        # orbit carries as the camera would): the start of a pure turn.
        start = pose(program.wait_for("orbit:"))
        picked = project(start, pivot)
        print("the pivot %s at %.2f %.2f on the screen" % (pivot, picked[0], picked[1]))
        assert math.dist(picked, (300.0, 170.0)) < 1.5, picked
        distance = math.dist(start[0], pivot)
        hold("Left", 1.0)
        end = program.wait_for_rest_away_from(start)
        seen = project(end, pivot)
        angle = turned(start, end)
        print("turned %.2f degrees; the pivot at %.3f %.3f" % (angle, seen[0], seen[1]))
        assert angle > 5.0, angle
        assert math.dist(seen, picked) < 0.5, (seen, picked)
        assert abs(math.dist(end[0], pivot) - distance) < 1e-6 * distance
        # A yaw: the view up stays, the eye went round the pivot.
        _, u0, _ = direction(start)
        _, u1, _ = direction(end)
        assert abs(dot(u0, u1) - 1.0) < 1e-9
        assert math.dist(start[0], end[0]) > 0.05
        xdotool("key", "t")
        program.wait_for("target camera")
        program.escape()
    finally:
        program.close()
