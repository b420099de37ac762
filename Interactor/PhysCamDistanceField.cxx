// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamDistanceField.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

namespace physcam
{

double PointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  // The closest point by Voronoi regions of the triangle (vertices, edges,
  // face), in barycentric terms: with ab = b - a, ac = c - a, ap = p - a,
  // d1 = ab·ap, d2 = ac·ap, ...; each region's test is a sign of these dots.
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = Dot(ab, ap);
  const double d2 = Dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return Norm(ap); // vertex a
  }
  const Vec3 bp = p - b;
  const double d3 = Dot(ab, bp);
  const double d4 = Dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return Norm(bp); // vertex b
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double denominator = d1 - d3;
    const double v = denominator > 0.0 ? d1 / denominator : 0.0;
    return Norm(ap - v * ab); // edge ab
  }
  const Vec3 cp = p - c;
  const double d5 = Dot(ab, cp);
  const double d6 = Dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return Norm(cp); // vertex c
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double denominator = d2 - d6;
    const double w = denominator > 0.0 ? d2 / denominator : 0.0;
    return Norm(ap - w * ac); // edge ac
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double denominator = (d4 - d3) + (d5 - d6);
    const double w = denominator > 0.0 ? (d4 - d3) / denominator : 0.0;
    return Norm(bp - w * (c - b)); // edge bc
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0))
  {
    // Degenerate (collinear) triangle: the nearest of its three edges.
    auto segment = [&p](const Vec3& s, const Vec3& e)
    {
      const Vec3 d = e - s;
      const double l2 = Dot(d, d);
      const double t = l2 > 0.0 ? std::min(1.0, std::max(0.0, Dot(p - s, d) / l2)) : 0.0;
      return Norm(p - (s + t * d));
    };
    return std::min(segment(a, b), std::min(segment(b, c), segment(a, c)));
  }
  const double v = vb / sum;
  const double w = vc / sum;
  return Norm(ap - v * ab - w * ac); // face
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
    }
  }
  return "";
}

std::uint64_t DistanceFieldBytes(const Grid& grid)
{
  // The distances, the squared distances and the transform's scratch: three
  // floats a point, and a float of headroom for the transform's line buffers.
  std::uint64_t points = 1;
  for (int d : grid.Dimensions)
  {
    points *= static_cast<std::uint64_t>(std::max(d, 0));
  }
  return 16 * points;
}

namespace
{
constexpr float Infinity = std::numeric_limits<float>::infinity();

// One line of the squared distance transform: f holds n samples spaced by s
// (f = 0 at seeds, +inf elsewhere, or the previous pass's squared distances);
// out(p) = min_q s²(p - q)² + f(q). Lower envelope of the parabolas rooted
// at each finite sample; v and z are scratch of size n and n + 1.
void Transform1D(const float* f, std::int64_t stride, int n, double s, float* out,
  std::vector<int>& v, std::vector<double>& z)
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
  int zBegin, int zEnd, float* out)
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
      float* row = out + (static_cast<std::int64_t>(k) * ny + j) * nx;
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        const Vec3 p{ o.x + i * s.x, o.y + j * s.y, o.z + k * s.z };
        const double d = PointTriangleDistance(p, a, b, c);
        if (d <= r && d < row[i])
        {
          row[i] = static_cast<float>(d);
        }
      }
    }
  }
}

template <typename Work>
void Parallel(int threads, std::int64_t count, const Work& work)
{
  if (threads <= 1 || count < 2)
  {
    work(0, 0, count);
    return;
  }
  std::vector<std::thread> pool;
  const std::int64_t chunk = (count + threads - 1) / threads;
  for (int t = 1; t < threads; ++t)
  {
    const std::int64_t begin = std::min(count, t * chunk);
    const std::int64_t end = std::min(count, begin + chunk);
    pool.emplace_back([&work, t, begin, end]() { work(t, begin, end); });
  }
  work(0, 0, std::min(count, chunk));
  for (std::thread& th : pool)
  {
    th.join();
  }
}
} // namespace

bool ComputeDistanceField(const TriangleMesh& mesh, const Grid& grid, std::vector<float>& distance,
  const std::function<bool(double)>& progress, int threads)
{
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
  const double r = 0.5 * Norm(s); // half the cell diagonal
  std::atomic<bool> aborted{ false };
  if (!ValidateMesh(mesh).empty())
  {
    distance.clear();
    return false; // never read beyond the points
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
        const double first = std::ceil((std::min(z0, std::min(z1, z2)) - r - o.z) / s.z);
        const double last = std::floor((std::max(z0, std::max(z1, z2)) + r - o.z) / s.z);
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
      for (const auto& binner : bins)
      {
        for (std::int64_t n : binner[static_cast<size_t>(t)])
        {
        if ((++done & 4095) == 0)
        {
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
        const auto& tri = mesh.Triangles[static_cast<size_t>(n)];
        // A triangle whose box holds far more grid points than lie within r
        // of it (a sliver across the grid's axes, a large slanted face) is
        // cut by longest-edge bisection: the union of the pieces is the
        // triangle, so the distance to it is the smallest over the pieces,
        // and the pieces' boxes hold only points near them. Without this, the
        // box of each of 10⁶ long slivers held a plane of the grid (minutes).
        const Vec3& ta = mesh.Points[static_cast<size_t>(tri[0])];
        const Vec3& tb = mesh.Points[static_cast<size_t>(tri[1])];
        const Vec3& tc = mesh.Points[static_cast<size_t>(tri[2])];
        if (std::max(Dot(tb - ta, tb - ta), std::max(Dot(tc - tb, tc - tb), Dot(ta - tc, ta - tc))) <=
          smallPiece2)
        {
          // The common case, a triangle within two cells: seeded as it is.
          SeedTriangle(ta, tb, tc, grid, r, static_cast<int>(zBegin), static_cast<int>(zEnd), out);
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
            BoxIsWasteful(a, b, c, std::sqrt(ab) + std::sqrt(bc) + std::sqrt(ca), r, s))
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
          SeedTriangle(a, b, c, grid, r, static_cast<int>(zBegin), static_cast<int>(zEnd), out);
        }
        }
      }
    });
  if (aborted)
  {
    return false;
  }

  // Pass 2: squared distance to the nearest seed, one axis at a time.
  std::vector<float> squared(static_cast<size_t>(count));
  for (std::int64_t n = 0; n < count; ++n)
  {
    squared[n] = distance[n] < Infinity ? 0.0f : Infinity;
  }
  std::vector<float> scratch(static_cast<size_t>(count));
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
          Transform1D(squared.data() + first, stride, n, s[axis], scratch.data() + first, v, z);
        }
      });
    squared.swap(scratch);
    if (progress && !progress(0.8 + 0.2 * (axis + 1) / 3.0))
    {
      return false;
    }
  }
  for (std::int64_t n = 0; n < count; ++n)
  {
    if (!(distance[n] < Infinity))
    {
      distance[n] = std::sqrt(squared[n]);
    }
  }
  return true;
}

} // namespace physcam
