// SPDX-License-Identifier: BSD-3-Clause
// Where the exact band of a distance field can be: a bit for each block of
// Block³ grid points, which threads set at once (private to
// Interactor/Fields). The cell bins count their occupied cells with it too.
#ifndef PhysCamBandBlocks_h
#define PhysCamBandBlocks_h

#include <atomic>
#include <bitset>
#include <cstdint>
#include <vector>

namespace physcam
{
namespace fields
{
constexpr int Block = 2; // the band's candidates are found in blocks of 2³ points

class Blocks
{
public:
  explicit Blocks(std::int64_t count)
    : Words(static_cast<std::size_t>((count + 63) / 64))
  {
    for (auto& w : Words)
    {
      w.store(0, std::memory_order_relaxed);
    }
  }
  void Mark(std::int64_t b)
  {
    // Most blocks are reached by many triangles: a bit already set is only
    // read, which keeps the threads from writing one another's cache lines.
    std::atomic<std::uint64_t>& word = Words[static_cast<std::size_t>(b >> 6)];
    const std::uint64_t bit = std::uint64_t{ 1 } << (b & 63);
    if (!(word.load(std::memory_order_relaxed) & bit))
    {
      word.fetch_or(bit, std::memory_order_relaxed);
    }
  }
  bool Marked(std::int64_t b) const
  {
    return (Words[static_cast<std::size_t>(b >> 6)].load(std::memory_order_relaxed) >> (b & 63)) & 1;
  }
  /// How many are marked.
  std::uint64_t Count() const
  {
    std::uint64_t count = 0;
    for (const auto& w : Words)
    {
      count += static_cast<std::uint64_t>(std::bitset<64>(w.load(std::memory_order_relaxed)).count());
    }
    return count;
  }

private:
  std::vector<std::atomic<std::uint64_t>> Words;
};
} // namespace fields
} // namespace physcam

#endif
