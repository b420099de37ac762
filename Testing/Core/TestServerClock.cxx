// SPDX-License-Identifier: BSD-3-Clause
// A window system's millisecond stamps on the steady clock: the same clock,
// a remote server's, the 32-bit wrap, bad times.
#include "PhysCamServerClock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

using physcam::ServerClock;

// A local server stamps with the monotonic clock: a stamp keeps its own
// time, however late the event is read (within the minute).
TEST(ServerClock, ALocalServersStampIsItsOwnTime)
{
  ServerClock clock;
  const double now = 5000.0;
  EXPECT_NEAR(clock.ToSteady(4999500u, now, now), 4999.5, 1e-9); // read half a second late
  EXPECT_NEAR(clock.ToSteady(4999990u, now, now), 4999.99, 1e-9);
  // 40 s late (a frame of a huge volume): still the stamp's own time.
  EXPECT_NEAR(clock.ToSteady(4960000u, now, now), 4960.0, 1e-9);
}

// A remote server's clock: the offset is the smallest lag seen, so an event
// read at once sets it, and a later one read late keeps its spacing.
TEST(ServerClock, ARemoteServersStampsKeepTheirSpacing)
{
  ServerClock clock;
  // The server's clock is at 100 s when ours is at 5000 s; read 20 ms late.
  EXPECT_NEAR(clock.ToSteady(100000u, 5000.02, 5000.02), 5000.02, 1e-9);
  // Read at once: the offset tightens to 4900 s exactly.
  EXPECT_NEAR(clock.ToSteady(101000u, 5001.0, 5001.0), 5001.0, 1e-9);
  // Read 300 ms late (a frame): stamped 1.5 s after the last, it keeps that.
  EXPECT_NEAR(clock.ToSteady(102500u, 5002.8, 5002.8), 5002.5, 1e-9);
  // A stamp never maps later than now, even if the offset were loose.
  EXPECT_LE(clock.ToSteady(103000u, 5002.9, 5002.9), 5002.9);
}

// The 32-bit millisecond counter wraps every 49.7 days: stamps on both
// sides of the wrap keep their spacing, in either order.
TEST(ServerClock, StampsAcrossTheWrapKeepTheirSpacing)
{
  ServerClock clock;
  const std::uint32_t last = 0xFFFFFF00u;   // 256 ms before the wrap
  const std::uint32_t after = 0x00000100u;  // 256 ms after it
  const double a = clock.ToSteady(last, 10.0, 10.0);
  const double b = clock.ToSteady(after, 10.6, 10.6);
  EXPECT_NEAR(b - a, 0.512, 1e-9);
  // Back across the wrap (an older stamp handled later).
  const double c = clock.ToSteady(last, 10.7, 10.7);
  EXPECT_NEAR(c, a, 1e-9);
}

// Bad clock readings: no NaN gets into the offset, and now is answered.
TEST(ServerClock, NonFiniteTimesAnswerNow)
{
  ServerClock clock;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(clock.ToSteady(1000u, nan, 5.0), 5.0);
  EXPECT_EQ(clock.ToSteady(1000u, inf, 5.0), 5.0);
  EXPECT_TRUE(std::isnan(clock.ToSteady(1000u, 5.0, nan)));
  // Afterwards the clock still maps a good stamp as before.
  EXPECT_NEAR(clock.ToSteady(4000u, 5.0, 5.0), 4.0, 1e-9);
}
