// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamFarField.h"

#include "PhysCamParallel.h"
#include "PhysCamTriangleTree.h"

#include <cmath>
#include <limits>

namespace physcam
{
namespace fields
{

namespace
{
constexpr double Unbounded = std::numeric_limits<double>::infinity();

// The lower envelope of the parabolas s²(p - q)² + f(q) over the samples q
// of one line (f = +inf: no seed there): which q is lowest at each p, in
// lowest[p] (-1 when no sample is finite). v and z: scratch of n and n + 1.
void LowerEnvelope(const double* f, int n, double s, int* v, double* z, int* lowest)
{
  const double s2 = s * s;
  int k = -1;
  for (int q = 0; q < n; ++q)
  {
    const double fq = f[q];
    if (!(fq < Unbounded))
    {
      continue;
    }
    double meet = -Unbounded;
    while (k >= 0)
    {
      const int r = v[k];
      // Where the parabolas of r and q meet.
      meet = ((fq + s2 * q * q) - (f[r] + s2 * r * r)) / (2.0 * s2 * (q - r));
      if (meet <= z[k])
      {
        --k;
        meet = -Unbounded;
      }
      else
      {
        break;
      }
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -Unbounded : meet;
    z[k + 1] = Unbounded;
  }
  if (k < 0)
  {
    std::fill(lowest, lowest + n, -1);
    return;
  }
  int j = 0;
  for (int p = 0; p < n; ++p)
  {
    while (z[j + 1] < p)
    {
      ++j;
    }
    lowest[p] = v[j];
  }
}

// The nearest seed along each x-line of plane k: the last one before and the
// first one after, the nearer (the one before on a tie).
template <typename Index>
void RowPass(const Grid& grid, const std::int32_t* nearest, Index* feature, std::int64_t k)
{
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  for (int j = 0; j < ny; ++j)
  {
    const std::int64_t row = (k * ny + j) * nx;
    const std::int32_t* seeds = nearest + row;
    Index* out = feature + row;
    std::int64_t before = -1;
    for (int i = 0; i < nx; ++i)
    {
      if (seeds[i] >= 0)
      {
        before = i;
      }
      out[i] = before < 0 ? None<Index> : static_cast<Index>(row + before);
    }
    std::int64_t after = -1;
    for (int i = nx - 1; i >= 0; --i)
    {
      if (seeds[i] >= 0)
      {
        after = i;
      }
      if (after >= 0 && (out[i] == None<Index> || after - i < i - (static_cast<std::int64_t>(out[i]) - row)))
      {
        out[i] = static_cast<Index>(row + after);
      }
    }
  }
}

// One axis of the transform over a tile of lines: the lines start at
// first[t] and step by stride, n points spaced by s; offAxis(t, feature)
// is the squared distance of a line's point to a seed's place on the axes
// done so far. Each point then takes the feature of its lowest parabola.
struct Scratch
{
  std::vector<double> F;
  std::vector<int> V;
  std::vector<double> Z;
  std::vector<int> Lowest;
  explicit Scratch(int n)
    : F(static_cast<size_t>(n))
    , V(static_cast<size_t>(n))
    , Z(static_cast<size_t>(n) + 1)
    , Lowest(static_cast<size_t>(n))
  {
  }
};

template <typename Index, typename OffAxis>
void LinePass(Index* feature, std::int64_t first, std::int64_t stride, int n, double s,
  std::vector<Index>& line, Scratch& scratch, const OffAxis& offAxis)
{
  for (int q = 0; q < n; ++q)
  {
    const Index f = feature[first + q * stride];
    line[static_cast<size_t>(q)] = f;
    scratch.F[static_cast<size_t>(q)] = f == None<Index> ? Unbounded : offAxis(q, f);
  }
  LowerEnvelope(scratch.F.data(), n, s, scratch.V.data(), scratch.Z.data(), scratch.Lowest.data());
  for (int p = 0; p < n; ++p)
  {
    const int q = scratch.Lowest[static_cast<size_t>(p)];
    feature[first + p * stride] = q < 0 ? None<Index> : line[static_cast<size_t>(q)];
  }
}
} // namespace

template <typename Index>
bool NearestSeeds(const Grid& grid, const std::int32_t* nearest, std::vector<Index>& feature,
  int threads, const std::function<bool(double)>& keepGoing)
{
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const int nz = grid.Dimensions[2];
  const std::int64_t plane = static_cast<std::int64_t>(nx) * ny;
  feature.resize(static_cast<size_t>(plane * nz));
  const Vec3& s = grid.Spacing;
  // x, then y, in each plane.
  Parallel(threads, nz,
    [&](int, std::int64_t begin, std::int64_t end)
    {
      Scratch scratch(ny);
      std::vector<Index> line(static_cast<size_t>(ny));
      for (std::int64_t k = begin; k < end; ++k)
      {
        RowPass(grid, nearest, feature.data(), k);
        for (int i = 0; i < nx; ++i)
        {
          const std::int64_t start = k * plane + i;
          LinePass(feature.data(), start, nx, ny, s.y, line, scratch,
            [&](int q, Index f)
            {
              const double dx =
                static_cast<double>(static_cast<std::int64_t>(f) - (start + q * nx)) * s.x;
              return dx * dx;
            });
        }
      }
    });
  if (keepGoing && !keepGoing(0.5))
  {
    return false;
  }
  // z, on the columns: seeds of one column's points lie in their planes.
  const double inverseNx = 1.0 / nx;
  Parallel(threads, plane,
    [&](int, std::int64_t begin, std::int64_t end)
    {
      Scratch scratch(nz);
      std::vector<Index> line(static_cast<size_t>(nz));
      for (std::int64_t column = begin; column < end; ++column)
      {
        const std::int64_t j = static_cast<std::int64_t>((column + 0.5) * inverseNx);
        const std::int64_t i = column - j * nx;
        LinePass(feature.data(), column, plane, nz, s.z, line, scratch,
          [&](int q, Index f)
          {
            const std::int64_t local = static_cast<std::int64_t>(f) - q * plane;
            const std::int64_t fj = static_cast<std::int64_t>((local + 0.5) * inverseNx);
            const double dx = static_cast<double>(i - (local - fj * nx)) * s.x;
            const double dy = static_cast<double>(j - fj) * s.y;
            return dx * dx + dy * dy;
          });
      }
    });
  return true;
}

template bool NearestSeeds<std::uint32_t>(const Grid&, const std::int32_t*,
  std::vector<std::uint32_t>&, int, const std::function<bool(double)>&);
template bool NearestSeeds<std::uint64_t>(const Grid&, const std::int32_t*,
  std::vector<std::uint64_t>&, int, const std::function<bool(double)>&);

namespace
{
template <typename Index>
bool FarTierWith(const TriangleTree& tree, const Grid& grid, std::vector<float>& distance,
  const std::vector<std::int32_t>& nearest, bool signedDistance,
  const std::function<double(const Vec3&, std::int32_t)>& sideOf, int threads,
  const std::function<bool(double)>& progress)
{
  std::vector<Index> feature;
  if (!NearestSeeds(grid, nearest.data(), feature, threads,
        [&progress](double f) { return !progress || progress(0.3 * f); }))
  {
    return false;
  }
  if (progress && !progress(0.3))
  {
    return false;
  }
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const std::int64_t count = static_cast<std::int64_t>(distance.size());
  Parallel(threads, grid.Dimensions[2],
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t n = begin * nx * ny; n < end * nx * ny && n < count; ++n)
      {
        const Index seed = feature[static_cast<size_t>(n)];
        if (nearest[static_cast<size_t>(n)] >= 0 || seed == None<Index>)
        {
          continue;
        }
        const std::int64_t i = n % nx;
        const std::int64_t j = (n / nx) % ny;
        const std::int64_t k = n / (static_cast<std::int64_t>(nx) * ny);
        const Vec3 p{ grid.Origin.x + i * grid.Spacing.x, grid.Origin.y + j * grid.Spacing.y,
          grid.Origin.z + k * grid.Spacing.z };
        // The triangle of the nearest seed, or of a face neighbour's nearest
        // seed when that one is nearer: the band's points sample its outer
        // surface only at the grid's points, so the nearest of them can be
        // the seed of a triangle a little farther than the nearest.
        std::int32_t triangle = nearest[static_cast<size_t>(seed)];
        double best2 = tree.Distance2(p, triangle);
        const std::int64_t step[6] = { -1, 1, -nx, nx, -nx * ny, nx * ny };
        const bool inside[6] = { i > 0, i + 1 < nx, j > 0, j + 1 < ny, k > 0,
          k + 1 < grid.Dimensions[2] };
        for (int e = 0; e < 6; ++e)
        {
          if (!inside[e])
          {
            continue;
          }
          const Index other = feature[static_cast<size_t>(n + step[e])];
          if (other == None<Index> || other == seed)
          {
            continue;
          }
          const std::int32_t t = nearest[static_cast<size_t>(other)];
          if (t == triangle)
          {
            continue;
          }
          const double d2 = tree.Distance2(p, t);
          if (d2 < best2)
          {
            best2 = d2;
            triangle = t;
          }
        }
        float value = static_cast<float>(std::sqrt(best2));
        if (signedDistance)
        {
          const float from = distance[static_cast<size_t>(seed)];
          if (from < 0.0f || (from == 0.0f && sideOf(p, triangle) < 0.0))
          {
            value = -value;
          }
        }
        distance[static_cast<size_t>(n)] = value;
      }
    });
  return !progress || progress(1.0);
}
} // namespace

bool FarTier(const TriangleTree& tree, const Grid& grid, std::vector<float>& distance,
  const std::vector<std::int32_t>& nearest, bool signedDistance,
  const std::function<double(const Vec3&, std::int32_t)>& sideOf, int threads,
  const std::function<bool(double)>& progress)
{
  if (distance.size() < std::numeric_limits<std::uint32_t>::max())
  {
    return FarTierWith<std::uint32_t>(
      tree, grid, distance, nearest, signedDistance, sideOf, threads, progress);
  }
  return FarTierWith<std::uint64_t>(
    tree, grid, distance, nearest, signedDistance, sideOf, threads, progress);
}

std::uint64_t FarTierBytes(const Grid& grid)
{
  std::uint64_t points = 1;
  for (int d : grid.Dimensions)
  {
    points *= static_cast<std::uint64_t>(std::max(d, 0));
  }
  return points * (points < std::numeric_limits<std::uint32_t>::max() ? 4 : 8);
}

} // namespace fields
} // namespace physcam
