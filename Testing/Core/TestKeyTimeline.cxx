// SPDX-License-Identifier: BSD-3-Clause
// The key timeline: held time within intervals, taps, autorepeat, bounds.
#include "PhysCamKeyTimeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

using physcam::KeyTimeline;

TEST(KeyTimeline, HeldTimeWithinAnyInterval)
{
  KeyTimeline keys;
  keys.Press(3, 1.0);
  EXPECT_TRUE(keys.IsHeld(3));
  EXPECT_DOUBLE_EQ(keys.HeldWithin(3, 0.0, 2.0), 1.0); // held from 1 s on
  keys.Release(3, 2.5);
  EXPECT_FALSE(keys.IsHeld(3));
  EXPECT_DOUBLE_EQ(keys.HeldWithin(3, 0.0, 10.0), 1.5);
  EXPECT_DOUBLE_EQ(keys.HeldWithin(3, 2.0, 2.25), 0.25);
  // Split into steps, the parts add up to the whole: what a frame schedule cannot change.
  double sum = 0.0;
  for (int i = 0; i < 1000; ++i)
  {
    sum += keys.HeldWithin(3, 0.003 * i, 0.003 * (i + 1));
  }
  EXPECT_NEAR(sum, 1.5, 1e-12);
  EXPECT_EQ(keys.HeldWithin(4, 0.0, 10.0), 0.0);
}

// A tap shorter than MinimumPress pushes for MinimumPress from its press,
// even when press and release fall between two frames.
TEST(KeyTimeline, ATapGivesTheMinimalPush)
{
  KeyTimeline keys;
  keys.Press(0, 2.0);
  keys.Release(0, 2.006); // 6 ms, as a quick tap
  // (2.0 + 0.05) - 2.0 carries the rounding of times near 2 s: 1e-15.
  EXPECT_NEAR(keys.HeldWithin(0, 0.0, 5.0), KeyTimeline::MinimumPress, 1e-14);
  EXPECT_TRUE(keys.PushesAfter(2.02));
  EXPECT_FALSE(keys.PushesAfter(2.0 + KeyTimeline::MinimumPress));
  // A longer press is its own length.
  keys.Press(1, 3.0);
  keys.Release(1, 3.2);
  EXPECT_NEAR(keys.HeldWithin(1, 0.0, 5.0), 0.2, 1e-14);
}

// X autorepeat: release/press pairs of a held key at one instant are no
// releases; a real release and press 30 ms apart are.
TEST(KeyTimeline, AutorepeatIsNoRelease)
{
  KeyTimeline keys;
  keys.Press(2, 0.0);
  for (int i = 1; i <= 36; ++i) // a 2 s hold: 36 pairs, 50 ms apart
  {
    keys.Release(2, 0.05 * i);
    keys.Press(2, 0.05 * i);
  }
  keys.Release(2, 2.0);
  EXPECT_DOUBLE_EQ(keys.HeldWithin(2, 0.0, 3.0), 2.0);
  // Pairs spaced by less than the gap (events queued behind a slow frame).
  keys.Press(5, 4.0);
  keys.Release(5, 4.3);
  keys.Press(5, 4.3 + 0.5 * KeyTimeline::AutorepeatGap);
  keys.Release(5, 5.0);
  EXPECT_NEAR(keys.HeldWithin(5, 0.0, 6.0), 1.0, 1e-12);
  // A real re-press, 30 ms after the release: two presses.
  keys.Press(6, 7.0);
  keys.Release(6, 7.1);
  keys.Press(6, 7.13);
  keys.Release(6, 7.23);
  EXPECT_NEAR(keys.HeldWithin(6, 0.0, 8.0), 0.2, 1e-12);
  EXPECT_NEAR(keys.HeldWithin(6, 7.1, 7.13), 0.0, 1e-12);
}

TEST(KeyTimeline, BadKeysAndTimesAreIgnoredAndMemoryIsBounded)
{
  KeyTimeline keys;
  keys.Press(-1, 0.0);
  keys.Press(KeyTimeline::MaxKeys, 0.0);
  keys.Press(0, std::nan(""));
  keys.Release(0, 1.0); // never pressed
  EXPECT_FALSE(keys.IsHeld(0));
  EXPECT_FALSE(keys.PushesAfter(-1.0));
  for (int i = 0; i < 10000; ++i)
  {
    keys.Press(1, i);
    keys.Release(1, i + 0.5);
  }
  // At most MaxIntervals kept: the last ones.
  EXPECT_DOUBLE_EQ(keys.HeldWithin(1, 0.0, 1e9), 0.5 * KeyTimeline::MaxIntervals);
  keys.Forget(9999.0);
  EXPECT_DOUBLE_EQ(keys.HeldWithin(1, 0.0, 1e9), 0.5);
  keys.Clear();
  EXPECT_EQ(keys.HeldWithin(1, 0.0, 1e9), 0.0);
}

// A pulse: a push of its own length from its time, or after the pushes still
// to come; none beyond maxAhead; a held key is not pulsed; bad values change nothing.
TEST(KeyTimeline, PulsesQueueUpWithinTheirBound)
{
  physcam::KeyTimeline k;
  k.Pulse(3, 1.0, 0.2, 1.0);
  EXPECT_DOUBLE_EQ(k.HeldWithin(3, 0.0, 5.0), 0.2);
  EXPECT_NEAR(k.HeldWithin(3, 1.1, 1.15), 0.05, 1e-12);
  EXPECT_FALSE(k.IsHeld(3));
  EXPECT_TRUE(k.PushesAfter(1.19));
  EXPECT_FALSE(k.PushesAfter(1.2));
  k.Pulse(3, 1.05, 0.2, 1.0); // queued: 1.2 to 1.4
  EXPECT_NEAR(k.HeldWithin(3, 0.0, 5.0), 0.4, 1e-12);
  EXPECT_NEAR(k.HeldWithin(3, 1.2, 1.4), 0.2, 1e-12);
  for (int i = 0; i < 10; ++i)
  {
    k.Pulse(3, 1.05, 0.2, 1.0); // up to a start of 2.0 at most: 1.4 ... 2.0
  }
  EXPECT_NEAR(k.HeldWithin(3, 0.0, 10.0), 1.2, 1e-12);
  // A later pulse after a gap starts at its own time; a tiny one is as long
  // as a tap's minimal push.
  k.Pulse(3, 5.0, 0.001, 1.0);
  EXPECT_NEAR(k.HeldWithin(3, 4.0, 6.0), physcam::KeyTimeline::MinimumPress, 1e-12);
  // Held keys are not pulsed; refused values change nothing.
  k.Press(4, 0.0);
  k.Pulse(4, 0.5, 0.2, 1.0);
  EXPECT_TRUE(k.IsHeld(4));
  const double before = k.HeldWithin(3, 0.0, 10.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  k.Pulse(3, nan, 0.2, 1.0);
  k.Pulse(3, 7.0, nan, 1.0);
  k.Pulse(3, 7.0, -1.0, 1.0);
  k.Pulse(3, 7.0, 0.2, nan);
  k.Pulse(-1, 7.0, 0.2, 1.0);
  k.Pulse(physcam::KeyTimeline::MaxKeys, 7.0, 0.2, 1.0);
  EXPECT_EQ(k.HeldWithin(3, 0.0, 10.0), before);
}

// A clock that skips a span (a stall beyond the longest catch-up): what
// happened before stays, what came after keeps its spacing, length earlier,
// and what happened wholly within the span is gone.
TEST(KeyTimeline, ASkippedSpanIsTakenOutOfTheTimeline)
{
  KeyTimeline keys;
  keys.Press(0, 1.0); // held across the span [5, 8): 1 .. 10 becomes 1 .. 7
  keys.Release(0, 10.0);
  keys.Press(1, 6.0); // wholly within it: dropped, no minimal push either
  keys.Release(1, 6.5);
  keys.Press(2, 4.0); // released within it: ends where it begins
  keys.Release(2, 7.0);
  keys.Press(3, 7.5); // pressed within it, held on: from its start
  keys.Press(4, 9.0); // after it: 1 s after the span, as before
  keys.Release(4, 9.5);
  keys.Drop(5.0, 3.0);
  EXPECT_DOUBLE_EQ(keys.HeldWithin(0, 0.0, 100.0), 6.0);
  EXPECT_DOUBLE_EQ(keys.HeldWithin(1, 0.0, 100.0), 0.0);
  EXPECT_DOUBLE_EQ(keys.HeldWithin(2, 0.0, 100.0), 1.0);
  EXPECT_TRUE(keys.IsHeld(3));
  EXPECT_DOUBLE_EQ(keys.HeldWithin(3, 0.0, 6.0), 1.0);
  EXPECT_DOUBLE_EQ(keys.HeldWithin(4, 0.0, 6.0), 0.0);
  EXPECT_DOUBLE_EQ(keys.HeldWithin(4, 6.0, 6.5), 0.5);
  // The times a clock that skipped it gives.
  EXPECT_EQ(KeyTimeline::Skipped(4.0, 5.0, 3.0), 4.0);
  EXPECT_EQ(KeyTimeline::Skipped(6.0, 5.0, 3.0), 5.0);
  EXPECT_EQ(KeyTimeline::Skipped(9.0, 5.0, 3.0), 6.0);
  EXPECT_EQ(KeyTimeline::Skipped(std::numeric_limits<double>::infinity(), 5.0, 3.0),
    std::numeric_limits<double>::infinity());
}

// Spans that are none change nothing: NaN, infinite, zero or negative.
TEST(KeyTimeline, ASkippedSpanThatIsNoneChangesNothing)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& span : { std::pair<double, double>{ nan, 1.0 }, { 1.0, nan }, { 1.0, inf },
         { inf, 1.0 }, { 1.0, 0.0 }, { 1.0, -2.0 } })
  {
    KeyTimeline keys;
    keys.Press(0, 1.0);
    keys.Release(0, 3.0);
    keys.Drop(span.first, span.second);
    EXPECT_DOUBLE_EQ(keys.HeldWithin(0, 0.0, 10.0), 2.0) << span.first << " " << span.second;
  }
}
