"""What the page may send (physcam.web.messages), how its times map to the
server's clock (physcam.web.clock), and what the view's stats tell a caller
that is no page, without a browser."""
import math

import pytest

from physcam.web.clock import RESYNC_SECONDS, PageClock
from physcam.web.messages import MAX_EVENTS_PER_MESSAGE, RateLimit, Refused, check_event, lets_go
from physcam.web.view import keysym_of


def test_good_events_come_back_as_plain_values():
    assert check_event(["key", "down", "KeyW", False, 12.5]) == ("key", "down", "KeyW", False, 12.5)
    assert check_event(["pointer", "move", 0, 0.5, 0.25, 960, 600, 3]) == (
        "pointer", "move", 0, 0.5, 0.25, 960.0, 600.0, 3.0)
    assert check_event(["hid", 1, "00ff10", 4]) == ("hid", 1, "00ff10", 4.0)
    assert check_event(["pad", [0, 0.5, -1, 0, 0, 1], 1]) == ("pad", (0.0, 0.5, -1.0, 0.0, 0.0, 1.0), 1.0)
    assert check_event(["frame"]) == ("frame",)
    assert check_event(["clock", 1234.5]) == ("clock", 1234.5)
    # A denormal axis is a number like any other (the dead zone makes it 0).
    assert check_event(["pad", [5e-324, 0, 0, 0, 0, 0], 1])[1][0] == 5e-324


@pytest.mark.parametrize("event, said", [
    ("key", "not a list"),
    ([], "not a list"),
    ([3], "not a string"),
    (["key", "down", "KeyW", False], "has 3 fields, not 4"),
    (["key", "press", "KeyW", False, 1], "not one of down, up"),
    (["key", "down", "KeyW", 1, 1], "the key's shift"),
    (["key", "down", "KeyW", False, math.nan], "not a finite number"),
    (["key", "down", "KeyW", False, -1], "outside"),
    (["key", "down", "K" * 33, False, 1], "more than 32"),
    (["pointer", "down", 7, 0.5, 0.5, 10, 10, 1], "outside"),
    (["pointer", "down", 0.5, 0.5, 0.5, 10, 10, 1], "not a whole number"),
    (["pointer", "down", True, 0.5, 0.5, 10, 10, 1], "not a number"),
    (["wheel", 1e6, 1], "outside"),
    (["resize", 10, 10], "outside"),
    (["hid", 1, "abc", 1], "not hexadecimal"),
    (["hid", 256, "00", 1], "outside"),
    (["hid", 1, "0" * 128, 1], "more than 126"),
    (["pad", [0] * 5, 1], "6 numbers"),
    (["pad", [0, 0, 0, 0, 0, math.inf], 1], "not a finite number"),
    (["pad", "000000", 1], "6 numbers"),
    (["hid-open", -1, 1, "x"], "outside"),
    (["hid-open", 1, 1, "x" * 200], "more than 128"),
    (["open", "/etc/passwd"], "the event's kind"),
])
def test_bad_events_are_refused_by_name(event, said):
    with pytest.raises(Refused) as refused:
        check_event(event)
    assert said in str(refused.value)


def test_only_ends_pass_the_rate_limit_unconditionally():
    assert lets_go(("key", "up", "KeyW", False, 1.0))
    assert lets_go(("pointer", "up", 0, 0, 0, 1, 1, 1.0))
    assert lets_go(("blur", 1.0)) and lets_go(("hid-close",))
    assert not lets_go(("key", "down", "KeyW", False, 1.0))
    assert not lets_go(("hid", 1, "00", 1.0))
    assert MAX_EVENTS_PER_MESSAGE == 256


def test_rate_limit_bounds_a_flood():
    now = [0.0]
    limit = RateLimit(rate=2000.0, burst=4000.0, clock=lambda: now[0])
    # 10^5 events in one second, 10 per 0.1 ms: the burst and then 2000 a
    # second pass, 4000 + 2000 = 6000 at most; the rest are counted.
    taken = 0
    for i in range(100000):
        now[0] = i * 1e-5
        taken += limit.take()
    assert 5990 <= taken <= 6000, taken
    assert limit.dropped == 100000 - taken


def test_page_clock_keeps_the_distance_between_events():
    clock = PageClock()
    # A press stamped 1000 ms read 40 ms after (the page's origin 5 s before
    # the server's), the release stamped 2000 ms read 10 ms after: the
    # quicker message makes the offset tighter, so the release maps to
    # 5 + 2.0 + 0.01 = 7.01, and the press (already mapped at 6.04) stays.
    press = clock.to_steady(1000.0, 5.0 + 1.0 + 0.040)
    release = clock.to_steady(2000.0, 5.0 + 2.0 + 0.010)
    assert press == pytest.approx(6.04)
    assert release == pytest.approx(7.01)
    # Never later than read, never earlier than the one before.
    assert clock.to_steady(2500.0, 7.2) <= 7.2
    assert clock.to_steady(1.0, 7.3) >= 7.01
    # A stamp that is not a number is read now.
    assert clock.to_steady(math.nan, 8.0) == 8.0
    # A clock that jumps by more than RESYNC_SECONDS starts again.
    jumped = clock.to_steady(2500.0 + 1000.0 * (RESYNC_SECONDS + 5.0), 9.0)
    assert jumped == 9.0


def test_key_codes_are_the_key_tables_keysyms():
    assert keysym_of("KeyW") == "w" and keysym_of("Digit0") == "0"
    assert keysym_of("ArrowLeft") == "Left" and keysym_of("Space") == "space"
    assert keysym_of("ShiftRight") == "Shift_R" and keysym_of("KeyWW") is None
    assert keysym_of("Escape") is None  # a page does not quit the server


def test_stats_asked_by_no_page_register_none():
    # The stats give the asking page its own frames; a caller that is no
    # page (a script, a benchmark) gets none, and asking adds no page.
    from trame.app import get_server
    from physcam.web.view import PhysicalCameraView

    view = PhysicalCameraView(get_server("stats-without-a-page"))
    stats = view.stats()
    assert stats["own"] is None, stats["own"]
    assert stats["pages"] == 0 and view.stats()["pages"] == 0
