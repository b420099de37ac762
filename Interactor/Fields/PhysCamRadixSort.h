// SPDX-License-Identifier: BSD-3-Clause
// A radix sort of 48-bit keys with their ids (private to Interactor/Fields):
// the triangle tree's curve order.
#ifndef PhysCamRadixSort_h
#define PhysCamRadixSort_h

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace physcam
{
namespace fields
{
// Sorts the keys and their ids by key: least significant digit first, three
// digits of 16 bits, stable, so that equal keys keep the triangles' order.
inline void RadixSort(std::vector<std::uint64_t>& keys, std::vector<std::int32_t>& ids)
{
  const std::size_t n = keys.size();
  std::vector<std::uint64_t> keys2(n);
  std::vector<std::int32_t> ids2(n);
  std::vector<std::size_t> count(65537);
  for (int digit = 0; digit < 3; ++digit)
  {
    const int shift = 16 * digit;
    std::fill(count.begin(), count.end(), 0);
    for (std::uint64_t k : keys)
    {
      ++count[((k >> shift) & 0xffff) + 1];
    }
    for (std::size_t b = 1; b < count.size(); ++b)
    {
      count[b] += count[b - 1];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t to = count[(keys[i] >> shift) & 0xffff]++;
      keys2[to] = keys[i];
      ids2[to] = ids[i];
    }
    keys.swap(keys2);
    ids.swap(ids2);
  }
}

} // namespace fields
} // namespace physcam

#endif
