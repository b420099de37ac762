// SPDX-License-Identifier: BSD-3-Clause
// The distance from a point to a triangle mesh by brute force: every
// triangle, exactly. What the distance field is checked against.
#ifndef BruteForceDistance_h
#define BruteForceDistance_h

#include "PhysCamDistanceField.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

// How many of two fields' values (of one size) differ in their bits: two
// ways to the same field must give it to the bit.
inline std::size_t DifferingValues(const std::vector<float>& a, const std::vector<float>& b)
{
  std::size_t differ = 0;
  for (std::size_t n = 0; n < a.size() && n < b.size(); ++n)
  {
    differ += std::memcmp(&a[n], &b[n], sizeof(float)) != 0 ? 1 : 0;
  }
  return differ;
}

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

// The same exact distance, for meshes of tens of thousands of triangles
// checked at every point of a grid: given a bound that the distance is
// probably below (the field's value), only the triangles that can be nearer
// than it are measured. The triangles are kept in buckets (of their
// centroids, on a grid of Cells³ over the mesh's box), each with the box of
// its triangles; a triangle is no nearer than its bucket's box, so a bucket
// whose box is farther than the bound is skipped. When no triangle is within
// the bound (the field below the distance, which is what the check is there
// to catch), every triangle is measured.
class BruteForceNearBound
{
public:
  explicit BruteForceNearBound(const physcam::TriangleMesh& mesh)
    : Mesh(mesh)
  {
    constexpr int Cells = 16;
    physcam::Vec3 low{ HUGE_VAL, HUGE_VAL, HUGE_VAL };
    physcam::Vec3 high{ -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
    for (const auto& x : mesh.Points)
    {
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], x[a]);
        high[a] = std::max(high[a], x[a]);
      }
    }
    std::vector<Bucket> grid(Cells * Cells * Cells);
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      const auto& tri = mesh.Triangles[t];
      int cell = 0;
      for (int a = 2; a >= 0; --a)
      {
        const double c = (mesh.Points[tri[0]][a] + mesh.Points[tri[1]][a] + mesh.Points[tri[2]][a]) / 3.0;
        const double u = high[a] > low[a] ? (c - low[a]) / (high[a] - low[a]) : 0.0;
        cell = cell * Cells + std::min(Cells - 1, std::max(0, static_cast<int>(u * Cells)));
      }
      Bucket& b = grid[static_cast<std::size_t>(cell)];
      b.Triangles.push_back(t);
      for (int v = 0; v < 3; ++v)
      {
        for (int a = 0; a < 3; ++a)
        {
          b.Low[a] = std::min(b.Low[a], mesh.Points[tri[v]][a]);
          b.High[a] = std::max(b.High[a], mesh.Points[tri[v]][a]);
        }
      }
    }
    for (Bucket& b : grid)
    {
      if (!b.Triangles.empty())
      {
        this->Buckets.push_back(std::move(b));
      }
    }
  }

  double Distance(const physcam::Vec3& p, double bound, physcam::Vec3* closest = nullptr) const
  {
    // A margin above the float the field is stored in (relative 6e-8) and
    // the few 1e-7 of the scene it may be below the distance by (a scene of
    // unit size, as the tests' are).
    const double reach = bound * (1.0 + 1e-6) + 1e-6;
    double best = std::numeric_limits<double>::infinity();
    for (const Bucket& b : this->Buckets)
    {
      double outside = 0.0; // squared distance from p to the bucket's box
      for (int a = 0; a < 3; ++a)
      {
        const double e = std::max({ b.Low[a] - p[a], 0.0, p[a] - b.High[a] });
        outside += e * e;
      }
      if (!(outside <= reach * reach))
      {
        continue;
      }
      for (std::size_t t : b.Triangles)
      {
        Consider(p, t, best, closest);
      }
    }
    if (best <= reach)
    {
      return best;
    }
    best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < this->Mesh.Triangles.size(); ++t)
    {
      Consider(p, t, best, closest);
    }
    return best;
  }

private:
  void Consider(const physcam::Vec3& p, std::size_t t, double& best, physcam::Vec3* closest) const
  {
    const auto& tri = this->Mesh.Triangles[t];
    physcam::Vec3 x;
    const double d = physcam::PointTriangleDistance(p, this->Mesh.Points[tri[0]],
      this->Mesh.Points[tri[1]], this->Mesh.Points[tri[2]], nullptr, &x);
    if (d < best)
    {
      best = d;
      if (closest)
      {
        *closest = x;
      }
    }
  }

  struct Bucket
  {
    std::vector<std::size_t> Triangles;
    physcam::Vec3 Low{ HUGE_VAL, HUGE_VAL, HUGE_VAL };
    physcam::Vec3 High{ -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  };
  const physcam::TriangleMesh& Mesh;
  std::vector<Bucket> Buckets;
};

#endif
