// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamCellBins.h"

#include "PhysCamParallel.h"
#include "PhysCamRadixSort.h"
#include "PhysCamTriangleDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace physcam
{
namespace fields
{
namespace
{
int Ones(std::uint64_t word)
{
#if defined(__GNUC__)
  return __builtin_popcountll(word);
#else
  int count = 0;
  for (; word; word &= word - 1)
  {
    ++count;
  }
  return count;
#endif
}
} // namespace

// Each triangle's cell (its centroid's, -1 .. n - 1 along each axis, as
// padded cells 0 .. n) in keys, with ids, and in slack how far the farthest
// reaches out of its cell; false when a centroid is beyond those cells or a
// triangle reaches out more than maxReach.
bool CellBins::Bin(const TriangleMesh& mesh, double maxReach, int threads,
  std::vector<std::uint64_t>& keys, std::vector<std::int32_t>& ids, double& slack) const
{
  const std::size_t count = mesh.Triangles.size();
  const Grid& grid = this->Cells;
  keys.resize(count);
  ids.resize(count);
  std::vector<double> reach(static_cast<size_t>(std::max(threads, 1)), 0.0);
  std::vector<char> outside(reach.size(), 0);
  const Vec3& o = grid.Origin;
  const Vec3& s = grid.Spacing;
  Parallel(threads, static_cast<std::int64_t>(count),
    [&](int t, std::int64_t begin, std::int64_t end)
    {
      double farthest = 0.0;
      bool out = false;
      for (std::int64_t n = begin; n < end && !out; ++n)
      {
        const auto& tri = mesh.Triangles[static_cast<size_t>(n)];
        const Vec3* c[3] = { &mesh.Points[static_cast<size_t>(tri[0])],
          &mesh.Points[static_cast<size_t>(tri[1])], &mesh.Points[static_cast<size_t>(tri[2])] };
        std::uint64_t key = 0;
        for (int a = 2; a >= 0; --a)
        {
          const double centroid = ((*c[0])[a] + (*c[1])[a] + (*c[2])[a]) / 3.0;
          const double cell = std::floor((centroid - o[a]) / s[a]);
          if (!(cell >= -1.0 && cell <= grid.Dimensions[a] - 1))
          {
            out = true;
            break;
          }
          const double low = o[a] + cell * s[a];
          const double high = o[a] + (cell + 1.0) * s[a];
          const double mn = std::min((*c[0])[a], std::min((*c[1])[a], (*c[2])[a]));
          const double mx = std::max((*c[0])[a], std::max((*c[1])[a], (*c[2])[a]));
          farthest = std::max(farthest, std::max(low - mn, mx - high));
          key = key * static_cast<std::uint64_t>(this->Padded[a]) + static_cast<std::uint64_t>(cell + 1.0);
        }
        keys[static_cast<size_t>(n)] = key;
        ids[static_cast<size_t>(n)] = static_cast<std::int32_t>(n);
      }
      reach[static_cast<size_t>(t)] = farthest;
      outside[static_cast<size_t>(t)] = out ? 1 : 0;
    });
  slack = *std::max_element(reach.begin(), reach.end());
  return std::find(outside.begin(), outside.end(), 1) == outside.end() && slack <= maxReach;
}

// The bits, counts, slots and boxes of the cells, from the sorted keys.
void CellBins::Fill(const TriangleMesh& mesh, const std::vector<std::uint64_t>& keys,
  const std::vector<std::int32_t>& ids, std::uint64_t cells, std::size_t occupied)
{
  const std::size_t count = keys.size();
  this->Start.reserve(occupied + 1);
  this->Occupied.assign(static_cast<size_t>((cells + 63) / 64), 0);
  this->Slots.resize(count);
  for (std::size_t n = 0; n < count; ++n)
  {
    const std::uint64_t key = keys[n];
    this->Occupied[static_cast<size_t>(key >> 6)] |= std::uint64_t{ 1 } << (key & 63);
    if (n == 0 || key != keys[n - 1])
    {
      this->Start.push_back(static_cast<std::uint32_t>(n));
    }
    this->Slots[n] = TriangleSlot::Of(mesh, static_cast<size_t>(ids[n]));
  }
  this->Start.push_back(static_cast<std::uint32_t>(count));
  // Each occupied cell's box of its triangles, rounded outward to floats, so
  // that it is never nearer than they are.
  this->Box.resize(6 * (this->Start.size() - 1));
  for (std::size_t cell = 0; cell + 1 < this->Start.size(); ++cell)
  {
    float* box = &this->Box[6 * cell];
    SlotsBox(this->Points, this->Slots.data() + this->Start[cell],
      this->Slots.data() + this->Start[cell + 1], box, box + 3);
  }
  this->Before.resize(this->Occupied.size());
  std::uint32_t before = 0;
  for (std::size_t w = 0; w < this->Occupied.size(); ++w)
  {
    this->Before[w] = before;
    before += static_cast<std::uint32_t>(Ones(this->Occupied[w]));
  }
}

// The cells within the band of a block's grid points (i .. i + 1, j .. j +
// 1, k .. k + 1), as offsets from (i, j, k), nearest first.
void CellBins::Order(double band, double slack)
{
  constexpr int span = 1; // a block's points beyond its first along each axis
  const Vec3& s = this->Cells.Spacing;
  // Cell i + d spans [i + d, i + d + 1] along its axis: (d - span)·s beyond
  // the last point for d > span, (-d - 1)·s before the first for d <= -2,
  // and 0 between; less the reach out of each cell.
  int radius[3];
  for (int a = 0; a < 3; ++a)
  {
    radius[a] = static_cast<int>(std::ceil((band + slack) / s[a])) + 2 + span;
  }
  const double band2 = band * band * (1.0 + 1e-9) + std::numeric_limits<double>::min();
  const auto gap = [&](int d, int a)
  {
    const double cells = d > span ? d - span : (d <= -2 ? -d - 1 : 0);
    const double g = std::max(0.0, cells * s[a] - slack);
    return g * g;
  };
  for (int k = -radius[2]; k <= radius[2]; ++k)
  {
    for (int j = -radius[1]; j <= radius[1]; ++j)
    {
      for (int i = -radius[0]; i <= radius[0]; ++i)
      {
        const double min2 = gap(i, 0) + gap(j, 1) + gap(k, 2);
        if (min2 <= band2)
        {
          this->Near.push_back({ { i, j, k }, min2 });
        }
      }
    }
  }
  std::stable_sort(this->Near.begin(), this->Near.end(),
    [](const Offset& a, const Offset& b) { return a.Min2 < b.Min2; });
}

CellBins::CellBins(
  const TriangleMesh& mesh, const Grid& grid, double band, double maxReach, int threads)
  : Points(mesh.Points)
  , Cells(grid)
{
  const std::size_t count = mesh.Triangles.size();
  std::uint64_t cells = 1;
  for (int a = 0; a < 3; ++a)
  {
    if (grid.Dimensions[a] < 2)
    {
      return;
    }
    this->Padded[a] = grid.Dimensions[a] + 1;
    cells *= static_cast<std::uint64_t>(this->Padded[a]);
  }
  if (count == 0 || cells >= (std::uint64_t{ 1 } << 47) ||
    count >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    return;
  }
  std::vector<std::uint64_t> keys;
  std::vector<std::int32_t> ids;
  double slack = 0.0;
  if (!this->Bin(mesh, maxReach, threads, keys, ids, slack))
  {
    return;
  }
  RadixSort(keys, ids);
  std::size_t occupied = 0;
  for (std::size_t n = 0; n < count; ++n)
  {
    occupied += n == 0 || keys[n] != keys[n - 1] ? 1 : 0;
  }
  if (count > static_cast<std::size_t>(MostInACell) * occupied)
  {
    return;
  }
  this->Fill(mesh, keys, ids, cells, occupied);
  this->Order(band, slack);
  this->Ready = true;
}

void CellBins::NearestOfBlock(
  int i, int j, int k, int count, const Vec3* p, double* bound2, std::int32_t* found) const
{
  const std::int64_t P0 = this->Padded[0];
  const std::int64_t P1 = this->Padded[1];
  const std::int64_t P2 = this->Padded[2];
  // The points by axis, eight lanes of which the missing ones never look
  // (a bound below any distance), and the block's box.
  double x[3][8];
  double look2[8];
  double lo[3] = { p[0].x, p[0].y, p[0].z };
  double hi[3] = { p[0].x, p[0].y, p[0].z };
  for (int m = 0; m < 8; ++m)
  {
    const Vec3& q = p[m < count ? m : 0];
    for (int a = 0; a < 3; ++a)
    {
      x[a][m] = q[a];
      lo[a] = std::min(lo[a], q[a]);
      hi[a] = std::max(hi[a], q[a]);
    }
    look2[m] = m < count ? bound2[m] : -1.0;
  }
  // The farthest any point of the block still looks.
  double reach2 = *std::max_element(look2, look2 + 8);
  for (const Offset& near : this->Near)
  {
    if (near.Min2 > reach2)
    {
      break;
    }
    const std::int64_t ci = i + near.D[0] + 1;
    const std::int64_t cj = j + near.D[1] + 1;
    const std::int64_t ck = k + near.D[2] + 1;
    if (ci < 0 || ci >= P0 || cj < 0 || cj >= P1 || ck < 0 || ck >= P2)
    {
      continue;
    }
    const std::uint64_t cell = static_cast<std::uint64_t>((ck * P1 + cj) * P0 + ci);
    const std::uint64_t word = this->Occupied[static_cast<size_t>(cell >> 6)];
    const std::uint64_t bit = std::uint64_t{ 1 } << (cell & 63);
    if (!(word & bit))
    {
      continue;
    }
    const std::uint32_t rank = this->Before[static_cast<size_t>(cell >> 6)] +
      static_cast<std::uint32_t>(Ones(word & (bit - 1)));
    const float* box = &this->Box[6 * static_cast<size_t>(rank)];
    const double low[3] = { box[0], box[1], box[2] };
    const double high[3] = { box[3], box[4], box[5] };
    // The gap between the triangles' box and the block's, then each point's.
    double gap2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double out = std::max(0.0, std::max(low[a] - hi[a], lo[a] - high[a]));
      gap2 += out * out;
    }
    if (gap2 > reach2)
    {
      continue;
    }
    double outside2[8];
    for (int m = 0; m < 8; ++m)
    {
      double sum = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double out = std::max(0.0, std::max(low[a] - x[a][m], x[a][m] - high[a]));
        sum += out * out;
      }
      outside2[m] = sum;
    }
    bool closer = false;
    for (int m = 0; m < count; ++m)
    {
      if (outside2[m] > look2[m])
      {
        continue;
      }
      for (std::uint32_t s = this->Start[rank]; s < this->Start[rank + 1]; ++s)
      {
        const TriangleSlot& slot = this->Slots[s];
        TakeNearer(slot.Distance2(this->Points, p[m]), slot.Id(), look2[m], found[m]);
      }
      closer = true;
    }
    if (closer)
    {
      reach2 = *std::max_element(look2, look2 + 8);
    }
  }
  std::copy(look2, look2 + count, bound2);
}

} // namespace fields
} // namespace physcam
