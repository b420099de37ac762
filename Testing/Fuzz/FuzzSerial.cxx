// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer: any byte stream into the serial Spaceball and Magellan decoders
// (the first byte chooses which); they never crash, keep their buffers
// bounded, and every error says why.
#include "PhysCamDeviceProtocols.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace physcam::devices;
  if (size == 0)
  {
    return 0;
  }
  SpaceballDecoder spaceball;
  MagellanDecoder magellan;
  const bool useSpaceball = (data[0] & 1) == 0;
  for (std::size_t i = 1; i < size; ++i)
  {
    const SerialEvent e = useSpaceball ? spaceball.Feed(data[i]) : magellan.Feed(data[i]);
    if (e.Type == SerialEvent::Kind::Error && e.Text.empty())
    {
      std::abort();
    }
    if (e.Type == SerialEvent::Kind::Motion)
    {
      for (int v : e.Axes)
      {
        if (v < -32768 || v > 32767)
        {
          std::abort();
        }
      }
    }
  }
  return 0;
}
