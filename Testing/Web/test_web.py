"""The web view in Debian's headless Chromium, driven by playwright: keys,
a 3D mouse through WebHID, a gamepad, the mouse, the wheel and touch, rest,
two pages, bad input, a page that leaves mid-hold, a port in use.

Each expectation is derived in its comment. The server is the real
``python3 -m physcam.web`` on a sphere (``--no-field``: no viscosity field,
no collision, the velocity preset), tracing every input it applied and the
camera after each advance of its clock.
"""
import math
import os
import socket
import struct
import subprocess
import time

import pytest
from playwright.sync_api import sync_playwright

import webpage
from webpage import FAKE_HID, Server, launch, open_page, stats, wait_at_rest, wait_moved_and_at_rest, wait_until

HERE = os.path.dirname(os.path.abspath(__file__))
HID_REPLAY = os.environ.get("PHYSCAM_HID_REPLAY", "")


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    return webpage.write_room(str(tmp_path_factory.mktemp("scene") / "sphere.vtp"))


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as p:
        b = launch(p)
        yield b
        b.close()


@pytest.fixture
def server(room, tmp_path):
    s = Server([room, "--no-field"], folder=str(tmp_path))
    yield s
    s.stop()


def position(page):
    return stats(page)["position"]


def distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


# ---------------------------------------------------------------------------
def test_hold_w_matches_desktop_and_tap_moves(server, browser):
    page = open_page(browser, server.url)
    start = position(page)
    page.focus("#physcam-view")
    t0 = time.monotonic()
    page.keyboard.down("w")
    t1 = time.monotonic()
    time.sleep(1.0)
    t2 = time.monotonic()
    page.keyboard.up("w")
    t3 = time.monotonic()
    wait_at_rest(page)
    entries = server.entries()
    keys = [e for e in entries if e["op"] == "key"]
    # One press and one release of W (binding 0), no autorepeat in between:
    # the page sends a hold as its two events.
    assert [(k["press"], k["binding"]) for k in keys] == [(True, 0), (False, 0)], keys
    # The page stamped the hold between the calls that made it: from the end
    # of down to the start of up at least, from the start of down to the end
    # of up at most (1 ms for the two clocks' resolution).
    page_hold = (keys[1]["stamp"] - keys[0]["stamp"]) / 1000.0
    assert t2 - t1 - 1e-3 <= page_hold <= t3 - t0 + 1e-3, (page_hold, t1 - t0, t2 - t1, t3 - t2)
    # The server holds the key as long as the page's stamps say, whatever
    # the messages' latency did: its mapping adds one offset to both, which
    # only ever shrinks (a quicker message), so never longer; the pings at
    # connect make it tight before the key, so it does not shrink by more
    # than a millisecond between the press and the release.
    held = keys[1]["t"] - keys[0]["t"]
    assert page_hold - 1e-3 <= held <= page_hold + 1e-9, (held, page_hold)
    # W pushes forward: the camera's z decreased (it looks down -z).
    end = position(page)
    assert end[2] < start[2] - 0.1, (start, end)
    # The desktop style's controller given the same timed key events and
    # the same clock calls reaches the same camera at every one of the
    # server's advances: within 1e-9 (the bound; the same
    # arithmetic in the same order gives bit-identical values).
    replayed = webpage.replay_on_desktop(entries)
    assert len(replayed) > 10
    for steps, host_steps, mine, theirs in replayed:
        assert steps == host_steps
        assert max(abs(a - b) for a, b in zip(mine, theirs)) <= 1e-9, (steps, mine, theirs)
    # A tap (down and up at once) pushes for at least 50 ms: the camera moves.
    before = position(page)
    steps = stats(page)["steps"]
    page.keyboard.press("w")
    wait_moved_and_at_rest(page, steps)
    after = position(page)
    assert distance(before, after) > 1e-3, (before, after)


# ---------------------------------------------------------------------------
def spacemouse_reports():
    """A recorded push: 1.2 s of a SpaceNavigator's reports every 8 ms, a
    forward push rising to half its travel with a slow twist, then rest.
    Report 1 is translation, 2 rotation (x, y, z as int16, little-endian)."""
    reports = []
    for i in range(150):
        push = int(-175 * min(1.0, i / 60.0)) if i < 140 else 0
        twist = int(40 * math.sin(i / 30.0)) if i < 140 else 0
        reports.append([1, struct.pack("<hhh", 0, push, 0).hex()])
        reports.append([2, struct.pack("<hhh", 0, 0, twist).hex()])
    return reports


@pytest.mark.skipif(not HID_REPLAY, reason="PHYSCAM_HID_REPLAY names the desktop's replay")
def test_webhid_trajectory_is_the_desktops(server, browser, tmp_path):
    page = open_page(browser, server.url, init_script=FAKE_HID)
    start = position(page)
    page.click("#physcam-hid-button")
    wait_until("the page's 3D mouse open", lambda: "SpaceNavigator" in page.inner_text("#physcam-device"))
    reports = spacemouse_reports()
    fired = page.evaluate("(r) => window.physcamFire(r, 4)", reports)
    assert fired == len(reports)
    wait_at_rest(page)
    entries = server.entries()
    kept = [e for e in entries if e["op"] == "hid"]
    # Every report reached the device, in order, each at a time no earlier
    # than the one before (reports count in order).
    assert len(kept) == len(reports), (len(kept), len(reports))
    assert [(e["id"], e["hex"]) for e in kept] == [tuple(r) for r in reports]
    assert all(b["t"] >= a["t"] for a, b in zip(kept, kept[1:]))
    # The push moved the camera forward.
    end = position(page)
    assert end[2] < start[2] - 0.05, (start, end)
    # The same reports, at the same times, through the HID backend from
    # hidapi's seam, the device's reader thread and its input pipeline on
    # the desktop, with the same clock calls: the same step counts and the
    # same camera after every advance, bit for bit.
    lines = webpage.hid_replay_lines(entries)
    script = tmp_path / "hid-replay.txt"
    script.write_text("\n".join(lines) + "\n")
    done = subprocess.run([HID_REPLAY, str(script)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr + done.stdout
    advances = sum(1 for e in entries if e["op"] == "advance")
    assert done.stdout.strip() == "same %d advances" % advances


# ---------------------------------------------------------------------------
FAKE_PAD = r"""
window.physcamPad = { axes: [0, 0, 0, 0], buttons: [], timestamp: 0, connected: true };
window.physcamGamepads = () => [window.physcamPad];
"""


def test_gamepad_pushes_as_the_keys(server, browser):
    page = open_page(browser, server.url, init_script=FAKE_PAD)
    start = position(page)
    # The left stick pushed up (axis 1 at -1) is W: forward, -z.
    page.evaluate("window.physcamPad.axes = [0, -1, 0, 0]; window.physcamPad.timestamp = performance.now()")
    wait_until("the camera moving", lambda: distance(position(page), start) > 0.05)
    page.evaluate("window.physcamPad.axes = [0, 0, 0, 0]")
    wait_at_rest(page)
    end = position(page)
    assert end[2] < start[2] - 0.05 and abs(end[0] - start[0]) < 1e-6, (start, end)


# ---------------------------------------------------------------------------
def test_mouse_wheel_touch_and_resize(server, browser):
    page = open_page(browser, server.url, has_touch=True)
    s0 = stats(page)
    # A left drag to the right turns the view to the right (yaw): the focal
    # point moves along +x relative to the eye.
    page.mouse.move(480, 300)
    page.mouse.down()
    page.mouse.move(640, 300, steps=5)
    time.sleep(0.4)
    page.mouse.up()
    s1 = wait_at_rest(page)
    look0 = [f - p for f, p in zip(s0["focal_point"], s0["position"])]
    look1 = [f - p for f, p in zip(s1["focal_point"], s1["position"])]
    assert look1[0] > look0[0] + 0.05, (look0, look1)
    # The wheel forward is a short push forward: the eye moves along the view.
    page.mouse.wheel(0, -100)
    s2 = wait_moved_and_at_rest(page, s1["steps"])
    assert distance(s2["position"], s1["position"]) > 1e-3
    # One finger dragged across the view turns it, as the left button does.
    cdp = page.context.new_cdp_session(page)
    cdp.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": 480, "y": 300}]})
    for x in range(480, 300, -20):
        cdp.send("Input.dispatchTouchEvent", {"type": "touchMove", "touchPoints": [{"x": x, "y": 300}]})
        time.sleep(0.03)
    time.sleep(0.3)
    cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
    s3 = wait_at_rest(page)
    look3 = [f - p for f, p in zip(s3["focal_point"], s3["position"])]
    assert look3[0] < look1[0] - 0.05, (look1, look3)
    # A smaller page: the server renders at the page's size, and sends a
    # frame of that size (frames of the flight may come before it).
    page.set_viewport_size({"width": 640, "height": 400})
    size = "[document.getElementById('physcam-image').naturalWidth, " \
        "document.getElementById('physcam-image').naturalHeight]"
    wait_until("a frame at the new size", lambda: page.evaluate(size) == [640, 400])
    # and at rest nothing more: the size stays.
    time.sleep(0.5)
    assert page.evaluate(size) == [640, 400]


# ---------------------------------------------------------------------------
def test_the_target_selector_and_t_move_another_target(server, browser):
    page = open_page(browser, server.url)
    # The sphere's targets: the camera, the flashlight, the orbit.
    options = page.eval_on_selector_all("#physcam-target option", "(o) => o.map((x) => x.value)")
    assert options == ["camera", "flashlight", "orbit"], options
    start = position(page)
    page.select_option("#physcam-target", "flashlight")
    wait_until("the flashlight chosen", lambda: stats(page)["target"] == "flashlight")
    assert page.eval_on_selector("#physcam-target", "(s) => s.value") == "flashlight"
    # W now pushes the flashlight: the camera stays where it was.
    page.focus("#physcam-view")
    steps = stats(page)["steps"]
    page.keyboard.press("w")
    wait_moved_and_at_rest(page, steps)
    assert position(page) == start
    assert "moving" in page.inner_text(".physcam-controls")
    # T: the next of the cycle, the orbit, shown in the selector.
    page.keyboard.press("t")
    wait_until("the orbit chosen", lambda: stats(page)["target"] == "orbit")
    wait_until("the selector showing it", lambda: page.eval_on_selector("#physcam-target", "(s) => s.value") == "orbit")
    page.select_option("#physcam-target", "camera")
    wait_until("the camera chosen", lambda: stats(page)["target"] == "camera")


# ---------------------------------------------------------------------------
def test_at_rest_nothing_is_sent_and_the_server_idles(server, browser):
    page = open_page(browser, server.url)
    page.focus("#physcam-view")
    steps = stats(page)["steps"]
    page.keyboard.press("w")
    wait_moved_and_at_rest(page, steps)
    time.sleep(0.5)  # the last frame's message
    frames = page.evaluate("window.physcamPage.frames")
    sent = stats(page)["frames"]
    cpu = server.cpu_seconds()
    time.sleep(10.0)
    used = server.cpu_seconds() - cpu
    # No frame over 10 s at rest, in the page and from the server; and the
    # server's CPU below 2 % of those 10 s (0.2 s; its one asyncio loop
    # has no timer at rest).
    assert page.evaluate("window.physcamPage.frames") == frames
    assert stats(page)["frames"] == sent
    assert used < 0.2, used


# ---------------------------------------------------------------------------
def test_two_pages_share_one_view(server, browser):
    a = open_page(browser, server.url)
    b = open_page(browser, server.url)
    assert stats(a)["pages"] == 2
    frames_b = b.evaluate("window.physcamPage.frames")
    start = position(a)
    a.focus("#physcam-view")
    steps = stats(a)["steps"]
    a.keyboard.press("w")
    wait_moved_and_at_rest(a, steps)
    # Page b sees the camera that page a moved: its frames went on too.
    assert b.evaluate("window.physcamPage.frames") > frames_b
    assert distance(position(b), start) > 1e-3
    # Page b holds D while it goes away: the hold ends with it, and the
    # camera comes to rest (a held key would push it for ever).
    b.focus("#physcam-view")
    b.keyboard.down("d")
    wait_until("the camera moving", lambda: stats(a)["moving"])
    time.sleep(0.3)
    b.context.close()
    wait_at_rest(a, timeout=30)
    releases = [e for e in server.entries() if e["op"] == "key" and not e["press"] and e["binding"] == 3]
    assert releases, "D was never let go"
    assert stats(a)["pages"] == 1


# ---------------------------------------------------------------------------
def test_a_slow_page_gets_fewer_frames_and_holds_back_no_other(server, browser):
    slow = open_page(browser, server.url)
    quick = open_page(browser, server.url)
    # The slow page shows its frames but says so to no one: the server sends
    # it at most 2 frames beyond the last it said it showed (none since
    # here), while the quick page gets every new frame of the flight that
    # comes while it has room, fewer than 2 of its own on the way.
    slow.evaluate("window.physcamHoldShown = true")
    slow_frames = slow.evaluate("window.physcamPage.frames")
    quick_received = quick.evaluate("window.physcamPage.received")
    quick_before = stats(quick)
    slow_before = stats(slow)
    quick.focus("#physcam-view")
    quick.keyboard.down("a")
    time.sleep(1.0)
    quick.keyboard.up("a")
    wait_at_rest(quick)
    wait_until("the newest frame on the quick page", lambda: quick.evaluate("window.physcamPage.lastStep")
               == stats(quick)["steps"])
    quick_after = stats(quick)
    slow_after = stats(slow)
    made = quick_after["frames"] - quick_before["frames"]
    got_slow = slow.evaluate("window.physcamPage.frames") - slow_frames
    sent_slow = slow_after["own"]["sent"] - slow_before["own"]["sent"]
    sent_quick = quick_after["own"]["sent"] - quick_before["own"]["sent"]
    withheld_quick = quick_after["own"]["withheld"] - quick_before["own"]["withheld"]
    received_quick = quick.evaluate("window.physcamPage.received") - quick_received
    # The flight made new frames (a second of it, at 6 a second even on a
    # machine loaded to a crawl: the sphere renders in milliseconds); the
    # slow page was sent at most 2 of them and showed no more.
    assert made >= 6, made
    assert sent_slow <= 2 and got_slow <= sent_slow, (sent_slow, got_slow, made)
    # How many the quick page gets depends on how soon it shows each, which
    # a loaded machine slows; what the server owes it does not: every frame
    # of the flight was sent to it, or was passed over because a newer one
    # came while 2 of its own were not shown yet. None is held for the slow
    # page's sake, none is lost on the way, and at rest it has shown them all.
    assert sent_quick + withheld_quick == made, (sent_quick, withheld_quick, made)
    assert sent_quick > sent_slow, (sent_quick, sent_slow, made)
    assert received_quick == sent_quick, (received_quick, sent_quick)
    assert quick_after["own"]["unshown"] == 0, quick_after["own"]
    # Once it says it showed them, it gets the newest frame: the camera at rest.
    slow.evaluate("window.physcamHoldShown = false; window.physcamShown()")
    wait_until("the newest frame on the slow page", lambda: slow.evaluate("window.physcamPage.lastStep")
               == stats(quick)["steps"])


# ---------------------------------------------------------------------------
def test_a_page_that_leaves_mid_hold_lets_go(server, browser):
    page = open_page(browser, server.url)
    watcher = open_page(browser, server.url)
    page.focus("#physcam-view")
    page.keyboard.down("w")
    wait_until("the camera moving", lambda: stats(watcher)["moving"])
    page.context.close()  # the socket closes with the hold on
    wait_at_rest(watcher, timeout=30)
    keys = [e for e in server.entries() if e["op"] == "key"]
    assert keys[-1]["press"] is False and keys[-1]["binding"] == 0


# ---------------------------------------------------------------------------
BAD_MESSAGES = [
    ("'not a list'", "not one list of events"),
    ("[['frame']], 'and more'", "not one list of events"),
    ("[[]]", "not a list that starts with its kind"),
    ("[['teleport', 1, 2, 3]]", "the event's kind"),
    ("[['key', 'down', 'KeyW', false, NaN]]", "not a finite number"),
    ("[['key', 'down', 'KeyW', 'yes', 1]]", "the key's shift"),
    ("[['key', 'down', 'x'.repeat(5000), false, 1]]", "more than 32"),
    ("[['pad', [NaN, 0, 0, 0, 0, 0], 1]]", "not a finite number"),
    ("[['pad', [1e308, 0, 0, 0, 0, 0], 1]]", "outside"),
    ("[['pad', [0, 0], 1]]", "not a list of 6 numbers"),
    ("[['pointer', 'down', 0, Infinity, 0.5, 960, 600, 1]]", "not a finite number"),
    ("[['resize', 1e9, 10]]", "outside"),
    ("[['hid', 1, 'zz', 1]]", "not hexadecimal"),
    ("[['hid', 1, '00'.repeat(200), 1]]", "more than 126"),
    ("[['hid', 1, '000000000000', 1]]", "whose 3D mouse is not open"),
    ("[['hid-open', 70000, 1, 'x']]", "outside"),
    ("[['target', '/etc/passwd']]", "is not one of"),
    ("[['file', '/etc/passwd']]", "the event's kind"),
]


def test_bad_input_is_refused_and_the_camera_unharmed(server, browser):
    page = open_page(browser, server.url)
    start = stats(page)
    for message, said in BAD_MESSAGES:
        page.evaluate("window.trame.trigger('physcam_input', [%s])" % message)
        text = wait_until("the refusal of %s" % message,
                          lambda: (lambda t: t if said in t else None)(page.inner_text("#physcam-message")),
                          timeout=10)
        assert text.startswith("refused:"), text
        assert stats(page)["position"] == start["position"], message
    # Named arguments besides the batch: refused too.
    page.evaluate("window.trame.trigger('physcam_input', [[['frame']]], {path: '/etc/passwd'})")
    wait_until("named arguments refused", lambda: page.inner_text("#physcam-message")
               == "refused: a message of the page is not one list of events" and stats(page)["refused"] >= 2)
    # Too many events in one message: the first 256 are read, the rest refused.
    page.evaluate("window.trame.trigger('physcam_input', [Array(300).fill(['frame'])])")
    wait_until("the long message refused", lambda: "more than 256" in page.inner_text("#physcam-message"))
    # A flood of 10^5 events within a second: 400 messages of 250 wheel
    # clicks each. The rate limit (2000 a second, bursts of 4000) takes at
    # most 4000 + 2000 x (the flood's duration) and drops the rest, said;
    # the clicks taken push the camera for at most 1 s (clicks add up to
    # 1 s at most), so it comes to rest, finite, and the server still answers.
    page.evaluate("""() => { const batch = Array(250).fill(['wheel', 1, performance.now()]);
        for (let i = 0; i < 400; ++i) window.trame.trigger('physcam_input', [batch]); }""")
    after = wait_at_rest(page, timeout=120)
    assert after["dropped"] > 50000, after
    assert all(math.isfinite(v) for v in after["position"] + after["focal_point"] + after["view_up"])
    wait_until("the drop said", lambda: "events dropped" in page.inner_text("#physcam-message"))
    assert server.process.poll() is None


# ---------------------------------------------------------------------------
def test_port_in_use_and_another_address(room, tmp_path):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen(1)
        port = s.getsockname()[1]
        done = subprocess.run([webpage.SERVER_PYTHON, "-m", "physcam.web", room, "--port", str(port)],
                              capture_output=True, text=True, timeout=120)
        assert done.returncode == 2
        assert "port %d on 127.0.0.1 is in use" % port in done.stderr, done.stderr
        # Another address than this machine's own is said, with what it
        # exposes (and this one's port is busy too: it goes no further).
        done = subprocess.run([webpage.SERVER_PYTHON, "-m", "physcam.web", room, "--host", "0.0.0.0",
                               "--port", str(port)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert "anyone who reaches 0.0.0.0:%d can see the scene and drive the camera" % port in done.stderr, done.stderr
    # A file that is not a scene: refused with what was wrong, exit 2.
    bad = tmp_path / "empty.vtp"
    bad.write_text("")
    done = subprocess.run([webpage.SERVER_PYTHON, "-m", "physcam.web", str(bad), "--port", str(webpage.free_port())],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "is an empty file" in done.stderr, done.stderr
    # A scene that is a FIFO or /dev/zero would block or read for ever: refused before any read.
    scene_fifo = tmp_path / "scene.vtp"
    os.mkfifo(scene_fifo)
    for path in (str(scene_fifo), "/dev/zero"):
        done = subprocess.run([webpage.SERVER_PYTHON, "-m", "physcam.web", path, "--port", str(webpage.free_port())],
                              capture_output=True, text=True, timeout=120)
        assert done.returncode == 2 and "is not a regular file" in done.stderr, (path, done.stderr)
    # A trace that is a FIFO would block the server: refused, naming it.
    fifo = tmp_path / "trace.fifo"
    os.mkfifo(fifo)
    done = subprocess.run([webpage.SERVER_PYTHON, "-m", "physcam.web", room, "--trace", str(fifo),
                           "--port", str(webpage.free_port())], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "is not a regular file" in done.stderr, done.stderr
    done = subprocess.run([webpage.SERVER_PYTHON, "-m", "physcam.web", room, "--preset", "teleport",
                           "--port", str(webpage.free_port())], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "'teleport' is not one of velocity" in done.stderr, done.stderr


# ---------------------------------------------------------------------------
def test_the_walkthrough_command_serves_a_volume(browser, tmp_path):
    """scripts/walkthrough --web PORT FILE, as a user runs it (the build there
    already: --no-build), on the phantom volume: the page shows it, W flies
    into it, the status line gives the metaphor and the regimes."""
    port = webpage.free_port()
    root = os.path.join(HERE, "..", "..")
    env = dict(os.environ, HOME=str(tmp_path))
    if os.environ.get("PHYSCAM_BUILD_DIR"):
        env["PHYSCAM_BUILD_DIR"] = os.environ["PHYSCAM_BUILD_DIR"]
    log = open(tmp_path / "walkthrough.log", "w+")
    process = subprocess.Popen([os.path.join(root, "scripts", "walkthrough"), "--no-build", "--web", str(port),
                                os.path.join(root, "Data", "phantom.vti")], stdout=log, stderr=subprocess.STDOUT,
                               env=env, start_new_session=True)
    try:
        url = "http://127.0.0.1:%d/" % port

        def answers():
            try:
                webpage.urllib.request.urlopen(url, timeout=2).close()
                return True
            except OSError:
                assert process.poll() is None, open(log.name).read()
                return False
        wait_until("the walkthrough's page", answers, timeout=180, every=0.3)
        page = open_page(browser, url)
        assert "velocity" in page.inner_text("#physcam-status")
        start = position(page)
        page.focus("#physcam-view")
        page.keyboard.down("w")
        time.sleep(0.5)
        page.keyboard.up("w")
        end = wait_at_rest(page)["position"]
        assert distance(start, end) > 1.0, (start, end)
        assert "regimes" in page.inner_text("#physcam-status")
        page.context.close()
    finally:
        os.killpg(process.pid, 2)
        process.wait(timeout=20)
        log.close()
