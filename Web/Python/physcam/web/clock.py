"""A page's event times on the server's steady clock.

The browser stamps every event with ``event.timeStamp``: milliseconds since
the page's time origin, on a monotonic clock of the user's machine. The
server's controller counts seconds on its steady clock
(``vtkPhysicalCameraController.GetSteadyTime()``). The two clocks run at the
same rate but from unknown origins, and a message takes some time to come.

``PageClock.to_steady(stamp_ms, read)`` maps a stamp to the steady clock
with the offset ``read - stamp`` at its smallest so far: an upper bound of
the true offset that the quickest message makes tight, so that the times of
two events keep their distance (a key held for 1 s in the page is held for
1 s on the server, whatever the network did to each message). A time never
maps later than the moment its message was read, nor earlier than the one
before it of the same page (events come in order). A page that restarts its
origin (a reload) gets a new clock.
"""
import math

# A stamp this far before the smallest offset seen (a clock that jumped, a
# forged stamp) starts the mapping again instead of moving every later event.
RESYNC_SECONDS = 10.0


class PageClock:
    """The mapping of one page's event stamps (ms) to the steady clock (s)."""

    def __init__(self):
        self.offset = math.inf  # steady - page, s
        self.last = -math.inf  # the last mapped time, s

    def to_steady(self, stamp_ms, read):
        """The steady time of an event stamped stamp_ms, read at steady time read."""
        if not (isinstance(stamp_ms, (int, float)) and math.isfinite(stamp_ms)):
            return read
        lag = read - stamp_ms / 1000.0
        if self.offset == math.inf or lag < self.offset - RESYNC_SECONDS or lag > self.offset + RESYNC_SECONDS:
            self.offset = lag
        else:
            self.offset = min(self.offset, lag)
        t = min(read, stamp_ms / 1000.0 + self.offset)
        t = max(t, self.last)
        self.last = t
        return t
