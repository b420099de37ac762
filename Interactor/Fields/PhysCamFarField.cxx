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

// One axis of the transform over LineWidth neighbouring lines at a time:
// line t (t < width) starts at first + t and steps by stride, n points
// spaced by s. Their points at each step share a cache line or two, read
// together and written together, where one line at a time would read a line
// of memory for each of its points. offAxis(t, q, seed) is the squared
// distance of line t's point q to the seed's place on the axes done so far.
// Each point then takes the seed of its lowest parabola.
constexpr int LineWidth = 16;

template <typename Index>
struct LinesScratch
{
  std::size_t N;
  std::vector<Index> Line;
  std::vector<double> F;
  std::vector<int> Lowest;
  std::vector<int> V;
  std::vector<double> Z;
  explicit LinesScratch(int n)
    : N(static_cast<std::size_t>(n))
    , Line(LineWidth * N)
    , F(LineWidth * N)
    , Lowest(LineWidth * N)
    , V(N)
    , Z(N + 1)
  {
  }
};

template <typename Features, typename OffAxis>
void LinesPass(const Features& features, std::int64_t first, int width, std::int64_t stride, double s,
  LinesScratch<typename Features::Index>& scratch, const OffAxis& offAxis)
{
  using Index = typename Features::Index;
  const std::size_t n = scratch.N;
  for (std::size_t q = 0; q < n; ++q)
  {
    const std::int64_t at = first + static_cast<std::int64_t>(q) * stride;
    for (int t = 0; t < width; ++t)
    {
      const Index seed = features.Get(at + t);
      const std::size_t slot = static_cast<std::size_t>(t) * n + q;
      scratch.Line[slot] = seed;
      scratch.F[slot] = seed == None<Index> ? Unbounded : offAxis(t, static_cast<std::int64_t>(q), seed);
    }
  }
  for (int t = 0; t < width; ++t)
  {
    const std::size_t line = static_cast<std::size_t>(t) * n;
    LowerEnvelope(scratch.F.data() + line, static_cast<int>(n), s, scratch.V.data(), scratch.Z.data(),
      scratch.Lowest.data() + line);
  }
  for (std::size_t q = 0; q < n; ++q)
  {
    const std::int64_t at = first + static_cast<std::int64_t>(q) * stride;
    for (int t = 0; t < width; ++t)
    {
      const std::size_t line = static_cast<std::size_t>(t) * n;
      const int from = scratch.Lowest[line + q];
      features.Set(at + t, from < 0 ? None<Index> : scratch.Line[line + static_cast<std::size_t>(from)]);
    }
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
      LinesScratch<Index> scratch(ny);
      std::vector<std::int64_t> before(static_cast<size_t>(nx));
      for (std::int64_t k = begin; k < end; ++k)
      {
        if (!RowPass(grid, features, k, before))
        {
          continue; // no seed in the plane: none for any of its points
        }
        for (int i = 0; i < nx; i += LineWidth)
        {
          const std::int64_t start = k * plane + i;
          LinesPass(features, start, std::min(LineWidth, nx - i), nx, s.y, scratch,
            [&](int t, std::int64_t q, Index f)
            {
              const double dx =
                static_cast<double>(static_cast<std::int64_t>(f) - (start + t + q * nx)) * s.x;
              return dx * dx;
            });
        }
      }
    });
  if (keepGoing && !keepGoing(0.5))
  {
    return false;
  }
  // z, on the columns (x fastest): seeds of one column's points lie in
  // their planes.
  const double inverseNx = 1.0 / nx;
  Parallel(threads, plane,
    [&](int, std::int64_t begin, std::int64_t end)
    {
      LinesScratch<Index> scratch(nz);
      for (std::int64_t first = begin; first < end; first += LineWidth)
      {
        const int width = static_cast<int>(std::min<std::int64_t>(LineWidth, end - first));
        std::int64_t ci[LineWidth];
        std::int64_t cj[LineWidth];
        for (int t = 0; t < width; ++t)
        {
          cj[t] = static_cast<std::int64_t>((first + t + 0.5) * inverseNx);
          ci[t] = first + t - cj[t] * nx;
        }
        LinesPass(features, first, width, plane, s.z, scratch,
          [&](int t, std::int64_t q, Index f)
          {
            const std::int64_t local = static_cast<std::int64_t>(f) - q * plane;
            const std::int64_t fj = static_cast<std::int64_t>((local + 0.5) * inverseNx);
            const double dx = static_cast<double>(ci[t] - (local - fj * nx)) * s.x;
            const double dy = static_cast<double>(cj[t] - fj) * s.y;
            return dx * dx + dy * dy;
          });
      }
    });
  return true;
}

// What the far tier's passes over the points share.
template <typename Features>
struct FarPass
{
  const MeshTriangles& Triangles;
  const Grid& G;
  float* Distance;
  const Features& Seeds;
  bool Signed;
  const std::function<double(const Vec3&, std::int32_t)>& SideOf;
};

// The far tier's value at point (i, j, k), whose nearest seed is seed: the
// distance to the triangle of that seed, or of a face neighbour's nearest
// seed when that is nearer. The band's points sample its outer surface
// only at the grid's points, so the nearest of them can be the seed of a
// triangle a little farther than the nearest. Each triangle is tried once:
// neighbours' seeds often share one. Signed as the seed is. foot, when
// given: the point of that triangle nearest to the point.
template <typename Features>
float FarValue(const FarPass<Features>& pass, std::int64_t i, std::int64_t j, std::int64_t k,
  typename Features::Index seed, Vec3* foot = nullptr)
{
  using Index = typename Features::Index;
  const Grid& grid = pass.G;
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const int nz = grid.Dimensions[2];
  const std::int64_t plane = static_cast<std::int64_t>(nx) * ny;
  const std::int64_t n = (k * ny + j) * nx + i;
  const Vec3 p = grid.Point(i, j, k);
  std::int32_t triangle = pass.Seeds.Triangle(seed);
  Vec3 x;
  TriangleFeature where;
  const auto distance2 = [&](std::int32_t t, Vec3& at)
  { return foot ? pass.Triangles.Distance2(p, t, at, where) : pass.Triangles.Distance2(p, t); };
  double best2 = distance2(triangle, x);
  if (foot)
  {
    *foot = x;
  }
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
    const Index other = pass.Seeds.Get(n + step[e]);
    if (other == None<Index> || other == seed)
    {
      continue;
    }
    const std::int32_t t = pass.Seeds.Triangle(other);
    if (std::find(tried, tried + triedCount, t) != tried + triedCount)
    {
      continue;
    }
    tried[triedCount++] = t;
    const double d2 = distance2(t, x);
    if (d2 < best2)
    {
      best2 = d2;
      triangle = t;
      if (foot)
      {
        *foot = x;
      }
    }
  }
  float value = static_cast<float>(std::sqrt(best2));
  if (pass.Signed)
  {
    const float from = pass.Distance[seed];
    if (from < 0.0f || (from == 0.0f && pass.SideOf(p, triangle) < 0.0))
    {
      value = -value;
    }
  }
  return value;
}

// Whether point n, whose nearest seed is seed, is the far tier's: it has a
// seed, and is not one itself (in the band).
template <typename Index>
bool IsFar(Index seed, std::int64_t n)
{
  return seed != None<Index> && static_cast<std::int64_t>(seed) != n;
}

// Point (i, j, k), n, from its triangles (FarValue) when it is far.
template <typename Features>
void ExactValue(const FarPass<Features>& pass, std::int64_t n, std::int64_t i, std::int64_t j, std::int64_t k)
{
  const typename Features::Index seed = pass.Seeds.Get(n);
  if (IsFar(seed, n))
  {
    pass.Distance[n] = FarValue(pass, i, j, k, seed);
  }
}

// The far points of plane k, each from its triangles.
template <typename Features>
void ExactValues(const FarPass<Features>& pass, std::int64_t k)
{
  const int nx = pass.G.Dimensions[0];
  const int ny = pass.G.Dimensions[1];
  for (std::int64_t j = 0; j < ny; ++j)
  {
    const std::int64_t row = (k * ny + j) * nx;
    for (std::int64_t i = 0; i < nx; ++i)
    {
      ExactValue(pass, row + i, i, j, k);
    }
  }
}

// The lattice of every second point along each axis: its points' far
// values, from their triangles, and their feet (the nearest points of those
// triangles). Usable: a far point at least FarCorners from the surface.
struct LatticePoint
{
  Vec3 Foot;
  double Value = 0.0;
  bool Usable = false;
};

// The lattice's cells that a far point may take its value from are those
// whose eight corners are all at least FarCorners (in r, the half cell
// diagonal) from the surface, on one side of it, and where the corners'
// feet agree with their values within CornersAgree (in r):
// Documentation/PHYSICS.md, "Distances to a mesh", gives the bound that
// they keep.
constexpr double FarCorners = 40.0;
constexpr double CornersAgree = 0.02;

// The lattice points of plane k (even) into out, (lx × ly, x fastest); their
// values written to the field when write.
template <typename Features>
void LatticePlane(const FarPass<Features>& pass, std::int64_t k, int lx, int ly, double usableFrom,
  bool write, std::vector<LatticePoint>& out)
{
  using Index = typename Features::Index;
  const int nx = pass.G.Dimensions[0];
  const int ny = pass.G.Dimensions[1];
  for (int b = 0; b < ly; ++b)
  {
    for (int a = 0; a < lx; ++a)
    {
      LatticePoint& l = out[static_cast<std::size_t>(b) * lx + a];
      l.Usable = false;
      const std::int64_t i = 2 * a;
      const std::int64_t j = 2 * b;
      const std::int64_t n = (k * ny + j) * nx + i;
      const Index seed = pass.Seeds.Get(n);
      if (!IsFar(seed, n))
      {
        continue;
      }
      const float value = FarValue(pass, i, j, k, seed, &l.Foot);
      if (write)
      {
        pass.Distance[n] = value;
      }
      l.Value = value;
      l.Usable = std::fabs(l.Value) >= usableFrom;
    }
  }
}

// The sign of the cells of one layer of the lattice (cx × cy, x fastest)
// whose eight corners are usable and on one side of the surface; 0 for the
// others.
void CellSides(const std::vector<LatticePoint>& below, const std::vector<LatticePoint>& above, int cx,
  int cy, std::vector<signed char>& side)
{
  const int lx = cx + 1;
  for (int b = 0; b < cy; ++b)
  {
    for (int a = 0; a < cx; ++a)
    {
      const std::size_t at = static_cast<std::size_t>(b) * lx + a;
      const std::size_t corners[4] = { at, at + 1, at + lx, at + lx + 1 };
      int positive = 0;
      int negative = 0;
      for (std::size_t c : corners)
      {
        for (const LatticePoint* l : { &below[c], &above[c] })
        {
          positive += l->Usable && l->Value > 0.0 ? 1 : 0;
          negative += l->Usable && l->Value < 0.0 ? 1 : 0;
        }
      }
      side[static_cast<std::size_t>(b) * cx + a] =
        static_cast<signed char>(positive == 8 ? 1 : (negative == 8 ? -1 : 0));
    }
  }
}

// The far value of point p, at (tx, ty, tz) in a usable cell of the lattice
// whose corners are corner[8] (x fastest) on the side side of the surface:
// the distance to the nearest of their feet, a point of the surface (so
// never below the exact distance), where it is within agree of the
// corners' values interpolated. Whether it is.
bool FromLattice(const LatticePoint* const corner[8], const Vec3& p, double tx, double ty, double tz,
  int side, double agree, float& value)
{
  double nearest2 = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c)
  {
    const Vec3 e = p - corner[c]->Foot;
    nearest2 = std::min(nearest2, Dot(e, e));
  }
  const auto along = [](double u, double v, double t) { return u + t * (v - u); };
  const auto edge = [&](int c) { return along(corner[c]->Value, corner[c + 1]->Value, tx); };
  const double interpolated =
    side * along(along(edge(0), edge(2), ty), along(edge(4), edge(6), ty), tz);
  const double nearest = std::sqrt(nearest2);
  if (nearest - interpolated > agree)
  {
    return false;
  }
  value = static_cast<float>(side * nearest);
  return true;
}

// The far points of the planes of the lattice's cells [begin, end) along z
// (each cell two planes, the last also the top plane and any beyond it),
// from the lattice where FromLattice allows. The lattice plane at the
// bottom of each cell is written by the share of that cell.
template <typename Features>
void LatticeSlabs(const FarPass<Features>& pass, std::int64_t begin, std::int64_t end, std::int64_t cells)
{
  const Grid& grid = pass.G;
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const int nz = grid.Dimensions[2];
  const int cx = (nx - 1) / 2;
  const int cy = (ny - 1) / 2;
  const int lx = cx + 1;
  const int ly = cy + 1;
  const double r = 0.5 * Norm(grid.Spacing);
  const std::size_t size = static_cast<std::size_t>(lx) * ly;
  std::vector<LatticePoint> below(size), above(size);
  std::vector<signed char> side(static_cast<std::size_t>(cx) * cy);
  LatticePlane(pass, 2 * begin, lx, ly, FarCorners * r, true, below);
  for (std::int64_t m = begin; m < end; ++m)
  {
    const bool last = m + 1 == cells;
    LatticePlane(pass, 2 * m + 2, lx, ly, FarCorners * r, m + 1 < end || last, above);
    CellSides(below, above, cx, cy, side);
    for (std::int64_t k = 2 * m; k <= 2 * m + (last ? 2 : 1); ++k)
    {
      const double tz = 0.5 * static_cast<double>(k - 2 * m);
      for (std::int64_t j = 0; j < ny; ++j)
      {
        const std::int64_t row = (k * ny + j) * nx;
        const std::int64_t b = std::min<std::int64_t>(j / 2, cy - 1);
        const double ty = 0.5 * static_cast<double>(j - 2 * b);
        for (std::int64_t i = 0; i < nx; ++i)
        {
          const std::int64_t n = row + i;
          if (((i | j | k) & 1) == 0)
          {
            continue; // of the lattice
          }
          const std::int64_t a = std::min<std::int64_t>(i / 2, cx - 1);
          const int s = i > 2 * cx || j > 2 * cy ? 0 : side[static_cast<std::size_t>(b * cx + a)];
          if (s == 0)
          {
            ExactValue(pass, n, i, j, k);
            continue;
          }
          const std::size_t at = static_cast<std::size_t>(b * lx + a);
          const LatticePoint* const corner[8] = { &below[at], &below[at + 1], &below[at + lx],
            &below[at + lx + 1], &above[at], &above[at + 1], &above[at + lx], &above[at + lx + 1] };
          float value;
          if (FromLattice(corner, grid.Point(i, j, k), 0.5 * static_cast<double>(i - 2 * a), ty, tz, s,
                CornersAgree * r, value))
          {
            pass.Distance[n] = value;
          }
          else
          {
            ExactValue(pass, n, i, j, k);
          }
        }
      }
    }
    std::swap(below, above);
  }
  if (end == cells)
  {
    for (std::int64_t k = 2 * cells + 1; k < nz; ++k)
    {
      ExactValues(pass, k);
    }
  }
}

template <typename Features>
bool FarTierWith(const MeshTriangles& triangles, const Grid& grid, float* distance, const Features& features,
  bool signedDistance, const std::function<double(const Vec3&, std::int32_t)>& sideOf, bool fromLattice,
  int threads, const std::function<bool(double)>& progress)
{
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
  const FarPass<Features> pass{ triangles, grid, distance, features, signedDistance, sideOf };
  const int ny = grid.Dimensions[1];
  const std::int64_t cells = (grid.Dimensions[2] - 1) / 2;
  if (fromLattice && cells > 0 && grid.Dimensions[0] > 2 && ny > 2)
  {
    Parallel(threads, cells,
      [&](int, std::int64_t begin, std::int64_t end) { LatticeSlabs(pass, begin, end, cells); });
  }
  else
  {
    Parallel(threads, grid.Dimensions[2],
      [&](int, std::int64_t begin, std::int64_t end)
      {
        for (std::int64_t k = begin; k < end; ++k)
        {
          ExactValues(pass, k);
        }
      });
  }
  return !progress || progress(1.0);
}
} // namespace

bool FarTier(const MeshTriangles& triangles, const Grid& grid, float* distance,
  std::vector<std::int32_t>& nearest, bool signedDistance,
  const std::function<double(const Vec3&, std::int32_t)>& sideOf, bool fromLattice, int threads,
  const std::function<bool(double)>& progress)
{
  if (nearest.size() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() - 2))
  {
    return FarTierWith(triangles, grid, distance, InPlace{ nearest.data() }, signedDistance, sideOf,
      fromLattice, threads, progress);
  }
  std::vector<std::uint64_t> feature(nearest.size());
  return FarTierWith(triangles, grid, distance, Separate{ nearest.data(), feature.data() },
    signedDistance, sideOf, fromLattice, threads, progress);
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
