// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer: any bytes as a HID report; the decoder never crashes, and what
// the pipeline makes of the axes is finite and within [-1, 1].
#include "PhysCamDeviceProtocols.h"
#include "PhysCamInputPipeline.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace physcam::devices;
  HidDecoder decoder;
  const HidReport kind = decoder.Decode(data, size);
  if (kind == HidReport::Refused && decoder.GetError().empty())
  {
    std::abort(); // a refusal always says why
  }
  for (int v : decoder.GetAxes())
  {
    if (v < -HidAxisLimit || v > HidAxisLimit)
    {
      std::abort();
    }
  }
  const Axes a = Process(decoder.GetAxes(), PipelineSettings());
  for (double v : a)
  {
    if (!std::isfinite(v) || v < -1.0 || v > 1.0)
    {
      std::abort();
    }
  }
  return 0;
}
