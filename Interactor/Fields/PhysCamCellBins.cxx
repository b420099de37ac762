// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamCellBins.h"

#include "PhysCamParallel.h"
#include "PhysCamRadixSort.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace physcam
{
namespace fields
{

// Each triangle's cell (its centroid's, -1 .. n - 1 along each axis, as
// padded cells 0 .. n) in keys, with ids; false when a centroid is beyond
// those cells or a triangle reaches more than maxReach out of its cell.
bool CellBins::Bin(const TriangleMesh& mesh, double maxReach, int threads,
  std::vector<std::uint64_t>& keys, std::vector<std::int32_t>& ids) const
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
  return std::find(outside.begin(), outside.end(), 1) == outside.end() &&
    *std::max_element(reach.begin(), reach.end()) <= maxReach;
}

// The box of each occupied cell's triangles, from the sorted keys, rounded
// outward to floats, so that it is never nearer than they are.
void CellBins::Fill(const TriangleMesh& mesh, const std::vector<std::uint64_t>& keys,
  const std::vector<std::int32_t>& ids, std::size_t occupied)
{
  this->Box.reserve(6 * occupied);
  constexpr double Far = std::numeric_limits<double>::infinity();
  double lo[3] = { Far, Far, Far };
  double hi[3] = { -Far, -Far, -Far };
  for (std::size_t n = 0; n < keys.size(); ++n)
  {
    for (std::int64_t v : mesh.Triangles[static_cast<std::size_t>(ids[n])])
    {
      const Vec3& corner = mesh.Points[static_cast<std::size_t>(v)];
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], corner[a]);
        hi[a] = std::max(hi[a], corner[a]);
      }
    }
    if (n + 1 == keys.size() || keys[n + 1] != keys[n])
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Box.push_back(std::nextafter(static_cast<float>(lo[a]), -std::numeric_limits<float>::infinity()));
      }
      for (int a = 0; a < 3; ++a)
      {
        this->Box.push_back(std::nextafter(static_cast<float>(hi[a]), std::numeric_limits<float>::infinity()));
        lo[a] = Far;
        hi[a] = -Far;
      }
    }
  }
}

CellBins::CellBins(const TriangleMesh& mesh, const Grid& grid, double maxReach, int threads)
  : Cells(grid)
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
  if (!this->Bin(mesh, maxReach, threads, keys, ids))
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
  this->Fill(mesh, keys, ids, occupied);
  this->Ready = true;
}

} // namespace fields
} // namespace physcam
