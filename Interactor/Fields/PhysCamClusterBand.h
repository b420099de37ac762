// SPDX-License-Identifier: BSD-3-Clause
// The clusters of the exact band (private to Interactor/Fields): where a
// mesh's triangles are many to a cell, a triangle's own regions hold almost
// no points, so the triangles are taken a few at a time. A point whose
// nearest triangle is in a cluster lies at its foot plus at most the band
// along a direction of the foot's feature: a face's normal, a direction in
// an edge's wedge, or in a vertex's cone. A cluster's region is its corners'
// box along the line of the mean of those directions, grown by the band
// along it and by the band times the sine of their widest angle to it across
// it; its points try the cluster's triangles (ClusterBand in
// PhysCamRegionBand.h scans them).
#ifndef PhysCamClusterBand_h
#define PhysCamClusterBand_h

#include "PhysCamDistanceField.h"
#include "PhysCamMeshFeatures.h"

#include <array>
#include <cstdint>
#include <vector>

namespace physcam
{
namespace fields
{
class MeshTriangles;

// The region of a cluster of triangles: a box, and within it (Oriented)
// the box along the axes Axis[0..2] from Low to High.
struct ClusterShape
{
  double Lo[3];
  double Hi[3];
  bool Oriented = false;
  Vec3 Axis[3];
  double Low[3];
  double High[3];
};

/// The directions from a vertex to the points whose foot it is: those
/// within the angle whose cosine and sine are Cos and Sin of the line of
/// Axis (both ways); none when Empty (a saddle), any when Wide.
struct VertexCone
{
  Vec3 Axis;
  double Cos = 1.0;
  double Sin = 0.0;
  bool Empty = true;
  bool Wide = false;
};

/// What VertexConeOf works in.
struct ConeScratch
{
  std::vector<std::int64_t> Ends;
  std::vector<Vec3> Edges;
  std::vector<Vec3> Rays;
  HullScratch Hull; // the edges seen along the fan's normal
};

/// Vertex id's cone (stars: the mesh's fans, normals: each triangle's unit
/// normal): the directions at an obtuse angle to each of its edges, as the
/// round cone about the mean of the cone's edges. They are found from the
/// hull of the edges seen along the fan's mean normal where every edge leans
/// away from it one way, else pair by pair (ConeExtents); none at a saddle.
VertexCone VertexConeOf(const TriangleMesh& mesh, const Stars& stars,
  const std::vector<Vec3>& normals, std::int64_t id, ConeScratch& scratch);

/// A mesh's clusters and their regions.
struct Clusters
{
  /// The triangles, cluster after cluster: cluster c is Order[Runs[c]] ..
  /// Order[Runs[c + 1] - 1].
  std::vector<std::int32_t> Order;
  std::vector<std::int64_t> Runs;
  std::vector<ClusterShape> Shapes;
  /// The regions' points times their triangles, summed (at most), and the
  /// surface's area.
  double Tries = 0.0;
  double Area = 0.0;
};

/// The clusters: runs of at most 8 triangles along their curve order
/// (CurveOrder), each at most 2 cells wide, and their regions out to reach,
/// grown by slack. A cluster that holds a border, a fin, a degenerate
/// triangle, or directions at 86° or more to their line, gets its corners'
/// box grown by reach.
Clusters ClustersOf(const TriangleMesh& mesh, const MeshTriangles& triangles, const Stars& stars,
  const std::vector<std::array<std::int32_t, 3>>& across, const Grid& grid, double reach,
  double slack, int threads);

} // namespace fields
} // namespace physcam

#endif
