"""The physical camera in a trame page: ``PhysicalCameraView``.

The server renders off screen and sends a frame only when the image has
changed, as binary (a JPEG in a msgpack message of its own, not base64 in
the state). The page sends its input as batches of events with the
browser's timestamps (``messages.py``), which reach the controller as a
window's do: each key press and release, drag and wheel click at its own
time on the steady clock (``clock.py``), so that a tap counts and a hold is
timed by its events, not by the frames. A 3D mouse opened in the page with
WebHID sends its raw reports, which go through the project's own HID
decoder, reader thread and input pipeline (``vtkSpaceballDevice.
OpenHidReports``), the same input source as on the desktop. A gamepad's
axes come as the keys' axes (a second source, ``SetDeviceInput``).

Several pages share the one view: each sees the same frames and drives the
same camera. A key is held while any page holds it; one drag and one 3D
mouse at a time (another page's is refused, said). A page that goes away
lets go of what it held: its keys, its drag, its 3D mouse, its gamepad.

At rest nothing steps, renders or sends, and no timer runs.
"""
import asyncio
import json
import math
import os

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkJPEGWriter
from vtkmodules.vtkRenderingCore import vtkCellPicker, vtkRenderWindow, vtkRenderer, vtkWindowToImageFilter
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the render window)

from physcam import vtkPhysicalCameraController, vtkPhysicalCameraParameters, vtkSpaceballDevice

from .clock import PageClock
from .messages import MAX_EVENTS_PER_MESSAGE, RateLimit, Refused, check_event, lets_go
from .scene import OrbitPreset, place_flashlight, regime_tags

ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "assets")
FRAME_TOPIC = "physcam.frame"
TICK_SECONDS = 1.0 / 60.0
# The first tick after input: once the 4 ms in which a release may still be
# taken back have passed and a step has seen it, so that its frame comes at once.
INPUT_TICK_SECONDS = 0.006
HUD_SECONDS = 0.1  # the page's status line at most this often while moving
MAX_PAGES = 8  # pages beyond these are told so and ignored
# A page gets a new frame while fewer than this many it was sent are not
# shown yet (it says "shown" at each): a slow page or network gets fewer
# frames, the newest, instead of a queue that grows; the other pages are not
# held back.
MAX_FRAMES_IN_FLIGHT = 2
MAX_PIXELS = 4096 * 2160
# Mouse drags as the window's style has them: full deflection at a quarter
# of the smaller side of the view, a dead zone of 2% around the press point.
DRAG_FULL_SCALE = 0.25
DRAG_DEAD_ZONE = 0.02
PAD_DEAD_ZONE = 0.1
DRAGS = {0: vtkPhysicalCameraController.DRAG_TURN, 1: vtkPhysicalCameraController.DRAG_PAN,
         2: vtkPhysicalCameraController.DRAG_PUSH}

# The page's key codes (KeyboardEvent.code: where the key is, whatever the
# layout) as the keysyms of the one key table.
_NAMED_CODES = {
    "ArrowLeft": "Left", "ArrowRight": "Right", "ArrowUp": "Up", "ArrowDown": "Down",
    "Space": "space", "Home": "Home", "F1": "F1", "ShiftLeft": "Shift_L", "ShiftRight": "Shift_R",
}


def keysym_of(code):
    """The keysym of a KeyboardEvent.code ("KeyW" -> "w"), or None."""
    if code.startswith("Key") and len(code) == 4 and code[3].isalpha():
        return code[3].lower()
    if code.startswith("Digit") and len(code) == 6 and code[5].isdigit():
        return code[5]
    return _NAMED_CODES.get(code)


def dead_zone(v, zone):
    if abs(v) <= zone:
        return 0.0
    return max(-1.0, min(1.0, (v - math.copysign(zone, v)) / (1.0 - zone)))


def open_trace(path):
    """The trace file, new or replaced; refused (ValueError, naming it) when it
    is not a regular file (a FIFO would block, a device would take anything)."""
    import stat
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        mode = None
    except OSError as e:
        raise ValueError("the trace file '%s' cannot be used: %s" % (path, e.strerror)) from None
    if mode is not None and not stat.S_ISREG(mode):
        raise ValueError("the trace file '%s' is not a regular file (a folder, a FIFO or a device)" % path)
    try:
        return open(path, "w")
    except OSError as e:
        raise ValueError("the trace file '%s' cannot be written: %s" % (path, e.strerror)) from None


class Page:
    """What one connected page holds."""

    def __init__(self, client):
        self.client = client
        self.clock = PageClock()
        self.rate = RateLimit()
        self.keys = set()  # bindings it holds
        self.drag = 0  # the controller's drag kind it holds, 0 none
        self.press = (0.0, 0.0)  # the drag's press point, px
        self.hid = False  # its 3D mouse drives the camera
        self.pad = False  # its gamepad gives input
        self.pending_move = None  # a pointer move beyond the rate, given at the next tick
        self.pending_hid = None  # the newest report beyond the rate
        self.refused = 0
        self.last_refusal = ""
        self.dropped_said = 0  # the dropped events the page was told of
        self.ignored = False  # one page too many
        self.unshown = []  # the numbers of the frames sent to it, not shown yet
        self.stale = True  # it has not been sent the newest frame
        self.frames = 0  # frames sent to it
        self.withheld = 0  # frames it never got: newer ones came while two of its own were unshown


class PhysicalCameraView:
    """A physical camera that a trame page drives and shows.

    server: the trame server. renderer: the scene (a new one when None), in
    an off-screen window of size (width, height). scene: what
    ``physcam.web.scene.load_scene`` gave (targets, fields, preset), or None.
    frames: "binary" (the default) or "base64" (the state, for comparison).
    trace: a file that gets every input as applied and the camera after
    each advance, as JSON lines (tests and benchmarks).
    """

    def __init__(self, server, renderer=None, scene=None, size=(960, 600), frames="binary",
                 quality=80, trace=None, tell=print):
        if frames not in ("binary", "base64"):
            raise ValueError("frames is %r, not 'binary' or 'base64'" % (frames,))
        self.server = server
        self.state = server.state
        self.tell = tell
        self.frames = frames
        self.scene = scene
        self.renderer = renderer if renderer is not None else vtkRenderer()
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.AddRenderer(self.renderer)
        self.window.SetSize(*size)
        self.controller = vtkPhysicalCameraController()
        self.controller.SetDefaultRenderer(self.renderer)
        self.device = vtkSpaceballDevice()
        self.device.SetUseSpacenavd(False)
        self.device.SetAutoConnect(True)
        self.device_added = False
        self.device.AddObserver(vtkSpaceballDevice.DeviceMessageEvent, self._device_message)
        self.device_page = None
        self.pages = {}
        self.drag_page = None
        self.key_holders = {}  # binding -> pages holding it
        self.timer = None
        self.dirty = True  # the image may have changed: render at the next tick
        self.last_frame = None
        self.last_message = None  # the newest frame's message
        self.frames_sent = 0
        self.bytes_sent = 0
        self.hud_at = -math.inf
        self.orbit_preset = OrbitPreset()
        self.flashlight_taken = False
        self.targets = [("camera", None), ("orbit", None)]
        self.controller.AddObserver(vtkPhysicalCameraController.TargetChangedEvent, self._target_changed)
        self.grab = vtkWindowToImageFilter()
        self.grab.SetInput(self.window)
        self.grab.ReadFrontBufferOff()
        self.grab.ShouldRerenderOff()  # the frame was just rendered: read it, do not render it again
        self.jpeg = vtkJPEGWriter()
        self.jpeg.SetInputConnection(self.grab.GetOutputPort())
        self.jpeg.WriteToMemoryOn()
        self.jpeg.SetQuality(quality)
        self.trace = open_trace(trace) if trace else None
        self.trace_started = False
        self.stamp = None  # the page's time of the key being applied, for the trace
        self.state.update({
            "physcam_status": "", "physcam_message": "", "physcam_device": "",
            "physcam_target": "camera", "physcam_targets": [n for n, _ in self.targets],
            # The window's keys but Escape: a page does not end the server.
            "physcam_help": vtkPhysicalCameraController.GetHelpText().replace("     Esc  quit", ""),
            "physcam_image": "", "physcam_pages": 0,
        })
        server.controller.trigger("physcam_input")(self.input)
        server.controller.trigger("physcam_stats")(self.stats)
        server.enable_module({"serve": {"__physcam": ASSETS}, "scripts": ["__physcam/physcam-view.js"],
                              "styles": ["__physcam/physcam-view.css"]})
        server.add_protocol_to_configure(self._configure_protocol)
        server.controller.on_server_ready.add(self._ready)
        if scene is not None:
            self.use_scene(scene)

    # ------------------------------------------------------------------
    # The page's widgets.
    def ui(self):
        """The view's widgets, in the layout being built (``with DivLayout(server): view.ui()``)."""
        from trame.widgets import html
        with html.Div(id="physcam-view", tabindex="0", classes="physcam-view"):
            html.Img(id="physcam-image", draggable="false", alt="the physical camera's view",
                     src=("physcam_image",) if self.frames == "base64" else None)
            with html.Div(classes="physcam-hud"):
                html.Div("{{ physcam_status }}", id="physcam-status")
                html.Div("{{ physcam_device }}", id="physcam-device")
                html.Div("{{ physcam_message }}", id="physcam-message", classes="physcam-message")
            with html.Div(classes="physcam-controls"):
                html.Label("moving", for_="physcam-target")
                with html.Select(id="physcam-target", value=("physcam_target",)):
                    html.Option("{{ t }}", v_for="t in physcam_targets", value=("t",),
                                selected=("t === physcam_target",))
                html.Button("3D mouse", id="physcam-hid-button", type="button",
                            title="open a SpaceMouse or SpaceNavigator plugged into this machine (WebHID)")
                html.Button("help", id="physcam-help-button", type="button")
            html.Pre("{{ physcam_help }}", id="physcam-help", classes="physcam-help")

    # ------------------------------------------------------------------
    # The server's life.
    def _configure_protocol(self, protocol):
        from wslink.websocket import LinkProtocol

        view = self

        class PageLinks(LinkProtocol):
            def onConnect(self, request, client_id):
                view._connected(client_id)

            def onClose(self, client_id):
                view._closed(client_id)

        protocol.registerLinkProtocol(PageLinks())

    def _ready(self, **_):
        self.dirty = True
        self._arm(0.0)

    def _connected(self, client):
        if client in self.pages:
            return
        page = Page(client)
        page.ignored = len(self.pages) >= MAX_PAGES
        self.pages[client] = page
        with self.state:
            self.state.physcam_pages = len(self.pages)
        self.dirty = self.dirty or self.last_message is None  # the new page gets the current frame
        self._arm(0.0)

    def _closed(self, client):
        page = self.pages.pop(client, None)
        if page is None:
            return
        self._let_go(page, self.controller.GetSteadyTime())
        with self.state:
            self.state.physcam_pages = len(self.pages)
        self._arm(0.0)

    def _client_id(self):
        """Which page made the call being answered ("page" when the server does not say)."""
        web_app = getattr(self.server, "_server", None)
        client = getattr(web_app, "last_active_client_id", None)
        return "page" if client is None else client

    def _client(self):
        client = self._client_id()
        if client not in self.pages:
            self._connected(client)
        return self.pages[client]

    def close(self):
        """Lets every page go and closes the device and the trace."""
        for page in list(self.pages.values()):
            self._let_go(page, self.controller.GetSteadyTime())
        self.device.Close()
        if self.timer is not None:
            self.timer.cancel()
            self.timer = None
        if self.trace:
            self.trace.close()
            self.trace = None

    # ------------------------------------------------------------------
    # The scene.
    def use_scene(self, scene):
        """What load_scene gave for this view's renderer: its targets, fields and preset."""
        self.scene = scene
        self.controller.RemoveAllTargetsFromCycle()
        self.targets = [("camera", None)] + list(scene.targets) + [("orbit", None)]
        for _, obj in scene.targets:
            self.controller.AddTargetToCycle(obj)
        with self.state:
            self.state.physcam_targets = [n for n, _ in self.targets]
        parameters = self.controller.GetParameters()
        if scene.characteristic_length > 0.0:
            self.controller.SetAutoCharacteristicLength(False)
            parameters.SetCharacteristicLength(scene.characteristic_length)
        parameters.ApplyPreset(scene.preset)
        if scene.viscosity is not None:
            if self.controller.SetViscosityField(scene.viscosity, "Viscosity") and scene.inside_volume:
                self.controller.SetViscosityFieldOutsidePolicy(
                    vtkPhysicalCameraParameters.FIELD_OUTSIDE_DEFAULT, 1.0)
        if scene.collision is not None:
            self.controller.SetCollisionField(scene.collision, "Distance")
        else:
            self.controller.SetCollideWithScene(False)
        # The camera attached now (its characteristic length from the scene's
        # bounds), not at the first push: what the parameters are from here on.
        self.controller.Advance(0.0)
        self.dirty = True

    # ------------------------------------------------------------------
    # Input.
    def input(self, batch=None, *extra, **named):
        """The trigger "physcam_input": a batch of the page's events."""
        page = self._client()
        if page.ignored:
            self._refuse(page, "%d pages already share this view; this one only watches" % MAX_PAGES)
            return
        if extra or named or not isinstance(batch, list):
            self._refuse(page, "a message of the page is not one list of events")
            return
        if len(batch) > MAX_EVENTS_PER_MESSAGE:
            self._refuse(page, "a message of %d events, more than %d" % (len(batch), MAX_EVENTS_PER_MESSAGE))
            batch = batch[:MAX_EVENTS_PER_MESSAGE]
        read = self.controller.GetSteadyTime()
        for raw in batch:
            try:
                event = check_event(raw)
            except Refused as e:
                self._refuse(page, str(e))
                continue
            if not lets_go(event) and not page.rate.take():
                # Beyond the rate: the newest move and report are kept for the next tick.
                if event[0] == "pointer" and event[1] == "move":
                    page.pending_move = event
                elif event[0] == "hid":
                    page.pending_hid = event
                continue
            try:
                self._apply(page, event, read)
            except Refused as e:
                self._refuse(page, str(e))
        if page.rate.dropped > page.dropped_said:
            page.dropped_said = page.rate.dropped
            self._refuse(page, "%d events dropped: the page sent more than %d a second"
                         % (page.rate.dropped, int(page.rate.rate)), quiet=True)
        self._arm(INPUT_TICK_SECONDS)

    def _apply(self, page, event, read):
        kind = event[0]
        if kind == "key":
            self.stamp = event[4]
            self._key(page, event[1] == "down", event[2], event[3], page.clock.to_steady(event[4], read))
        elif kind == "pointer":
            self._pointer(page, event, page.clock.to_steady(event[7], read))
        elif kind == "wheel":
            t = page.clock.to_steady(event[2], read)
            for _ in range(min(abs(event[1]), 10)):
                self._start_clock()
                self.controller.WheelClick(1 if event[1] > 0 else -1, t)
            self._record({"op": "wheel", "clicks": event[1], "t": t})
        elif kind == "resize":
            self._resize(event[1], event[2])
        elif kind == "hid-open":
            self._hid_open(page, event[1], event[2], event[3])
        elif kind == "hid":
            self._hid_report(page, event[1], event[2], page.clock.to_steady(event[3], read))
        elif kind == "hid-close":
            self._hid_close(page)
        elif kind == "pad":
            self._pad(page, event[1])
        elif kind == "blur":
            self._let_go(page, page.clock.to_steady(event[1], read), keep_devices=True)
        elif kind == "target":
            self._choose_target(event[1])
        elif kind == "frame":
            page.stale = True
            page.unshown = []
            self.dirty = self.dirty or self.last_message is None
        elif kind == "clock":
            page.clock.to_steady(event[1], read)
        elif kind == "shown":
            page.unshown = [n for n in page.unshown if n > event[1]]
            self._deliver()

    def _start_clock(self):
        if not self.controller.GetRealTime():
            self._begin_trace()
            self.controller.StartRealTime()
            self._record({"op": "clock"})

    def _key(self, page, down, code, shift, t):
        sym = keysym_of(code)
        if sym is None:
            return
        controller = self.controller
        controller.SetShift(shift)
        binding = vtkPhysicalCameraController.FindKeyBinding(sym)
        if binding >= 0:
            holders = self.key_holders.setdefault(binding, set())
            if down and page.client not in holders:
                holders.add(page.client)
                page.keys.add(binding)
                if len(holders) == 1:
                    self._start_clock()
                    effective = controller.PressKey(binding, shift, t)
                    self._record({"op": "key", "press": True, "binding": binding, "shift": shift, "t": t,
                                  "effective": effective, "stamp": self.stamp})
            elif not down and page.client in holders:
                self._release(page, binding, t)
            return
        if not down:
            if sym == "space":
                controller.SetBrakeKey(False)
            return
        if sym == "space":
            controller.SetBrakeKey(True)
        elif sym.isdigit():
            name = vtkPhysicalCameraParameters.GetPresetName(9 if sym == "0" else int(sym) - 1)
            if name:
                controller.GetParameters().ApplyPreset(name)
                self.dirty = True
        elif sym == "t":
            controller.NextTarget()
        elif sym == "Home":
            controller.ResetView()
            self.dirty = True

    def _release(self, page, binding, t):
        holders = self.key_holders.get(binding, set())
        holders.discard(page.client)
        page.keys.discard(binding)
        if not holders:
            effective = self.controller.ReleaseKey(binding, t)
            self._record({"op": "key", "press": False, "binding": binding, "t": t, "effective": effective,
                          "stamp": self.stamp})

    def _pointer(self, page, event, t):
        _, action, button, x, y, width, height, _ = event
        px, py = x * width, (1.0 - y) * height  # up positive, as the window's
        if action == "down":
            if self.drag_page is not None and self.drag_page is not page:
                raise Refused("another page is dragging the camera")
            if page.drag or button not in DRAGS:
                return
            page.drag = DRAGS[button]
            page.press = (px, py)
            self.drag_page = page
            self._start_clock()
            self.controller.BeginDrag(page.drag, t)
            self._record({"op": "drag", "kind": page.drag, "t": t})
        elif page.drag:
            if action == "move":
                scale = DRAG_FULL_SCALE * max(1.0, min(width, height))
                dx = dead_zone((px - page.press[0]) / scale, DRAG_DEAD_ZONE)
                dy = dead_zone((py - page.press[1]) / scale, DRAG_DEAD_ZONE)
                self.controller.DragTo(dx, dy, t)
                self._record({"op": "drag-to", "dx": dx, "dy": dy, "t": t})
            else:
                self._end_drag(page, t)

    def _end_drag(self, page, t):
        if page.drag:
            self.controller.EndDrag(page.drag, t)
            self._record({"op": "drag-end", "kind": page.drag, "t": t})
            page.drag = 0
        if self.drag_page is page:
            self.drag_page = None

    def _resize(self, width, height):
        if width * height > MAX_PIXELS:
            raise Refused("a view of %d x %d pixels, more than %d" % (width, height, MAX_PIXELS))
        if tuple(self.window.GetSize()) != (width, height):
            self.window.SetSize(width, height)
            self.dirty = True

    def _hid_open(self, page, vendor, product, name):
        if self.device_page is not None and self.device_page is not page:
            raise Refused("the 3D mouse of another page drives the camera")
        self.device.SetUseProfiles(True)
        if not self.device.OpenHidReports(vendor, product, name):
            raise Refused("the page's 3D mouse (%04x:%04x %s) cannot be used: %s"
                          % (vendor, product, name, self.device.GetLastError()))
        if not self.device_added:
            self.controller.AddInputSource(self.device)
            self.device_added = True
        self.device_page = page
        page.hid = True
        with self.state:
            self.state.physcam_device = "3D mouse: %s, through the page" % self.device.GetDeviceName()
        self._record({"op": "device", "vendor": vendor, "product": product, "name": name,
                      "profile": self.device.GetProfilePath() if self.device.GetUseProfiles() else ""})

    def _hid_report(self, page, report_id, data, t):
        if self.device_page is not page:
            raise Refused("a HID report from a page whose 3D mouse is not open")
        effective = self.device.PushHidReport(report_id, data, t)
        if math.isnan(effective):
            raise Refused("a HID report the device refused: " + self.device.GetLastMessage())
        self._start_clock()
        self.controller.StartClockAt(effective)
        self._record({"op": "hid", "t": effective, "id": report_id, "hex": data})

    def _hid_close(self, page):
        if self.device_page is page:
            self.device.UnplugHidReports()
            self.device_page = None
            page.hid = False
            with self.state:
                self.state.physcam_device = "3D mouse: closed by the page"

    def _pad(self, page, axes):
        axes = [dead_zone(a, PAD_DEAD_ZONE) for a in axes]
        self._start_clock()
        self.controller.SetDeviceInput(axes)
        page.pad = any(axes)

    def _let_go(self, page, t, keep_devices=False):
        """Everything page holds is let go at t: its keys, its drag; and its devices unless kept."""
        self.stamp = None
        for binding in sorted(page.keys):
            self._release(page, binding, t)
        self._end_drag(page, t)
        if not keep_devices:
            if page.pad:
                self.controller.SetDeviceInput([0.0] * 6)
                page.pad = False
            if page.hid:
                self._hid_close(page)
        self.controller.SetBrakeKey(False)
        self.controller.SetShift(False)

    def _refuse(self, page, why, quiet=False):
        page.refused += 1
        if why != page.last_refusal and not quiet:
            self.tell("physcam web: refused from a page: " + why)
        page.last_refusal = why
        with self.state:
            self.state.physcam_message = "refused: " + why

    def _device_message(self, device, event, message=None):
        text = self.device.GetLastMessage()
        if text:
            with self.state:
                self.state.physcam_message = text

    # ------------------------------------------------------------------
    # Targets: the page's selector, T and the cycle.
    def _choose_target(self, name):
        names = [n for n, _ in self.targets]
        if name not in names:
            raise Refused("the target %r is not one of %s" % (name, ", ".join(names)))
        obj = dict(self.targets)[name]
        if name == "camera":
            self.controller.SetTargetToCamera()
        elif name == "orbit":
            self.controller.SetTargetToOrbit()
        elif obj.IsA("vtkLight"):
            self.controller.SetTargetToLight(obj)
        else:
            self.controller.SetTargetToProp(obj)

    def _target_changed(self, controller, event):
        target = controller.GetTarget()
        if self.orbit_preset.follow(controller.GetParameters(), target == vtkPhysicalCameraController.TARGET_ORBIT):
            self._pivot_at_centre()
        held = {vtkPhysicalCameraController.TARGET_LIGHT: controller.GetTargetLight(),
                vtkPhysicalCameraController.TARGET_PROP: controller.GetTargetProp()}.get(target)
        name = "orbit" if target == vtkPhysicalCameraController.TARGET_ORBIT else "camera"
        for n, obj in self.targets:
            if held is not None and obj is held:
                name = n
        light = self.scene.flashlight if self.scene else None
        if name == "flashlight" and light is not None and not self.flashlight_taken:
            self.flashlight_taken = True
            place_flashlight(light, self.renderer.GetActiveCamera(),
                             controller.GetParameters().GetCharacteristicLength())
        with self.state:
            self.state.physcam_target = name
        self.dirty = True

    def _pivot_at_centre(self):
        width, height = self.window.GetSize()
        picker = vtkCellPicker()
        picker.SetTolerance(0.0005)
        if not (picker.Pick(width // 2, height // 2, 0.0, self.renderer)
                and self.controller.SetOrbitPivot(*picker.GetPickPosition())):
            self.controller.ClearOrbitPivot()

    # ------------------------------------------------------------------
    # Time: one-shot ticks while anything moves, none at rest.
    def _arm(self, delay=TICK_SECONDS):
        if self.timer is not None:
            return
        try:
            loop = asyncio.get_event_loop()
        except RuntimeError:
            return
        self.timer = loop.call_later(delay, self._tick)

    def _tick(self):
        self.timer = None
        try:
            self._step()
        except Exception as e:  # noqa: BLE001 (a tick must not end the server's loop)
            self.tell("physcam web: a tick failed: %s" % e)

    def _step(self):
        controller = self.controller
        for page in self.pages.values():
            self._apply_pending(page)
        moving = controller.GetRealTime()
        stepped = False
        if moving:
            self.device.Poll()
            before = controller.GetStepCount()
            now = controller.GetSteadyTime()
            controller.AdvanceRealTimeTo(now)
            stepped = controller.GetStepCount() != before
            self.dirty = self.dirty or stepped
            self._record_advance(now)
        if self.dirty and self.pages:
            self._send_frame()
        self._deliver()
        # At rest only once a step has seen the input: a source's report
        # that came since the last step counts from the next one.
        at_rest = controller.IsAtRest() and (stepped or not moving)
        if moving and at_rest:
            controller.StopAtRest()
            controller.StopRealTime()
            self._record({"op": "rest"})
        self._update_hud(force=at_rest)
        if moving and not at_rest:
            self._arm()

    def _apply_pending(self, page):
        read = self.controller.GetSteadyTime()
        for name in ("pending_move", "pending_hid"):
            event = getattr(page, name)
            if event is not None:
                setattr(page, name, None)
                try:
                    self._apply(page, event, read)
                except Refused as e:
                    self._refuse(page, str(e))

    # ------------------------------------------------------------------
    # Frames.
    def _send_frame(self):
        """Renders; a new image becomes the newest frame, for every page."""
        self.dirty = False
        self.window.Render()
        self.grab.Modified()
        self.jpeg.Write()
        image = bytes(memoryview(vtk_to_numpy(self.jpeg.GetResult())))
        if image == self.last_frame:
            return
        self.last_frame = image
        self.frames_sent += 1
        width, height = self.window.GetSize()
        if self.frames == "base64":
            import base64
            with self.state:
                self.state.physcam_image = "data:image/jpeg;base64," + base64.b64encode(image).decode("ascii")
            self.bytes_sent += len(self.state.physcam_image)
            return
        self.last_message = {"n": self.frames_sent, "width": width, "height": height,
                             "step": self.controller.GetStepCount(), "image": image}
        for page in self.pages.values():
            if page.stale and len(page.unshown) >= MAX_FRAMES_IN_FLIGHT:
                page.withheld += 1  # the frame it waits for is no longer the newest
            page.stale = True

    def _deliver(self):
        """The newest frame to each page that lacks it and has room for it."""
        message = self.last_message
        if message is None or self.frames == "base64":
            return
        for page in self.pages.values():
            if not page.stale or len(page.unshown) >= MAX_FRAMES_IN_FLIGHT:
                continue  # up to date, or it gets the newest once it has shown one
            page.stale = False
            page.unshown.append(message["n"])
            page.frames += 1
            self.server.protocol.publish(FRAME_TOPIC, message,
                                         client_id=None if page.client == "page" else page.client)
            self.bytes_sent += len(message["image"])
    def stats(self, *_, **__):
        """The trigger "physcam_stats": what the server sent and where the camera is (tests, benchmarks)."""
        camera = self.renderer.GetActiveCamera()
        return {"frames": self.frames_sent, "bytes": self.bytes_sent, "steps": self.controller.GetStepCount(),
                "moving": self.controller.GetRealTime(), "position": list(camera.GetPosition()),
                "focal_point": list(camera.GetFocalPoint()), "view_up": list(camera.GetViewUp()),
                "pages": len(self.pages), "target": self.state.physcam_target,
                "sent": {str(p.client): p.frames for p in self.pages.values()},
                "own": self._own_frames(),
                "refused": sum(p.refused for p in self.pages.values()),
                "dropped": sum(p.rate.dropped for p in self.pages.values())}

    def _own_frames(self):
        """The frames of the page that asks: sent to it, withheld from it, not shown yet
        (None for a caller that is no page: asking registers none)."""
        page = self.pages.get(self._client_id())
        if page is None:
            return None
        return {"sent": page.frames, "withheld": page.withheld, "unshown": len(page.unshown)}

    # ------------------------------------------------------------------
    # The status line: the regime of each axis, the speed, the target.
    def status_text(self):
        controller = self.controller
        p = controller.GetParameters()
        v, w = [0.0] * 3, [0.0] * 3
        controller.GetLinearVelocity(v)
        controller.GetAngularVelocity(w)
        unit = self.scene.length_unit if self.scene else "units"
        return "%s   %.2f %s/s   %.0f deg/s   viscosity x%.2f   regimes %s" % (
            p.GetMetaphorName(), math.sqrt(sum(x * x for x in v)), unit,
            math.degrees(math.sqrt(sum(x * x for x in w))), controller.GetViscosityFieldValue(), regime_tags(controller))

    def _update_hud(self, force=False):
        now = self.controller.GetSteadyTime()
        if not force and now - self.hud_at < HUD_SECONDS:
            return
        self.hud_at = now
        with self.state:
            self.state.physcam_status = self.status_text()

    # ------------------------------------------------------------------
    # The trace.
    def _record(self, entry):
        if self.trace:
            try:
                self.trace.write(json.dumps(entry) + "\n")
                self.trace.flush()
            except (OSError, ValueError) as e:
                # A full disk, a file gone: the trace stops, said; the camera goes on.
                self.tell("physcam web: the trace %s stops: %s" % (self.trace.name, e))
                try:
                    self.trace.close()
                except OSError:
                    pass
                self.trace = None

    def _begin_trace(self):
        if not self.trace or self.trace_started:
            return
        self.trace_started = True
        parameters = self.trace.name + ".parameters"
        self.controller.GetParameters().Save(parameters)
        camera = self.renderer.GetActiveCamera()
        self._record({"op": "start", "parameters": parameters,
                      "camera": list(camera.GetPosition()) + list(camera.GetFocalPoint())
                      + list(camera.GetViewUp()) + [camera.GetViewAngle()]})

    def _record_advance(self, now):
        if self.trace:
            camera = self.renderer.GetActiveCamera()
            self._record({"op": "advance", "t": now, "steps": self.controller.GetStepCount(),
                          "camera": list(camera.GetPosition()) + list(camera.GetFocalPoint())
                          + list(camera.GetViewUp())})

