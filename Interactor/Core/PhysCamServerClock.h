// SPDX-License-Identifier: BSD-3-Clause
/**
 * A window system's input times on the steady clock. X (and Qt's events on
 * X) stamp every key and button event with the server's time: milliseconds
 * in 32 bits, which wrap every 49.7 days. ToSteady unwraps a stamp across
 * the wrap (against the previous one, either way) and maps it to the steady
 * clock (seconds since its epoch):
 * - Xorg, Xvfb and Xwayland stamp with the system's monotonic clock, the
 *   steady clock's own: a stamp within the last minute before the event was
 *   read means the same clock (offset 0, so that even a first event read
 *   late keeps its own time).
 * - Otherwise (a remote server, or a local one up for more than 49.7 days)
 *   the offset is the smallest (read - stamp) seen so far: an upper bound
 *   that events read at once (the window idle) make tight.
 * A stamp never maps later than now. Plain C++.
 */
#ifndef PhysCamServerClock_h
#define PhysCamServerClock_h

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace physcam
{

class ServerClock
{
public:
  /// The steady time of the event stamped ms, read at steady time read; now
  /// is the steady clock's time. Non-finite read or now give now (or NaN).
  double ToSteady(std::uint32_t ms, double read, double now)
  {
    if (!std::isfinite(read) || !std::isfinite(now))
    {
      return now;
    }
    if (!this->HaveBase)
    {
      this->Unwrapped = ms / 1000.0;
      this->HaveBase = true;
    }
    else
    {
      // The signed distance from the previous stamp, in the 32-bit circle.
      const std::int32_t step = static_cast<std::int32_t>(ms - this->Last);
      this->Unwrapped += step / 1000.0;
    }
    this->Last = ms;
    const double lag = std::min(read, now) - this->Unwrapped;
    this->Offset = lag >= 0.0 && lag < SameClockWithin ? 0.0 : std::min(this->Offset, lag);
    return std::min(now, this->Unwrapped + this->Offset);
  }

  /// s: a stamp this far behind the steady clock, or less, is of that clock.
  static constexpr double SameClockWithin = 60.0;

private:
  bool HaveBase = false;
  std::uint32_t Last = 0;
  double Unwrapped = 0.0; ///< the server's time in s, unwrapped
  double Offset = std::numeric_limits<double>::infinity(); ///< steady - server, s
};

} // namespace physcam

#endif
