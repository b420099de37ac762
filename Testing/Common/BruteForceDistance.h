// SPDX-License-Identifier: BSD-3-Clause
// The distance from a point to a triangle mesh by brute force: every
// triangle, exactly. What the distance field is checked against.
#ifndef BruteForceDistance_h
#define BruteForceDistance_h

#include "PhysCamDistanceField.h"

#include <algorithm>
#include <limits>

inline double BruteForceDistance(const physcam::TriangleMesh& mesh, const physcam::Vec3& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.Triangles)
  {
    best = std::min(best,
      physcam::PointTriangleDistance(p, mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]]));
  }
  return best;
}

#endif
