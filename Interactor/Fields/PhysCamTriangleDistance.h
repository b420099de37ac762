// SPDX-License-Identifier: BSD-3-Clause
// The exact distance from a point to a triangle, inline for the passes that
// ask it millions of times, the form of a triangle that the tree's search
// keeps, with its box, and the rule of every search for the nearest one
// (private to Interactor/Fields).
#ifndef PhysCamTriangleDistance_h
#define PhysCamTriangleDistance_h

#include "PhysCamDistanceField.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace physcam
{
namespace fields
{
// Whether the triangle with edges ab and ac from its first corner is
// degenerate: two corners in one place, or all three on a line.
inline bool IsDegenerate(const Vec3& ab, const Vec3& ac)
{
  const Vec3 normal = Cross(ab, ac);
  return Dot(normal, normal) <= 1e-24 * Dot(ab, ab) * Dot(ac, ac);
}

// The squared distance from p to the triangle (a, b, c), which is not
// degenerate, its nearest feature in where and its nearest point in x.
// The closest point by Voronoi regions of the triangle (vertices, edges,
// face), in barycentric terms: with ab = b - a, ac = c - a, ap = p - a,
// d1 = ab·ap, d2 = ac·ap, ...; each region's test is a sign of these dots.
#if defined(__GNUC__)
#define PHYSCAM_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define PHYSCAM_ALWAYS_INLINE inline
#endif
PHYSCAM_ALWAYS_INLINE double ProperTriangleDistance2(
  const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, TriangleFeature& where, Vec3& x)
{
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = Dot(ab, ap);
  const double d2 = Dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    where = TriangleFeature::VertexA;
    x = a;
    return Dot(ap, ap);
  }
  const Vec3 bp = p - b;
  const double d3 = Dot(ab, bp);
  const double d4 = Dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    where = TriangleFeature::VertexB;
    x = b;
    return Dot(bp, bp);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double denominator = d1 - d3;
    const double v = denominator > 0.0 ? d1 / denominator : 0.0;
    where = TriangleFeature::EdgeAB;
    x = a + v * ab;
    const Vec3 e = ap - v * ab;
    return Dot(e, e);
  }
  const Vec3 cp = p - c;
  const double d5 = Dot(ab, cp);
  const double d6 = Dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    where = TriangleFeature::VertexC;
    x = c;
    return Dot(cp, cp);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double denominator = d2 - d6;
    const double w = denominator > 0.0 ? d2 / denominator : 0.0;
    where = TriangleFeature::EdgeCA;
    x = a + w * ac;
    const Vec3 e = ap - w * ac;
    return Dot(e, e);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double denominator = (d4 - d3) + (d5 - d6);
    const double w = denominator > 0.0 ? (d4 - d3) / denominator : 0.0;
    where = TriangleFeature::EdgeBC;
    x = b + w * (c - b);
    const Vec3 e = bp - w * (c - b);
    return Dot(e, e);
  }
  const double sum = va + vb + vc;
  const double v = vb / sum;
  const double w = vc / sum;
  where = TriangleFeature::Face;
  x = a + v * ab + w * ac;
  const Vec3 e = ap - v * ab - w * ac;
  return Dot(e, e);
}

/// The squared distance from p to a triangle that may be degenerate (then
/// the union of its edges).
PHYSCAM_ALWAYS_INLINE double TriangleDistance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
  bool degenerate, TriangleFeature& where, Vec3& x)
{
  if (!degenerate)
  {
    return ProperTriangleDistance2(p, a, b, c, where, x);
  }
  double best = std::numeric_limits<double>::infinity();
  const auto segment = [&p, &best, &x](const Vec3& s, const Vec3& e)
  {
    const Vec3 d = e - s;
    const double l2 = Dot(d, d);
    const double t = l2 > 0.0 ? std::min(1.0, std::max(0.0, Dot(p - s, d) / l2)) : 0.0;
    const Vec3 y = s + t * d;
    const Vec3 py = p - y;
    const double distance2 = Dot(py, py);
    if (distance2 < best)
    {
      best = distance2;
      x = y;
    }
  };
  where = TriangleFeature::Degenerate;
  segment(a, b);
  segment(b, c);
  segment(a, c);
  return best;
}

/// The squared distance alone, for the searches.
PHYSCAM_ALWAYS_INLINE double TriangleDistance2(
  const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, bool degenerate)
{
  TriangleFeature where;
  Vec3 x;
  return TriangleDistance2(p, a, b, c, degenerate, where, x);
}

/// Whether triangle t of mesh is degenerate (IsDegenerate).
inline bool IsDegenerateTriangle(const TriangleMesh& mesh, std::size_t t)
{
  const auto& tri = mesh.Triangles[t];
  const Vec3& a = mesh.Points[static_cast<std::size_t>(tri[0])];
  return IsDegenerate(
    mesh.Points[static_cast<std::size_t>(tri[1])] - a, mesh.Points[static_cast<std::size_t>(tri[2])] - a);
}

/// A triangle as the tree keeps it, 16 bytes: its corners, read from the
/// mesh's points, and its id, with bit 31 set when it is degenerate.
struct TriangleSlot
{
  std::int32_t Corner[3];
  std::uint32_t Tag;

  static TriangleSlot Of(const TriangleMesh& mesh, std::size_t t)
  {
    TriangleSlot slot;
    for (int v = 0; v < 3; ++v)
    {
      slot.Corner[v] = static_cast<std::int32_t>(mesh.Triangles[t][static_cast<std::size_t>(v)]);
    }
    slot.Tag = static_cast<std::uint32_t>(t) | (IsDegenerateTriangle(mesh, t) ? 0x80000000u : 0u);
    return slot;
  }

  std::int32_t Id() const { return static_cast<std::int32_t>(Tag & 0x7fffffffu); }

  /// The squared distance from p to the triangle.
  PHYSCAM_ALWAYS_INLINE double Distance2(const std::vector<Vec3>& points, const Vec3& p) const
  {
    return TriangleDistance2(p, points[static_cast<std::size_t>(Corner[0])],
      points[static_cast<std::size_t>(Corner[1])], points[static_cast<std::size_t>(Corner[2])],
      (Tag & 0x80000000u) != 0);
  }
};

/// The searches' rule: the triangle id at squared distance d2 becomes the
/// nearest (found, at bound2) when it is nearer, or as near and lower (of
/// triangles at one distance the lowest: the answer depends on neither the
/// search's order nor the shape of what it searches).
inline void TakeNearer(double d2, std::int32_t id, double& bound2, std::int32_t& found)
{
  if (d2 < bound2 || (d2 == bound2 && found >= 0 && id < found))
  {
    bound2 = d2;
    found = id;
  }
}

/// The box of the slots [first, end), in floats rounded outward, so that it
/// is never nearer to a point than the triangles in it.
inline void SlotsBox(const std::vector<Vec3>& points, const TriangleSlot* first,
  const TriangleSlot* end, float low[3], float high[3])
{
  double lo[3] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (const TriangleSlot* slot = first; slot != end; ++slot)
  {
    for (int v = 0; v < 3; ++v)
    {
      const Vec3& corner = points[static_cast<std::size_t>(slot->Corner[v])];
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], corner[a]);
        hi[a] = std::max(hi[a], corner[a]);
      }
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    low[a] = std::nextafter(static_cast<float>(lo[a]), -std::numeric_limits<float>::infinity());
    high[a] = std::nextafter(static_cast<float>(hi[a]), std::numeric_limits<float>::infinity());
  }
}

/// The triangles of a mesh by their ids, for the distance from a point to
/// one of them (which of them are degenerate is a bit each).
class MeshTriangles
{
public:
  MeshTriangles(const TriangleMesh& mesh)
    : Mesh(mesh)
    , Degenerate((mesh.Triangles.size() + 63) / 64, 0)
  {
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      if (IsDegenerateTriangle(mesh, t))
      {
        Degenerate[t >> 6] |= std::uint64_t{ 1 } << (t & 63);
      }
    }
  }

  /// Whether triangle t is degenerate (IsDegenerate).
  bool IsDegenerate(std::int32_t t) const
  {
    const std::size_t n = static_cast<std::size_t>(t);
    return ((Degenerate[n >> 6] >> (n & 63)) & 1) != 0;
  }

  /// The squared distance from p to triangle t.
  double Distance2(const Vec3& p, std::int32_t t) const
  {
    const auto& tri = Mesh.Triangles[static_cast<std::size_t>(t)];
    return TriangleDistance2(p, Mesh.Points[static_cast<std::size_t>(tri[0])],
      Mesh.Points[static_cast<std::size_t>(tri[1])], Mesh.Points[static_cast<std::size_t>(tri[2])],
      IsDegenerate(t));
  }

  /// The squared distance from p to triangle t, and the triangle's point
  /// nearest to p in x.
  double Distance2(const Vec3& p, std::int32_t t, Vec3& x, TriangleFeature& where) const
  {
    const auto& tri = Mesh.Triangles[static_cast<std::size_t>(t)];
    return TriangleDistance2(p, Mesh.Points[static_cast<std::size_t>(tri[0])],
      Mesh.Points[static_cast<std::size_t>(tri[1])], Mesh.Points[static_cast<std::size_t>(tri[2])],
      IsDegenerate(t), where, x);
  }

private:
  const TriangleMesh& Mesh;
  std::vector<std::uint64_t> Degenerate;
};
} // namespace fields
} // namespace physcam

#endif
