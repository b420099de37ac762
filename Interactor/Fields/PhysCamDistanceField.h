// SPDX-License-Identifier: BSD-3-Clause
/**
 * Distance from the points of a regular grid to the nearest surface of a
 * triangle mesh. Plain C++ (no VTK), in two tiers and named passes:
 *
 * - The exact band: every grid point within the band b of the surface gets
 *   its exact distance (to float precision) and the triangle it is nearest
 *   to. b is ExactBand, and at least 3 cells (3 times the largest spacing).
 *   The passes: whether the triangles are small and few to a cell, as a
 *   volume's boundary is (PhysCamCellBins.h); then the exact nearest
 *   triangle of each point within b from the triangles' regions (each
 *   face's prism, edge's wedge and vertex's cone scan converted, its points
 *   trying its triangles: PhysCamRegionBand.h); else, for many small
 *   triangles to a cell on a smooth surface, the same from clusters of a few
 *   triangles, each region holding every direction of its faces, edges and
 *   vertices (ClusterBand); else the blocks of 2³ points that come within b
 *   of a triangle's box (MarkBandBlocks, large triangles cut first) and, in
 *   them, a point at a time, the nearest triangle from a tree of boxes
 *   (PhysCamTriangleTree.h, ExactBand): the same triangle either way.
 * - Beyond the band, the far tier: the distance to the triangle of the band
 *   point nearest to the point, found by one separable feature transform
 *   seeded by the band (PhysCamFarField.h), linear in the grid's points.
 *
 * The far tier's promise, for a point p at exact distance d(p) > b whose
 * nearest surface point lies within the grid: the value is never below d(p)
 * (it is the distance to a triangle of the mesh), and above it by less than
 * r, the half diagonal of a cell, on every surface of the tests (smooth and
 * folded closed surfaces, soups, the building, Colin27); the bound that holds
 * for any surface is 2r. Of triangles at one distance the lowest is taken,
 * so the field depends on neither the threads nor the tree's shape. Signed,
 * its sign is the nearest band point's, which is exact: a band of more than
 * 2r puts the nearest band point on p's side.
 * Derivations and the measured figures: Documentation/PHYSICS.md, "Distances
 * to a mesh".
 *
 * Every pass runs on several threads; the band reports progress and can be
 * aborted. The result does not depend on the number of threads
 * (Testing/Core/TestCollision.cxx, TheSameFieldOnAnyNumberOfThreads).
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

  /// Point (i, j, k).
  Vec3 Point(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    return { Origin.x + i * Spacing.x, Origin.y + j * Spacing.y, Origin.z + k * Spacing.z };
  }
  /// Point n, x fastest.
  Vec3 Point(std::int64_t n) const
  {
    const std::int64_t nx = Dimensions[0];
    const std::int64_t plane = nx * Dimensions[1];
    return Point(n % nx, (n / nx) % Dimensions[1], n / plane);
  }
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

/// The memory ComputeDistanceField needs for grid, bytes (its result
/// included; the mesh's bins and regions, or its tree, add about 40 bytes a
/// triangle beside it).
std::uint64_t DistanceFieldBytes(const Grid& grid);

/// The width of the exact band ComputeDistanceField keeps on grid when
/// exactBand is asked: exactBand, and at least 3 cells (3 times the largest
/// spacing).
double DistanceFieldBand(const Grid& grid, double exactBand);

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
  /// exact distance (at least 3 cells, whatever is asked: DistanceFieldBand).
  double ExactBand = 0.0;
  /// threads <= 0: as many as the hardware has.
  int Threads = 0;
  /// The band's nearest triangles from the triangles' regions when they are
  /// small and few to a cell (a volume's boundary: one cell each), from
  /// clusters of them when they are many to a cell on a smooth surface,
  /// else from a tree of boxes; false: always the tree. Either way the same
  /// field.
  bool BinTriangles = true;
  /// Negative inside: the mesh must be closed and consistently oriented
  /// (CheckClosed says so; MergeCoincidentPoints joins faces that only share
  /// places). The sign comes from the pseudo-normal at the nearest feature.
  bool Signed = false;
  /// Beyond the band, the points far from the surface (40 half cell
  /// diagonals r and more) take the distance to the nearest foot of their
  /// cell's corners on the lattice of every second point, where it agrees
  /// with the corners' values: never below the exact distance, and at most
  /// 0.073 r above it beyond the corners' own error (Documentation/PHYSICS.md,
  /// "Distances to a mesh"); false: every point beyond the band from its own
  /// nearest triangles.
  bool FarFromLattice = true;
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

/// As above, into the caller's memory: distance holds a float for every
/// point of grid (x fastest), and is filled whatever the outcome (+infinity
/// where nothing was computed).
bool ComputeDistanceField(const TriangleMesh& mesh, const Grid& grid, float* distance,
  const std::function<bool(double)>& progress, const DistanceFieldOptions& options);

} // namespace physcam

#endif
