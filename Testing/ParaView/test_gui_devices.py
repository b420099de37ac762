"""The ParaView plugin's devices in the GUI under Xvfb: a serial Magellan on
a pseudo-terminal, spacenavd on a socket, USB devices through the plugin's
own hidapi (both of their sides played), each found, driving the view,
unplugged and found again; the device page of the panel; a button that resets
the camera; a twist at a slow frame rate. The same ParaView, report and
helpers as test_gui.py (real X input from xdotool, outcomes from the report
and from screenshots; every wait on such a line, with a deadline)."""
import math
import os
import time

import pytest

# test_gui puts the real-X helpers (Testing/X) on the path.
from test_gui import (SCENE, ParaView, box, centre, fields, focused_view, folder,  # noqa: F401
                      home_without_welcome, places, screenshot, type_into)
from xwindow import Magellan, SpaceMouseWireless, SpaceNavigator, Spacenavd, xdotool  # noqa: E402


def test_a_device_flies_the_view_and_is_found_again_when_plugged_back(folder):
    """A serial Magellan (a pseudo-terminal that answers as the device does),
    set in ParaView's settings: found at start and shown in the toolbar,
    pushed forward it flies the view forward, and a touch of 0.1 s at rest is
    taken at once; unplugged, the plugin says so;
    plugged back, it is found again and drives again."""
    link = os.path.join(folder, "magellan")
    magellan = Magellan(link)
    home = home_without_welcome(os.path.join(folder, "home"), {"SerialPort": link})
    paraview = ParaView(folder, home)
    try:
        paraview.wait_for("started enabled 1")
        assert paraview.wait_for("device").startswith("device Magellan"), paraview.seen
        magellan.streaming.wait(timeout=30)
        focused_view(paraview)

        def pushed_forward():
            """The poses at the start and the rest of a push forward (minus z
            on the device is forward for the camera), from a camera at rest."""
            paraview.wait_for_quiet()
            paraview.skip()
            magellan.push([0, 0, -300, 0, 0, 0], 0.5)
            return fields(paraview.wait_for("moving")), fields(paraview.wait_for("rest", timeout=120.0))

        start, rest = pushed_forward()
        assert rest["position"][2] < start["position"][2] - 0.01, (start, rest)
        assert abs(rest["position"][0] - start["position"][0]) < 1e-6, (start, rest)
        # A touch of 0.1 s at rest: the plugin's timer looks only once a
        # second then, and the device's reader wakes the plugin at its first
        # report, so the touch is taken at once: its motion starts well
        # within the timer's second (a timer alone would miss nine touches in
        # ten). How far it goes depends on the frames that read the device
        # meanwhile (a machine busy enough to delay the first frame past the
        # touch reads it already let go): not asserted here.
        paraview.wait_for_quiet()
        paraview.skip()
        touched = time.monotonic()
        magellan.push([0, 0, -300, 0, 0, 0], 0.1)
        paraview.wait_for("moving")
        taken = time.monotonic() - touched
        paraview.wait_for("rest", timeout=120.0)
        print("a touch of 0.1 s taken after %.3f s (the report read every 0.05 s)" % taken)
        assert taken < 0.5, taken
        # Unplugged: said; plugged back: found again, and it drives again.
        magellan.close()
        paraview.wait_for("device unplugged")
        magellan = Magellan(link)
        assert paraview.wait_for("device").startswith("device Magellan"), paraview.seen
        magellan.streaming.wait(timeout=30)
        again, after = pushed_forward()
        assert after["position"][2] < again["position"][2] - 0.01, (again, after)
    finally:
        paraview.close()
        magellan.close()


def slow_scene(delay):
    """The sphere's scene, with every frame of the view taking delay seconds
    more (an observer of its renderer sleeps: a view as slow as a large
    volume in software)."""
    return SCENE.replace("Render()\n", """Render()
import time
if %r > 0:
    GetActiveViewOrCreate("RenderView").GetRenderer().AddObserver(
        "EndEvent", lambda caller, event: time.sleep(%r))
""" % (delay, delay), 1)


def twist_in_paraview(folder, delay):
    """The angle (degrees) a 1 s twist of a serial Magellan about its
    vertical axis turns the view whose frames take delay seconds more, and
    the frames a second while it moved."""
    os.makedirs(folder, exist_ok=True)
    link = os.path.join(folder, "magellan")
    magellan = Magellan(link)
    home = home_without_welcome(os.path.join(folder, "home"), {"SerialPort": link})
    paraview = ParaView(folder, home, scene=slow_scene(delay))
    try:
        paraview.wait_for("started enabled 1")
        assert paraview.wait_for("device").startswith("device Magellan"), paraview.seen
        magellan.streaming.wait(timeout=30)
        focused_view(paraview)
        paraview.wait_for_quiet()
        paraview.skip()
        magellan.push([0, 0, 0, 0, 300, 0], 1.0)
        start = fields(paraview.wait_for("moving"))
        rest_line = paraview.wait_for("rest", timeout=120.0)
    finally:
        paraview.close()
        magellan.close()
    rest = fields(rest_line)
    words = rest_line.split()
    frames = int(words[words.index("frames") + 1])
    seconds = float(words[words.index("seconds") + 1])

    def unit(v):
        n = math.sqrt(sum(c * c for c in v))
        return [c / n for c in v]

    before = unit([f - p for f, p in zip(start["focal"], start["position"])])
    after = unit([f - p for f, p in zip(rest["focal"], rest["position"])])
    cos = max(-1.0, min(1.0, sum(a * b for a, b in zip(before, after))))
    return math.degrees(math.acos(cos)), frames / seconds


def test_a_device_twist_turns_the_view_the_same_at_a_slow_frame_rate(folder):
    """The device's reports keep the times they came at, and each step of the
    model, taken late after a slow frame, gets the report of its own time:
    a 1 s twist turns the view as far at ParaView's own frame rate as when
    every frame takes 0.3 s more (3 frames a second). Within 5%, as for the
    library's window: the twist's own length, timed by the test's player,
    varies by a report (16 ms) or two."""
    light, light_fps = twist_in_paraview(os.path.join(folder, "light"), 0.0)
    slow, slow_fps = twist_in_paraview(os.path.join(folder, "slow"), 0.3)
    print("a 1 s twist: %.2f degrees at %.0f frames a second, %.2f degrees at %.1f"
          % (light, light_fps, slow, slow_fps))
    assert slow_fps < 5.0, "the slow run was not slow"
    assert light_fps > 2.0 * slow_fps, (light_fps, slow_fps)
    assert light > 10.0, light
    assert slow == pytest.approx(light, rel=0.05), (light, slow)


def test_spacenavd_flies_the_view_and_is_found_again_when_it_comes_back(folder):
    """spacenavd (its socket, at the path given in SPNAV_SOCKET, played by the
    test as the daemon plays it) with no serial port set: the plugin finds it
    at start and shows it; a push forward flies the view forward; the daemon
    stopped, the plugin says the connection was lost; the daemon back, it is
    found again and drives again."""
    path = os.path.join(folder, "spnav.sock")
    daemon = Spacenavd(path)
    home = home_without_welcome(os.path.join(folder, "home"))
    paraview = ParaView(folder, home, environment={"SPNAV_SOCKET": path})
    try:
        paraview.wait_for("started enabled 1")
        assert paraview.wait_for("device").startswith("device spacenavd"), paraview.seen
        assert daemon.connected.wait(timeout=30)
        focused_view(paraview)

        def pushed_forward():
            paraview.wait_for_quiet()
            paraview.skip()
            daemon.push([0, 0, 300, 0, 0, 0], 0.5)
            return fields(paraview.wait_for("moving")), fields(paraview.wait_for("rest", timeout=120.0))

        start, rest = pushed_forward()
        print("spacenavd pushed forward: z %.4f to %.4f" % (start["position"][2], rest["position"][2]))
        assert rest["position"][2] < start["position"][2] - 0.01, (start, rest)
        assert abs(rest["position"][0] - start["position"][0]) < 1e-6, (start, rest)
        assert abs(rest["position"][1] - start["position"][1]) < 1e-6, (start, rest)
        daemon.close()
        lost = paraview.wait_for("device", where=lambda l: "lost" in l or "unplugged" in l)
        daemon = Spacenavd(path)
        assert paraview.wait_for("device").startswith("device spacenavd"), paraview.seen
        assert daemon.connected.wait(timeout=30)
        again, after = pushed_forward()
        assert after["position"][2] < again["position"][2] - 0.01, (again, after)
    finally:
        paraview.close()
        daemon.close()
    print("when the daemon stopped: " + lost)


def device_page_shows(paraview, text, timeout=60.0):
    """Waits until the Device page's device line reads text (what the page
    shows, as the plugin reports it), and returns it."""
    end = time.monotonic() + timeout
    while True:
        shown = [l for l in paraview.lines() if l.startswith("tab device ")]
        if shown and shown[-1] == "tab device " + text:
            return shown[-1]
        assert time.monotonic() < end, "the Device page shows %r, not %r" % (
            shown[-1] if shown else None, text)
        time.sleep(0.05)


def device_line_pixels(paraview):
    """The Device page's device line as it is on the screen (grey levels)."""
    box = places(paraview.last("panel", where=lambda l: "deviceshown hidden" not in l))["deviceshown"]
    return list(screenshot().crop((box[0], box[1], box[0] + box[2], box[1] + box[3])).convert("L").getdata())


@pytest.mark.skipif(not os.environ.get("PHYSCAM_FAKE_HIDAPI"), reason="the played hidapi is not built")
def test_a_usb_device_through_hidapi_is_the_one_the_device_page_shows_and_is_found_again_when_plugged_back(folder):
    """A USB device reached through the plugin's own hidapi calls, both of
    its sides played (FakeHidapi.c, loaded before hidapi: what the kernel
    reads of its descriptors, and its reports both ways). A SpaceNavigator
    with a serial number of the test's: the Device page shows that model, its
    ids and that serial number; the plugin turns its LED on; pushed away from
    the user it flies the view forward, twisted it turns the view. Unplugged:
    said, the page shows none. Another device plugged in its place, a
    SpaceMouse Wireless with combined reports and a serial number of its own:
    the page shows it, and it flies the view."""
    path = os.path.join(folder, "usb-device.sock")
    # A serial number with markup in it: the page shows it as text.
    device = SpaceNavigator(path, serial="SN-<b>4711</b>")
    home = home_without_welcome(os.path.join(folder, "home"))
    played = {"LD_PRELOAD": os.environ["PHYSCAM_FAKE_HIDAPI"], "PHYSCAM_FAKE_HID_SOCKET": path}
    paraview = ParaView(folder, home, environment=played)
    try:
        paraview.wait_for("started enabled 1")
        assert paraview.wait_for("device").startswith("device SpaceNavigator"), paraview.seen
        assert device.connected.wait(timeout=30)
        device_page_shows(paraview, "SpaceNavigator, 046d:c626, serial SN-<b>4711</b>")
        # The host's side: the plugin wrote the LED's report (id 4, on).
        assert device.wait_written(b"\x04\x01"), device.written
        view = focused_view(paraview)
        # The Device page, on the screen: its device line has text.
        paraview.skip()
        xdotool("mousemove", *centre(places(paraview.last("panel"))["tab1"]), "click", "1")
        paraview.wait_for("panel", where=lambda l: "deviceshown hidden" not in l)
        navigator_pixels = device_line_pixels(paraview)
        assert min(navigator_pixels) < max(navigator_pixels) - 60, "the device line is blank"

        def pushed(played, translation, rotation):
            xdotool("mousemove", *centre(view), "click", "1")
            paraview.wait_for_quiet()
            paraview.skip()
            played.push(translation, rotation, 0.5)
            return fields(paraview.wait_for("moving")), fields(paraview.wait_for("rest", timeout=120.0))

        # Away from the user (minus y in the HID frame) is forward.
        start, rest = pushed(device, [0, -300, 0], [0, 0, 0])
        print("the SpaceNavigator pushed forward: z %.4f to %.4f" % (start["position"][2], rest["position"][2]))
        assert rest["position"][2] < start["position"][2] - 0.01, (start, rest)
        assert abs(rest["position"][0] - start["position"][0]) < 1e-6, (start, rest)
        # Twisted about its vertical axis (z in the HID frame, pressed down):
        # the view direction turns about the view's up, which stays.
        start, rest = pushed(device, [0, 0, 0], [0, 0, 300])
        before = [f - p for f, p in zip(start["focal"], start["position"])]
        after = [f - p for f, p in zip(rest["focal"], rest["position"])]
        cos = sum(a * b for a, b in zip(before, after)) / math.hypot(*before) / math.hypot(*after)
        turned = math.degrees(math.acos(max(-1.0, min(1.0, cos))))
        print("twisted: the view turned %.2f degrees" % turned)
        assert turned > 5.0, (start, rest)
        assert math.dist(rest["up"], start["up"]) < 1e-6, (start, rest)
        device.close()
        assert "unplugged" in paraview.wait_for("device", where=lambda l: "unplugged" in l or "lost" in l)
        device_page_shows(paraview, "none connected")
        # Another device in its place: the page shows what it says of itself.
        device = SpaceMouseWireless(path, serial="SMW-PLAYED-0815")
        assert paraview.wait_for("device").startswith("device SpaceMouse Wireless"), paraview.seen
        assert device.connected.wait(timeout=30)
        device_page_shows(paraview, "SpaceMouse Wireless (cable), 256f:c62e, serial SMW-PLAYED-0815")
        assert device.wait_written(b"\x04\x01"), device.written
        end = time.monotonic() + 30.0
        while device_line_pixels(paraview) == navigator_pixels:
            assert time.monotonic() < end, "the Device page still draws the SpaceNavigator"
            time.sleep(0.05)
        again, after = pushed(device, [0, -300, 0], [0, 0, 0])
        print("the SpaceMouse Wireless pushed forward: z %.4f to %.4f" % (again["position"][2], after["position"][2]))
        assert after["position"][2] < again["position"][2] - 0.01, (again, after)
    finally:
        paraview.close()
        device.close()


def test_the_device_settings_in_the_panel_shape_its_input_and_are_kept(folder):
    """The panel's device settings on a serial Magellan. Kept values that are
    no values (NaN, 1e9 beyond its range, a word) read as the device's
    defaults. The z axis inverted with its check box: pushed forward, the
    view flies backward. The move sensitivity typed as 0: a push forward with
    a turn turns the view where it stands. /dev/zero typed as the serial
    port is refused, naming it; the Magellan's port typed back finds it
    again. The next ParaView starts with those settings."""
    from physcam import vtkSpaceballDevice
    defaults = vtkSpaceballDevice()
    link = os.path.join(folder, "magellan")
    magellan = Magellan(link)
    home = home_without_welcome(os.path.join(folder, "home"), {
        "SerialPort": link, "Device\\DeadZone": "nan", "Device\\ResponseExponent": "1e9",
        "Device\\Button1": "banana"})
    paraview = ParaView(folder, home)
    try:
        paraview.wait_for("started enabled 1")
        kept = paraview.wait_for("settings device").split()
        assert float(kept[kept.index("dead-zone") + 1]) == defaults.GetDeadZone(), kept
        assert float(kept[kept.index("response") + 1]) == defaults.GetResponseExponent(), kept
        assert kept[kept.index("buttons") + 1] == "3", kept  # the brake, the model's default
        assert paraview.wait_for("device").startswith("device Magellan"), paraview.seen
        magellan.streaming.wait(timeout=30)
        view = focused_view(paraview)
        # The panel's Device page.
        paraview.skip()
        xdotool("mousemove", *centre(places(paraview.last("panel"))["tab1"]), "click", "1")
        paraview.wait_for("panel", where=lambda l: "invert2 hidden" not in l)
        panel = places(paraview.last("panel"))

        def pushed(axes):
            """The poses at the start and the rest of a push, from a camera at rest."""
            xdotool("mousemove", *centre(view), "click", "1")
            paraview.wait_for_quiet()
            paraview.skip()
            magellan.push(axes, 0.5)
            return fields(paraview.wait_for("moving")), fields(paraview.wait_for("rest", timeout=120.0))

        paraview.skip()
        xdotool("mousemove", *centre(panel["invert2"]), "click", "1")
        line = paraview.wait_for("settings device")
        assert " inverted 0 0 1 0 0 0 " in line, line
        start, rest = pushed([0, 0, -300, 0, 0, 0])
        assert rest["position"][2] > start["position"][2] + 0.01, (start, rest)
        # The z axis off with its own check box: a push forward with a turn
        # turns the view where it stands; on again, the next push moves it.
        paraview.skip()
        xdotool("mousemove", *centre(panel["on2"]), "click", "1")
        line = paraview.wait_for("settings device", where=lambda l: " on 1 1 0 1 1 1 " in l)
        start, rest = pushed([0, 0, -300, 0, 300, 0])
        assert rest["position"] == start["position"], (start, rest)
        assert max(abs(a - b) for a, b in zip(rest["focal"], start["focal"])) > 1e-3, (start, rest)
        paraview.skip()
        xdotool("mousemove", *centre(panel["on2"]), "click", "1")
        paraview.wait_for("settings device", where=lambda l: " on 1 1 1 1 1 1 " in l)
        # The y axis's own dead zone typed in: the others keep theirs.
        paraview.skip()
        type_into(panel["zone1"], "0.5")
        line = paraview.wait_for("settings device", where=lambda l: " dead-zones " in l and
                                 l.split(" dead-zones ")[1].split()[1] == "0.5")
        zones = [float(v) for v in line.split(" dead-zones ")[1].split()[:6]]
        assert zones[1] == 0.5 and zones[0] == defaults.GetDeadZone() == zones[2], line
        paraview.skip()
        type_into(panel["move"], "0")
        line = paraview.wait_for("settings device", where=lambda l: " sensitivity 0 " in l)
        start, rest = pushed([0, 0, -300, 0, 300, 0])
        assert rest["position"] == start["position"], (start, rest)
        turned = max(abs(a - b) for a, b in zip(rest["focal"], start["focal"]))
        assert turned > 1e-3, (start, rest)
        # A port that is no serial line, typed in: refused, saying why and
        # naming it; the Magellan's port typed back: found again.
        for port, told in (("/dev/zero", "/dev/zero"), (link, "device Magellan")):
            paraview.skip()
            type_into(panel["port"], port)
            line = paraview.wait_for("", where=lambda l, told=told: told in l and not l.startswith("settings"))
            print("serial port %s: %s" % (port, line))
            if port == link:
                assert line.startswith("device Magellan"), line
            else:
                assert "/dev/zero is not a serial port" in line, line
    finally:
        paraview.close()
        magellan.close()
    # Kept: the next ParaView (a report of its own) starts with them.
    magellan = Magellan(link)
    later = os.path.join(folder, "later")
    os.makedirs(later)
    paraview = ParaView(later, home)
    try:
        again = paraview.wait_for("settings device")
    finally:
        paraview.close()
        magellan.close()
    assert " sensitivity 0 1 " in again and " inverted 0 0 1 0 0 0 " in again, again
    assert " on 1 1 1 1 1 1 " in again and " dead-zones 0.03 0.5 0.03 " in again, again


def test_a_device_button_set_to_reset_the_camera_is_paraviews_reset_during_a_flight(folder):
    """Button 1 of a serial Magellan set (in the kept settings) to reset the
    camera, pressed while W flies the view: the plugin resets the camera as
    ParaView's Reset Camera does (to the data's bounds, along the view's
    direction: W flew along it, so back to the pose the flight started from),
    sees the camera moved by ParaView, and goes on from there while W is
    held. At rest, a tap too quick for any poll resets it too."""
    link = os.path.join(folder, "magellan")
    magellan = Magellan(link)
    fit = 5  # vtkInteractorStylePhysicalCamera::ACTION_FIT_SCENE
    home = home_without_welcome(os.path.join(folder, "home"),
                                {"SerialPort": link, "Device\\Button1": fit})
    paraview = ParaView(folder, home)
    try:
        paraview.wait_for("started enabled 1")
        assert "buttons %d" % fit in paraview.wait_for("settings device"), paraview.seen
        assert paraview.wait_for("device").startswith("device Magellan"), paraview.seen
        magellan.streaming.wait(timeout=30)
        focused_view(paraview)
        paraview.wait_for_quiet()
        paraview.skip()
        xdotool("keydown", "w")
        start = fields(paraview.wait_for("moving"))
        time.sleep(0.5)  # the input itself: flying forward before the button
        magellan.press(1, 0.2)  # a press as a hand gives it
        paraview.wait_for("device button 1 resets the camera")
        reset = fields(paraview.wait_for("camera moved by ParaView"))
        time.sleep(0.5)  # W held on after the reset
        xdotool("keyup", "w")
        rest = fields(paraview.wait_for("rest", timeout=120.0))
        # At rest, a tap of the button so quick that no poll sees it down
        # (press and release in one write): the steps of its time take it.
        paraview.wait_for_quiet()
        paraview.skip()
        magellan.press(1, 0.0)
        paraview.wait_for("device button 1 resets the camera")
        tapped = fields(paraview.wait_for("rest", timeout=120.0))
    finally:
        paraview.close()
        magellan.close()
    scale = math.dist(start["position"], start["focal"])
    print("reset at %r (the flight began at %r); at rest %r; a tap at rest: %r"
          % (reset["position"], start["position"], rest["position"], tapped["position"]))
    for key in ("position", "focal"):
        assert math.dist(reset[key], start[key]) < 1e-6 * scale, (key, start, reset)
        assert math.dist(tapped[key], start[key]) < 1e-6 * scale, (key, start, tapped)
    # Then W flew on from the reset pose, forward (minus z here).
    assert rest["position"][2] < reset["position"][2] - 0.01, (reset, rest)
