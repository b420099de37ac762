// SPDX-License-Identifier: BSD-3-Clause
/**
 * Distance from the points of a regular grid to the nearest surface of a
 * triangle mesh. Plain C++ (no VTK), in two passes:
 *
 * 1. Seeds: for every triangle, the exact point-triangle distance of each grid
 *    point within r of it, r the half diagonal of a grid cell. Those points
 *    (every point within r of the surface) keep their exact distance.
 * 2. Everywhere else: the exact Euclidean distance transform to the seed
 *    points (Felzenszwalb and Huttenlocher's lower envelope of parabolas, one
 *    axis at a time, with the grid's spacing).
 *
 * Error bound: let q be the surface point nearest to p and c the grid point
 * nearest to q; |c - q| <= r, so c is a seed and the transform gives at most
 * |p - c| <= d(p) + r. Every seed lies within r of the surface, so d(p) <= the
 * transform + r. The distance is within half a cell diagonal of the exact one
 * (the surface inside the grid), and exact within r of the surface.
 *
 * Both passes run on several threads (the seed pass on slabs of the grid,
 * so that no thread needs a copy of it); the seed pass reports progress and
 * can be aborted.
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

/// Exact distance from p to the triangle (a, b, c), degenerate triangles included.
double PointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// "" when every triangle names points of the mesh, else the first that does not.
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

} // namespace physcam

#endif
