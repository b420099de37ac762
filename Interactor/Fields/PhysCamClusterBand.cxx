// SPDX-License-Identifier: BSD-3-Clause
// The clusters of the exact band, their directions and their regions
// (PhysCamClusterBand.h).
#include "PhysCamClusterBand.h"

#include "PhysCamParallel.h"
#include "PhysCamTriangleDistance.h"
#include "PhysCamTriangleTree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace physcam
{
namespace fields
{
namespace
{
constexpr int ClusterSize = 8; // triangles a cluster, at most

// The cone of every direction.
VertexCone WideCone()
{
  VertexCone c;
  c.Empty = false;
  c.Wide = true;
  return c;
}

// The round cone about the mean of rays (unit) that holds them all; wide
// when they are not well within a right angle of it.
VertexCone ConeOf(const std::vector<Vec3>& rays)
{
  Vec3 sum;
  for (const Vec3& r : rays)
  {
    sum = sum + r;
  }
  if (!(Norm(sum) > 1e-6))
  {
    return WideCone();
  }
  VertexCone c;
  c.Empty = false;
  c.Axis = Normalized(sum);
  double least = 1.0;
  for (const Vec3& r : rays)
  {
    least = std::min(least, Dot(r, c.Axis));
  }
  // A hair wider, for the rounding of the rays.
  const double angle = std::acos(std::max(-1.0, std::min(1.0, least))) + 1e-9;
  c.Wide = !(angle < 1.5);
  c.Cos = std::cos(angle);
  c.Sin = std::sin(angle);
  return c;
}

// The volume of the box from lo to hi.
double Volume(const double lo[3], const double hi[3])
{
  return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

} // namespace

VertexCone VertexConeOf(const TriangleMesh& mesh, const Stars& stars,
  const std::vector<Vec3>& normals, std::int64_t id, ConeScratch& scratch)
{
  const std::int64_t first = stars.First[static_cast<std::size_t>(id)];
  const std::int64_t last = stars.First[static_cast<std::size_t>(id) + 1];
  if (first == last)
  {
    return VertexCone{}; // no triangle: no foot
  }
  std::vector<Vec3>& edges = scratch.Edges;
  std::vector<Vec3>& rays = scratch.Rays;
  Vec3 normal;
  for (std::int64_t a = first; a < last; ++a)
  {
    normal = normal + normals[static_cast<std::size_t>(stars.Triangles[static_cast<std::size_t>(a)])];
  }
  FanEdges(mesh, stars, id, scratch.Ends, edges);
  if (Norm(normal) > 1e-6 && HullRays(edges, Normalized(normal), rays, scratch.Hull))
  {
    return ConeOf(rays);
  }
  double low[3];
  double high[3];
  if (!ConeExtents(edges, nullptr, low, high, rays))
  {
    return VertexCone{}; // a saddle: the cone is its apex
  }
  return rays.empty() ? WideCone() : ConeOf(rays);
}

namespace
{
// What the clusters read of the mesh: each triangle's unit normal, its
// neighbours, and each vertex's cone of directions.
struct ClusterMesh
{
  const TriangleMesh& Mesh;
  const MeshTriangles& Triangles;
  const Stars& Around;
  const std::vector<std::array<std::int32_t, 3>>& Across;
  std::vector<Vec3> Normal;
  std::vector<VertexCone> AtVertex;

  const Vec3& Point(std::int64_t id) const
  {
    return this->Mesh.Points[static_cast<std::size_t>(id)];
  }
  const std::array<std::int64_t, 3>& Corners(std::int32_t t) const
  {
    return this->Mesh.Triangles[static_cast<std::size_t>(t)];
  }

  // The triangle across edge e of t when the edge is an inner one between
  // two proper triangles, each the other's across it; else -1.
  std::int32_t Neighbour(std::int32_t t, int e) const
  {
    const auto& tri = this->Corners(t);
    const std::int32_t o = this->Across[static_cast<std::size_t>(t)][static_cast<std::size_t>(e)];
    if (o < 0 || this->Triangles.IsDegenerate(t) || this->Triangles.IsDegenerate(o))
    {
      return -1;
    }
    return AcrossOf(this->Mesh, this->Across, o, tri[e], tri[(e + 1) % 3]) == t ? o : -1;
  }

  // The wedge of edge e of t: the directions between its faces' normals on
  // the side they turn away from, r1 and r2 (false: on a border, along a
  // fin, beside a degenerate triangle, or where the two faces lie folded
  // onto one another). Each normal is turned away from the other face's
  // third corner; one as good as flat with the other either way.
  bool Wedge(std::int32_t t, int e, Vec3& r1, Vec3& r2) const
  {
    const std::int32_t o = this->Neighbour(t, e);
    if (o < 0)
    {
      return false;
    }
    const auto& tri = this->Corners(t);
    const Vec3& a = this->Point(tri[e]);
    const Vec3 toT = this->Point(ThirdOf(tri, tri[e], tri[(e + 1) % 3])) - a;
    const Vec3 toO = this->Point(ThirdOf(this->Corners(o), tri[e], tri[(e + 1) % 3])) - a;
    const Vec3& nT = this->Normal[static_cast<std::size_t>(t)];
    const Vec3& nO = this->Normal[static_cast<std::size_t>(o)];
    const double sT = Dot(nT, toO);
    const double sO = Dot(nO, toT);
    const bool levelT = sT * sT <= 1e-18 * Dot(toO, toO); // o within t's plane
    const bool levelO = sO * sO <= 1e-18 * Dot(toT, toT);
    if (levelT || levelO)
    {
      // Within one plane: on either side of the edge the wedge is the line
      // of the normal (either way round); folded onto one side, it is the
      // half of the plane across the edge away from both.
      const Vec3 edge = this->Point(tri[(e + 1) % 3]) - a;
      if (!(Dot(Cross(edge, toT), Cross(edge, toO)) < 0.0))
      {
        return false;
      }
    }
    r1 = sT <= 0.0 ? nT : -nT;
    r2 = sO <= 0.0 ? nO : -nO;
    if (Dot(r1, r2) < 0.0 && levelO)
    {
      r2 = -r2;
    }
    if (Dot(r1, r2) < 0.0 && levelT)
    {
      r1 = -r1;
    }
    return true;
  }
};

// The cluster's region from its members' faces, edges and vertices: the
// box of their corners grown along the line of their mean direction by the
// reach, and across it by the reach times the sine of the widest angle to
// that line; when some direction is wide, or the angle nearly right, the
// box of the corners grown by the reach. Gives its points (at most).
double ShapeOfCluster(const ClusterMesh& mesh, const std::int32_t* members, int count,
  double reach, double slack, const Grid& grid, ClusterShape& shape, std::vector<Vec3>& rays,
  std::vector<Vec3>& pairs)
{
  // The rays that bound every direction: each face's normal (rays), each
  // edge's wedge's two (pairs, turned together), and each vertex's cone.
  rays.clear();
  pairs.clear();
  double lo[3] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  bool wide = false;
  Vec3 sum;

  for (int m = 0; m < count; ++m)
  {
    const std::int32_t t = members[m];
    const auto& tri = mesh.Corners(t);
    for (int c = 0; c < 3; ++c)
    {
      const Vec3& p = mesh.Point(tri[c]);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
    wide = wide || mesh.Triangles.IsDegenerate(t);
    if (wide)
    {
      continue;
    }
    const Vec3& n = mesh.Normal[static_cast<std::size_t>(t)];
    rays.push_back(n);
    sum = sum + (Dot(n, sum) < 0.0 ? -n : n);
    for (int e = 0; e < 3; ++e)
    {
      Vec3 r1;
      Vec3 r2;
      if (!mesh.Wedge(t, e, r1, r2))
      {
        wide = true;
        break;
      }
      const Vec3 both = r1 + r2;
      const double turn = Dot(both, sum) < 0.0 ? -1.0 : 1.0;
      pairs.push_back(turn * r1);
      pairs.push_back(turn * r2);
      sum = sum + turn * both;
      const VertexCone& v = mesh.AtVertex[static_cast<std::size_t>(tri[e])];
      wide = wide || v.Wide;
    }
  }
  Vec3 axis;
  double cosine = -1.0;
  if (!wide && Norm(sum) > 1e-6)
  {
    axis = Normalized(sum);
    cosine = 1.0;
    for (const Vec3& r : rays)
    {
      cosine = std::min(cosine, std::abs(Dot(r, axis)));
    }
    // A wedge's two rays on one side of the plane normal to the line, or
    // the arc between them crosses it.
    for (std::size_t r = 0; r < pairs.size(); r += 2)
    {
      const double d1 = Dot(pairs[r], axis);
      const double d2 = Dot(pairs[r + 1], axis);
      cosine = std::min(cosine, d1 * d2 > 0.0 ? std::min(std::abs(d1), std::abs(d2)) : -1.0);
    }
    for (int m = 0; m < count; ++m)
    {
      for (std::int64_t c : mesh.Corners(members[m]))
      {
        const VertexCone& v = mesh.AtVertex[static_cast<std::size_t>(c)];
        if (!v.Empty)
        {
          // cos(angle to the axis + the cone's half angle), at most.
          const double to = std::abs(Dot(v.Axis, axis));
          cosine = std::min(cosine, to * v.Cos - std::sqrt(std::max(0.0, 1.0 - to * to)) * v.Sin);
        }
      }
    }
  }
  const double angle = cosine > 0.0 ? std::acos(std::min(1.0, cosine)) + 1e-7 : 2.0;
  shape.Oriented = angle < 1.5;
  const double grow = reach + slack;
  for (int a = 0; a < 3; ++a)
  {
    shape.Lo[a] = lo[a] - grow;
    shape.Hi[a] = hi[a] + grow;
  }
  const Vec3& s = grid.Spacing;
  double points = Volume(shape.Lo, shape.Hi);
  if (shape.Oriented)
  {
    shape.Axis[0] = axis;
    shape.Axis[1] = UnitAcross(axis);
    shape.Axis[2] = Cross(axis, shape.Axis[1]);
    const double across = reach * std::sin(angle);
    for (int w = 0; w < 3; ++w)
    {
      shape.Low[w] = std::numeric_limits<double>::infinity();
      shape.High[w] = -shape.Low[w];
      for (int m = 0; m < count; ++m)
      {
        for (std::int64_t c : mesh.Corners(members[m]))
        {
          const double d = Dot(shape.Axis[w], mesh.Point(c));
          shape.Low[w] = std::min(shape.Low[w], d);
          shape.High[w] = std::max(shape.High[w], d);
        }
      }
      const double by = (w == 0 ? reach : across) + 2.0 * slack;
      shape.Low[w] -= by;
      shape.High[w] += by;
    }
    // Its box: the oriented box's corners, within the corners' box grown.
    constexpr double Far = std::numeric_limits<double>::infinity();
    double blo[3] = { Far, Far, Far };
    double bhi[3] = { -Far, -Far, -Far };
    for (int corner = 0; corner < 8; ++corner)
    {
      Vec3 p;
      for (int w = 0; w < 3; ++w)
      {
        p = p + ((corner >> w) & 1 ? shape.High[w] : shape.Low[w]) * shape.Axis[w];
      }
      for (int a = 0; a < 3; ++a)
      {
        blo[a] = std::min(blo[a], p[a] - slack);
        bhi[a] = std::max(bhi[a], p[a] + slack);
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      shape.Lo[a] = std::max(shape.Lo[a], blo[a]);
      shape.Hi[a] = std::min(shape.Hi[a], bhi[a]);
    }
    points = std::min(points, Volume(shape.Low, shape.High));
  }
  return points / (s.x * s.y * s.z);
}
} // namespace

Clusters ClustersOf(const TriangleMesh& mesh, const MeshTriangles& triangles, const Stars& stars,
  const std::vector<std::array<std::int32_t, 3>>& across, const Grid& grid, double reach,
  double slack, int threads)
{
  Clusters out;
  const std::size_t n = mesh.Triangles.size();
  ClusterMesh clusters{ mesh, triangles, stars, across, std::vector<Vec3>(n), {} };
  // The surface's area, summed a share of the triangles a thread.
  std::vector<double> areas(static_cast<std::size_t>(std::max(1, threads)), 0.0);
  Parallel(threads, static_cast<std::int64_t>(n),
    [&](int thread, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t t = begin; t < end; ++t)
      {
        const auto& tri = mesh.Triangles[static_cast<std::size_t>(t)];
        const Vec3& a = mesh.Points[static_cast<std::size_t>(tri[0])];
        const Vec3 c = Cross(mesh.Points[static_cast<std::size_t>(tri[1])] - a,
          mesh.Points[static_cast<std::size_t>(tri[2])] - a);
        clusters.Normal[static_cast<std::size_t>(t)] = Normalized(c);
        areas[static_cast<std::size_t>(thread)] += 0.5 * Norm(c);
      }
    });
  for (double a : areas)
  {
    out.Area += a;
  }
  clusters.AtVertex.resize(mesh.Points.size());
  Parallel(threads, static_cast<std::int64_t>(mesh.Points.size()),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      ConeScratch scratch;
      for (std::int64_t v = begin; v < end; ++v)
      {
        clusters.AtVertex[static_cast<std::size_t>(v)] =
          VertexConeOf(mesh, stars, clusters.Normal, v, scratch);
      }
    });
  // The clusters: runs of a few triangles in the order of their centroids
  // along a curve through space, each run ending where its box would grow
  // wider than two cells (where the curve jumps).
  std::vector<std::int32_t>& order = out.Order;
  {
    std::vector<std::uint64_t> keys;
    CurveOrder(mesh, threads, keys, order);
  }
  const Vec3& s = grid.Spacing;
  const double widest = 2.0 * std::max(s.x, std::max(s.y, s.z));
  std::vector<std::int64_t>& runs = out.Runs;
  runs.assign(1, 0);
  {
    double lo[3];
    double hi[3];
    for (std::size_t m = 0; m < n; ++m)
    {
      const auto& tri = mesh.Triangles[static_cast<std::size_t>(order[m])];
      const Vec3& p0 = mesh.Points[static_cast<std::size_t>(tri[0])];
      const Vec3& p1 = mesh.Points[static_cast<std::size_t>(tri[1])];
      const Vec3& p2 = mesh.Points[static_cast<std::size_t>(tri[2])];
      double tlo[3];
      double thi[3];
      for (int a = 0; a < 3; ++a)
      {
        tlo[a] = std::min(p0[a], std::min(p1[a], p2[a]));
        thi[a] = std::max(p0[a], std::max(p1[a], p2[a]));
      }
      bool fits = static_cast<std::int64_t>(m) - runs.back() < ClusterSize && m > 0;
      for (int a = 0; a < 3 && fits; ++a)
      {
        fits = std::max(hi[a], thi[a]) - std::min(lo[a], tlo[a]) <= widest;
      }
      if (m > 0 && !fits)
      {
        runs.push_back(static_cast<std::int64_t>(m));
      }
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = fits ? std::min(lo[a], tlo[a]) : tlo[a];
        hi[a] = fits ? std::max(hi[a], thi[a]) : thi[a];
      }
    }
    runs.push_back(static_cast<std::int64_t>(n));
  }
  const std::int64_t count = static_cast<std::int64_t>(runs.size()) - 1;
  out.Shapes.resize(static_cast<std::size_t>(count));
  std::vector<double> tries(static_cast<std::size_t>(count));
  Parallel(threads, count,
    [&](int, std::int64_t begin, std::int64_t end)
    {
      std::vector<Vec3> rays;
      std::vector<Vec3> pairs;
      for (std::int64_t c = begin; c < end; ++c)
      {
        const std::int64_t from = runs[static_cast<std::size_t>(c)];
        const int members = static_cast<int>(runs[static_cast<std::size_t>(c) + 1] - from);
        tries[static_cast<std::size_t>(c)] = members *
          ShapeOfCluster(clusters, order.data() + from, members, reach, slack, grid,
            out.Shapes[static_cast<std::size_t>(c)], rays, pairs);
      }
    });
  for (double t : tries)
  {
    out.Tries += t;
  }
  return out;
}

} // namespace fields
} // namespace physcam
