// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamKeyTimeline.h"

#include <algorithm>
#include <cmath>

namespace physcam
{

namespace
{
bool ValidKey(int key)
{
  return key >= 0 && key < KeyTimeline::MaxKeys;
}
} // namespace

void KeyTimeline::Press(int key, double t)
{
  if (!ValidKey(key) || !std::isfinite(t))
  {
    return;
  }
  std::vector<Interval>& k = this->Keys[key];
  if (!k.empty())
  {
    Interval& last = k.back();
    if (!std::isfinite(last.Released))
    {
      return; // held already
    }
    if (t - last.Released <= AutorepeatGap)
    {
      last.Released = std::numeric_limits<double>::infinity(); // autorepeat: still held
      return;
    }
  }
  if (k.size() >= MaxIntervals)
  {
    k.erase(k.begin());
  }
  Interval i;
  i.Start = t;
  k.push_back(i);
}

void KeyTimeline::Release(int key, double t)
{
  if (!ValidKey(key) || !std::isfinite(t) || this->Keys[key].empty())
  {
    return;
  }
  Interval& last = this->Keys[key].back();
  if (std::isfinite(last.Released))
  {
    return; // not held
  }
  last.Released = std::max(t, last.Start);
}

void KeyTimeline::Pulse(int key, double t, double seconds, double maxAhead)
{
  if (!ValidKey(key) || !std::isfinite(t) || !std::isfinite(seconds) || !(seconds > 0.0) ||
    !(maxAhead >= 0.0))
  {
    return;
  }
  std::vector<Interval>& k = this->Keys[key];
  double start = t;
  if (!k.empty())
  {
    if (!std::isfinite(k.back().Released))
    {
      return; // held
    }
    start = std::max(start, k.back().End());
  }
  if (start - t > maxAhead)
  {
    return;
  }
  if (k.size() >= MaxIntervals)
  {
    k.erase(k.begin());
  }
  Interval i;
  i.Start = start;
  // At least MinimumPress long, as every interval; exactly seconds when longer.
  i.Released = start + seconds;
  k.push_back(i);
}

bool KeyTimeline::IsHeld(int key) const
{
  return ValidKey(key) && !this->Keys[key].empty() &&
    !std::isfinite(this->Keys[key].back().Released);
}

double KeyTimeline::HeldWithin(int key, double t0, double t1) const
{
  if (!ValidKey(key) || !(t1 > t0))
  {
    return 0.0;
  }
  double held = 0.0;
  for (const Interval& i : this->Keys[key])
  {
    const double from = std::max(t0, i.Start);
    const double to = std::min(t1, i.End());
    if (to > from)
    {
      held += to - from;
    }
  }
  return std::min(held, t1 - t0);
}

bool KeyTimeline::PushesAfter(double t) const
{
  for (const std::vector<Interval>& k : this->Keys)
  {
    if (!k.empty() && k.back().End() > t)
    {
      return true;
    }
  }
  return false;
}

void KeyTimeline::Forget(double t)
{
  for (std::vector<Interval>& k : this->Keys)
  {
    // The last interval stays: a release that autorepeat may take back needs it.
    while (k.size() > 1 && k.front().End() < t)
    {
      k.erase(k.begin());
    }
  }
}

double KeyTimeline::Skipped(double t, double from, double length)
{
  if (!(t > from))
  {
    return t; // before the span (or -infinity, NaN: as they are)
  }
  return t < from + length ? from : t - length;
}

void KeyTimeline::Drop(double from, double length)
{
  if (!std::isfinite(from) || !std::isfinite(length) || !(length > 0.0))
  {
    return;
  }
  const double to = from + length;
  for (std::vector<Interval>& k : this->Keys)
  {
    std::vector<Interval> kept;
    kept.reserve(k.size());
    for (const Interval& i : k)
    {
      if (i.Start >= from && std::isfinite(i.Released) && i.Released < to)
      {
        continue; // pressed and released within the span
      }
      Interval moved;
      moved.Start = Skipped(i.Start, from, length);
      moved.Released = std::isfinite(i.Released) ? Skipped(i.Released, from, length) : i.Released;
      kept.push_back(moved);
    }
    k.swap(kept);
  }
}

void KeyTimeline::Clear()
{
  for (std::vector<Interval>& k : this->Keys)
  {
    k.clear();
  }
}

} // namespace physcam
