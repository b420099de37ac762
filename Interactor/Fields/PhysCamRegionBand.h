// SPDX-License-Identifier: BSD-3-Clause
// The exact band of a distance field from the triangles' regions (private to
// Interactor/Fields).
//
// The nearest point q of the surface to a grid point p lies on a face, an
// edge or a vertex, and p - q is then normal to the surface there: p lies in
// that feature's region. A face's region is the prism over it along its
// normal, an edge's the wedge between its faces' planes on the side they
// turn away from, a vertex's the cone of the directions that make an obtuse
// angle with each of its edges; each is cut at the band. Instead of searching
// the triangles near each point, the pass goes the other way: each region is
// scan converted, row by row of the grid, and the points in it try the
// triangles of its feature (the face's, the edge's two, the vertex's fan).
// Every triangle that can be nearest to a point is tried there, and a point
// tries a few triangles where a search reads a dozen. Each point keeps, of
// the triangles it tried, the nearest, and of those at one distance the
// lowest: the answer of a search over all the triangles, to the bit.
//
// The regions are grown by a hair (1e-5 of a cell), which more than covers
// the rounding of their planes and of the distances. A feature whose
// neighbours are not known (an open border, a vertex repeated at one place,
// a degenerate triangle) gets a larger region: more points try it, none
// misses it. A degenerate triangle's region is its box grown by the band.
#ifndef PhysCamRegionBand_h
#define PhysCamRegionBand_h

#include "PhysCamBandBlocks.h"
#include "PhysCamDistanceField.h"
#include "PhysCamMeshFeatures.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace physcam
{
namespace fields
{
class MeshTriangles;

enum class BandOutcome
{
  Done,
  Aborted,  ///< progress asked to stop
  Unsuited ///< a band so wide that the grid holds fewer than 3 slabs: nothing done
};

/// The exact band: every grid point whose nearest triangle is nearer than
/// sqrt(reach2) gets, in distance, the distance to it (as a float) and, in
/// nearest, which triangle it is; the others are left as they are (+infinity
/// and -1). With marked, only the points of its marked blocks (blocks: how
/// many along each axis). The z-planes are handed to the threads in slabs
/// of at least the planes a triangle's regions span. Once the band is known
/// to suit the grid, across gets AcrossEdges(mesh), which the sign reads too.
BandOutcome RegionBand(const TriangleMesh& mesh, const MeshTriangles& triangles, const Grid& grid,
  double reach2, const Blocks* marked, const int blocks[3], int threads,
  const std::function<bool(double)>& progress, float* distance, std::vector<std::int32_t>& nearest,
  std::vector<std::array<std::int32_t, 3>>& across);

/// The exact band as RegionBand gives it, from clusters of a few triangles
/// near each other (for meshes of many triangles to a cell, whose regions
/// hold almost no points): each cluster's region holds every direction its
/// faces', edges' and vertices' regions take from them (a box along their
/// mean normal, as wide as their widest angle to it allows), and its points
/// try its triangles. Unsuited, with nothing done to distance and nearest,
/// when the regions' points times their triangles would be more than
/// mostTries times the points of the band (its area times its width), or
/// the band too wide for 3 slabs; across gets AcrossEdges(mesh) either way.
BandOutcome ClusterBand(const TriangleMesh& mesh, const MeshTriangles& triangles, const Grid& grid,
  double reach2, double mostTries, int threads, const std::function<bool(double)>& progress,
  float* distance, std::vector<std::int32_t>& nearest, std::vector<std::array<std::int32_t, 3>>& across);

} // namespace fields
} // namespace physcam

#endif
