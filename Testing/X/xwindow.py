"""What the real-X tests share: the program in its window, read line by line;
poses; xdotool; X's key repeat; the program's CPU time; a serial Magellan
played through a pseudo-terminal, spacenavd played on a socket of its own,
and a USB SpaceNavigator played to the program's hidapi
(Testing/Devices/FakeHidapi.c), for devices the program really reads.
"""
import contextlib
import ctypes
import ctypes.util
import math
import os
import pty
import queue
import select
import socket
import struct
import subprocess
import sys
import threading
import time
import tty

WALKTHROUGH = os.environ.get("PHYSCAM_WALKTHROUGH", "")


class Program:
    """A program in a window (the walkthrough by default), its output read line by line."""

    def __init__(self, folder, *args, command=None, name="physcam-walkthrough"):
        self.parameters = os.path.join(folder, "saved-parameters.json")
        self.name = name
        if command is None:
            command = [WALKTHROUGH, "--size", "480x300", "--quit-after", "120",
                       "--save-parameters", self.parameters, *args]
        self.process = subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=folder)
        self.lines = queue.Queue()
        self.seen = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.process.stdout:
            self.lines.put(line.rstrip("\n"))
        self.lines.put(None)

    def wait_for(self, prefix, timeout=60.0):
        """The next line that starts with the program's name, ': ' and prefix."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                line = self.lines.get(timeout=max(0.01, end - time.monotonic()))
            except queue.Empty:
                break
            if line is None:
                break
            self.seen.append(line)
            if line.startswith(self.name + ": " + prefix):
                return line
        raise AssertionError("no '%s' within %.0f s; the program said:\n%s"
                             % (prefix, timeout, "\n".join(self.seen)))

    def wait_for_rest_away_from(self, start, timeout=60.0):
        """The pose of the first rest at another place than start (the window
        may also come to rest once after it opens, before any input)."""
        end = time.monotonic() + timeout
        while True:
            at = pose(self.wait_for("at rest", timeout=max(0.1, end - time.monotonic())))
            if at != start:
                return at

    def open_window(self, title="PhysCam walkthrough", timeout=60.0):
        """The pose when the window opened, with the window found and focused."""
        start = pose(self.wait_for("window open", timeout=timeout))
        self.window = window_of_program(title)
        return start

    def tap(self, key, since):
        """A tap of key (press and release a few milliseconds apart, between
        two frames); the pose of the next rest away from since."""
        xdotool("key", "--delay", "0", key)
        return self.wait_for_rest_away_from(since)

    def escape(self, closed="window closed"):
        """Escape closes the window: its closing line, the program's exit status 0."""
        xdotool("key", "Escape")
        line = self.wait_for(closed)
        assert self.process.wait(timeout=30) == 0
        return line

    def close(self):
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait(timeout=30)


def png_rows(path):
    """The RGB pixels of a PNG, row by row from the top (as the screen has them)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    # VTK's rows go up from the bottom.
    return [[scalars.GetTuple((height - 1 - y) * width + x)[:3] for x in range(width)]
            for y in range(height)]


def pose(line):
    """(position, focal point, view up) of a pose line."""
    words = line.split()
    at = words.index("position")
    numbers = [float(w) for w in words[at + 1:at + 4] + words[at + 5:at + 8] + words[at + 9:at + 12]]
    return numbers[0:3], numbers[3:6], numbers[6:9]


def xdotool(*args):
    subprocess.run(["xdotool", *args], check=True, timeout=30)


@contextlib.contextmanager
def key_repeat(delay_ms, interval_ms):
    """X's key repeat (XKB's: the first repeat delay_ms after the press, then
    one every interval_ms) for the with block, and back as it was after it."""
    x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    x11.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]
    uint_p = ctypes.POINTER(ctypes.c_uint)
    x11.XkbGetAutoRepeatRate.argtypes = [ctypes.c_void_p, ctypes.c_uint, uint_p, uint_p]
    x11.XkbSetAutoRepeatRate.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_uint, ctypes.c_uint]
    core_keyboard = 0x100  # XkbUseCoreKbd
    display = x11.XOpenDisplay(None)
    assert display, "cannot open the X display %r" % os.environ.get("DISPLAY")

    def rate():
        delay, interval = ctypes.c_uint(), ctypes.c_uint()
        assert x11.XkbGetAutoRepeatRate(display, core_keyboard, ctypes.byref(delay),
                                        ctypes.byref(interval)), "the X server has no XKB"
        return delay.value, interval.value

    try:
        before = rate()
        assert x11.XkbSetAutoRepeatRate(display, core_keyboard, delay_ms, interval_ms)
        x11.XSync(display, 0)
        assert rate() == (delay_ms, interval_ms), (rate(), delay_ms, interval_ms)
        yield before
    finally:
        try:
            x11.XkbSetAutoRepeatRate(display, core_keyboard, *before)
            x11.XSync(display, 0)
        finally:
            x11.XCloseDisplay(display)


@contextlib.contextmanager
def busy_cores(count):
    """count processes that keep a core busy each, for the with block."""
    loops = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(count)]
    try:
        yield
    finally:
        for loop in loops:
            loop.kill()
            loop.wait()


def find_window(name, visible=False, timeout=60.0):
    """The first window whose name matches name, polled with a deadline. A
    search fails (X's BadWindow) when a window it lists goes away before it
    asks for its name, as a program's transient windows do while it starts:
    that search is made again."""
    end = time.monotonic() + timeout
    while True:
        found = subprocess.run(["xdotool", "search"] + (["--onlyvisible"] if visible else []) +
                               ["--name", name], timeout=30, capture_output=True, text=True)
        if found.returncode == 0 and found.stdout.split():
            return found.stdout.split()[0]
        assert time.monotonic() < end, "no window named '%s' within %.0f s: %s" % (name, timeout, found.stderr)
        time.sleep(0.1)


def window_of_program(name="PhysCam walkthrough"):
    """The program's window, focused: the pointer inside it (VTK takes the
    keyboard focus on entering) and the keyboard focus given."""
    window = find_window(name)
    xdotool("mousemove", "--window", window, "240", "150")
    xdotool("windowfocus", "--sync", window)
    return window


def cpu_seconds(pid):
    """User and system CPU time of a process and all its threads, in seconds."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    # Fields 14 and 15 of proc(5) (utime, stime), counted after the command name.
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def cpu_share_over(pid, seconds):
    """The share of one core the process used over the next seconds."""
    before, t0 = cpu_seconds(pid), time.monotonic()
    time.sleep(seconds)  # the measured interval itself, not a wait for the program
    return (cpu_seconds(pid) - before) / (time.monotonic() - t0)


def direction(start):
    """The unit view direction, view up and right vector of a pose."""
    d = [f - p for f, p in zip(start[1], start[0])]
    n = math.hypot(*d)
    d = [v / n for v in d]
    u = start[2]
    right = [d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]]
    return d, u, right


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def turned(a, b):
    """The angle between the view directions of two poses, in degrees."""
    da, _, _ = direction(a)
    db, _, _ = direction(b)
    return math.degrees(math.acos(max(-1.0, min(1.0, dot(da, db)))))


NIBBLES = "0AB3D56GH9:K<MN?"


def magellan_motion(axes):
    """A Magellan motion packet: 'd', four characters per axis, carriage return."""
    out = "d"
    for v in axes:
        u = max(0, min(65535, int(v) + 32768))
        out += "".join(NIBBLES[(u >> s) & 0xF] for s in (12, 8, 4, 0))
    return out + "\r"


def magellan_buttons(buttons):
    """A Magellan button packet: 'k', the buttons held (bit 0: button 1), three nibbles."""
    return "k" + "".join(NIBBLES[(buttons >> s) & 0xF] for s in (0, 4, 8)) + "\r"


class Magellan:
    """A serial Magellan on a pseudo-terminal, at a stable path (a symbolic
    link to the slave side): it answers the version request and, once the
    host turns it on, reports motion only while it is touched, as the
    device does."""

    def __init__(self, link):
        self.master, self.slave = pty.openpty()
        tty.setraw(self.master)
        self.link = link
        if os.path.lexists(link):
            os.unlink(link)
        os.symlink(os.ttyname(self.slave), link)
        self.streaming = threading.Event()
        self.running = True
        self.lock = threading.Lock()
        self.server = threading.Thread(target=self._serve, daemon=True)
        self.server.start()

    def _serve(self):
        heard = b""
        while self.running:
            # With a timeout, so that close() can end this thread before it
            # closes the master: a read blocked on it would keep it open, and
            # the device would never see the line hang up.
            if not select.select([self.master], [], [], 0.05)[0]:
                continue
            try:
                chunk = os.read(self.master, 256)
            except OSError:
                return
            heard += chunk
            if b"vQ\r" in heard:
                heard = heard.split(b"vQ\r", 1)[1]
                self.send("vMagellan Version 6.70 3Dconnexion GmbH 05/11/00\r")
            if b"m3\r" in heard:
                heard = b""
                self.send(magellan_motion([0] * 6))
                self.streaming.set()

    def send(self, text):
        with self.lock:
            os.write(self.master, text.encode("ascii"))

    def push(self, axes, seconds):
        """Deflected as axes (device units) for seconds, a report every 16 ms, then let go."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.send(magellan_motion(axes))
            time.sleep(0.016)  # the device's report rate
        self.send(magellan_motion([0] * 6))

    def press(self, buttons, seconds):
        """The buttons (bit 0: button 1) held for seconds, then let go."""
        self.send(magellan_buttons(buttons))
        time.sleep(seconds)
        self.send(magellan_buttons(0))

    def close(self):
        """Unplugged: the line hangs up (the device reads its end)."""
        self.running = False
        if self.server is not threading.current_thread():
            self.server.join(timeout=5)
        for fd in (self.master, self.slave):
            try:
                os.close(fd)
            except OSError:
                pass
        if os.path.lexists(self.link):
            os.unlink(self.link)


class PlayedSocket:
    """A device's end of a Unix socket that a program connects to (a daemon's,
    or hidapi's as FakeHidapi.c plays it): listening at path, one client at
    a time (a new one replaces the last), what the client writes read and
    handed to received (which drops it), connected set while one is
    connected."""

    def __init__(self, path, kind):
        self.path = path
        if os.path.lexists(path):
            os.unlink(path)
        self.listener = socket.socket(socket.AF_UNIX, kind)
        self.listener.bind(path)
        self.listener.listen(4)
        self.connected = threading.Event()
        self.client = None
        self.running = True
        self.lock = threading.Lock()
        self.server = threading.Thread(target=self._serve, daemon=True)
        self.server.start()

    def _serve(self):
        while self.running:
            readable = [self.listener] + ([self.client] if self.client else [])
            try:
                ready = select.select(readable, [], [], 0.05)[0]
            except (OSError, ValueError):
                return
            if self.listener in ready:
                client, _ = self.listener.accept()
                with self.lock:
                    if self.client:
                        self.client.close()
                    self.client = client
                self.connected.set()
            if self.client and self.client in ready:
                try:
                    data = self.client.recv(256)
                    if not data:
                        with self.lock:
                            self.client.close()
                            self.client = None
                        self.connected.clear()
                    else:
                        self.received(data)
                except OSError:
                    pass

    def received(self, data):
        """What the client wrote: dropped, unless a device keeps it."""

    def send_bytes(self, data):
        """One message to the client, if one is connected (a gone one is ignored)."""
        with self.lock:
            if self.client:
                try:
                    self.client.sendall(data)
                except OSError:
                    pass

    def close(self):
        """Gone: the socket removed (nothing lists or reaches it any more),
        then the connection closed."""
        self.running = False
        if self.server is not threading.current_thread():
            self.server.join(timeout=5)
        if os.path.lexists(self.path):
            os.unlink(self.path)
        with self.lock:
            if self.client:
                self.client.close()
                self.client = None
        self.listener.close()


class Spacenavd(PlayedSocket):
    """spacenavd's socket (libspnav's, at the path a program is given in
    SPNAV_SOCKET), answering as the daemon's first protocol does: it takes
    whatever the client sends (libspnav asks for a newer protocol, hears
    nothing, and sends a sensitivity), and sends each event as eight 32-bit
    integers: the type (0 motion, 1 press, 2 release), then the six axes and
    the period for a motion, or the button for a press or a release."""

    def __init__(self, path):
        super().__init__(path, socket.SOCK_STREAM)

    def send(self, *values):
        self.send_bytes(struct.pack("=8i", *(list(values) + [0] * (8 - len(values)))))

    def push(self, axes, seconds):
        """Deflected as axes (about ±500 full scale) for seconds, an event every 16 ms, then let go."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.send(0, *[int(a) for a in axes], 16)
            time.sleep(0.016)
        self.send(0, 0, 0, 0, 0, 0, 0, 16)


def hid_axes(report, values):
    """A HID motion report: its id, then the axes as little-endian 16-bit
    counts, clamped to ±512 (a SpaceNavigator's id 1 translation or id 2
    rotation, three each; a combined report's id 1, all six)."""
    return struct.pack("<B%dh" % len(values), report, *[max(-512, min(512, int(v))) for v in values])


# The report descriptor of a 3Dconnexion device's first collection, as far as
# the kernel and hidapi read it: Usage Page (Generic Desktop), Usage
# (Multi-axis Controller), Collection (Application). A CadMouse's says Mouse
# (usage 2) there.
MULTI_AXIS_DESCRIPTOR = bytes([0x05, 0x01, 0x09, 0x08, 0xA1, 0x01])


class PlayedHidDevice(PlayedSocket):
    """A USB HID device as a program's hidapi sees it through FakeHidapi.c,
    both of its sides played: what the kernel knows of it from its
    descriptors (written beside the socket as its hidraw node's sysfs has
    them: PATH.uevent with its bus, vendor and product ids, name and serial
    number, and PATH.descriptor), and its reports both ways on the socket
    (SOCK_SEQPACKET, at the path the program is given in
    PHYSCAM_FAKE_HID_SOCKET, one message a report). The reports the program
    writes are kept in written. Listed while the socket is there; unplugged
    (close): the socket removed, the connection closed, then its sysfs
    files."""

    def __init__(self, path, vendor, product, name, serial, descriptor=MULTI_AXIS_DESCRIPTOR):
        for suffix, data in ((".uevent", ("HID_ID=0003:%08X:%08X\nHID_NAME=%s\nHID_UNIQ=%s\n"
                                            % (vendor, product, name, serial)).encode()),
                             (".descriptor", descriptor)):
            with open(path + suffix, "wb") as f:
                f.write(data)
        self.written = []
        self.written_lock = threading.Lock()
        super().__init__(path, socket.SOCK_SEQPACKET)

    def received(self, data):
        with self.written_lock:
            self.written.append(bytes(data))

    def wait_written(self, report, timeout=30.0):
        """Waits until the program has written report (bytes); True if it has."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            with self.written_lock:
                if bytes(report) in self.written:
                    return True
            time.sleep(0.02)
        return False

    def close(self):
        super().close()
        for suffix in (".uevent", ".descriptor"):
            if os.path.lexists(self.path + suffix):
                os.unlink(self.path + suffix)


class SpaceNavigator(PlayedHidDevice):
    """A USB SpaceNavigator (046d:c626): split reports, the translation (id 1)
    and the rotation (id 2) each three little-endian 16-bit axes."""

    def __init__(self, path, serial="SN-PLAYED-0001"):
        super().__init__(path, 0x046D, 0xC626, "3Dconnexion SpaceNavigator", serial)

    def push(self, translation, rotation, seconds):
        """Deflected (HID counts, about ±350 full scale; +y toward the user,
        +z pressed down) for seconds, reports every 8 ms, then let go."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.send_bytes(hid_axes(1, translation))
            self.send_bytes(hid_axes(2, rotation))
            time.sleep(0.008)
        self.send_bytes(hid_axes(1, [0, 0, 0]))
        self.send_bytes(hid_axes(2, [0, 0, 0]))


class SpaceMouseWireless(PlayedHidDevice):
    """A SpaceMouse Wireless on its cable (256f:c62e): combined reports, id 1
    and the six axes (x y z rx ry rz) as little-endian 16-bit counts, one
    about every 16 ms."""

    def __init__(self, path, serial="SMW-PLAYED-0002"):
        super().__init__(path, 0x256F, 0xC62E, "3Dconnexion SpaceMouse Wireless", serial)

    def push(self, translation, rotation, seconds):
        """Deflected as SpaceNavigator.push is, for seconds, then let go."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.send_bytes(hid_axes(1, list(translation) + list(rotation)))
            time.sleep(0.016)
        self.send_bytes(hid_axes(1, [0] * 6))
