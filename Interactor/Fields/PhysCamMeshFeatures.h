// SPDX-License-Identifier: BSD-3-Clause
// What the exact band reads of a mesh's features (private to
// Interactor/Fields): the triangles around each vertex, the triangle across
// each edge, the direction across an edge within a triangle, and the cone of
// directions that a set of normals leaves, for the regions' boxes
// (PhysCamRegionBand) and the clusters' directions (PhysCamClusterBand).
#ifndef PhysCamMeshFeatures_h
#define PhysCamMeshFeatures_h

#include "PhysCamDistanceField.h"

#include <array>
#include <cstdint>
#include <vector>

namespace physcam
{
namespace fields
{
/// The triangles around each vertex of a mesh, in the order of their ids:
/// vertex v's are Triangles[First[v]] .. Triangles[First[v + 1] - 1] (a
/// triangle that names v twice is there twice).
struct Stars
{
  std::vector<std::int64_t> First;
  std::vector<std::int32_t> Triangles;
};
Stars StarsOf(const TriangleMesh& mesh);

/// Across each edge e of each triangle (from corner e to corner e + 1), the
/// first other triangle in the fan of its first end that has both its ends;
/// -1 on a border.
std::vector<std::array<std::int32_t, 3>> AcrossEdges(
  const TriangleMesh& mesh, const Stars& stars, int threads);

/// The edges of vertex id's fan (stars: StarsOf), as unit directions from
/// it to each other corner of its triangles, once each, in the order of the
/// corners' ids; a corner at the vertex's own place gives none. ends is
/// scratch (the corners).
void FanEdges(const TriangleMesh& mesh, const Stars& stars, std::int64_t id,
  std::vector<std::int64_t>& ends, std::vector<Vec3>& edges);

/// The edge of a triangle (its corners tri) that runs between u and v,
/// either way: e for the edge from corner e to corner e + 1; -1 none.
int EdgeOf(const std::array<std::int64_t, 3>& tri, std::int64_t u, std::int64_t v);

/// Across the edge (u, v) of triangle o (AcrossEdges): the triangle across
/// names, -1 when o has no such edge or the edge is a border.
std::int32_t AcrossOf(const TriangleMesh& mesh,
  const std::vector<std::array<std::int32_t, 3>>& across,
  std::int32_t o, std::int64_t u, std::int64_t v);

/// The corner of a triangle (its corners tri) that is neither u nor v.
inline std::int64_t ThirdOf(const std::array<std::int64_t, 3>& tri, std::int64_t u, std::int64_t v)
{
  return tri[0] != u && tri[0] != v ? tri[0] : (tri[1] != u && tri[1] != v ? tri[1] : tri[2]);
}

/// The direction within a triangle's plane, across its edge from `from`
/// along unit `along`, towards its corner `opposite`, of length 1.
Vec3 Inward(const Vec3& from, const Vec3& along, const Vec3& opposite);

/// A unit direction across unit: from the grid's axis it is least along.
Vec3 UnitAcross(const Vec3& unit);

/// What HullRays works in.
struct HullScratch
{
  struct Point2
  {
    double X;
    double Y;
  };
  std::vector<Point2> Flat; // the edges seen along the axis
  std::vector<int> Order;   // Flat's points sorted
  std::vector<int> Hull;
};

/// The edges of the cone of directions at an obtuse angle to each of edges
/// (unit), when every edge leans away from axis (unit), one way or the other
/// (false otherwise, or when the rays do not hold every edge to their side).
/// The edges' cone is then pointed, and its faces are the sides of the
/// convex hull of the edges seen along the axis (their central projection
/// onto a plane across it); each face's normal, turned away from the edges,
/// is an edge of the vertex's cone.
bool HullRays(
  const std::vector<Vec3>& edges, const Vec3& axis, std::vector<Vec3>& rays, HullScratch& scratch);

/// Widens low and high (the extents along each axis, as ConeExtents gives
/// them) by the round cone about the mean of rays (unit) that holds them
/// all: false, and nothing widened, when that cone is wider than 80°.
bool RoundConeExtents(const std::vector<Vec3>& rays, double low[3], double high[3]);

/// How far along each axis, down (low) and up (high), the unit directions d
/// with d·n <= 0 for every n of normals reach, among those across along
/// (along: nullptr for the directions of all space): the extents of a cone
/// of directions; false when the cone is its apex alone. rays gets the
/// cone's edges (none when the normals are all parallel).
bool ConeExtents(const std::vector<Vec3>& normals, const Vec3* along, double low[3], double high[3],
  std::vector<Vec3>& rays);

} // namespace fields
} // namespace physcam

#endif
