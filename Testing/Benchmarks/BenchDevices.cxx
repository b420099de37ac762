// SPDX-License-Identifier: BSD-3-Clause
// The cost of decoding one device report and running the input pipeline on it.
#include "PhysCamDeviceProtocols.h"
#include "PhysCamInputPipeline.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace
{
using namespace physcam::devices;

void HidReportAndPipeline(benchmark::State& state)
{
  const std::vector<std::uint8_t> report = EncodeHidCombined({ 300, -120, 40, 12, -250, 90 });
  HidDecoder decoder;
  const PipelineSettings settings;
  for (auto _ : state)
  {
    decoder.Decode(report.data(), report.size());
    benchmark::DoNotOptimize(Process(decoder.GetAxes(), settings));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(HidReportAndPipeline);

// One serial packet fed byte by byte, then the pipeline on its axes.
template <typename Decoder>
void SerialPacketAndPipeline(benchmark::State& state, const std::vector<std::uint8_t>& packet,
  const PipelineSettings& settings)
{
  Decoder decoder;
  for (auto _ : state)
  {
    SerialEvent e;
    for (std::uint8_t b : packet)
    {
      e = decoder.Feed(b);
    }
    benchmark::DoNotOptimize(Process(e.Axes, settings));
  }
  state.SetItemsProcessed(state.iterations());
}

void SpaceballPacketAndPipeline(benchmark::State& state)
{
  PipelineSettings settings;
  settings.Frame = DeviceFrame::Spaceball;
  settings.TranslationFullScale = SpaceballDecoder::TranslationFullScale;
  settings.RotationFullScale = SpaceballDecoder::RotationFullScale;
  SerialPacketAndPipeline<SpaceballDecoder>(
    state, EncodeSpaceballMotion({ 3000, -1200, 13, 17, -250, 19 }, 128), settings);
}
BENCHMARK(SpaceballPacketAndPipeline);

void MagellanPacketAndPipeline(benchmark::State& state)
{
  PipelineSettings settings;
  settings.Frame = DeviceFrame::Magellan;
  SerialPacketAndPipeline<MagellanDecoder>(
    state, EncodeMagellanMotion({ 300, -120, 40, 12, -250, 90 }), settings);
}
BENCHMARK(MagellanPacketAndPipeline);
} // namespace
