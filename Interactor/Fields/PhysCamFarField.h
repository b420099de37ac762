// SPDX-License-Identifier: BSD-3-Clause
// The far tier of the distance fields (private to Interactor/Fields): every
// point beyond the exact band gets the distance to the triangle of the band
// point nearest to it, found by one feature transform seeded by the band.
//
// The transform is separable (Felzenszwalb and Huttenlocher's lower envelope
// of parabolas, one axis at a time, with the grid's spacing) and keeps, for
// each point, only its nearest seed: the squared distances of each pass are
// computed from the seeds' places, so it needs one index a point, which it
// keeps in the band's own array of nearest triangles. x and y
// run in each z-plane, z along the columns, y and z over 16 neighbouring
// lines at a time (their points at each step share a cache line); the
// planes and the columns are shared over the threads, and
// the result does not depend on how many. Far from the surface, a point
// between points of the lattice of every second point may take its value
// from theirs: the distance to the nearest of their feet.
// Documentation/PHYSICS.md, "Distances to a mesh", gives the bounds it keeps.
#ifndef PhysCamFarField_h
#define PhysCamFarField_h

#include "PhysCamDistanceField.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace physcam
{
namespace fields
{
class MeshTriangles;

template <typename Index>
constexpr Index None = ~Index{ 0 };

/// The far tier: every point whose nearest[] is below 0 gets, in distance
/// (x fastest), the distance to the triangle nearest[s] of its nearest seed
/// s (the points whose nearest[] is at least 0: the band), or of a face
/// neighbour's nearest seed when that is nearer, with the sign of s's
/// distance when signed (a seed at distance 0: the sign sideOf(p, triangle)
/// gives). Points with no seed keep +infinity. nearest is the transform's
/// own memory: on return it no longer names the band's triangles.
/// fromLattice: the points far from the surface take instead the distance
/// to the nearest foot of their cell's corners on the lattice of every
/// second point, where those feet agree with the corners' values.
/// progress(fraction) as in ComputeDistanceField, from the calling thread.
bool FarTier(const MeshTriangles& triangles, const Grid& grid, float* distance,
  std::vector<std::int32_t>& nearest, bool signedDistance,
  const std::function<double(const Vec3&, std::int32_t)>& sideOf, bool fromLattice, int threads,
  const std::function<bool(double)>& progress);

/// The bytes FarTier needs beyond distance and nearest, for grid (and the
/// scratch of each thread: a few lines of the grid for the transform, two
/// planes of the lattice, 20 bytes a point of a plane, for the values).
std::uint64_t FarTierBytes(const Grid& grid);

} // namespace fields
} // namespace physcam

#endif
