"""What the page may send, checked before anything of it reaches the camera.

Every message of the page is a batch of events, each a short list whose
first item names its kind. ``check_event`` returns the event as plain Python
values, or raises ``Refused`` with a message that names what was wrong: an
unknown kind, a field of the wrong type, a number that is not finite or out
of its range, a string or a list beyond its bound. ``RateLimit`` bounds how
many events a page may send a second; what is beyond it is dropped and said
(releases, the ends of drags and a frame's "shown" are never dropped: they
only let go).
"""
import math
import time

MAX_EVENTS_PER_MESSAGE = 256
MAX_STRING = 32
MAX_HID_HEX = 126  # 63 data bytes, WebHID's reports without their id
MAX_STAMP_MS = 1e12  # 30 years of a page's clock

# The kinds of events and what each carries after its kind: the stamp is
# the event's timeStamp in the page (ms).
#   ["key", "down"|"up", code, shift, stamp]
#   ["pointer", "down"|"move"|"up", button, x, y, width, height, stamp]
#   ["wheel", clicks, stamp]
#   ["resize", width, height]
#   ["hid-open", vendorId, productId, name]
#   ["hid", reportId, hex, stamp]
#   ["hid-close"]
#   ["pad", [6 axes], stamp]  (the Gamepad API's sticks, mapped as the keys are)
#   ["blur", stamp]          (the page lost the focus: every key let go)
#   ["target", name]         (the page's target selector)
#   ["frame"]                (the page is ready for frames: send the current one)
#   ["shown", n]             (the page showed frame n: it has room for another)
#   ["clock", stamp]         (the page's time now: its clock's offset, before any input)
KINDS = ("key", "pointer", "wheel", "resize", "hid-open", "hid", "hid-close", "pad", "blur", "target",
         "frame", "shown", "clock")


class Refused(ValueError):
    """A message or an event of the page that is not what the page sends."""


def _number(value, what, low, high, integer=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise Refused("%s is %s, not a number" % (what, type(value).__name__))
    if not math.isfinite(value):
        raise Refused("%s is %r, not a finite number" % (what, value))
    if not low <= value <= high:
        raise Refused("%s is %r, outside %g to %g" % (what, value, low, high))
    if integer and value != int(value):
        raise Refused("%s is %r, not a whole number" % (what, value))
    return int(value) if integer else float(value)


def _string(value, what, choices=None, limit=MAX_STRING):
    if not isinstance(value, str):
        raise Refused("%s is %s, not a string" % (what, type(value).__name__))
    if len(value) > limit:
        raise Refused("%s has %d characters, more than %d" % (what, len(value), limit))
    if choices is not None and value not in choices:
        raise Refused("%s is %r, not one of %s" % (what, value[:MAX_STRING], ", ".join(choices)))
    return value


def _stamp(value):
    return _number(value, "the event's time", 0.0, MAX_STAMP_MS)


def _arity(event, n):
    if len(event) != n:
        raise Refused("a %r event has %d fields, not %d" % (event[0], len(event) - 1, n - 1))


def check_event(event):
    """The event as checked values, or Refused."""
    if not isinstance(event, (list, tuple)) or not event:
        raise Refused("an event is %s, not a list that starts with its kind" % type(event).__name__)
    kind = _string(event[0], "the event's kind", KINDS)
    if kind == "key":
        _arity(event, 5)
        if not isinstance(event[3], bool):
            raise Refused("the key's shift is %s, not true or false" % type(event[3]).__name__)
        return (kind, _string(event[1], "the key's action", ("down", "up")),
                _string(event[2], "the key's code"), event[3], _stamp(event[4]))
    if kind == "pointer":
        _arity(event, 8)
        return (kind, _string(event[1], "the pointer's action", ("down", "move", "up")),
                _number(event[2], "the pointer's button", 0, 4, integer=True),
                _number(event[3], "the pointer's x", -1.0, 2.0),
                _number(event[4], "the pointer's y", -1.0, 2.0),
                _number(event[5], "the view's width", 1, 16384),
                _number(event[6], "the view's height", 1, 16384),
                _stamp(event[7]))
    if kind == "wheel":
        _arity(event, 3)
        return (kind, _number(event[1], "the wheel's clicks", -100, 100, integer=True), _stamp(event[2]))
    if kind == "resize":
        _arity(event, 3)
        return (kind, _number(event[1], "the view's width", 16, 4096, integer=True),
                _number(event[2], "the view's height", 16, 4096, integer=True))
    if kind == "hid-open":
        _arity(event, 4)
        return (kind, _number(event[1], "the device's vendor id", 0, 0xFFFF, integer=True),
                _number(event[2], "the device's product id", 0, 0xFFFF, integer=True),
                _string(event[3], "the device's name", limit=128))
    if kind == "hid":
        _arity(event, 4)
        data = _string(event[2], "the report's data", limit=MAX_HID_HEX)
        if len(data) % 2 or any(c not in "0123456789abcdefABCDEF" for c in data):
            raise Refused("the report's data is not hexadecimal bytes")
        return (kind, _number(event[1], "the report's id", 0, 255, integer=True), data, _stamp(event[3]))
    if kind in ("hid-close", "frame"):
        _arity(event, 1)
        return (kind,)
    if kind == "pad":
        _arity(event, 3)
        axes = event[1]
        if not isinstance(axes, (list, tuple)) or len(axes) != 6:
            raise Refused("the gamepad's axes are not a list of 6 numbers")
        return (kind, tuple(_number(a, "a gamepad axis", -1.0, 1.0) for a in axes), _stamp(event[2]))
    if kind in ("blur", "clock"):
        _arity(event, 2)
        return (kind, _stamp(event[1]))
    if kind == "shown":
        _arity(event, 2)
        return (kind, _number(event[1], "the frame's number", 0, 2 ** 53, integer=True))
    # "target"
    _arity(event, 2)
    return (kind, _string(event[1], "the target"))


def lets_go(event):
    """Whether a checked event only ends something (never dropped by the rate limit)."""
    kind = event[0]
    return ((kind == "key" and event[1] == "up") or (kind == "pointer" and event[1] == "up")
            or kind in ("blur", "hid-close", "shown"))


class RateLimit:
    """A token bucket: rate events a second, bursts up to burst."""

    def __init__(self, rate=2000.0, burst=4000.0, clock=time.monotonic):
        self.rate = rate
        self.burst = burst
        self.clock = clock
        self.tokens = burst
        self.when = clock()
        self.dropped = 0

    def take(self):
        now = self.clock()
        self.tokens = min(self.burst, self.tokens + (now - self.when) * self.rate)
        self.when = now
        if self.tokens >= 1.0:
            self.tokens -= 1.0
            return True
        self.dropped += 1
        return False
