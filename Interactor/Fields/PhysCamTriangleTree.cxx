// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamTriangleTree.h"

#include "PhysCamParallel.h"
#include "PhysCamRadixSort.h"
#include "PhysCamTriangleDistance.h"

#include <cmath>
#include <limits>

namespace physcam
{
namespace fields
{

namespace
{
// 16 bits of v to every third bit of 48.
std::uint64_t Spread16(std::uint64_t v)
{
  v &= 0xffff;
  v = (v | v << 16) & 0x0000ff0000ffULL;
  v = (v | v << 8) & 0x00f00f00f00fULL;
  v = (v | v << 4) & 0x0c30c30c30c3ULL;
  v = (v | v << 2) & 0x249249249249ULL;
  return v;
}

} // namespace

void CurveOrder(const TriangleMesh& mesh, int threads, std::vector<std::uint64_t>& keys,
  std::vector<std::int32_t>& ids)
{
  const std::size_t n = mesh.Triangles.size();
  Vec3 low{ std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  Vec3 high = -low;
  for (const Vec3& p : mesh.Points)
  {
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], p[a]);
      high[a] = std::max(high[a], p[a]);
    }
  }
  keys.resize(n);
  ids.resize(n);
  Parallel(threads, static_cast<std::int64_t>(n),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t t = begin; t < end; ++t)
      {
        const auto& tri = mesh.Triangles[static_cast<size_t>(t)];
        std::uint64_t key = 0;
        for (int a = 0; a < 3; ++a)
        {
          const double centroid = (mesh.Points[static_cast<size_t>(tri[0])][a] +
                                    mesh.Points[static_cast<size_t>(tri[1])][a] +
                                    mesh.Points[static_cast<size_t>(tri[2])][a]) /
            3.0;
          const double extent = high[a] - low[a];
          const double unit = extent > 0.0 ? (centroid - low[a]) / extent : 0.0;
          const double cell = std::min(65535.0, std::max(0.0, std::floor(unit * 65536.0)));
          key |= Spread16(static_cast<std::uint64_t>(cell)) << a;
        }
        keys[static_cast<size_t>(t)] = key;
        ids[static_cast<size_t>(t)] = static_cast<std::int32_t>(t);
      }
    });
  RadixSort(keys, ids);
}

TriangleTree::TriangleTree(const TriangleMesh& mesh, int threads)
  : Points(mesh.Points)
{
  const std::size_t n = mesh.Triangles.size();
  std::vector<std::uint64_t> keys;
  std::vector<std::int32_t> ids;
  CurveOrder(mesh, threads, keys, ids);
  Slots.resize(n);
  for (std::size_t s = 0; s < n; ++s)
  {
    Slots[s] = TriangleSlot::Of(mesh, static_cast<size_t>(ids[s]));
  }
  Nodes.reserve(n > 0 ? 2 * ((n + LeafSize - 1) / LeafSize) : 1);
  if (n > 0)
  {
    Build(0, static_cast<std::int64_t>(n), keys, 0);
  }
}

std::int32_t TriangleTree::Build(
  std::int64_t begin, std::int64_t end, const std::vector<std::uint64_t>& keys, int depth)
{
  const std::int32_t index = static_cast<std::int32_t>(Nodes.size());
  Nodes.emplace_back();
  if (end - begin <= LeafSize)
  {
    Node& leaf = Nodes[static_cast<size_t>(index)];
    leaf.Index = static_cast<std::int32_t>(begin);
    leaf.Count = static_cast<std::int32_t>(end - begin);
    SlotsBox(Points, Slots.data() + begin, Slots.data() + end, leaf.Low, leaf.High);
    return index;
  }
  // Where the highest bit in which the run's keys differ turns from 0 to 1;
  // the middle when they are alike, or when that split is very uneven deep
  // down (keys of one cell).
  std::int64_t split = begin + (end - begin) / 2;
  const std::uint64_t first = keys[static_cast<size_t>(begin)];
  const std::uint64_t last = keys[static_cast<size_t>(end - 1)];
  if (first != last && depth < 64)
  {
    int bit = 63;
    while (!(((first ^ last) >> bit) & 1))
    {
      --bit;
    }
    const std::uint64_t mask = ~((std::uint64_t{ 1 } << bit) - 1);
    const std::uint64_t upper = (first & mask) | (std::uint64_t{ 1 } << bit);
    std::int64_t lo = begin;
    std::int64_t hi = end - 1;
    while (lo < hi) // the first key at or above upper
    {
      const std::int64_t mid = lo + (hi - lo) / 2;
      if (keys[static_cast<size_t>(mid)] >= upper)
      {
        hi = mid;
      }
      else
      {
        lo = mid + 1;
      }
    }
    split = lo;
  }
  Build(begin, split, keys, depth + 1);
  const std::int32_t second = Build(split, end, keys, depth + 1);
  Node& node = Nodes[static_cast<size_t>(index)];
  const Node& a = Nodes[static_cast<size_t>(index) + 1];
  const Node& b = Nodes[static_cast<size_t>(second)];
  for (int i = 0; i < 3; ++i)
  {
    node.Low[i] = std::min(a.Low[i], b.Low[i]);
    node.High[i] = std::max(a.High[i], b.High[i]);
  }
  node.Index = second;
  node.Count = 0;
  return index;
}

double TriangleTree::BoxDistance2(const Node& node, const Vec3& p) const
{
  double sum = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double below = static_cast<double>(node.Low[a]) - p[a];
    const double above = p[a] - static_cast<double>(node.High[a]);
    const double out = std::max(0.0, std::max(below, above));
    sum += out * out;
  }
  return sum;
}

std::int32_t TriangleTree::Nearest(const Vec3& p, double& bound2, std::int32_t hint) const
{
  if (Nodes.empty() || !(BoxDistance2(Nodes[0], p) <= bound2))
  {
    return hint;
  }
  // Depth-first, the nearer child first; a node waits with its box's
  // distance and is skipped when the best found since is nearer.
  constexpr int Depth = 160; // the build's depth is at most 64 + log2(count)
  // Left uninitialised: a search writes only the entries it pushes.
  struct Waiting
  {
    std::int32_t Node;
    double Distance2;
  };
  Waiting stack[Depth];
  int top = 0;
  std::int32_t node = 0;
  std::int32_t found = hint;
  for (;;)
  {
    const Node& n = Nodes[static_cast<size_t>(node)];
    if (n.Count > 0)
    {
      for (std::int32_t s = n.Index; s < n.Index + n.Count; ++s)
      {
        const TriangleSlot& slot = Slots[static_cast<size_t>(s)];
        TakeNearer(slot.Distance2(Points, p), slot.Id(), bound2, found);
      }
    }
    else
    {
      std::int32_t near = node + 1;
      std::int32_t far = n.Index;
      double dNear = BoxDistance2(Nodes[static_cast<size_t>(near)], p);
      double dFar = BoxDistance2(Nodes[static_cast<size_t>(far)], p);
      if (dFar < dNear)
      {
        std::swap(near, far);
        std::swap(dNear, dFar);
      }
      if (dNear <= bound2)
      {
        if (dFar <= bound2 && top < Depth)
        {
          stack[top++] = { far, dFar };
        }
        node = near;
        continue;
      }
    }
    node = -1;
    while (top > 0)
    {
      const Waiting& waiting = stack[--top];
      if (waiting.Distance2 <= bound2)
      {
        node = waiting.Node;
        break;
      }
    }
    if (node < 0)
    {
      return found;
    }
  }
}

} // namespace fields
} // namespace physcam
