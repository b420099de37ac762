// SPDX-License-Identifier: BSD-3-Clause
// The fans, the triangles across the edges and the cones of directions of a
// mesh (PhysCamMeshFeatures.h).
#include "PhysCamMeshFeatures.h"

#include "PhysCamParallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace physcam
{
namespace fields
{

Stars StarsOf(const TriangleMesh& mesh)
{
  Stars stars;
  const std::size_t vertices = mesh.Points.size();
  stars.First.assign(vertices + 1, 0);
  stars.Triangles.resize(3 * mesh.Triangles.size());
  for (const auto& t : mesh.Triangles)
  {
    for (std::int64_t v : t)
    {
      ++stars.First[static_cast<std::size_t>(v) + 1];
    }
  }
  for (std::size_t v = 0; v < vertices; ++v)
  {
    stars.First[v + 1] += stars.First[v];
  }
  std::vector<std::int64_t> fill(stars.First.begin(), stars.First.end() - 1);
  for (std::size_t n = 0; n < mesh.Triangles.size(); ++n)
  {
    for (std::int64_t v : mesh.Triangles[n])
    {
      stars.Triangles[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] =
        static_cast<std::int32_t>(n);
    }
  }
  return stars;
}

std::vector<std::array<std::int32_t, 3>> AcrossEdges(
  const TriangleMesh& mesh, const Stars& stars, int threads)
{
  std::vector<std::array<std::int32_t, 3>> across(mesh.Triangles.size(), { -1, -1, -1 });
  Parallel(threads, static_cast<std::int64_t>(mesh.Triangles.size()),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t t = begin; t < end; ++t)
      {
        const auto& tri = mesh.Triangles[static_cast<std::size_t>(t)];
        for (int e = 0; e < 3; ++e)
        {
          const std::int64_t u = tri[e];
          const std::int64_t v = tri[(e + 1) % 3];
          if (u == v)
          {
            continue;
          }
          for (std::int64_t a = stars.First[static_cast<std::size_t>(u)];
               a < stars.First[static_cast<std::size_t>(u) + 1]; ++a)
          {
            const std::int32_t other = stars.Triangles[static_cast<std::size_t>(a)];
            const auto& o = mesh.Triangles[static_cast<std::size_t>(other)];
            if (other != t && (o[0] == v || o[1] == v || o[2] == v))
            {
              across[static_cast<std::size_t>(t)][static_cast<std::size_t>(e)] = other;
              break;
            }
          }
        }
      }
    });
  return across;
}

void FanEdges(const TriangleMesh& mesh, const Stars& stars, std::int64_t id,
  std::vector<std::int64_t>& ends, std::vector<Vec3>& edges)
{
  ends.clear();
  for (std::int64_t a = stars.First[static_cast<std::size_t>(id)];
       a < stars.First[static_cast<std::size_t>(id) + 1]; ++a)
  {
    for (std::int64_t end :
      mesh.Triangles[static_cast<std::size_t>(stars.Triangles[static_cast<std::size_t>(a)])])
    {
      if (end != id)
      {
        ends.push_back(end);
      }
    }
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  const Vec3& at = mesh.Points[static_cast<std::size_t>(id)];
  edges.clear();
  for (std::int64_t end : ends)
  {
    const Vec3 edge = mesh.Points[static_cast<std::size_t>(end)] - at;
    if (Norm(edge) > 0.0)
    {
      edges.push_back(Normalized(edge));
    }
  }
}

int EdgeOf(const std::array<std::int64_t, 3>& tri, std::int64_t u, std::int64_t v)
{
  for (int e = 0; e < 3; ++e)
  {
    const std::int64_t p = tri[e];
    const std::int64_t q = tri[(e + 1) % 3];
    if ((p == u && q == v) || (p == v && q == u))
    {
      return e;
    }
  }
  return -1;
}

std::int32_t AcrossOf(const TriangleMesh& mesh,
  const std::vector<std::array<std::int32_t, 3>>& across,
  std::int32_t o, std::int64_t u, std::int64_t v)
{
  const int e = EdgeOf(mesh.Triangles[static_cast<std::size_t>(o)], u, v);
  return e < 0 ? -1 : across[static_cast<std::size_t>(o)][static_cast<std::size_t>(e)];
}

// The direction within a triangle's plane, across its edge from `from` along
// unit `along`, towards its corner `opposite`, of length 1.
Vec3 Inward(const Vec3& from, const Vec3& along, const Vec3& opposite)
{
  const Vec3 w = opposite - from;
  return Normalized(w - Dot(w, along) * along);
}

Vec3 UnitAcross(const Vec3& unit)
{
  const Vec3 size{ std::abs(unit.x), std::abs(unit.y), std::abs(unit.z) };
  Vec3 other;
  other[size.x <= size.y ? (size.x <= size.z ? 0 : 2) : (size.y <= size.z ? 1 : 2)] = 1.0;
  return Normalized(Cross(unit, other));
}

// A vertex's cone's edges from the hull of its edges seen along the axis,
// where they all lean away from it (the header says how).
bool HullRays(
  const std::vector<Vec3>& edges, const Vec3& axis, std::vector<Vec3>& rays, HullScratch& scratch)
{
  std::vector<HullScratch::Point2>& flat = scratch.Flat;
  std::vector<int>& order = scratch.Order;
  std::vector<int>& hull = scratch.Hull;
  rays.clear();
  const std::size_t k = edges.size();
  if (k < 3)
  {
    return false;
  }
  double lean = 0.0;
  for (const Vec3& e : edges)
  {
    lean += Dot(e, axis);
  }
  const Vec3 up = lean < 0.0 ? axis : -axis; // every edge below it
  const Vec3 u = UnitAcross(up);
  const Vec3 v = Cross(up, u);
  flat.clear();
  for (const Vec3& e : edges)
  {
    const double below = -Dot(e, up);
    if (!(below > 1e-9))
    {
      return false;
    }
    flat.push_back({ Dot(e, u) / below, Dot(e, v) / below });
  }
  // The hull, counter-clockwise (Andrew's monotone chain), with no point
  // on a side between two corners.
  order.resize(k);
  for (std::size_t m = 0; m < k; ++m)
  {
    order[m] = static_cast<int>(m);
  }
  std::sort(order.begin(), order.end(),
    [&flat](int a, int b)
    { return flat[a].X < flat[b].X || (flat[a].X == flat[b].X && flat[a].Y < flat[b].Y); });
  const auto turn = [&flat](int o, int a, int b)
  {
    return (flat[a].X - flat[o].X) * (flat[b].Y - flat[o].Y) -
      (flat[a].Y - flat[o].Y) * (flat[b].X - flat[o].X);
  };
  hull.clear();
  for (int pass = 0; pass < 2; ++pass)
  {
    const std::size_t base = hull.size();
    for (std::size_t m = 0; m < k; ++m)
    {
      const int p = order[pass == 0 ? m : k - 1 - m];
      while (hull.size() >= base + 2 && !(turn(hull[hull.size() - 2], hull.back(), p) > 0.0))
      {
        hull.pop_back();
      }
      hull.push_back(p);
    }
    hull.pop_back(); // each chain's last point begins the other
  }
  const std::size_t corners = hull.size();
  if (corners < 3)
  {
    return false;
  }
  for (std::size_t m = 0; m < corners; ++m)
  {
    const Vec3& a = edges[static_cast<std::size_t>(hull[m])];
    const Vec3& b = edges[static_cast<std::size_t>(hull[(m + 1) % corners])];
    Vec3 r = Cross(a, b);
    if (!(Norm(r) > 1e-12))
    {
      return false;
    }
    r = Normalized(r);
    if (Dot(r, edges[static_cast<std::size_t>(hull[(m + 2) % corners])]) > 0.0)
    {
      r = -r;
    }
    for (const Vec3& e : edges)
    {
      if (Dot(r, e) > 1e-9)
      {
        return false;
      }
    }
    rays.push_back(r);
  }
  return true;
}

bool RoundConeExtents(const std::vector<Vec3>& rays, double low[3], double high[3])
{
  Vec3 mean;
  for (const Vec3& r : rays)
  {
    mean = mean + r;
  }
  const double length = Norm(mean);
  double cosine = 1.0;
  for (const Vec3& r : rays)
  {
    cosine = std::min(cosine, length > 0.0 ? Dot(r, mean) / length : -1.0);
  }
  cosine -= 1e-9;
  if (!(cosine > 0.17)) // not within 80° of the mean
  {
    return false;
  }
  const Vec3 c = (1.0 / length) * mean;
  const double sine = std::sqrt(std::max(0.0, 1.0 - cosine * cosine));
  for (int a = 0; a < 3; ++a)
  {
    // The largest cosine of an angle to the axis within the round cone.
    const double at = std::sqrt(std::max(0.0, 1.0 - c[a] * c[a]));
    high[a] = std::max(high[a], c[a] >= cosine ? 1.0 : c[a] * cosine + at * sine);
    low[a] = std::min(low[a], -c[a] >= cosine ? -1.0 : -(-c[a] * cosine + at * sine));
  }
  return true;
}

// How far along each axis, down (low) and up (high), the unit directions d
// with d·n <= 0 for every n of normals reach, among those across along
// (along: 0 for the directions of all space): the extents of a cone of
// directions, for the box of a region; false when the cone is its apex
// alone. rays is scratch.
//
// The cone's edges come first: a cone that is more than its apex, with two
// normals that are not parallel, has one (a pointed cone its extreme rays,
// any other the line it holds), so when none counts the cone is its apex
// alone (a saddle's vertex, which is nearest to no point). A pointed cone is
// the hull of its edges, so it lies within the round cone about their mean
// that holds them all, whose extents are a cosine each. Any other cone (or
// one wider than 80° from the mean) takes the extremes of a linear function
// over the cone cut by the unit ball: at the apex, an edge, the axis's own
// direction or its projection onto a side of the cone, each that the cone
// holds (to 1e-9).
bool ConeExtents(const std::vector<Vec3>& normals, const Vec3* along, double low[3], double high[3],
  std::vector<Vec3>& rays)
{
  constexpr double Within = 1e-9;
  for (int a = 0; a < 3; ++a)
  {
    low[a] = 0.0;
    high[a] = 0.0;
  }
  // v and -v at once: each counts when every normal is at least a right
  // angle from it; those that count are added to the extents (and to rays
  // when given).
  const auto both = [&](const Vec3& v, std::vector<Vec3>* found)
  {
    // |t| <= Within·|v| as t² <= Within²·|v|²: no root until v counts.
    const double length2 = Dot(v, v);
    if (!(length2 > 1e-24))
    {
      return false;
    }
    const double within2 = Within * Within * length2;
    bool plus = true;
    bool minus = true;
    for (const Vec3& n : normals)
    {
      const double t = Dot(v, n);
      const bool small = t * t <= within2;
      plus = plus && (t <= 0.0 || small);
      minus = minus && (t >= 0.0 || small);
      if (!plus && !minus)
      {
        return false;
      }
    }
    const Vec3 d = (1.0 / std::sqrt(length2)) * v;
    for (int sign = 0; sign < 2; ++sign)
    {
      if (sign == 0 ? !plus : !minus)
      {
        continue;
      }
      const Vec3 u = sign == 0 ? d : -d;
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], u[a]);
        high[a] = std::max(high[a], u[a]);
      }
      if (found)
      {
        found->push_back(u);
      }
    }
    return true;
  };
  rays.clear();
  bool parallel = true;
  for (std::size_t i = 0; i < normals.size(); ++i)
  {
    if (along)
    {
      parallel = false;
      both(Cross(*along, normals[i]), &rays);
      continue;
    }
    for (std::size_t j = i + 1; j < normals.size(); ++j)
    {
      const Vec3 c = Cross(normals[i], normals[j]);
      parallel = parallel && !(Dot(c, c) > 1e-24);
      both(c, &rays);
    }
  }
  if (!parallel && rays.empty())
  {
    return false;
  }
  if (!parallel && RoundConeExtents(rays, low, high))
  {
    return true;
  }
  for (int a = 0; a < 3; ++a)
  {
    Vec3 axis;
    axis[a] = 1.0;
    if (along) // within the plane across along
    {
      axis = axis - (*along)[a] * *along;
    }
    both(axis, nullptr);
    for (const Vec3& n : normals)
    {
      both(axis - Dot(axis, n) * n, nullptr);
    }
  }
  return true;
}

} // namespace fields
} // namespace physcam
