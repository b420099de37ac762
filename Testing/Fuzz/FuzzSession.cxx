// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer: any text as a session file; a session that is accepted has
// finite, non-decreasing times and axes within [-1, 1]; a refused one names
// its line.
#include "PhysCamInputPipeline.h"

#include <cmath>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace physcam::devices;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<SessionSample> samples;
  const std::string error = ParseSession(text, samples);
  if (!error.empty())
  {
    if (error.rfind("line ", 0) != 0 || !samples.empty())
    {
      std::abort();
    }
    return 0;
  }
  double last = 0.0;
  for (const SessionSample& s : samples)
  {
    if (!std::isfinite(s.Time) || s.Time < last)
    {
      std::abort();
    }
    last = s.Time;
    for (double v : s.Values)
    {
      if (!(v >= -1.0 && v <= 1.0))
      {
        std::abort();
      }
    }
  }
  return 0;
}
