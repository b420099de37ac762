"""Shared by the web view's tests and its benchmark: the real server
(python3 -m physcam.web) in a process of its own, Debian's Chromium driven
by playwright, the server's trace, and the desktop's controller fed the
same timed input.

Needs: the venv with trame and playwright (PHYSCAM_WEB_PYTHON runs the
server), Debian's /usr/bin/chromium, an X display for the server's
off-screen rendering (the tests run under xvfb-run), PYTHONPATH with the
physcam package.
"""
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

CHROMIUM = os.environ.get("PHYSCAM_CHROMIUM", "/usr/bin/chromium")
SERVER_PYTHON = os.environ.get("PHYSCAM_WEB_PYTHON", sys.executable)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def write_room(path):
    """A scene to fly at: a sphere of radius 1 five metres ahead of the default view."""
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    sphere = vtkSphereSource()
    sphere.SetRadius(1.0)
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(24)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(sphere.GetOutputPort())
    writer.Write()
    return path


class Server:
    """python3 -m physcam.web in a process of its own, with a trace."""

    def __init__(self, args=(), folder=None, size="960x600", trace=True):
        self.folder = folder or tempfile.mkdtemp(prefix="physcam-web-")
        os.makedirs(self.folder, exist_ok=True)
        self.port = free_port()
        self.trace = os.path.join(self.folder, "trace.jsonl") if trace else None
        self.log = open(os.path.join(self.folder, "server.log"), "w+")
        command = [SERVER_PYTHON, "-m", "physcam.web", "--port", str(self.port), "--size", size] + list(args)
        if self.trace:
            command += ["--trace", self.trace]
        env = dict(os.environ)
        env["HOME"] = self.folder  # no device profile of the user's
        self.process = subprocess.Popen(command, stdout=self.log, stderr=subprocess.STDOUT, env=env)
        self.url = "http://127.0.0.1:%d/" % self.port
        deadline = time.monotonic() + 120
        while True:
            if self.process.poll() is not None:
                raise RuntimeError("the server ended: " + self.output())
            try:
                urllib.request.urlopen(self.url, timeout=2).close()
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise RuntimeError("the server did not answer within 120 s: " + self.output())
                time.sleep(0.2)

    def output(self):
        self.log.flush()
        with open(self.log.name) as f:
            return f.read()

    def cpu_seconds(self):
        """The server's user and system CPU time so far, s."""
        with open("/proc/%d/stat" % self.process.pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def entries(self):
        with open(self.trace) as f:
            return [json.loads(line) for line in f if line.strip()]

    def stop(self):
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGINT)
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self.log.close()


def launch(playwright):
    return playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=["--no-sandbox"])


def open_page(browser, url, init_script=None, viewport=(960, 600), has_touch=False):
    context = browser.new_context(viewport={"width": viewport[0], "height": viewport[1]}, has_touch=has_touch)
    if init_script:
        context.add_init_script(init_script)
    page = context.new_page()
    page.goto(url)
    page.wait_for_function("window.physcamPage && window.physcamPage.frames > 0", timeout=60000)
    return page


def stats(page):
    return page.evaluate("window.trame.trigger('physcam_stats')")


def wait_until(what, condition, timeout=30.0, every=0.05):
    """Waits until condition() is true (its value), or fails naming what."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError("not within %g s: %s" % (timeout, what))
        time.sleep(every)


def wait_moved_and_at_rest(page, steps_before, timeout=60.0):
    """Waits until the server has stepped past steps_before (the input took
    effect) and then until the camera is at rest again."""
    wait_until("the input taking effect", lambda: stats(page)["steps"] > steps_before, timeout)
    return wait_at_rest(page, timeout)


def wait_at_rest(page, timeout=60.0):
    return wait_until("the camera at rest", lambda: (lambda s: s if not s["moving"] else None)(stats(page)),
                      timeout)


def replay_on_desktop(entries):
    """The trace's timed key input given to a desktop style's controller, with the
    host's clock calls: the camera after each of the trace's advances, and
    the host's, as (steps, mine, the host's) triples."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderWindowInteractor, vtkRenderer
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    from physcam import vtkInteractorStylePhysicalCamera

    renderer = vtkRenderer()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    style = vtkInteractorStylePhysicalCamera()
    style.SetDefaultRenderer(renderer)
    interactor.SetInteractorStyle(style)
    controller = style.GetController()
    controller.SetAutoCharacteristicLength(False)
    out = []
    for e in entries:
        op = e["op"]
        if op == "start":
            assert controller.GetParameters().Load(e["parameters"]), e["parameters"]
            camera = renderer.GetActiveCamera()
            c = e["camera"]
            camera.SetPosition(c[0:3])
            camera.SetFocalPoint(c[3:6])
            camera.SetViewUp(c[6:9])
            camera.SetViewAngle(c[9])
        elif op == "clock":
            controller.StartRealTime()
        elif op == "key":
            if e["press"]:
                controller.PressKey(e["binding"], e["shift"], e["t"])
            else:
                controller.ReleaseKey(e["binding"], e["t"])
        elif op == "advance":
            controller.AdvanceRealTimeTo(e["t"])
            camera = renderer.GetActiveCamera()
            mine = list(camera.GetPosition()) + list(camera.GetFocalPoint()) + list(camera.GetViewUp())
            out.append((controller.GetStepCount(), e["steps"], mine, e["camera"]))
        elif op == "rest":
            controller.StopAtRest()
            controller.StopRealTime()
        elif op in ("drag", "drag-to", "drag-end", "wheel", "hid", "device"):
            raise AssertionError("the key replay meets a %r" % op)
    return out


def hid_replay_lines(entries):
    """The trace as physcam-hid-replay's lines."""
    lines = []
    for e in entries:
        op = e["op"]
        if op == "start":
            lines.append("parameters %s" % e["parameters"])
            lines.append("camera " + " ".join(repr(v) for v in e["camera"]))
        elif op == "device":
            lines.append("device %d %d %s" % (e["vendor"], e["product"], e["name"]))
            if e.get("profile") and os.path.isfile(e["profile"]):
                lines.append("profile %s" % e["profile"])
        elif op == "clock":
            lines.append("clock")
        elif op == "hid":
            lines.append("hid %r %d %s" % (e["t"], e["id"], e["hex"]))
        elif op == "advance":
            lines.append("advance %r %d " % (e["t"], e["steps"]) + " ".join(repr(v) for v in e["camera"]))
        elif op == "rest":
            lines.append("rest")
        elif op in ("key", "drag", "drag-to", "drag-end", "wheel"):
            raise AssertionError("the HID replay meets a %r" % op)
    return lines


# A stand-in for navigator.hid: requestDevice gives one SpaceNavigator whose
# input reports the test fires with window.physcamFire(reports, everyMs):
# each report [id, hex] at its turn, with the time the page's clock gives.
FAKE_HID = r"""
(() => {
  const listeners = [];
  const device = {
    vendorId: 0x046d, productId: 0xc626, productName: "SpaceNavigator", opened: false,
    open: async () => { device.opened = true; },
    addEventListener: (name, f) => { if (name === "inputreport") listeners.push(f); },
  };
  window.physcamHid = {
    requestDevice: async () => [device],
    addEventListener: () => {},
  };
  window.physcamFire = (reports, everyMs) => new Promise((done) => {
    let i = 0;
    const next = () => {
      if (i >= reports.length) { done(i); return; }
      const [id, hex] = reports[i++];
      const bytes = new Uint8Array(hex.length / 2);
      for (let k = 0; k < bytes.length; ++k) bytes[k] = parseInt(hex.substr(2 * k, 2), 16);
      const event = { reportId: id, data: new DataView(bytes.buffer), timeStamp: performance.now() };
      listeners.forEach((f) => f(event));
      setTimeout(next, everyMs);
    };
    next();
  });
})();
"""

HEX = re.compile(r"^[0-9a-f]*$")
