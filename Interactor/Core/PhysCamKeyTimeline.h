// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the keys did and when: each key's presses and releases on one clock
 * (seconds), and how long each key was held within any interval. The camera
 * then responds to what the user did and for how long, not to which keys
 * happened to be down when a frame was drawn: a tap between two frames
 * counts, a release and a press queued behind a slow frame keep their order
 * and their spacing, and the same key times give the same motion whatever
 * the frame schedule. Plain C++, no VTK.
 *
 * Two rules shape the intervals:
 * - Autorepeat: X repeats a held key as release/press pairs at the same
 *   instant. A press that follows the same key's release within
 *   AutorepeatGap is no new press: the release is taken back. (No human
 *   releases and presses a key again within 4 ms.) A release is therefore
 *   final only AutorepeatGap after it happened: SettledUntil().
 * - A tap gives a minimal push: a key held for less than MinimumPress counts
 *   as held for MinimumPress from its press.
 */
#ifndef PhysCamKeyTimeline_h
#define PhysCamKeyTimeline_h

#include <limits>
#include <vector>

namespace physcam
{

class KeyTimeline
{
public:
  static constexpr int MaxKeys = 32;
  static constexpr double MinimumPress = 0.05;   ///< s, the push of the shortest tap
  static constexpr double AutorepeatGap = 0.004; ///< s
  /// The intervals kept for a key; older ones are dropped first (Forget drops
  /// them once the simulation has passed them).
  static constexpr std::size_t MaxIntervals = 64;

  /// key in [0, MaxKeys); t in seconds. A press of a held key is ignored.
  void Press(int key, double t);
  /// A release of a key that is not held is ignored.
  void Release(int key, double t);
  /**
   * A push of seconds (> 0) given at t, as a wheel click gives: it starts at
   * t, or when the key's pushes still to come end, so that clicks in quick
   * succession add up; a push that would start more than maxAhead seconds
   * after t is dropped (a wheel spun hard does not queue a long flight).
   * Never taken for autorepeat. A key that is held is not pulsed.
   */
  void Pulse(int key, double t, double seconds, double maxAhead);

  /// Pressed and not released (a release that autorepeat may yet take back counts as held).
  bool IsHeld(int key) const;
  /// Seconds key was held within [t0, t1] (its minimal push included).
  double HeldWithin(int key, double t0, double t1) const;
  /// Whether any key is held, or pushes (a tap's minimal push) after t.
  bool PushesAfter(double t) const;
  /// The time up to which the timeline is final at time now.
  static double SettledUntil(double now) { return now - AutorepeatGap; }

  /// Drops the intervals that ended before t.
  void Forget(double t);
  /**
   * Takes the span [from, from + length) out of the timeline, as a clock
   * that skips it (a stall beyond the longest catch-up): what happened
   * before from stays, what happened after the span comes length earlier,
   * and a time within the span becomes from. An interval wholly within it
   * is dropped (a tap then gives no push); one that began before it and
   * ended within it ends at from. Non-finite or non-positive spans change
   * nothing.
   */
  void Drop(double from, double length);
  /// A time t on the clock that skips [from, from + length) (as Drop maps it).
  static double Skipped(double t, double from, double length);
  void Clear();

private:
  struct Interval
  {
    double Start = 0.0;
    double Released = std::numeric_limits<double>::infinity(); // when the key went up
    double End() const
    {
      return Released < Start + MinimumPress ? Start + MinimumPress : Released;
    }
  };
  std::vector<Interval> Keys[MaxKeys];
};

} // namespace physcam

#endif
