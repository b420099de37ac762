// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamFarField.h"

#include "PhysCamParallel.h"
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

// Where the transform keeps each point's nearest seed. In place: a grid of
// fewer than 2³¹ - 2 points keeps it in the nearest triangles' own array
// (a seed, nearest >= 0, keeps its triangle and is its own nearest seed;
// another point holds -2 - its seed's index, or -1 when it has none), so that
// the far tier needs no memory beyond them. Separate: a larger grid's
// indices are 64-bit, in an array of their own.
struct InPlace
{
  using Index = std::uint32_t;
  std::int32_t* Nearest;
  Index Get(std::int64_t n) const
  {
    const std::int32_t v = Nearest[n];
    return v >= 0 ? static_cast<Index>(n) : (v == -1 ? None<Index> : static_cast<Index>(-2 - v));
  }
  void Set(std::int64_t n, Index seed) const
  {
    if (Nearest[n] < 0)
    {
      Nearest[n] = seed == None<Index> ? -1 : -2 - static_cast<std::int32_t>(seed);
    }
  }
  bool IsSeed(std::int64_t n) const { return Nearest[n] >= 0; }
  std::int32_t Triangle(Index seed) const { return Nearest[seed]; }
};

struct Separate
{
  using Index = std::uint64_t;
  const std::int32_t* Nearest;
  Index* Feature;
  Index Get(std::int64_t n) const { return Feature[n]; }
  void Set(std::int64_t n, Index seed) const { Feature[n] = seed; }
  bool IsSeed(std::int64_t n) const { return Nearest[n] >= 0; }
  std::int32_t Triangle(Index seed) const { return Nearest[seed]; }
};

// The nearest seed along each x-line of plane k: the last one before and the
// first one after, the nearer (the one before on a tie). Whether the plane
// has a seed.
template <typename Features>
bool RowPass(const Grid& grid, const Features& features, std::int64_t k, std::vector<std::int64_t>& before)
{
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  using Index = typename Features::Index;
  bool any = false;
  for (int j = 0; j < ny; ++j)
  {
    const std::int64_t row = (k * ny + j) * nx;
    std::int64_t last = -1;
    for (int i = 0; i < nx; ++i)
    {
      last = features.IsSeed(row + i) ? i : last;
      before[static_cast<size_t>(i)] = last;
    }
    std::int64_t after = -1;
    for (int i = nx - 1; i >= 0; --i)
    {
      after = features.IsSeed(row + i) ? i : after;
      const std::int64_t b = before[static_cast<size_t>(i)];
      std::int64_t nearest = b;
      if (after >= 0 && (b < 0 || after - i < i - b))
      {
        nearest = after;
      }
      features.Set(row + i, nearest < 0 ? None<Index> : static_cast<Index>(row + nearest));
    }
    any = any || last >= 0;
  }
  return any;
}

// One axis of the transform over one line: it starts at first and steps by
// stride, n points spaced by s; offAxis(q, seed) is the squared distance of
// the line's point q to the seed's place on the axes done so far. Each point
// then takes the seed of its lowest parabola.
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

template <typename Features, typename OffAxis>
void LinePass(const Features& features, std::int64_t first, std::int64_t stride, int n, double s,
  std::vector<typename Features::Index>& line, Scratch& scratch, const OffAxis& offAxis)
{
  using Index = typename Features::Index;
  for (int q = 0; q < n; ++q)
  {
    const Index f = features.Get(first + q * stride);
    line[static_cast<size_t>(q)] = f;
    scratch.F[static_cast<size_t>(q)] = f == None<Index> ? Unbounded : offAxis(q, f);
  }
  LowerEnvelope(scratch.F.data(), n, s, scratch.V.data(), scratch.Z.data(), scratch.Lowest.data());
  for (int p = 0; p < n; ++p)
  {
    const int q = scratch.Lowest[static_cast<size_t>(p)];
    features.Set(first + p * stride, q < 0 ? None<Index> : line[static_cast<size_t>(q)]);
  }
}

// For every point of grid, its nearest seed.
template <typename Features>
bool NearestSeeds(const Grid& grid, const Features& features, int threads,
  const std::function<bool(double)>& keepGoing)
{
  using Index = typename Features::Index;
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const int nz = grid.Dimensions[2];
  const std::int64_t plane = static_cast<std::int64_t>(nx) * ny;
  const Vec3& s = grid.Spacing;
  // x, then y, in each plane.
  Parallel(threads, nz,
    [&](int, std::int64_t begin, std::int64_t end)
    {
      Scratch scratch(ny);
      std::vector<Index> line(static_cast<size_t>(ny));
      std::vector<std::int64_t> before(static_cast<size_t>(nx));
      for (std::int64_t k = begin; k < end; ++k)
      {
        if (!RowPass(grid, features, k, before))
        {
          continue; // no seed in the plane: none for any of its points
        }
        for (int i = 0; i < nx; ++i)
        {
          const std::int64_t start = k * plane + i;
          LinePass(features, start, nx, ny, s.y, line, scratch,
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
        LinePass(features, column, plane, nz, s.z, line, scratch,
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

// The far tier's value at point (i, j, k), whose nearest seed is seed: the
// distance to the triangle of that seed, or of a face neighbour's nearest
// seed when that one is nearer. The band's points sample its outer surface
// only at the grid's points, so the nearest of them can be the seed of a
// triangle a little farther than the nearest. Each triangle is tried once:
// neighbours' seeds often share one. Signed as the seed is.
template <typename Features>
float FarValue(const MeshTriangles& triangles, const Grid& grid, const float* distance,
  const Features& features, bool signedDistance,
  const std::function<double(const Vec3&, std::int32_t)>& sideOf, std::int64_t i, std::int64_t j,
  std::int64_t k, typename Features::Index seed)
{
  using Index = typename Features::Index;
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const int nz = grid.Dimensions[2];
  const std::int64_t plane = static_cast<std::int64_t>(nx) * ny;
  const std::int64_t n = (k * ny + j) * nx + i;
  const Vec3 p = grid.Point(i, j, k);
  std::int32_t triangle = features.Triangle(seed);
  double best2 = triangles.Distance2(p, triangle);
  std::int32_t tried[7] = { triangle };
  int triedCount = 1;
  const std::int64_t step[6] = { -1, 1, -nx, nx, -plane, plane };
  const bool inside[6] = { i > 0, i + 1 < nx, j > 0, j + 1 < ny, k > 0, k + 1 < nz };
  for (int e = 0; e < 6; ++e)
  {
    if (!inside[e])
    {
      continue;
    }
    const Index other = features.Get(n + step[e]);
    if (other == None<Index> || other == seed)
    {
      continue;
    }
    const std::int32_t t = features.Triangle(other);
    if (std::find(tried, tried + triedCount, t) != tried + triedCount)
    {
      continue;
    }
    tried[triedCount++] = t;
    const double d2 = triangles.Distance2(p, t);
    if (d2 < best2)
    {
      best2 = d2;
      triangle = t;
    }
  }
  float value = static_cast<float>(std::sqrt(best2));
  if (signedDistance)
  {
    const float from = distance[seed];
    if (from < 0.0f || (from == 0.0f && sideOf(p, triangle) < 0.0))
    {
      value = -value;
    }
  }
  return value;
}

template <typename Features>
bool FarTierWith(const MeshTriangles& triangles, const Grid& grid, float* distance, const Features& features,
  bool signedDistance, const std::function<double(const Vec3&, std::int32_t)>& sideOf, int threads,
  const std::function<bool(double)>& progress)
{
  using Index = typename Features::Index;
  // The points whose nearest is below 0 are the far tier's: marked before
  // the transform writes their seeds there (a point is a seed or not, as
  // its distance says: finite in the band, infinite beyond).
  if (!NearestSeeds(grid, features, threads,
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
  const int nz = grid.Dimensions[2];
  Parallel(threads, nz,
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t k = begin; k < end; ++k)
      {
        for (std::int64_t j = 0; j < ny; ++j)
        {
          const std::int64_t row = (k * ny + j) * nx;
          for (std::int64_t i = 0; i < nx; ++i)
          {
            const std::int64_t n = row + i;
            const Index seed = features.Get(n);
            if (seed == None<Index> || static_cast<std::int64_t>(seed) == n)
            {
              continue; // no seed, or a seed itself: in the band
            }
            distance[n] = FarValue(
              triangles, grid, distance, features, signedDistance, sideOf, i, j, k, seed);
          }
        }
      }
    });
  return !progress || progress(1.0);
}
} // namespace

bool FarTier(const MeshTriangles& triangles, const Grid& grid, float* distance,
  std::vector<std::int32_t>& nearest, bool signedDistance,
  const std::function<double(const Vec3&, std::int32_t)>& sideOf, int threads,
  const std::function<bool(double)>& progress)
{
  if (nearest.size() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() - 2))
  {
    return FarTierWith(triangles, grid, distance, InPlace{ nearest.data() }, signedDistance, sideOf,
      threads, progress);
  }
  std::vector<std::uint64_t> feature(nearest.size());
  return FarTierWith(triangles, grid, distance, Separate{ nearest.data(), feature.data() },
    signedDistance, sideOf, threads, progress);
}

std::uint64_t FarTierBytes(const Grid& grid)
{
  std::uint64_t points = 1;
  for (int d : grid.Dimensions)
  {
    points *= static_cast<std::uint64_t>(std::max(d, 0));
  }
  return points < static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max() - 2) ? 0
                                                                                           : 8 * points;
}

} // namespace fields
} // namespace physcam
