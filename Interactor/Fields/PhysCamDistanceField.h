// SPDX-License-Identifier: BSD-3-Clause
/**
 * Distance from the points of a regular grid to the nearest surface of a
 * triangle mesh. Plain C++ (no VTK), in three passes:
 *
 * 1. Seeds: for every triangle, the exact point-triangle distance of each grid
 *    point within the band b of it (b at least r, the half diagonal of a grid
 *    cell), and which triangle is nearest. Every point within b of the
 *    surface is a seed and keeps its exact distance.
 * 2. The feature transform: the exact Euclidean distance transform to the
 *    seed points (Felzenszwalb and Huttenlocher's lower envelope of
 *    parabolas, one axis at a time, with the grid's spacing), carrying along
 *    the nearest seed's triangle.
 * 3. Every other point walks on the mesh from the better of its seed's
 *    triangle and the one its x-neighbour ended on (within a segment of 32
 *    points along x), to nearer triangles across edges and around vertices,
 *    while one is nearer, and looks around its triangle's corners before it
 *    stops; then rounds take the triangles of the neighbouring points where
 *    nearer and walk on from them (on a closed surface the six face
 *    neighbours, and within 12 r all 26; 26 and more where triangles have
 *    open edges: soups, borders) until nothing changes
 *    (Documentation/PHYSICS.md, "Distances to a mesh").
 *
 * Error bound beyond the band: the result is the distance to a triangle of
 * the mesh, so never below the exact distance d(p). Let q be the surface
 * point nearest to p and c* the grid point nearest to q (|c* - q| <= r, a
 * seed). The transform's seed c has |p - c| <= |p - c*| <= d(p) + r, and c's
 * triangle is within r of c, so the result is at most d(p) + 2r; the walk
 * only lowers it. Measured against brute force (Testing/Core/TestCollision.cxx
 * on triangle soups and spheres with bumps, Testing/Walkthrough on the
 * building) it is within 0.1 r, within 0.03 r on a sphere of 10⁶ triangles;
 * on the folded boundary of a brain (Colin27), a few points in a million are
 * up to 0.16 r off (Documentation/PHYSICS.md).
 *
 * Every pass runs on several threads (the seed pass on slabs of the grid,
 * so that no thread needs a copy of it; the walks and the rounds on runs of
 * blocks, segments of 32 points along x in tiles of 8 z-planes, so that
 * neighbouring points, which walk to the same triangles, read them from the
 * cache); the seed pass reports
 * progress and can be aborted. The result does not depend on the number of
 * threads (Testing/Core/TestCollision.cxx, TheSameFieldOnAnyNumberOfThreads).
 */
#ifndef PhysCamDistanceField_h
#define PhysCamDistanceField_h

#include "PhysCamMath.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace physcam
{

/// An axis-aligned grid of points: point (i, j, k) at Origin + Spacing ⊙ (i, j, k).
struct Grid
{
  int Dimensions[3] = { 0, 0, 0 };
  Vec3 Origin;
  Vec3 Spacing{ 1.0, 1.0, 1.0 };
};

struct TriangleMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<std::int64_t, 3>> Triangles;
};

/// Where on a triangle the point nearest to p lies.
enum class TriangleFeature
{
  Face,
  VertexA,
  VertexB,
  VertexC,
  EdgeAB,
  EdgeBC,
  EdgeCA,
  Degenerate ///< the triangle has no area: the nearest of its edges
};

/// Exact distance from p to the triangle (a, b, c), degenerate triangles
/// included; feature, when given, tells where the nearest point lies, and
/// closest, when given, is that point.
double PointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
  TriangleFeature* feature = nullptr, Vec3* closest = nullptr);

/// "" when every triangle names points of the mesh, at finite places; else
/// the first triangle that does not.
std::string ValidateMesh(const TriangleMesh& mesh);

/// The memory ComputeDistanceField needs for grid, bytes (its result included).
std::uint64_t DistanceFieldBytes(const Grid& grid);

/**
 * Fills distance (x fastest) with the distance of every grid point to the
 * mesh; points farther than the grid allows to tell (no triangle at all) get
 * +infinity. progress(fraction in [0, 1]) is called now and then from the
 * calling thread; when it returns false the computation stops and the
 * function returns false. threads <= 0: as many as the hardware has. A mesh
 * that ValidateMesh refuses gives false and an empty distance.
 */
bool ComputeDistanceField(const TriangleMesh& mesh, const Grid& grid, std::vector<float>& distance,
  const std::function<bool(double)>& progress = nullptr, int threads = 0);

/// How ComputeDistanceField works.
struct DistanceFieldOptions
{
  /// Scene units: every point within this distance of the surface gets its
  /// exact distance (at least half a cell diagonal, whatever is asked).
  double ExactBand = 0.0;
  /// threads <= 0: as many as the hardware has.
  int Threads = 0;
  /// Negative inside: the mesh must be closed and consistently oriented
  /// (CheckClosed says so; MergeCoincidentPoints joins faces that only share
  /// places). The sign comes from the pseudo-normal at the nearest feature.
  bool Signed = false;
};

/// "" when every edge of the mesh is shared by exactly two triangles that run
/// it in opposite directions (a closed, consistently oriented surface), else
/// what is wrong, with how many edges.
std::string CheckClosed(const TriangleMesh& mesh);

/// The mesh with points at exactly the same place made one (faces of boxes
/// that repeat their corners, as vtkCubeSource's, then share their edges).
TriangleMesh MergeCoincidentPoints(const TriangleMesh& mesh);

/// As above, with options.
bool ComputeDistanceField(const TriangleMesh& mesh, const Grid& grid, std::vector<float>& distance,
  const std::function<bool(double)>& progress, const DistanceFieldOptions& options);

} // namespace physcam

#endif
