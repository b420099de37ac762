// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamCellBins.h"

#include "PhysCamBandBlocks.h"
#include "PhysCamParallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace physcam
{
namespace fields
{
bool TrianglesBinInCells(const TriangleMesh& mesh, const Grid& grid, double maxReach, int threads)
{
  const std::size_t count = mesh.Triangles.size();
  std::int64_t padded[3];
  std::uint64_t cells = 1;
  for (int a = 0; a < 3; ++a)
  {
    if (grid.Dimensions[a] < 2)
    {
      return false;
    }
    padded[a] = grid.Dimensions[a] + 1; // cells -1 .. n - 1 along each axis
    cells *= static_cast<std::uint64_t>(padded[a]);
  }
  if (count == 0 || cells >= (std::uint64_t{ 1 } << 47) ||
    count >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    return false;
  }
  // A bit for each cell that holds a centroid; a triangle that reaches too
  // far out of its cell, or a centroid beyond the cells, ends the look.
  Blocks occupied(static_cast<std::int64_t>(cells));
  std::atomic<bool> fits{ true };
  const Vec3& o = grid.Origin;
  const Vec3& s = grid.Spacing;
  Parallel(threads, static_cast<std::int64_t>(count),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t n = begin; n < end && fits.load(std::memory_order_relaxed); ++n)
      {
        const auto& tri = mesh.Triangles[static_cast<std::size_t>(n)];
        const Vec3* c[3] = { &mesh.Points[static_cast<std::size_t>(tri[0])],
          &mesh.Points[static_cast<std::size_t>(tri[1])], &mesh.Points[static_cast<std::size_t>(tri[2])] };
        std::uint64_t key = 0;
        for (int a = 2; a >= 0; --a)
        {
          const double centroid = ((*c[0])[a] + (*c[1])[a] + (*c[2])[a]) / 3.0;
          const double cell = std::floor((centroid - o[a]) / s[a]);
          const double low = o[a] + cell * s[a];
          const double high = o[a] + (cell + 1.0) * s[a];
          const double mn = std::min((*c[0])[a], std::min((*c[1])[a], (*c[2])[a]));
          const double mx = std::max((*c[0])[a], std::max((*c[1])[a], (*c[2])[a]));
          if (!(cell >= -1.0 && cell <= grid.Dimensions[a] - 1) ||
            !(std::max(low - mn, mx - high) <= maxReach))
          {
            fits.store(false, std::memory_order_relaxed);
            return;
          }
          key = key * static_cast<std::uint64_t>(padded[a]) + static_cast<std::uint64_t>(cell + 1.0);
        }
        occupied.Mark(static_cast<std::int64_t>(key));
      }
    });
  return fits && count <= static_cast<std::uint64_t>(MostInACell) * occupied.Count();
}

} // namespace fields
} // namespace physcam
