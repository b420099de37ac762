// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamDistanceField.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <thread>

namespace physcam
{

namespace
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
inline double ProperTriangleDistance2(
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
} // namespace

double PointTriangleDistance(
  const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, TriangleFeature* feature, Vec3* closest)
{
  Vec3 unusedPoint;
  Vec3& x = closest ? *closest : unusedPoint;
  TriangleFeature unused;
  TriangleFeature& where = feature ? *feature : unused;
  // A degenerate triangle is the union of its edges: the region tests of
  // ProperTriangleDistance2 assume a proper triangle and would misplace p.
  if (IsDegenerate(b - a, c - a))
  {
    double best = std::numeric_limits<double>::infinity();
    auto segment = [&p, &best, &x](const Vec3& s, const Vec3& e)
    {
      const Vec3 d = e - s;
      const double l2 = Dot(d, d);
      const double t = l2 > 0.0 ? std::min(1.0, std::max(0.0, Dot(p - s, d) / l2)) : 0.0;
      const Vec3 y = s + t * d;
      const double distance = Norm(p - y);
      if (distance < best)
      {
        best = distance;
        x = y;
      }
    };
    where = TriangleFeature::Degenerate;
    segment(a, b);
    segment(b, c);
    segment(a, c);
    return best;
  }
  return std::sqrt(ProperTriangleDistance2(p, a, b, c, where, x));
}

std::string ValidateMesh(const TriangleMesh& mesh)
{
  const std::int64_t points = static_cast<std::int64_t>(mesh.Points.size());
  for (std::size_t n = 0; n < mesh.Triangles.size(); ++n)
  {
    for (std::int64_t id : mesh.Triangles[n])
    {
      if (id < 0 || id >= points)
      {
        return "triangle " + std::to_string(n) + " names point " + std::to_string(id) +
          ", but the mesh has " + std::to_string(points) + " points";
      }
      // A corner that is not finite (a NaN read from a file) makes every
      // distance to its triangle NaN, which no comparison takes: the field
      // would say that nothing is near, where the triangle is.
      const Vec3& p = mesh.Points[static_cast<size_t>(id)];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      {
        char place[96];
        std::snprintf(place, sizeof(place), "%g %g %g", p.x, p.y, p.z);
        return "triangle " + std::to_string(n) + " has a corner, point " + std::to_string(id) +
          ", at " + place + ", which is not a finite place";
      }
    }
  }
  return "";
}

std::uint64_t DistanceFieldBytes(const Grid& grid)
{
  // The distances, the squared distances and the transform's scratch (three
  // floats a point), the features and their copy (two 32-bit ids), a byte for
  // the seeds, and headroom for the transform's line buffers.
  std::uint64_t points = 1;
  for (int d : grid.Dimensions)
  {
    points *= static_cast<std::uint64_t>(std::max(d, 0));
  }
  return 28 * points;
}

namespace
{
constexpr float Infinity = std::numeric_limits<float>::infinity();

// One line of the squared distance transform: f holds n samples spaced by s
// (f = 0 at seeds, +inf elsewhere, or the previous pass's squared distances);
// out(p) = min_q s²(p - q)² + f(q). Lower envelope of the parabolas rooted
// at each finite sample; v and z are scratch of size n and n + 1. idOut(p)
// is idIn of the minimizing q: after the three axes, the nearest seed's
// triangle (a feature transform).
void Transform1D(const float* f, const std::int32_t* idIn, std::int64_t stride, int n, double s,
  float* out, std::int32_t* idOut, std::vector<int>& v, std::vector<double>& z)
{
  const double s2 = s * s;
  int k = -1;
  for (int q = 0; q < n; ++q)
  {
    const double fq = f[q * stride];
    if (!(fq < Infinity))
    {
      continue;
    }
    while (k >= 0)
    {
      const int r = v[k];
      const double fr = f[r * stride];
      // Where the parabolas of r and q meet.
      const double meet = ((fq + s2 * q * q) - (fr + s2 * r * r)) / (2.0 * s2 * (q - r));
      if (meet <= z[k])
      {
        --k;
      }
      else
      {
        break;
      }
    }
    ++k;
    v[k] = q;
    if (k == 0)
    {
      z[0] = -std::numeric_limits<double>::infinity();
    }
    else
    {
      const int r = v[k - 1];
      const double fr = f[r * stride];
      z[k] = ((fq + s2 * q * q) - (fr + s2 * r * r)) / (2.0 * s2 * (q - r));
    }
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0)
  {
    for (int p = 0; p < n; ++p)
    {
      out[p * stride] = Infinity;
      idOut[p * stride] = -1;
    }
    return;
  }
  int j = 0;
  for (int p = 0; p < n; ++p)
  {
    while (z[j + 1] < p)
    {
      ++j;
    }
    const int q = v[j];
    out[p * stride] = static_cast<float>(s2 * (p - q) * (p - q) + f[q * stride]);
    // The feature: the nearest seed's triangle travels with its parabola.
    idOut[p * stride] = idIn[q * stride];
  }
}

using Piece = std::array<Vec3, 3>;

// Whether the box of triangle (a, b, c) grown by r holds many more grid
// points than the points within r of the triangle: about
// (2r·area + (π/2)r²·perimeter + (4/3)πr³) / cell volume of them (the slab over
// the face, the half cylinders along the edges, the corners' ball).
bool BoxIsWasteful(
  const Vec3& a, const Vec3& b, const Vec3& c, double perimeter, double r, const Vec3& s)
{
  double box = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    const double extent = std::max(a[i], std::max(b[i], c[i])) - std::min(a[i], std::min(b[i], c[i]));
    box *= (extent + 2.0 * r) / s[i] + 1.0;
  }
  const double area = 0.5 * Norm(Cross(b - a, c - a));
  const double pi = 3.14159265358979323846;
  const double near = (2.0 * r * area + 0.5 * pi * r * r * perimeter + 4.0 / 3.0 * pi * r * r * r) /
    (s.x * s.y * s.z);
  return box > 8.0 * near + 27.0;
}

// The seeds of one triangle: every grid point of the slab [zBegin, zEnd)
// within r of it gets its exact distance, if smaller than the one it has.
inline void SeedTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Grid& grid, double r,
  int zBegin, int zEnd, float* out, std::int32_t* nearest, std::int32_t id)
{
  const Vec3& o = grid.Origin;
  const Vec3& s = grid.Spacing;
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  int lo[3];
  int hi[3];
  // z first: most triangles lie outside a thread's slab.
  for (int i = 2; i >= 0; --i)
  {
    const double mn = std::min(a[i], std::min(b[i], c[i])) - r;
    const double mx = std::max(a[i], std::max(b[i], c[i])) + r;
    // In double, clamped to the grid before any conversion to int.
    const double first = std::max(0.0, std::ceil((mn - o[i]) / s[i]));
    const double last =
      std::min(static_cast<double>(grid.Dimensions[i] - 1), std::floor((mx - o[i]) / s[i]));
    if (!(first <= last))
    {
      return;
    }
    lo[i] = static_cast<int>(first);
    hi[i] = static_cast<int>(last);
    if (i == 2)
    {
      lo[2] = std::max(lo[2], zBegin);
      hi[2] = std::min(hi[2], zEnd - 1);
      if (lo[2] > hi[2])
      {
        return;
      }
    }
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
  {
    for (int j = lo[1]; j <= hi[1]; ++j)
    {
      const std::int64_t first = (static_cast<std::int64_t>(k) * ny + j) * nx;
      float* row = out + first;
      std::int32_t* ids = nearest + first;
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        const Vec3 p{ o.x + i * s.x, o.y + j * s.y, o.z + k * s.z };
        const double d = PointTriangleDistance(p, a, b, c);
        if (d <= r && (d < row[i] || (d == row[i] && id < ids[i])))
        {
          // Ties go to the lower triangle: the result does not depend on
          // the order the threads see the triangles in.
          row[i] = static_cast<float>(d);
          ids[i] = id;
        }
      }
    }
  }
}

// work(t, begin, end) for the shares t of [0, count), on up to threads
// threads. A share whose thread cannot be started (no thread or no stack
// left to the process: std::system_error) runs on the calling thread after
// its own: the shares are independent, so the result is the same. Every
// started thread is joined before anything is thrown, and the first
// exception of a share is thrown then: a joinable thread destroyed, or an
// exception leaving a thread, would end the program.
template <typename Work>
void Parallel(int threads, std::int64_t count, const Work& work)
{
  if (threads <= 1 || count < 2)
  {
    work(0, 0, count);
    return;
  }
  constexpr int MaxThreads = 64;
  threads = std::min(threads, MaxThreads);
  std::exception_ptr failed[MaxThreads];
  const std::int64_t chunk = (count + threads - 1) / threads;
  const auto share = [&work, &failed, count, chunk](int t)
  {
    const std::int64_t begin = std::min(count, t * chunk);
    const std::int64_t end = std::min(count, begin + chunk);
    try
    {
      work(t, begin, end);
    }
    catch (...)
    {
      failed[t] = std::current_exception();
    }
  };
  // Shares 1 to pool.size() get a thread each, in order, until one cannot
  // be started; the rest run here.
  std::vector<std::thread> pool;
  try
  {
    pool.reserve(static_cast<std::size_t>(threads));
    for (int t = 1; t < threads; ++t)
    {
      pool.emplace_back(share, t);
    }
  }
  catch (const std::exception&)
  {
  }
  share(0);
  for (int t = static_cast<int>(pool.size()) + 1; t < threads; ++t)
  {
    share(t);
  }
  for (std::thread& th : pool)
  {
    th.join();
  }
  for (int t = 0; t < threads; ++t)
  {
    if (failed[t])
    {
      std::rethrow_exception(failed[t]);
    }
  }
}
} // namespace

namespace
{
// The sign of every point's distance, for a closed and consistently oriented
// mesh (CheckClosed): negative inside. The nearest point of the point's
// triangle is on its face, an edge or a vertex; the sign is that of (p - x)·n
// for x on that feature and n its angle-weighted pseudo-normal: the face's
// normal, the sum of the two faces' normals along an edge, the sum of the
// faces' normals around a vertex weighted by their angles there (Bærentzen
// and Aanæs: (p - x)·n > 0 exactly outside, at the nearest point). A mesh
// whose triangles turn inward (a negative volume) is read the other way.
template <typename AcrossOf>
void ApplySign(const TriangleMesh& mesh, const Grid& grid, const std::vector<std::int32_t>& order,
  std::size_t triangleCount, const std::vector<std::int32_t>& nearest, std::vector<float>& distance,
  int threads, const AcrossOf& acrossOf)
{
  std::vector<Vec3> faceNormal(triangleCount);
  std::vector<Vec3> vertexNormal(mesh.Points.size());
  double volume = 0.0;
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    const auto& tri = mesh.Triangles[t];
    const Vec3& a = mesh.Points[static_cast<size_t>(tri[0])];
    const Vec3& b = mesh.Points[static_cast<size_t>(tri[1])];
    const Vec3& c = mesh.Points[static_cast<size_t>(tri[2])];
    const Vec3 n = Cross(b - a, c - a);
    volume += Dot(a, Cross(b, c)) / 6.0;
    const double length = Norm(n);
    if (!(length > 0.0))
    {
      continue;
    }
    const Vec3 unit = (1.0 / length) * n;
    faceNormal[t] = unit;
    const Vec3* corner[3] = { &a, &b, &c };
    for (int v = 0; v < 3; ++v)
    {
      const Vec3 e1 = *corner[(v + 1) % 3] - *corner[v];
      const Vec3 e2 = *corner[(v + 2) % 3] - *corner[v];
      const double angle = std::atan2(Norm(Cross(e1, e2)), Dot(e1, e2));
      Vec3& sum = vertexNormal[static_cast<size_t>(tri[v])];
      sum = sum + angle * unit;
    }
  }
  const double orientation = volume < 0.0 ? -1.0 : 1.0;
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const std::int64_t count = static_cast<std::int64_t>(distance.size());
  Parallel(threads, count,
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t n = begin; n < end; ++n)
      {
        const std::int32_t rank = nearest[static_cast<size_t>(n)];
        if (rank < 0 || !(distance[static_cast<size_t>(n)] > 0.0f))
        {
          continue;
        }
        const std::int32_t t = order[static_cast<size_t>(rank)];
        const auto& tri = mesh.Triangles[static_cast<size_t>(t)];
        const std::int64_t i = n % nx;
        const std::int64_t j = (n / nx) % ny;
        const std::int64_t k = n / (static_cast<std::int64_t>(nx) * ny);
        const Vec3 p{ grid.Origin.x + i * grid.Spacing.x, grid.Origin.y + j * grid.Spacing.y,
          grid.Origin.z + k * grid.Spacing.z };
        const Vec3* corner[3] = { &mesh.Points[static_cast<size_t>(tri[0])],
          &mesh.Points[static_cast<size_t>(tri[1])], &mesh.Points[static_cast<size_t>(tri[2])] };
        TriangleFeature feature;
        PointTriangleDistance(p, *corner[0], *corner[1], *corner[2], &feature);
        Vec3 normal = faceNormal[static_cast<size_t>(t)];
        Vec3 anchor = *corner[0];
        const auto alongEdge = [&](int edge)
        {
          const std::int32_t other = acrossOf(rank, edge);
          if (other >= 0)
          {
            normal = normal + faceNormal[static_cast<size_t>(other)];
          }
          anchor = *corner[edge];
        };
        switch (feature)
        {
          case TriangleFeature::VertexA:
          case TriangleFeature::VertexB:
          case TriangleFeature::VertexC:
          {
            const int v = feature == TriangleFeature::VertexA
              ? 0
              : (feature == TriangleFeature::VertexB ? 1 : 2);
            normal = vertexNormal[static_cast<size_t>(tri[v])];
            anchor = *corner[v];
            break;
          }
          case TriangleFeature::EdgeAB:
            alongEdge(0);
            break;
          case TriangleFeature::EdgeBC:
            alongEdge(1);
            break;
          case TriangleFeature::EdgeCA:
            alongEdge(2);
            break;
          default:
            break;
        }
        if (orientation * Dot(p - anchor, normal) < 0.0)
        {
          distance[static_cast<size_t>(n)] = -distance[static_cast<size_t>(n)];
        }
      }
    });
}
} // namespace

bool ComputeDistanceField(const TriangleMesh& mesh, const Grid& grid, std::vector<float>& distance,
  const std::function<bool(double)>& progress, int threads)
{
  DistanceFieldOptions options;
  options.Threads = threads;
  return ComputeDistanceField(mesh, grid, distance, progress, options);
}

bool ComputeDistanceField(const TriangleMesh& mesh, const Grid& grid, std::vector<float>& distance,
  const std::function<bool(double)>& progress, const DistanceFieldOptions& options)
{
  int threads = options.Threads;
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const int nz = grid.Dimensions[2];
  const std::int64_t count = static_cast<std::int64_t>(nx) * ny * nz;
  distance.assign(static_cast<size_t>(std::max<std::int64_t>(count, 0)), Infinity);
  if (count <= 0)
  {
    return true;
  }
  if (threads <= 0)
  {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  threads = std::min(threads, 16);
  const Vec3& o = grid.Origin;
  const Vec3& s = grid.Spacing;
  // Every point within the band gets its exact distance from the seeds: at
  // least half the cell diagonal (so that every surface point has a seed
  // within reach), more when asked.
  const double halfDiagonal = 0.5 * Norm(s);
  const double r = std::isfinite(options.ExactBand) ? std::max(halfDiagonal, options.ExactBand)
                                                    : halfDiagonal;
  std::atomic<bool> aborted{ false };
  if (!ValidateMesh(mesh).empty() ||
    mesh.Triangles.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    distance.clear();
    return false; // never read beyond the points
  }
  // The feature: the triangle nearest each seed, then each point.
  std::vector<std::int32_t> nearest(static_cast<size_t>(count), -1);

  const std::size_t triangleCount = mesh.Triangles.size();
  // The triangles around each vertex (the mesh's own connectivity), for the
  // walk below.
  const std::size_t vertices = mesh.Points.size();
  std::vector<std::int64_t> around(vertices + 1, 0);
  std::vector<std::int32_t> aroundList(3 * mesh.Triangles.size());
  for (const auto& t : mesh.Triangles)
  {
    for (std::int64_t v : t)
    {
      ++around[static_cast<size_t>(v) + 1];
    }
  }
  for (std::size_t v = 0; v < vertices; ++v)
  {
    around[v + 1] += around[v];
  }
  {
    std::vector<std::int64_t> fill(around.begin(), around.end() - 1);
    for (std::size_t n = 0; n < mesh.Triangles.size(); ++n)
    {
      for (std::int64_t v : mesh.Triangles[n])
      {
        aroundList[static_cast<size_t>(fill[static_cast<size_t>(v)]++)] =
          static_cast<std::int32_t>(n);
      }
    }
  }
  // Across each edge of each triangle, the triangle on the other side (-1 on
  // a border): found in the fan of the edge's first vertex.
  std::vector<std::array<std::int32_t, 3>> across(triangleCount, { -1, -1, -1 });
  Parallel(threads, static_cast<std::int64_t>(triangleCount),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t t = begin; t < end; ++t)
      {
        const auto& tri = mesh.Triangles[static_cast<size_t>(t)];
        for (int e = 0; e < 3; ++e)
        {
          const std::int64_t u = tri[e];
          const std::int64_t v = tri[(e + 1) % 3];
          if (u == v)
          {
            continue;
          }
          for (std::int64_t a = around[static_cast<size_t>(u)];
               a < around[static_cast<size_t>(u) + 1]; ++a)
          {
            const std::int32_t other = aroundList[static_cast<size_t>(a)];
            const auto& o = mesh.Triangles[static_cast<size_t>(other)];
            if (other != t && (o[0] == v || o[1] == v || o[2] == v))
            {
              across[static_cast<size_t>(t)][e] = other;
              break;
            }
          }
        }
      }
    });
  // A triangle with an open edge (no triangle across it: a soup, a border)
  // is seeded a cell further: beyond the band its points cannot walk over
  // the mesh, and the rounds alone find its neighbours' triangles.
  const double openBand = std::max(r, halfDiagonal + std::max(s.x, std::max(s.y, s.z)));
  std::vector<std::uint8_t> openTriangle(triangleCount, 0);
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    const auto& e = across[t];
    openTriangle[t] = e[0] < 0 || e[1] < 0 || e[2] < 0;
  }
  // Pass 1: the seeds, exact near the surface. Each thread owns a slab of
  // z-planes and writes only there, so no two threads share a point and no
  // thread needs a copy of the grid: every thread walks all the triangles
  // and keeps the part of each one's box that lies in its slab.
  const std::int64_t triangles = static_cast<std::int64_t>(mesh.Triangles.size());
  const double smallPiece = 2.0 * std::max(s.x, std::max(s.y, s.z));
  const double smallPiece2 = smallPiece * smallPiece;
  const int slabs = static_cast<int>(std::min<std::int64_t>(threads, nz));
  // The slabs are Parallel's shares of the z-planes; each triangle is listed
  // for the slabs its box (grown by r) reaches, by all threads at once (bins
  // of binner b for slab t), so that each slab thread reads only its own.
  const std::int64_t slabPlanes = (nz + slabs - 1) / slabs;
  std::vector<std::vector<std::vector<std::int64_t>>> bins(static_cast<size_t>(slabs),
    std::vector<std::vector<std::int64_t>>(static_cast<size_t>(slabs)));
  Parallel(slabs, triangles,
    [&](int b, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t n = begin; n < end; ++n)
      {
        const auto& tri = mesh.Triangles[static_cast<size_t>(n)];
        const double z0 = mesh.Points[static_cast<size_t>(tri[0])].z;
        const double z1 = mesh.Points[static_cast<size_t>(tri[1])].z;
        const double z2 = mesh.Points[static_cast<size_t>(tri[2])].z;
        const double band = openTriangle[static_cast<size_t>(n)] ? openBand : r;
        const double first = std::ceil((std::min(z0, std::min(z1, z2)) - band - o.z) / s.z);
        const double last = std::floor((std::max(z0, std::max(z1, z2)) + band - o.z) / s.z);
        if (!(first <= last) || last < 0.0 || first > nz - 1)
        {
          continue; // outside the grid (or not finite)
        }
        const std::int64_t k0 = static_cast<std::int64_t>(std::max(0.0, first));
        const std::int64_t k1 = static_cast<std::int64_t>(std::min<double>(nz - 1, last));
        for (std::int64_t t = k0 / slabPlanes; t <= k1 / slabPlanes; ++t)
        {
          bins[static_cast<size_t>(b)][static_cast<size_t>(t)].push_back(n);
        }
      }
    });
  Parallel(slabs, nz,
    [&](int t, std::int64_t zBegin, std::int64_t zEnd)
    {
      float* out = distance.data();
      std::vector<Piece> pieces;
      std::int64_t done = 0;
      // The points the triangles' boxes held since the last look at abort
      // and progress: a look every 4096 triangles, or sooner when the boxes
      // are large (an ExactBand of the grid's size puts the whole slab in
      // every box, and 4096 triangles were seconds without a look).
      double work = 0.0;
      const double slabDepth = static_cast<double>(zEnd - zBegin);
      for (const auto& binner : bins)
      {
        for (std::int64_t n : binner[static_cast<size_t>(t)])
        {
        const auto& tri = mesh.Triangles[static_cast<size_t>(n)];
        const double band = openTriangle[static_cast<size_t>(n)] ? openBand : r;
        const Vec3& ta = mesh.Points[static_cast<size_t>(tri[0])];
        const Vec3& tb = mesh.Points[static_cast<size_t>(tri[1])];
        const Vec3& tc = mesh.Points[static_cast<size_t>(tri[2])];
        if (band > halfDiagonal + smallPiece)
        {
          const double spanX = std::max(ta.x, std::max(tb.x, tc.x)) - std::min(ta.x, std::min(tb.x, tc.x));
          const double spanY = std::max(ta.y, std::max(tb.y, tc.y)) - std::min(ta.y, std::min(tb.y, tc.y));
          const double spanZ = std::max(ta.z, std::max(tb.z, tc.z)) - std::min(ta.z, std::min(tb.z, tc.z));
          work += std::min<double>(nx, (spanX + 2.0 * band) / s.x + 1.0) *
            std::min<double>(ny, (spanY + 2.0 * band) / s.y + 1.0) *
            std::min(slabDepth, (spanZ + 2.0 * band) / s.z + 1.0);
        }
        if ((++done & 4095) == 0 || work >= 1048576.0)
        {
          work = 0.0;
          if (aborted.load(std::memory_order_relaxed))
          {
            return;
          }
          if (t == 0 && progress && !progress(0.8 * done / std::max<std::int64_t>(1, triangles / slabs)))
          {
            aborted = true;
            return;
          }
        }
        // A triangle whose box holds far more grid points than lie within r
        // of it (a sliver across the grid's axes, a large slanted face) is
        // cut by longest-edge bisection: the union of the pieces is the
        // triangle, so the distance to it is the smallest over the pieces,
        // and the pieces' boxes hold only points near them. Without this, the
        // box of each of 10⁶ long slivers held a plane of the grid (minutes).
        if (std::max(Dot(tb - ta, tb - ta), std::max(Dot(tc - tb, tc - tb), Dot(ta - tc, ta - tc))) <=
          smallPiece2)
        {
          // The common case, a triangle within two cells: seeded as it is.
          SeedTriangle(ta, tb, tc, grid, band, static_cast<int>(zBegin), static_cast<int>(zEnd), out,
            nearest.data(), static_cast<std::int32_t>(n));
          continue;
        }
        pieces.clear();
        pieces.push_back({ ta, tb, tc });
        while (!pieces.empty())
        {
          const Piece piece = pieces.back();
          pieces.pop_back();
          const Vec3& a = piece[0];
          const Vec3& b = piece[1];
          const Vec3& c = piece[2];
          const double ab = Dot(b - a, b - a);
          const double bc = Dot(c - b, c - b);
          const double ca = Dot(a - c, a - c);
          const double longest = std::max(ab, std::max(bc, ca));
          // A triangle within two cells is never cut: its box holds few points.
          if (longest > smallPiece2 && pieces.size() < 4096 &&
            BoxIsWasteful(a, b, c, std::sqrt(ab) + std::sqrt(bc) + std::sqrt(ca), band, s))
          {
            if (longest == ab)
            {
              const Vec3 m = 0.5 * (a + b);
              pieces.push_back({ a, m, c });
              pieces.push_back({ m, b, c });
            }
            else if (longest == bc)
            {
              const Vec3 m = 0.5 * (b + c);
              pieces.push_back({ a, b, m });
              pieces.push_back({ a, m, c });
            }
            else
            {
              const Vec3 m = 0.5 * (c + a);
              pieces.push_back({ a, b, m });
              pieces.push_back({ m, b, c });
            }
            continue;
          }
          SeedTriangle(a, b, c, grid, band, static_cast<int>(zBegin), static_cast<int>(zEnd), out,
            nearest.data(), static_cast<std::int32_t>(n));
        }
        }
      }
    });
  if (aborted)
  {
    return false;
  }

  // Beyond r only the open triangles seeded: what they gave there is a
  // candidate, not yet the distance.
  std::vector<std::int32_t> prior;
  if (openBand > r)
  {
    prior.assign(static_cast<size_t>(count), -1);
    for (std::int64_t n = 0; n < count; ++n)
    {
      if (distance[n] > r && distance[n] < Infinity)
      {
        prior[static_cast<size_t>(n)] = nearest[n];
      }
    }
  }
  // Pass 2: squared distance to the nearest seed, one axis at a time, and
  // that seed's triangle.
  std::vector<float> squared(static_cast<size_t>(count));
  for (std::int64_t n = 0; n < count; ++n)
  {
    squared[n] = distance[n] <= r ? 0.0f : Infinity;
  }
  std::vector<float> scratch(static_cast<size_t>(count));
  std::vector<std::int32_t> features(static_cast<size_t>(count));
  const int dims[3] = { nx, ny, nz };
  const std::int64_t strides[3] = { 1, nx, static_cast<std::int64_t>(nx) * ny };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int n = dims[axis];
    const std::int64_t stride = strides[axis];
    const std::int64_t lines = count / n;
    const int a1 = (axis + 1) % 3;
    const int a2 = (axis + 2) % 3;
    Parallel(threads, lines,
      [&](int, std::int64_t begin, std::int64_t end)
      {
        std::vector<int> v(static_cast<size_t>(n));
        std::vector<double> z(static_cast<size_t>(n) + 1);
        for (std::int64_t line = begin; line < end; ++line)
        {
          // The line's first point: its index on the two other axes.
          const std::int64_t u1 = line % dims[a1];
          const std::int64_t u2 = line / dims[a1];
          const std::int64_t first = u1 * strides[a1] + u2 * strides[a2];
          Transform1D(squared.data() + first, nearest.data() + first, stride, n, s[axis],
            scratch.data() + first, features.data() + first, v, z);
        }
      });
    squared.swap(scratch);
    nearest.swap(features);
    if (progress && !progress(0.8 + 0.2 * (axis + 1) / 3.0))
    {
      return false;
    }
  }
  // Pass 3: every point beyond the band gets the exact distance to its
  // nearest seed's triangle, and then to those of its six neighbours when
  // one is nearer (twice, each round reading the last one's features: the
  // result does not depend on the threads). Each is the distance to a
  // triangle of the mesh, so never below the exact one.
  squared.clear();
  squared.shrink_to_fit();
  scratch.clear();
  scratch.shrink_to_fit();
  // The seeds stay as they are: mark the others.
  std::vector<std::uint8_t> seeded(static_cast<size_t>(count));
  for (std::int64_t n = 0; n < count; ++n)
  {
    seeded[n] = distance[n] <= r ? 1 : 0;
  }
  // The nearest seed's triangle is off to the side of the foot of p: a seed
  // deeper in the band's shell, laterally ℓ away, is nearer than the seed on
  // the normal, and its triangle costs about ℓ²/(2d), up to the shell's
  // thickness far away. So each point walks on the mesh from the better of
  // its seed's triangle and the triangle its predecessor on the x line ended
  // on, to the nearest of the three triangles across its edges (and around
  // a vertex that is the nearest point, when its fan is small) while one is
  // nearer. On a surface of many small triangles this reaches the triangle
  // under p in a few moves; on a soup it stays, and the rounds below work.
  //
  // The walks and the rounds read each triangle as one cache line: its
  // corners relative to the grid's origin in float (the field is a float:
  // 6e-8 of the scene relative, far below what it stores beyond the band)
  // and the triangles across its edges.
  struct alignas(64) Compact // 63 bytes: one cache line
  {
    float Corner[3][3];
    std::int32_t Across[3];
    std::int32_t Vertex[3];
    // Per edge: bit e when the triangle across it bends to the side its
    // normal points to, bit e + 3 when it bends to the other (neither: flat).
    std::uint8_t Bends;
    // Bit 0 when every other corner of the triangles around its corners
    // (small fans) is on or behind its plane (against its normal), bit 1
    // when on or in front of it.
    std::uint8_t Ring;
    // Whether the triangle is not degenerate (IsDegenerate, on these
    // corners): its distance needs no test for it.
    bool Proper;

    Vec3 At(int k) const { return { Corner[k][0], Corner[k][1], Corner[k][2] }; }
    bool HasVertex(std::int32_t v) const
    {
      return Vertex[0] == v || Vertex[1] == v || Vertex[2] == v;
    }
  };
  // In the order of their centroids along a Morton curve over the grid's
  // cells, so that triangles near in space are near in memory: the walks of
  // neighbouring grid points then read the same cache lines.
  std::vector<std::int32_t> order(triangleCount);
  std::vector<std::int32_t> rank(triangleCount);
  {
    std::vector<std::uint64_t> keys(triangleCount);
    const auto spread = [](std::uint64_t v)
    {
      // 21 bits to every third of 63.
      v &= 0x1fffff;
      v = (v | v << 32) & 0x1f00000000ffffULL;
      v = (v | v << 16) & 0x1f0000ff0000ffULL;
      v = (v | v << 8) & 0x100f00f00f00f00fULL;
      v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
      v = (v | v << 2) & 0x1249249249249249ULL;
      return v;
    };
    Parallel(threads, static_cast<std::int64_t>(triangleCount),
      [&](int, std::int64_t begin, std::int64_t end)
      {
        for (std::int64_t t = begin; t < end; ++t)
        {
          const auto& tri = mesh.Triangles[static_cast<size_t>(t)];
          std::uint64_t code = 0;
          for (int a = 0; a < 3; ++a)
          {
            const double centroid = (mesh.Points[static_cast<size_t>(tri[0])][a] +
                                      mesh.Points[static_cast<size_t>(tri[1])][a] +
                                      mesh.Points[static_cast<size_t>(tri[2])][a]) / 3.0;
            const double cell = (centroid - o[a]) / s[a];
            const double clamped = std::min(1023.0, std::max(0.0, cell));
            code |= spread(static_cast<std::uint64_t>(clamped)) << a;
          }
          keys[static_cast<size_t>(t)] = code << 32 | static_cast<std::uint64_t>(t);
        }
      });
    // Least significant digit first, 16 bits at a time, on the 30 code bits
    // and the index (a stable order: the result does not depend on threads).
    std::vector<std::uint64_t> sorted(triangleCount);
    for (int shift = 0; shift < 64; shift += 16)
    {
      std::vector<std::size_t> start(65537, 0);
      for (std::uint64_t k : keys)
      {
        ++start[((k >> shift) & 0xffff) + 1];
      }
      for (std::size_t d = 0; d < 65536; ++d)
      {
        start[d + 1] += start[d];
      }
      for (std::uint64_t k : keys)
      {
        sorted[start[(k >> shift) & 0xffff]++] = k;
      }
      keys.swap(sorted);
    }
    for (std::size_t i = 0; i < triangleCount; ++i)
    {
      const std::int32_t old = static_cast<std::int32_t>(keys[i] & 0xffffffffULL);
      order[i] = old;
      rank[static_cast<size_t>(old)] = static_cast<std::int32_t>(i);
    }
  }
  static_assert(sizeof(Compact) == 64, "a triangle is one cache line");
  std::vector<Compact> compact(triangleCount);
  Parallel(threads, static_cast<std::int64_t>(triangleCount),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t t = begin; t < end; ++t)
      {
        Compact& c = compact[static_cast<size_t>(t)];
        const std::int32_t old = order[static_cast<size_t>(t)];
        for (int v = 0; v < 3; ++v)
        {
          const std::int64_t vertex = mesh.Triangles[static_cast<size_t>(old)][v];
          const Vec3& x = mesh.Points[static_cast<size_t>(vertex)];
          for (int a = 0; a < 3; ++a)
          {
            c.Corner[v][a] = static_cast<float>(x[a] - o[a]);
          }
          const std::int32_t other = across[static_cast<size_t>(old)][v];
          c.Across[v] = other < 0 ? -1 : rank[static_cast<size_t>(other)];
          c.Vertex[v] = static_cast<std::int32_t>(vertex);
        }
        c.Proper = !IsDegenerate(c.At(1) - c.At(0), c.At(2) - c.At(0));
      }
    });
  // How each edge bends, from the triangle's own side.
  Parallel(threads, static_cast<std::int64_t>(triangleCount),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t t = begin; t < end; ++t)
      {
        Compact& c = compact[static_cast<size_t>(t)];
        c.Bends = 0;
        const Vec3 a = c.At(0), b = c.At(1), e = c.At(2);
        const Vec3 n = Cross(b - a, e - a);
        for (int edge = 0; edge < 3; ++edge)
        {
          if (c.Across[edge] < 0)
          {
            continue;
          }
          const Compact& o2 = compact[static_cast<size_t>(c.Across[edge])];
          // The other triangle's vertex off the shared edge.
          const std::int32_t u = c.Vertex[edge];
          const std::int32_t w = c.Vertex[(edge + 1) % 3];
          for (int v = 0; v < 3; ++v)
          {
            if (o2.Vertex[v] != u && o2.Vertex[v] != w)
            {
              const double side = Dot(o2.At(v) - a, n);
              c.Bends |= side > 0.0 ? (1u << edge) : (side < 0.0 ? (8u << edge) : 0u);
              break;
            }
          }
        }
      }
    });
  // From here on a triangle is named by its place in that order.
  for (std::int32_t& id : aroundList)
  {
    id = rank[static_cast<size_t>(id)];
  }
  for (std::int64_t n = 0; n < count; ++n)
  {
    if (nearest[n] >= 0)
    {
      nearest[n] = rank[static_cast<size_t>(nearest[n])];
    }
  }
  for (std::int32_t& id : prior)
  {
    id = id >= 0 ? rank[static_cast<size_t>(id)] : -1;
  }
  across.clear();
  across.shrink_to_fit();
  // A vertex with more triangles around it than this (a sphere's pole) is
  // walked around through the edges' neighbours only.
  constexpr std::int64_t SmallFan = 16;
  // Every triangle around the corners of c that have small fans (c itself
  // among them, once per corner).
  // They are all fetched before the first is visited, so that their loads
  // from memory overlap.
  const auto aroundCorners = [&](const Compact& c, const auto& visit)
  {
    std::int32_t fans[3 * SmallFan];
    int count = 0;
    for (int corner = 0; corner < 3; ++corner)
    {
      const std::int64_t v = c.Vertex[corner];
      const std::int64_t first = around[static_cast<size_t>(v)];
      const std::int64_t last = around[static_cast<size_t>(v) + 1];
      if (last - first <= SmallFan)
      {
        for (std::int64_t k = first; k < last; ++k)
        {
          const std::int32_t t = aroundList[static_cast<size_t>(k)];
          __builtin_prefetch(&compact[static_cast<size_t>(t)]);
          fans[count++] = t;
        }
      }
    }
    for (int k = 0; k < count; ++k)
    {
      visit(fans[k]);
    }
  };
  // Where the triangles around each triangle's corners lie against its
  // plane (the walk's last look, below, skips them when they all lie behind
  // it as seen from the point).
  Parallel(threads, static_cast<std::int64_t>(triangleCount),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t t = begin; t < end; ++t)
      {
        Compact& c = compact[static_cast<size_t>(t)];
        const Vec3 a = c.At(0), b = c.At(1), e = c.At(2);
        const Vec3 n = Cross(b - a, e - a);
        bool behind = true;
        bool front = true;
        aroundCorners(c,
          [&](std::int32_t other)
          {
            const Compact& o2 = compact[static_cast<size_t>(other)];
            for (int q = 0; q < 3; ++q)
            {
              if (c.HasVertex(o2.Vertex[q]))
              {
                continue;
              }
              const double side = Dot(o2.At(q) - a, n);
              behind = behind && side <= 0.0;
              front = front && side >= 0.0;
            }
          });
        c.Ring = static_cast<std::uint8_t>((behind ? 1u : 0u) | (front ? 2u : 0u));
      }
    });
  // The squared distance from p (relative to the grid's origin) to triangle
  // id: the walks and rounds compare squares, and take the root of what they
  // keep.
  const auto featureDistance2 = [&](const Vec3& p, std::int32_t id, TriangleFeature& feature)
  {
    const Compact& c = compact[static_cast<size_t>(id)];
    const Vec3 a = c.At(0), b = c.At(1), e = c.At(2);
    if (c.Proper)
    {
      Vec3 unused;
      return ProperTriangleDistance2(p, a, b, e, feature, unused);
    }
    const double d = PointTriangleDistance(p, a, b, e, &feature);
    return d * d;
  };
  const auto relativeAt = [&](std::int64_t n)
  {
    const std::int64_t i = n % nx;
    const std::int64_t j = (n / nx) % ny;
    const std::int64_t k = n / (static_cast<std::int64_t>(nx) * ny);
    return Vec3{ i * s.x, j * s.y, k * s.z };
  };
  constexpr int maxMoves = 256;
  constexpr int longWalk = 16;
  // From triangle id (at squared distance d2, nearest on feature) to the
  // triangle it returns, at squared distance out2 (nearest on *outFeature,
  // when given). *looked, when given, tells whether the walk stopped after
  // its last look (below) over the fans of all three corners, none of them
  // large: then no triangle that shares a corner with the one returned is
  // nearer.
  const auto walk = [&](const Vec3& p, std::int32_t id, double d2, TriangleFeature feature,
                      double& out2, TriangleFeature* outFeature = nullptr,
                      bool* looked = nullptr)
  {
    if (looked)
    {
      *looked = false;
    }
    std::int32_t from = -1; // the triangle the last move left: known to be farther
    for (int move = 0; move < maxMoves; ++move)
    {
      std::int32_t next = id;
      double nextDistance2 = d2;
      TriangleFeature nextFeature = feature;
      const auto consider = [&](std::int32_t other)
      {
        if (other < 0 || other == id || other == from)
        {
          return;
        }
        TriangleFeature of;
        const double e2 = featureDistance2(p, other, of);
        if (e2 < nextDistance2 || (e2 == nextDistance2 && next != id && other < next))
        {
          nextDistance2 = e2;
          next = other;
          nextFeature = of;
        }
      };
      const Compact& here = compact[static_cast<size_t>(id)];
      // What this move may read next, fetched now so that the loads overlap:
      // the triangles across the edges, and the fans of the corners.
      for (int k = 0; k < 3; ++k)
      {
        if (here.Across[k] >= 0)
        {
          __builtin_prefetch(&compact[static_cast<size_t>(here.Across[k])]);
        }
        __builtin_prefetch(&around[static_cast<size_t>(here.Vertex[k])]);
      }
      // Its corners, and the side of its plane p is on (> 0: the side its
      // normal points to), for the face's rule and the last look below.
      const Vec3 a = here.At(0), b = here.At(1), e = here.At(2);
      const double side = Dot(p - a, Cross(b - a, e - a));
      int vertex = -1;
      switch (feature)
      {
        // Nearest on an edge: only the triangle across it can be nearer
        // (the others are on the far side of their own edges).
        case TriangleFeature::EdgeAB:
          consider(here.Across[0]);
          break;
        case TriangleFeature::EdgeBC:
          consider(here.Across[1]);
          break;
        case TriangleFeature::EdgeCA:
          consider(here.Across[2]);
          break;
        case TriangleFeature::VertexA:
          vertex = 0;
          break;
        case TriangleFeature::VertexB:
          vertex = 1;
          break;
        case TriangleFeature::VertexC:
          vertex = 2;
          break;
        case TriangleFeature::Face:
        {
          // On the face: the foot of p on the triangle's plane. A neighbour
          // that bends away from p lies wholly beyond that plane, so it is
          // farther; only one that bends toward p (the surface curving
          // around p, as inside a sphere) can be nearer.
          const unsigned toward = side > 0.0 ? 1u : 8u;
          for (int edge = 0; edge < 3; ++edge)
          {
            if (here.Bends & (toward << edge))
            {
              consider(here.Across[edge]);
            }
          }
          break;
        }
        default:
          // A degenerate triangle: all three.
          for (std::int32_t other : here.Across)
          {
            consider(other);
          }
          break;
      }
      if (vertex >= 0)
      {
        // Nearest at a vertex: the triangles around it (a large fan, as at
        // a sphere's pole, through the edges' neighbours only).
        const std::int64_t v = here.Vertex[vertex];
        const std::int64_t first = around[static_cast<size_t>(v)];
        const std::int64_t last = around[static_cast<size_t>(v) + 1];
        if (last - first <= SmallFan)
        {
          for (std::int64_t a = first; a < last; ++a)
          {
            consider(aroundList[static_cast<size_t>(a)]);
          }
        }
        else
        {
          consider(here.Across[vertex]);
          consider(here.Across[(vertex + 2) % 3]);
        }
      }
      if (next == id || !(nextDistance2 < d2))
      {
        // The rules above look across the edges and around the nearest
        // vertex. Before the walk stops, the other triangles around the
        // three corners (small fans) are looked at too: one of them can bend
        // toward p where its neighbours across the edges bend away (a bumpy
        // surface). Only one that reaches into the ball of radius d around p
        // can be nearer: it has a corner beyond the plane through the nearest
        // point x normal to p - x (the ball lies wholly beyond it), and its
        // own plane passes nearer to p than d.
        // On the face, with all of them behind the plane as seen from p,
        // none can be nearer (the ball lies wholly in front).
        Vec3 x;
        PointTriangleDistance(p, a, b, e, nullptr, &x);
        const bool hidden = feature == TriangleFeature::Face &&
          ((side > 0.0 && (here.Ring & 1u)) || (side < 0.0 && (here.Ring & 2u)));
        const Vec3 toward = p - x;
        if (looked)
        {
          *looked = true;
          for (int corner = 0; corner < 3; ++corner)
          {
            const std::int64_t v = here.Vertex[corner];
            if (around[static_cast<size_t>(v) + 1] - around[static_cast<size_t>(v)] > SmallFan)
            {
              *looked = false;
            }
          }
        }
        if (!hidden)
        {
          aroundCorners(here,
            [&](std::int32_t t)
            {
              if (t == id)
              {
                return;
              }
              const Compact& c = compact[static_cast<size_t>(t)];
              const Vec3 y0 = c.At(0), y1 = c.At(1), y2 = c.At(2);
              if (!(Dot(y0 - x, toward) > 0.0 || Dot(y1 - x, toward) > 0.0 ||
                    Dot(y2 - x, toward) > 0.0))
              {
                return;
              }
              const Vec3 normal = Cross(y1 - y0, y2 - y0);
              const double height = Dot(normal, p - y0);
              if (height * height < d2 * Dot(normal, normal))
              {
                consider(t);
              }
            });
        }
      }
      if (next == id || !(nextDistance2 < d2))
      {
        break;
      }
      if (looked)
      {
        *looked = false; // a nearer one was found: the walk goes on
      }
      const double before2 = d2;
      from = id;
      id = next;
      d2 = nextDistance2;
      feature = nextFeature;
      // A long walk whose moves gain almost nothing crosses a surface that
      // is nearly at the same distance all over (deep inside a round shape,
      // near its centre): what is left to gain there is below what the field
      // can show.
      if (move >= longWalk && std::sqrt(before2) - std::sqrt(d2) < 1e-6 * halfDiagonal)
      {
        break;
      }
    }
    out2 = d2;
    if (outFeature)
    {
      *outFeature = feature;
    }
    return id;
  };
  // The points are visited in blocks: segments of SegmentX points along x,
  // in tiles of TileZ z-planes, all the segments of a tile at one x and y,
  // then at the next y, then the next x. Neighbouring points walk to the
  // same triangles, and a block's points read them while they are still in
  // the cache. Measured side by side (medians of 6 on a sphere of 10⁶
  // triangles at 128³): plane after plane took 1.46 times as long as whole x
  // lines in tiles, and those 1.05 times as long as these blocks.
  // The order changes no result: a walk starts from its own segment's points
  // only, and a round reads the last one's features.
  constexpr std::int64_t TileZ = 8;
  constexpr std::int64_t SegmentX = 32;
  const std::int64_t lines = count / nx;
  const std::int64_t segmentsPerLine = (nx + SegmentX - 1) / SegmentX;
  const std::int64_t segments = lines * segmentsPerLine;
  // The segment at place order: its line (returned) and its first x.
  const auto segmentAt = [&](std::int64_t order, std::int64_t& x0)
  {
    const std::int64_t perTile = segmentsPerLine * ny * TileZ;
    const std::int64_t tile = order / perTile;
    const std::int64_t first = tile * TileZ;
    const std::int64_t planes = std::min<std::int64_t>(TileZ, nz - first);
    const std::int64_t within = order - tile * perTile;
    const std::int64_t rest = within % (ny * planes);
    x0 = within / (ny * planes) * SegmentX;
    return rest / planes + static_cast<std::int64_t>(ny) * (first + rest % planes);
  };
  // Whether each point's walk ended with its last look (walk's *looked).
  std::vector<std::uint8_t> lookedAround(static_cast<size_t>(count), 0);
  Parallel(threads, segments,
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t order = begin; order < end; ++order)
      {
        std::int64_t x0;
        const std::int64_t line = segmentAt(order, x0);
        std::int32_t previous = -1;
        const std::int64_t lineEnd = line * nx + std::min<std::int64_t>(nx, x0 + SegmentX);
        for (std::int64_t n = line * nx + x0; n < lineEnd; ++n)
        {
          // The seeds' triangles of the points ahead are scattered over the
          // mesh: fetched ahead, so that their loads overlap this point's work.
          if (n + 8 < lineEnd && nearest[n + 8] >= 0)
          {
            __builtin_prefetch(&compact[static_cast<size_t>(nearest[n + 8])]);
          }
          if (nearest[n] < 0)
          {
            continue;
          }
          if (seeded[n])
          {
            previous = nearest[n];
            continue;
          }
          const Vec3 p = relativeAt(n);
          TriangleFeature feature;
          double d2 = featureDistance2(p, nearest[n], feature);
          std::int32_t id = nearest[n];
          const std::int32_t candidates[2] = { previous,
            prior.empty() ? -1 : prior[static_cast<size_t>(n)] };
          for (std::int32_t candidate : candidates)
          {
            if (candidate >= 0 && candidate != id)
            {
              TriangleFeature other;
              const double e2 = featureDistance2(p, candidate, other);
              if (e2 < d2)
              {
                d2 = e2;
                id = candidate;
                feature = other;
              }
            }
          }
          bool looked = false;
          id = walk(p, id, d2, feature, d2, nullptr, &looked);
          lookedAround[static_cast<size_t>(n)] = looked ? 1 : 0;
          nearest[n] = id;
          distance[n] = static_cast<float>(std::sqrt(d2));
          previous = id;
        }
      }
    });
  // The neighbours whose triangles are candidates: the 26 around a point
  // first, then the 98 of the next shell (for open triangles, first round).
  std::int64_t steps[124];
  int offsets[124][3];
  {
    int e = 0;
    for (int ring = 1; ring <= 2; ++ring)
    {
      for (int dk = -ring; dk <= ring; ++dk)
      {
        for (int dj = -ring; dj <= ring; ++dj)
        {
          for (int di = -ring; di <= ring; ++di)
          {
            if (std::max({ std::abs(di), std::abs(dj), std::abs(dk) }) != ring)
            {
              continue;
            }
            offsets[e][0] = di;
            offsets[e][1] = dj;
            offsets[e][2] = dk;
            steps[e] =
              di + static_cast<std::int64_t>(nx) * (dj + static_cast<std::int64_t>(ny) * dk);
            ++e;
          }
        }
      }
    }
  }
  // Whether neighbour e of the point at index lies in the grid.
  const auto neighbourInside = [&](const std::int64_t index[3], int e)
  {
    for (int a = 0; a < 3; ++a)
    {
      const std::int64_t u = index[a] + offsets[e][a];
      if (u < 0 || u >= dims[a])
      {
        return false;
      }
    }
    return true;
  };
  // Rounds until nothing changes. The first visits every point beyond the
  // band with its neighbours' triangles; each later one only the neighbours
  // of the points that changed, with those points' triangles. Every round
  // reads the last round's features and writes its changes after it, so the
  // result does not depend on the threads. A change lowers a distance by
  // more than gain, so the rounds end; a better triangle moves one cell a
  // round, so they are bounded by the grid's span in cells (beyond which
  // nothing is left to carry). Far from the folded boundary of the Colin27
  // head, better triangles travel 37 rounds; a bound of 32 rounds left points
  // at the grid's edge 0.11 to 0.15 r off.
  const int maxRounds = static_cast<int>(std::min<std::int64_t>(
    std::numeric_limits<int>::max(), static_cast<std::int64_t>(nx) + ny + nz));
  const double gain = 1e-3 * halfDiagonal;
  const std::int64_t plane = static_cast<std::int64_t>(nx) * ny;
  const double nearWalk = 3.0 * halfDiagonal;
  const double nearFolds = 12.0 * halfDiagonal;
  struct Change
  {
    std::int64_t Point;
    std::int32_t Id;
    float Distance;
  };
  std::vector<std::uint8_t> changed(static_cast<size_t>(count), 0);
  std::vector<std::int64_t> active;
  std::vector<std::int64_t> changedList;
  std::vector<std::int32_t> stamp;
  for (int round = 0; round < maxRounds; ++round)
  {
    if (round > 0)
    {
      if (changedList.empty())
      {
        break;
      }
      // The neighbours of what changed, each once, in order.
      if (stamp.empty())
      {
        stamp.assign(static_cast<size_t>(count), -1);
      }
      active.clear();
      for (std::int64_t c : changedList)
      {
        const std::int64_t index[3] = { c % nx, (c / nx) % ny,
          c / (static_cast<std::int64_t>(nx) * ny) };
        for (int e = 0; e < 26; ++e)
        {
          const std::int64_t n = c + steps[e];
          if (neighbourInside(index, e) && !seeded[n] && stamp[n] != round)
          {
            stamp[n] = round;
            active.push_back(n);
          }
        }
      }
      std::sort(active.begin(), active.end());
    }
    // The first round in the walks' blocks (SegmentX places a segment, the
    // last one of each line partly empty), the later ones in the order of
    // the points.
    const std::int64_t work =
      round == 0 ? segments * SegmentX : static_cast<std::int64_t>(active.size());
    std::vector<std::vector<Change>> found(static_cast<size_t>(threads));
    Parallel(threads, work,
      [&](int t, std::int64_t begin, std::int64_t end)
      {
        std::vector<Change>& mine = found[static_cast<size_t>(t)];
        for (std::int64_t w = begin; w < end; ++w)
        {
          std::int64_t n = 0;
          if (round == 0)
          {
            std::int64_t x0;
            const std::int64_t line = segmentAt(w / SegmentX, x0);
            if (x0 + w % SegmentX >= nx)
            {
              continue;
            }
            n = line * nx + x0 + w % SegmentX;
          }
          else
          {
            n = active[static_cast<size_t>(w)];
          }
          if (seeded[n] || nearest[n] < 0)
          {
            continue;
          }
          // A triangle with an open edge (a soup, a border) is where the
          // walk could not go on: its points ask all 26 neighbours (the first
          // round the 98 beyond them too). On a closed surface the walk did
          // the work, and the first round asks the six face neighbours: a
          // point whose walk ended in a hollow of the surface that is not the
          // nearest (far inside a folded surface, where many hollows are
          // nearly as near) takes a neighbour's better one, and the later
          // rounds carry it on. This holds at any distance and on one piece
          // of surface as on many. Within nearFolds (12 r) of a folded
          // surface the hollow that is nearest can be narrower than a cell
          // there (the tip of a fold seen from inside it), so that none of
          // the face neighbours lies in its reach: the first round also
          // compares the triangles of the 20 other neighbours. With the face
          // neighbours alone, on the Colin27 head's boundary at a quarter of
          // its range (1.9 M triangles), 80 of the points within 6 voxels of
          // it were 0.10 to 0.45 r off (3 within 8 voxels are 0.12 to 0.16 r
          // off now), and on a sphere with 15 bumps a turn 5 points were up
          // to 0.41 r off (Testing/Core/TestCollision.cxx,
          // CloseBeyondTheBandOnFoldedClosedSurfaces).
          const Compact& own = compact[static_cast<size_t>(nearest[n])];
          const bool open = own.Across[0] < 0 || own.Across[1] < 0 || own.Across[2] < 0;
          const std::int64_t index[3] = { n % nx, (n / nx) % ny,
            n / (static_cast<std::int64_t>(nx) * ny) };
          const Vec3 p = relativeAt(n);
          // Compared in double: the stored float would let a triangle at the
          // same distance (a fan around the nearest vertex) look nearer.
          double best = -1.0;
          double best2 = -1.0; // its square, as computed
          std::int32_t bestId = nearest[n];
          TriangleFeature bestFeature = TriangleFeature::Face; // of a neighbour's triangle taken
          // The first round's candidates are mostly the same few triangles,
          // and on a coarse mesh most of them share a corner with the point's
          // own. Two kinds are passed over without measuring them, which
          // changes nothing, since neither can be taken nor walked from:
          // - one already asked about, when it may not be walked from: if it
          //   was not taken then, it is at least the best then less gain,
          //   and the best has only come lower since;
          // - one that shares a corner with the point's own triangle, when
          //   the point's walk ended with its last look (lookedAround): it
          //   is not nearer than the own triangle, so not nearer than the
          //   best; and while the own triangle is the best it may not be
          //   walked from either (it touches the best, below).
          // Measured on the Colin27 head (below) with one thread, this takes
          // 42 % of the first round's distances away.
          const bool ownLooked = lookedAround[static_cast<size_t>(n)] != 0;
          std::int32_t asked[26];
          int askedCount = 0;
          // mayWalk: whether a triangle that is not nearer is walked from.
          const auto consider = [&](std::int32_t id, bool mayWalk)
          {
            if (id < 0 || id == bestId)
            {
              return;
            }
            if (round == 0)
            {
              bool again = false;
              for (int k = 0; k < askedCount; ++k)
              {
                again = again || asked[k] == id;
              }
              if (again && !mayWalk)
              {
                return;
              }
              if (!again && askedCount < 26)
              {
                asked[askedCount++] = id;
              }
              if (ownLooked && (!mayWalk || bestId == nearest[n]))
              {
                const Compact& other = compact[static_cast<size_t>(id)];
                if (own.HasVertex(other.Vertex[0]) || own.HasVertex(other.Vertex[1]) ||
                  own.HasVertex(other.Vertex[2]))
                {
                  return;
                }
              }
            }
            if (best < 0.0)
            {
              TriangleFeature unused;
              best2 = featureDistance2(p, bestId, unused);
              best = std::sqrt(best2);
            }
            TriangleFeature feature;
            double d2 = featureDistance2(p, id, feature);
            double d = std::sqrt(d2);
            // Near the surface (within NearWalk) a neighbour's triangle that
            // is not nearer can still lie on the slope of a nearer hollow
            // than the point's own (just beyond the band, where the seeds'
            // triangles are on both sides of a fold): the point walks from
            // it, unless it touches the point's own triangle (whose fans
            // its walk has seen).
            if (mayWalk && !(d < best - gain) && best < nearWalk)
            {
              const Compact& a = compact[static_cast<size_t>(bestId)];
              const Compact& b = compact[static_cast<size_t>(id)];
              const bool touches =
                a.HasVertex(b.Vertex[0]) || a.HasVertex(b.Vertex[1]) || a.HasVertex(b.Vertex[2]);
              if (!touches)
              {
                double walked2;
                TriangleFeature walkedFeature;
                const std::int32_t to = walk(p, id, d2, feature, walked2, &walkedFeature);
                const double walked = std::sqrt(walked2);
                if (walked < best - gain)
                {
                  id = to;
                  d = walked;
                  d2 = walked2;
                  feature = walkedFeature;
                }
              }
            }
            // Only a gain above Gain counts: on a fine mesh each neighbour's
            // triangle is a hair nearer, and following those hairs would
            // take a round per cell for nothing the field can show.
            if (d < best - gain)
            {
              best = d;
              best2 = d2;
              bestId = id;
              bestFeature = feature;
            }
          };
          if (round == 0 && !open)
          {
            if (index[0] > 0)
              consider(nearest[n - 1], true);
            if (index[0] + 1 < nx)
              consider(nearest[n + 1], true);
            if (index[1] > 0)
              consider(nearest[n - nx], true);
            if (index[1] + 1 < ny)
              consider(nearest[n + nx], true);
            if (index[2] > 0)
              consider(nearest[n - plane], true);
            if (index[2] + 1 < nz)
              consider(nearest[n + plane], true);
            if ((best >= 0.0 ? best : distance[n]) < nearFolds)
            {
              for (int e = 0; e < 26; ++e)
              {
                const int steps1 =
                  std::abs(offsets[e][0]) + std::abs(offsets[e][1]) + std::abs(offsets[e][2]);
                // The face neighbours were asked.
                if (steps1 > 1 && neighbourInside(index, e))
                {
                  consider(nearest[n + steps[e]], false);
                }
              }
            }
          }
          else
          {
            const int neighbours = round == 0 ? 124 : 26;
            for (int e = 0; e < neighbours; ++e)
            {
              // The later rounds ask every neighbour that changed.
              if (neighbourInside(index, e) && (round == 0 || changed[n + steps[e]]))
              {
                consider(nearest[n + steps[e]], true);
              }
            }
          }
          if (bestId != nearest[n])
          {
            // A neighbour's triangle is where that neighbour's walk ended:
            // this point walks on from it to its own nearest.
            bestId = walk(p, bestId, best2, bestFeature, best2);
            mine.push_back({ n, bestId, static_cast<float>(std::sqrt(best2)) });
          }
        }
      });
    for (std::int64_t c : changedList)
    {
      changed[static_cast<size_t>(c)] = 0;
    }
    changedList.clear();
    for (const auto& mine : found)
    {
      for (const Change& c : mine)
      {
        nearest[static_cast<size_t>(c.Point)] = c.Id;
        distance[static_cast<size_t>(c.Point)] = c.Distance;
        changed[static_cast<size_t>(c.Point)] = 1;
        changedList.push_back(c.Point);
      }
    }
  }
  if (options.Signed)
  {
    ApplySign(mesh, grid, order, compact.size(), nearest, distance, threads,
      [&](std::int32_t t, int edge)
      {
        const std::int32_t other = compact[static_cast<size_t>(t)].Across[edge];
        return other < 0 ? -1 : order[static_cast<size_t>(other)];
      });
  }
  return true;
}

//------------------------------------------------------------------------------
std::string CheckClosed(const TriangleMesh& mesh)
{
  // Every edge, directed as its triangle runs it: a closed, consistently
  // oriented surface runs each edge once each way.
  struct Edge
  {
    std::int64_t From, To;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * mesh.Triangles.size());
  for (const auto& t : mesh.Triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      if (t[e] != t[(e + 1) % 3])
      {
        edges.push_back({ t[e], t[(e + 1) % 3] });
      }
    }
  }
  const auto key = [](const Edge& e)
  { return std::make_pair(std::min(e.From, e.To), std::max(e.From, e.To)); };
  std::sort(edges.begin(), edges.end(),
    [&](const Edge& a, const Edge& b) { return key(a) < key(b); });
  std::int64_t open = 0, shared = 0, flipped = 0;
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    int forward = 0;
    while (j < edges.size() && key(edges[j]) == key(edges[i]))
    {
      forward += edges[j].From < edges[j].To ? 1 : 0;
      ++j;
    }
    const std::size_t count = j - i;
    if (count == 1)
    {
      ++open;
    }
    else if (count > 2)
    {
      ++shared;
    }
    else if (forward != 1)
    {
      ++flipped;
    }
    i = j;
  }
  if (open > 0)
  {
    return "the surface is not closed: " + std::to_string(open) +
      " of its edges border only one triangle";
  }
  if (shared > 0)
  {
    return "the surface is not a closed manifold: " + std::to_string(shared) +
      " of its edges are shared by more than two triangles";
  }
  if (flipped > 0)
  {
    return "the surface is not consistently oriented: " + std::to_string(flipped) +
      " of its edges are run the same way by both their triangles";
  }
  return "";
}

TriangleMesh MergeCoincidentPoints(const TriangleMesh& mesh)
{
  std::vector<std::int64_t> byPlace(mesh.Points.size());
  for (std::size_t i = 0; i < byPlace.size(); ++i)
  {
    byPlace[i] = static_cast<std::int64_t>(i);
  }
  const auto less = [&](std::int64_t a, std::int64_t b)
  {
    const Vec3& p = mesh.Points[static_cast<size_t>(a)];
    const Vec3& q = mesh.Points[static_cast<size_t>(b)];
    return p.x != q.x ? p.x < q.x : (p.y != q.y ? p.y < q.y : (p.z != q.z ? p.z < q.z : a < b));
  };
  std::sort(byPlace.begin(), byPlace.end(), less);
  TriangleMesh merged;
  std::vector<std::int64_t> target(mesh.Points.size());
  for (std::size_t i = 0; i < byPlace.size(); ++i)
  {
    const Vec3& p = mesh.Points[static_cast<size_t>(byPlace[i])];
    if (i == 0 || !(merged.Points.back().x == p.x && merged.Points.back().y == p.y &&
                    merged.Points.back().z == p.z))
    {
      merged.Points.push_back(p);
    }
    target[static_cast<size_t>(byPlace[i])] = static_cast<std::int64_t>(merged.Points.size()) - 1;
  }
  merged.Triangles.reserve(mesh.Triangles.size());
  for (const auto& t : mesh.Triangles)
  {
    merged.Triangles.push_back({ target[static_cast<size_t>(t[0])],
      target[static_cast<size_t>(t[1])], target[static_cast<size_t>(t[2])] });
  }
  return merged;
}

} // namespace physcam
