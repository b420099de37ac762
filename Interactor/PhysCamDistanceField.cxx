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

  // Pass 1: the seeds, exact near the surface. Each thread keeps its own
  // minimum, merged afterwards (no atomics in the inner loop).
  std::vector<std::vector<float>> partial(static_cast<size_t>(threads - 1));
  const std::int64_t triangles = static_cast<std::int64_t>(mesh.Triangles.size());
  Parallel(threads, triangles,
    [&](int t, std::int64_t begin, std::int64_t end)
    {
      std::vector<float>* target = &distance;
      if (t > 0)
      {
        partial[t - 1].assign(static_cast<size_t>(count), Infinity);
        target = &partial[t - 1];
      }
      float* out = target->data();
      for (std::int64_t n = begin; n < end; ++n)
      {
        if (t == 0 && ((n - begin) & 4095) == 0)
        {
          if (aborted.load(std::memory_order_relaxed) ||
            (progress && !progress(0.8 * (n - begin) / std::max<std::int64_t>(1, end - begin))))
          {
            aborted = true;
            return;
          }
        }
        else if (((n - begin) & 4095) == 0 && aborted.load(std::memory_order_relaxed))
        {
          return;
        }
        const auto& tri = mesh.Triangles[static_cast<size_t>(n)];
        const Vec3& a = mesh.Points[static_cast<size_t>(tri[0])];
        const Vec3& b = mesh.Points[static_cast<size_t>(tri[1])];
        const Vec3& c = mesh.Points[static_cast<size_t>(tri[2])];
        int lo[3];
        int hi[3];
        bool outside = false;
        for (int i = 0; i < 3; ++i)
        {
          const double mn = std::min(a[i], std::min(b[i], c[i])) - r;
          const double mx = std::max(a[i], std::max(b[i], c[i])) + r;
          lo[i] = static_cast<int>(std::max(0.0, std::ceil((mn - o[i]) / s[i])));
          const double top = std::floor((mx - o[i]) / s[i]);
          hi[i] = static_cast<int>(std::min(static_cast<double>(grid.Dimensions[i] - 1), top));
          outside = outside || lo[i] > hi[i] || !std::isfinite(mn) || !std::isfinite(mx);
        }
        if (outside)
        {
          continue;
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
    });
  if (aborted)
  {
    return false;
  }
  for (const std::vector<float>& part : partial)
  {
    for (std::int64_t n = 0; n < count; ++n)
    {
      distance[n] = std::min(distance[n], part[n]);
    }
  }
  partial.clear();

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
