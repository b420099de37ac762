// SPDX-License-Identifier: BSD-3-Clause
// The exact band from the triangles' regions, and from clusters of them: the
// regions' planes and rows, their scan over slabs of z-planes (PhysCamRegionBand.h).
#include "PhysCamRegionBand.h"

#include "PhysCamClusterBand.h"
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
// n·p <= C.
struct Plane
{
  Vec3 N;
  double C;
};

// A triangle that the points of a region try, with its corners at hand.
struct Candidate
{
  std::int32_t Id;
  bool Degenerate;
  Vec3 Corner[3];
};

// A convex piece of space: within a box and planes, and within a ball or the
// cylinder round a line (Round), and the triangles its points try.
struct Region
{
  enum Shape
  {
    Boxed,
    Ball,
    Cylinder
  };
  double Lo[3];
  double Hi[3];
  std::vector<Plane> Planes;
  Shape Round = Boxed;
  Vec3 Centre; // the ball's centre, or a point of the cylinder's axis
  Vec3 Axis;   // the cylinder's, of length 1
  double Radius2 = 0.0;
  std::vector<Candidate> Tries;

  void Reset()
  {
    this->Planes.clear();
    this->Tries.clear();
    this->Round = Boxed;
  }
  // The box of points p + s·r·d for the points given and s in [-1, 1], with
  // r·|d| along each axis.
  void BoxAround(const Vec3* points, int count, const double reach[3])
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Lo[a] = std::numeric_limits<double>::infinity();
      this->Hi[a] = -this->Lo[a];
      for (int m = 0; m < count; ++m)
      {
        this->Lo[a] = std::min(this->Lo[a], points[m][a] - reach[a]);
        this->Hi[a] = std::max(this->Hi[a], points[m][a] + reach[a]);
      }
    }
  }
  // The half-space (p - at)·n <= slack.
  void Keep(const Vec3& n, const Vec3& at, double slack) { this->Planes.push_back({ n, Dot(n, at) + slack }); }
};

// The hair the regions are grown by: 1e-5 of a cell, and more where the
// grid's coordinates are large enough for their rounding to be more.
double RegionSlack(const Grid& grid)
{
  const Vec3& s = grid.Spacing;
  double magnitude = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    magnitude = std::max(magnitude,
      std::abs(grid.Origin[a]) + std::abs(grid.Origin[a] + s[a] * (grid.Dimensions[a] - 1)));
  }
  return 1e-5 * std::max(s.x, std::max(s.y, s.z)) + 1e-12 * magnitude;
}

// How far from its feature a region reaches: the band and two slacks.
double RegionReach(const Grid& grid, double reach2)
{
  return std::sqrt(reach2) + 2.0 * RegionSlack(grid);
}

// ceil(x) within [lo, hi], or hi + 1 above it (and for NaN), for lo >= 0:
// compared in double before any conversion to int, which then truncates a
// value of at least 0.
int CeilWithin(double x, int lo, int hi)
{
  if (x != x || x > hi)
  {
    return hi + 1;
  }
  if (!(x > lo))
  {
    return lo;
  }
  const int whole = static_cast<int>(x);
  return whole + (whole < x ? 1 : 0);
}

// floor(x) within [lo, hi], or lo - 1 below it (and for NaN), for lo >= 0.
int FloorWithin(double x, int lo, int hi)
{
  if (!(x >= lo))
  {
    return lo - 1;
  }
  return x >= hi ? hi : static_cast<int>(x);
}

// A region's plane as a row along x meets it: it bounds x from above or
// below, or not at all (a plane this near to parallel to x), at
// (C - N.y·y - N.z·z) / N.x.
struct RowPlane
{
  double Inverse; // 1 / N.x, or 0
  double Ny;
  double Nz;
  double C;
  double AtZ; // C - N.z·z for the row's plane
};

constexpr double Level = 1e-9;

// The planes in three runs: those that bound x from above, from below, and
// not at all; ups and downs: the first two runs' lengths.
void PrepareRows(const Region& r, std::vector<RowPlane>& rows, std::size_t& ups, std::size_t& downs)
{
  const auto kindOf = [](const Plane& h)
  { return !(std::abs(h.N.x) > Level) ? 2 : (h.N.x > 0.0 ? 0 : 1); };
  rows.clear();
  for (int kind = 0; kind < 3; ++kind)
  {
    for (const Plane& h : r.Planes)
    {
      if (kindOf(h) == kind)
      {
        rows.push_back({ kind < 2 ? 1.0 / h.N.x : 0.0, h.N.y, h.N.z, h.C, 0.0 });
      }
    }
    if (kind == 0)
    {
      ups = rows.size();
    }
    else if (kind == 1)
    {
      downs = rows.size() - ups;
    }
  }
}

// The x-range of the row (y, z) in region r (its planes prepared at z),
// false when the row misses it.
bool RowRange(const Region& r, const std::vector<RowPlane>& planes, std::size_t ups,
  std::size_t downs, double y, double z, double& xlo, double& xhi)
{
  xlo = r.Lo[0];
  xhi = r.Hi[0];
  std::size_t h = 0;
  for (; h < ups; ++h)
  {
    xhi = std::min(xhi, (planes[h].AtZ - planes[h].Ny * y) * planes[h].Inverse);
  }
  for (; h < ups + downs; ++h)
  {
    xlo = std::max(xlo, (planes[h].AtZ - planes[h].Ny * y) * planes[h].Inverse);
  }
  for (; h < planes.size(); ++h)
  {
    if (planes[h].AtZ - planes[h].Ny * y < -Level * std::max(std::abs(xlo), std::abs(xhi)))
    {
      return false;
    }
  }
  if (!(xlo <= xhi))
  {
    return false;
  }
  if (r.Round == Region::Ball)
  {
    const double dy = y - r.Centre.y;
    const double dz = z - r.Centre.z;
    const double rest = r.Radius2 - dy * dy - dz * dz;
    if (!(rest >= 0.0))
    {
      return false;
    }
    const double half = std::sqrt(rest);
    xlo = std::max(xlo, r.Centre.x - half);
    xhi = std::min(xhi, r.Centre.x + half);
  }
  else if (r.Round == Region::Cylinder)
  {
    // |w|² - (w·e)² <= R² for w = (x, y, z) - centre: a quadratic in x.
    const Vec3& e = r.Axis;
    const double a = 1.0 - e.x * e.x;
    if (a > 1e-6)
    {
      const double wy = y - r.Centre.y;
      const double wz = z - r.Centre.z;
      const double s = wy * e.y + wz * e.z;
      const double b = -2.0 * e.x * s;
      const double c = wy * wy + wz * wz - s * s - r.Radius2;
      const double disc = b * b - 4.0 * a * c;
      if (!(disc >= 0.0))
      {
        return false;
      }
      const double root = std::sqrt(disc);
      xlo = std::max(xlo, r.Centre.x + (-b - root) / (2.0 * a));
      xhi = std::min(xhi, r.Centre.x + (-b + root) / (2.0 * a));
    }
  }
  return xlo <= xhi;
}

// The band's pass over the slab of z-planes [k0, k1]: builds the regions of
// the triangles that reach it and has their points try them.
class SlabScan
{
public:
  SlabScan(const TriangleMesh& mesh, const MeshTriangles& triangles, const Stars& stars,
    const std::vector<std::array<std::int32_t, 3>>& across, const Grid& grid, double reach2,
    const Blocks* marked, const int blocks[3], float* distance, std::int32_t* nearest)
    : Mesh(mesh)
    , Triangles(triangles)
    , Around(stars)
    , Across(across)
    , Cells(grid)
    , Reach2(reach2)
    , Marked(marked)
    , BlockCounts{ blocks[0], blocks[1], blocks[2] }
    , Distance(distance)
    , Nearest(nearest)
    , Slack(RegionSlack(grid))
    , Reach(RegionReach(grid, reach2))
  {
  }

  void Triangle(std::int32_t t)
  {
    this->Face(t);
    for (int e = 0; e < 3; ++e)
    {
      this->Edge(t, e);
    }
    const auto& tri = this->Mesh.Triangles[static_cast<std::size_t>(t)];
    for (int v = 0; v < 3; ++v)
    {
      const std::int64_t id = tri[v];
      const bool first = (v == 0 || tri[0] != id) && (v < 2 || tri[1] != id);
      if (first && this->Around.Triangles[static_cast<std::size_t>(
                     this->Around.First[static_cast<std::size_t>(id)])] == t)
      {
        this->Vertex(id);
      }
    }
  }

  // Every point of a cluster's region tries its triangles.
  void Cluster(const ClusterShape& shape, const std::int32_t* members, int count)
  {
    Region& r = this->Work;
    r.Reset();
    for (int a = 0; a < 3; ++a)
    {
      r.Lo[a] = shape.Lo[a];
      r.Hi[a] = shape.Hi[a];
      if (shape.Oriented)
      {
        r.Planes.push_back({ shape.Axis[a], shape.High[a] });
        r.Planes.push_back({ -shape.Axis[a], -shape.Low[a] });
      }
    }
    for (int m = 0; m < count; ++m)
    {
      this->Add(r, members[m]);
    }
    this->Scan(r);
  }

private:
  const Vec3& Point(std::int64_t id) const { return this->Mesh.Points[static_cast<std::size_t>(id)]; }
  // Triangle t among r's candidates, its corners as the mesh's triangles
  // have them (the order of the distance, so the same value to the bit).
  void Add(Region& r, std::int32_t t) const
  {
    const auto& tri = this->Mesh.Triangles[static_cast<std::size_t>(t)];
    r.Tries.push_back(
      { t, this->Degenerate(t), { this->Point(tri[0]), this->Point(tri[1]), this->Point(tri[2]) } });
  }
  bool Degenerate(std::int32_t t) const { return this->Triangles.IsDegenerate(t); }

  // The prism over a face, within the band of its plane.
  void Face(std::int32_t t)
  {
    Region& r = this->Work;
    r.Reset();
    this->Add(r, t);
    const Vec3* c = r.Tries.back().Corner;
    if (this->Degenerate(t))
    {
      const double reach[3] = { this->Reach, this->Reach, this->Reach };
      r.BoxAround(c, 3, reach);
      this->Scan(r);
      return;
    }
    const Vec3 n = Normalized(Cross(c[1] - c[0], c[2] - c[0]));
    const double reach[3] = { this->Reach * std::abs(n.x) + this->Slack,
      this->Reach * std::abs(n.y) + this->Slack, this->Reach * std::abs(n.z) + this->Slack };
    r.BoxAround(c, 3, reach);
    r.Keep(n, c[0], this->Reach);
    r.Keep(-n, c[0], this->Reach);
    for (int e = 0; e < 3; ++e)
    {
      const Vec3& from = c[e];
      const Vec3 along = Normalized(c[(e + 1) % 3] - from);
      r.Keep(-Inward(from, along, c[(e + 2) % 3]), from, this->Slack);
    }
    this->Scan(r);
  }

  // The wedge of edge e of triangle t, when t keeps it: every other
  // triangle along it is tried in the wedge of a triangle that keeps it.
  void Edge(std::int32_t t, int e)
  {
    const auto& tri = this->Mesh.Triangles[static_cast<std::size_t>(t)];
    const std::int64_t u = tri[e];
    const std::int64_t v = tri[(e + 1) % 3];
    const std::int32_t other = this->Across[static_cast<std::size_t>(t)][static_cast<std::size_t>(e)];
    if (other >= 0 && other < t && AcrossOf(this->Mesh, this->Across, other, u, v) == t)
    {
      return; // other keeps it, and tries t
    }
    const Vec3& a = this->Point(u);
    const Vec3& b = this->Point(v);
    if (!(Norm(b - a) > 0.0))
    {
      return; // a point: the vertices' cones hold its triangles
    }
    Region& r = this->Work;
    r.Reset();
    const Vec3 along = Normalized(b - a);
    const Vec3 ends[2] = { a, b };
    r.Keep(-along, a, this->Slack);
    r.Keep(along, b, this->Slack);
    r.Round = Region::Cylinder;
    r.Centre = a;
    r.Axis = along;
    r.Radius2 = this->Reach * this->Reach;
    this->Add(r, t);
    if (!this->Degenerate(t))
    {
      r.Keep(Inward(a, along, this->Point(tri[(e + 2) % 3])), a, this->Slack);
    }
    if (other >= 0)
    {
      this->Add(r, other);
      const auto& o = this->Mesh.Triangles[static_cast<std::size_t>(other)];
      if (!this->Degenerate(other))
      {
        r.Keep(Inward(a, along, this->Point(ThirdOf(o, u, v))), a, this->Slack);
      }
    }
    // The wedge's directions: across the edge, away from its faces.
    this->Normals.clear();
    for (std::size_t h = 2; h < r.Planes.size(); ++h)
    {
      this->Normals.push_back(r.Planes[h].N);
    }
    if (this->BoxOfCone(r, ends, 2, &along))
    {
      this->Scan(r);
    }
  }

  // r's box: the points given and their cone of directions (Normals) out to
  // the reach, grown by the slack. A vertex's cone (axis: its fan's normal)
  // from the hull of its edges where they all lean away from the axis,
  // else, and an edge's (along it), pair by pair.
  bool BoxOfCone(Region& r, const Vec3* points, int count, const Vec3* along, const Vec3* axis = nullptr)
  {
    double low[3] = { 0.0, 0.0, 0.0 };
    double high[3] = { 0.0, 0.0, 0.0 };
    const bool hull = axis && HullRays(this->Normals, *axis, this->Rays, this->Hull) &&
      RoundConeExtents(this->Rays, low, high);
    if (!hull && !ConeExtents(this->Normals, along, low, high, this->Rays))
    {
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      r.Lo[a] = std::numeric_limits<double>::infinity();
      r.Hi[a] = -r.Lo[a];
      for (int m = 0; m < count; ++m)
      {
        r.Lo[a] = std::min(r.Lo[a], points[m][a] + this->Reach * low[a] - 2.0 * this->Slack);
        r.Hi[a] = std::max(r.Hi[a], points[m][a] + this->Reach * high[a] + 2.0 * this->Slack);
      }
    }
    return true;
  }

  // The cone of vertex id within the ball of the band: the directions at an
  // obtuse angle to each of its edges; its whole fan is tried.
  void Vertex(std::int64_t id)
  {
    Region& r = this->Work;
    r.Reset();
    const Vec3& at = this->Point(id);
    r.Round = Region::Ball;
    r.Centre = at;
    r.Radius2 = this->Reach * this->Reach;
    for (std::int64_t a = this->Around.First[static_cast<std::size_t>(id)];
         a < this->Around.First[static_cast<std::size_t>(id) + 1]; ++a)
    {
      const std::int32_t t = this->Around.Triangles[static_cast<std::size_t>(a)];
      if (r.Tries.empty() || r.Tries.back().Id != t)
      {
        this->Add(r, t);
      }
    }
    FanEdges(this->Mesh, this->Around, id, this->Ends, this->Normals);
    for (const Vec3& edge : this->Normals)
    {
      r.Keep(edge, at, this->Slack);
    }
    Vec3 fan; // the fan's normal, its faces' weighted by their areas
    for (const Candidate& t : r.Tries)
    {
      fan = fan + Cross(t.Corner[1] - t.Corner[0], t.Corner[2] - t.Corner[0]);
    }
    const double length = Norm(fan);
    const Vec3 axis = length > 0.0 ? (1.0 / length) * fan : fan;
    if (this->BoxOfCone(r, &at, 1, nullptr, length > 0.0 ? &axis : nullptr))
    {
      this->Scan(r);
    }
  }

  // Every grid point in r (of a marked block, when blocks are given) tries
  // r's triangles.
  void Scan(const Region& r)
  {
    const Grid& g = this->Cells;
    const Vec3& o = g.Origin;
    const Vec3& s = g.Spacing;
    int lo[3];
    int hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = CeilWithin((r.Lo[a] - o[a]) / s[a], 0, g.Dimensions[a] - 1);
      hi[a] = FloorWithin((r.Hi[a] - o[a]) / s[a], 0, g.Dimensions[a] - 1);
      if (lo[a] > hi[a])
      {
        return;
      }
    }
    const std::int64_t nx = g.Dimensions[0];
    const std::int64_t ny = g.Dimensions[1];
    // A hair of rounding in the row's range is within the regions' slack.
    const double perCell = 1.0 / s.x;
    std::size_t ups = 0;
    std::size_t downs = 0;
    PrepareRows(r, this->Rows, ups, downs);
    for (int k = lo[2]; k <= hi[2]; ++k)
    {
      const double z = o.z + k * s.z;
      for (RowPlane& h : this->Rows)
      {
        h.AtZ = h.C - h.Nz * z;
      }
      for (int j = lo[1]; j <= hi[1]; ++j)
      {
        const double y = o.y + j * s.y;
        double xlo;
        double xhi;
        if (!RowRange(r, this->Rows, ups, downs, y, z, xlo, xhi))
        {
          continue;
        }
        const int first = CeilWithin((xlo - o.x) * perCell, lo[0], hi[0]);
        const int last = FloorWithin((xhi - o.x) * perCell, lo[0], hi[0]);
        const std::int64_t blockRow =
          ((static_cast<std::int64_t>(k / Block) * this->BlockCounts[1]) + j / Block) * this->BlockCounts[0];
        for (int i = first; i <= last; ++i)
        {
          if (this->Marked && !this->Marked->Marked(blockRow + i / Block))
          {
            continue;
          }
          const Vec3 p = g.Point(i, j, k);
          double best2 = std::numeric_limits<double>::infinity();
          std::int32_t best = -1;
          for (const Candidate& t : r.Tries)
          {
            TakeNearer(TriangleDistance2(p, t.Corner[0], t.Corner[1], t.Corner[2], t.Degenerate),
              t.Id, best2, best);
          }
          this->Keep((k * ny + j) * nx + i, p, best, best2);
        }
      }
    }
  }

  // Point n (at p) keeps triangle t at squared distance d2 when it is
  // nearer than the one it has, or as near and lower. What a point has is
  // the float of the root of the squared distance, which orders as the
  // squared distances do; where the two floats are one, the squared distance
  // of the triangle it has is asked again.
  void Keep(std::int64_t n, const Vec3& p, std::int32_t t, double d2)
  {
    const std::int32_t kept = this->Nearest[n];
    if (kept == t)
    {
      return;
    }
    if (kept < 0)
    {
      if (d2 < this->Reach2)
      {
        this->Distance[n] = static_cast<float>(std::sqrt(d2));
        this->Nearest[n] = t;
      }
      return;
    }
    const float d = static_cast<float>(std::sqrt(d2));
    if (d > this->Distance[n])
    {
      return;
    }
    if (d == this->Distance[n])
    {
      const double keptD2 = this->Triangles.Distance2(p, kept);
      if (!(d2 < keptD2 || (d2 == keptD2 && t < kept)))
      {
        return;
      }
    }
    this->Distance[n] = d;
    this->Nearest[n] = t;
  }

  const TriangleMesh& Mesh;
  const MeshTriangles& Triangles;
  const Stars& Around;
  const std::vector<std::array<std::int32_t, 3>>& Across;
  const Grid& Cells;
  const double Reach2;
  const Blocks* Marked; // when given, only points of its marked blocks
  const int BlockCounts[3];
  float* Distance;
  std::int32_t* Nearest;
  const double Slack;
  const double Reach;
  Region Work;
  std::vector<std::int64_t> Ends;
  std::vector<Vec3> Normals;
  std::vector<RowPlane> Rows;
  std::vector<Vec3> Rays;
  HullScratch Hull;
};
} // namespace

namespace
{
// Runs visit(scan, item) for items 0 .. count - 1 in slabs of z-planes, on
// threads: item m's regions reach planes first(m) .. last(m) at most (first
// may be -1 and last nz: below and above the grid). The slabs are a few for
// each thread, each the most planes an item spans thick at least: the
// items that begin in a slab reach no farther than the next one. The even
// slabs run first, then the odd ones, so no two threads write one point,
// and each item is visited once. Fewer than 3 slabs is left to the caller
// (no threads, no progress to report in between); else ready() runs once
// before the slabs, and make() gives each slab its scan.
template <typename Planes, typename Ready, typename Make, typename Visit>
BandOutcome InSlabs(std::int64_t count, int nz, int threads,
  const std::function<bool(double)>& progress, const Planes& planes, const Ready& ready,
  const Make& make, const Visit& visit)
{
  // How many items begin at each plane (first + 2, for planes -1 .. nz),
  // and the most planes an item spans.
  std::vector<std::int64_t> start(static_cast<std::size_t>(nz) + 3, 0);
  int span = 0;
  for (std::int64_t m = 0; m < count; ++m)
  {
    int first;
    int last;
    planes(m, first, last);
    span = std::max(span, last - first);
    ++start[static_cast<std::size_t>(first + 2)];
  }
  const int thick = std::max(span + 1, std::max(4, nz / std::max(1, 8 * threads)));
  const std::int64_t slabs = (nz + thick - 1) / thick;
  if (slabs < 3)
  {
    return BandOutcome::Unsuited;
  }
  ready();
  for (std::size_t z = 1; z < start.size(); ++z)
  {
    start[z] += start[z - 1];
  }
  std::vector<std::int32_t> order(static_cast<std::size_t>(count));
  {
    std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
    for (std::int64_t m = 0; m < count; ++m)
    {
      int first;
      int last;
      planes(m, first, last);
      order[static_cast<std::size_t>(fill[static_cast<std::size_t>(first + 1)]++)] =
        static_cast<std::int32_t>(m);
    }
  }
  for (int parity = 0; parity < 2; ++parity)
  {
    const auto part = [&progress, parity](double f)
    { return !progress || progress(0.5 * (parity + f)); };
    const bool done = ForEachRow(threads, (slabs + 1 - parity) / 2, part,
      [&](std::int64_t half)
      {
        SlabScan scan = make();
        const int k0 = static_cast<int>(2 * half + parity) * thick;
        const int k1 = std::min(nz - 1, k0 + thick - 1);
        // The items whose first plane is in the slab (or below the grid).
        const std::int64_t from = start[static_cast<std::size_t>(k0 == 0 ? 0 : k0 + 1)];
        const std::int64_t to = start[static_cast<std::size_t>(k1 + 2)];
        for (std::int64_t m = from; m < to; ++m)
        {
          visit(scan, order[static_cast<std::size_t>(m)]);
        }
      });
    if (!done)
    {
      return BandOutcome::Aborted;
    }
  }
  return BandOutcome::Done;
}

// The z-planes that lo .. hi (grown by reach) reach: -1 below the grid, nz
// above it.
void PlanesOf(const Grid& grid, double lo, double hi, double reach, int& first, int& last)
{
  const int nz = grid.Dimensions[2];
  const double o = grid.Origin.z;
  const double s = grid.Spacing.z;
  first = static_cast<int>(std::min<double>(nz, std::max(-1.0, std::ceil((lo - reach - o) / s))));
  last = static_cast<int>(std::min<double>(nz, std::max(-1.0, std::floor((hi + reach - o) / s))));
}
} // namespace

BandOutcome RegionBand(const TriangleMesh& mesh, const MeshTriangles& triangles, const Grid& grid,
  double reach2, const Blocks* marked, const int blocks[3], int threads,
  const std::function<bool(double)>& progress, float* distance, std::vector<std::int32_t>& nearest,
  std::vector<std::array<std::int32_t, 3>>& across)
{
  // The z-planes a triangle's regions reach (they all lie in its box grown
  // by the band and the slack: planes() has two slacks more).
  const double reach = RegionReach(grid, reach2) + 4.0 * RegionSlack(grid);
  const auto planes = [&](std::int64_t t, int& first, int& last)
  {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (std::int64_t v : mesh.Triangles[static_cast<std::size_t>(t)])
    {
      lo = std::min(lo, mesh.Points[static_cast<std::size_t>(v)].z);
      hi = std::max(hi, mesh.Points[static_cast<std::size_t>(v)].z);
    }
    PlanesOf(grid, lo, hi, reach, first, last);
  };
  // Once the band suits the grid: the fans, and the triangle across each
  // edge, which the sign reads too.
  Stars stars;
  const auto ready = [&]()
  {
    stars = StarsOf(mesh);
    across = AcrossEdges(mesh, stars, threads);
  };
  const auto make = [&]()
  {
    return SlabScan(
      mesh, triangles, stars, across, grid, reach2, marked, blocks, distance, nearest.data());
  };
  return InSlabs(static_cast<std::int64_t>(mesh.Triangles.size()), grid.Dimensions[2], threads,
    progress, planes, ready, make, [](SlabScan& scan, std::int32_t t) { scan.Triangle(t); });
}

BandOutcome ClusterBand(const TriangleMesh& mesh, const MeshTriangles& triangles, const Grid& grid,
  double reach2, double mostTries, int threads, const std::function<bool(double)>& progress,
  float* distance, std::vector<std::int32_t>& nearest, std::vector<std::array<std::int32_t, 3>>& across)
{
  if (mesh.Triangles.empty())
  {
    return BandOutcome::Unsuited;
  }
  const Stars stars = StarsOf(mesh);
  across = AcrossEdges(mesh, stars, threads);
  const double slack = RegionSlack(grid);
  const Clusters clusters =
    ClustersOf(mesh, triangles, stars, across, grid, RegionReach(grid, reach2), slack, threads);
  // Against the points of the band: its area times its width, a cell's
  // volume a point.
  const Vec3& s = grid.Spacing;
  const double bandPoints = clusters.Area * 2.0 * std::sqrt(reach2) / (s.x * s.y * s.z);
  if (!std::isfinite(clusters.Tries) || !std::isfinite(bandPoints) ||
    !(clusters.Tries <= mostTries * std::max(1.0, bandPoints)))
  {
    return BandOutcome::Unsuited;
  }
  const std::int64_t count = static_cast<std::int64_t>(clusters.Shapes.size());
  const auto& shapes = clusters.Shapes;
  const auto& runs = clusters.Runs;
  const auto& order = clusters.Order;
  // The z-planes a cluster's region reaches: its box (grown already) and
  // two slacks more.
  const auto planes = [&](std::int64_t c, int& first, int& last)
  {
    const ClusterShape& shape = shapes[static_cast<std::size_t>(c)];
    PlanesOf(grid, shape.Lo[2], shape.Hi[2], 2.0 * slack, first, last);
  };
  const int blocks[3] = { 1, 1, 1 };
  const auto make = [&]()
  {
    return SlabScan(
      mesh, triangles, stars, across, grid, reach2, nullptr, blocks, distance, nearest.data());
  };
  return InSlabs(count, grid.Dimensions[2], threads, progress, planes, []() {}, make,
    [&](SlabScan& scan, std::int32_t c)
    {
      const std::int64_t from = runs[static_cast<std::size_t>(c)];
      const int members = static_cast<int>(runs[static_cast<std::size_t>(c) + 1] - from);
      scan.Cluster(shapes[static_cast<std::size_t>(c)], order.data() + from, members);
    });
}

} // namespace fields
} // namespace physcam
