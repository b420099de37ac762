// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamDistanceField.h"

#include "PhysCamBandBlocks.h"
#include "PhysCamCellBins.h"
#include "PhysCamFarField.h"
#include "PhysCamParallel.h"
#include "PhysCamRegionBand.h"
#include "PhysCamTriangleDistance.h"
#include "PhysCamTriangleTree.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>

namespace physcam
{

using fields::IsDegenerate;

double PointTriangleDistance(
  const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, TriangleFeature* feature, Vec3* closest)
{
  Vec3 unusedPoint;
  Vec3& x = closest ? *closest : unusedPoint;
  TriangleFeature unused;
  TriangleFeature& where = feature ? *feature : unused;
  // A degenerate triangle is the union of its edges: the region tests of
  // ProperTriangleDistance2 assume a proper triangle and would misplace p.
  return std::sqrt(fields::TriangleDistance2(p, a, b, c, IsDegenerate(b - a, c - a), where, x));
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
  // The distances and the nearest triangles (a float and a 32-bit id a
  // point), the far tier's nearest seeds and the band's blocks.
  std::uint64_t points = 1;
  for (int d : grid.Dimensions)
  {
    points *= static_cast<std::uint64_t>(std::max(d, 0));
  }
  return 8 * points + fields::FarTierBytes(grid) + points / 64 + 64;
}

namespace
{
using fields::ForEachRow;
using fields::Parallel;
using fields::TriangleTree;
constexpr float Infinity = std::numeric_limits<float>::infinity();
// The most triangles the clusters' regions may try for each point of the
// band before the tree's search is cheaper: the tree reads about a hundred
// boxes and triangles for a point among many small triangles.
constexpr double ClusterTries = 48.0;
using fields::Block;
using fields::Blocks;

// The squared band a point's search looks within: a hair over, so that a
// point at exactly the band is in it.
double SearchReach2(double band)
{
  return band * band * (1.0 + 1e-12) + std::numeric_limits<double>::min();
}

// The squared band the blocks are marked within: a hair over the searches'.
double MarkReach2(double band)
{
  return band * band * (1.0 + 1e-9);
}

// The side of a closed, consistently oriented mesh (CheckClosed) a point is
// on, from the triangle nearest to it: the nearest point of that triangle is
// on its face, an edge or a vertex, and the side is the sign of (p - x)·n for
// x on that feature and n its angle-weighted pseudo-normal: the face's normal,
// the sum of the two faces' normals along an edge, the sum of the faces'
// normals around a vertex weighted by their angles there (Bærentzen and
// Aanæs: (p - x)·n > 0 exactly outside, at the nearest point). A mesh whose
// triangles turn inward (a negative volume) is read the other way.
class Sides
{
public:
  // across: the triangle across each edge (fields::AcrossEdges).
  Sides(const TriangleMesh& mesh, std::vector<std::array<std::int32_t, 3>> across)
    : Mesh(mesh)
    , Across(std::move(across))
    , FaceNormal(mesh.Triangles.size())
    , VertexNormal(mesh.Points.size())
  {
    double volume = 0.0;
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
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
      FaceNormal[t] = unit;
      const Vec3* corner[3] = { &a, &b, &c };
      for (int v = 0; v < 3; ++v)
      {
        const Vec3 e1 = *corner[(v + 1) % 3] - *corner[v];
        const Vec3 e2 = *corner[(v + 2) % 3] - *corner[v];
        const double angle = std::atan2(Norm(Cross(e1, e2)), Dot(e1, e2));
        Vec3& sum = VertexNormal[static_cast<size_t>(tri[v])];
        sum = sum + angle * unit;
      }
    }
    Orientation = volume < 0.0 ? -1.0 : 1.0;
  }

  /// Below 0 inside, above 0 outside (0: on the pseudo-normal's plane).
  double Of(const Vec3& p, std::int32_t t) const
  {
    const auto& tri = Mesh.Triangles[static_cast<size_t>(t)];
    const Vec3* corner[3] = { &Mesh.Points[static_cast<size_t>(tri[0])],
      &Mesh.Points[static_cast<size_t>(tri[1])], &Mesh.Points[static_cast<size_t>(tri[2])] };
    TriangleFeature feature;
    PointTriangleDistance(p, *corner[0], *corner[1], *corner[2], &feature);
    Vec3 normal = FaceNormal[static_cast<size_t>(t)];
    Vec3 anchor = *corner[0];
    int edge = -1;
    switch (feature)
    {
      case TriangleFeature::VertexA:
      case TriangleFeature::VertexB:
      case TriangleFeature::VertexC:
      {
        const int v = feature == TriangleFeature::VertexA
          ? 0
          : (feature == TriangleFeature::VertexB ? 1 : 2);
        normal = VertexNormal[static_cast<size_t>(tri[v])];
        anchor = *corner[v];
        break;
      }
      case TriangleFeature::EdgeAB:
        edge = 0;
        break;
      case TriangleFeature::EdgeBC:
        edge = 1;
        break;
      case TriangleFeature::EdgeCA:
        edge = 2;
        break;
      default:
        break;
    }
    if (edge >= 0)
    {
      const std::int32_t other = Across[static_cast<size_t>(t)][static_cast<size_t>(edge)];
      if (other >= 0)
      {
        normal = normal + FaceNormal[static_cast<size_t>(other)];
      }
      anchor = *corner[edge];
    }
    return Orientation * Dot(p - anchor, normal);
  }

private:
  const TriangleMesh& Mesh;
  std::vector<std::array<std::int32_t, 3>> Across;
  std::vector<Vec3> FaceNormal;
  std::vector<Vec3> VertexNormal;
  double Orientation = 1.0;
};

// The blocks (lo .. hi on each axis) whose points' box the box (mn, mx) grown
// by the band reaches, false when none; the grown box's coordinates are
// clamped to the grid in double before any conversion to int.
bool BlocksReached(const Grid& grid, double band, const double mn[3], const double mx[3],
  int lo[3], int hi[3])
{
  const Vec3& o = grid.Origin;
  const Vec3& s = grid.Spacing;
  for (int a = 0; a < 3; ++a)
  {
    const double first = std::max(0.0, std::ceil((mn[a] - band - o[a]) / s[a]));
    const double last = std::min(
      static_cast<double>(grid.Dimensions[a] - 1), std::floor((mx[a] + band - o[a]) / s[a]));
    if (!(first <= last))
    {
      return false;
    }
    lo[a] = static_cast<int>(first) / Block;
    hi[a] = static_cast<int>(last) / Block;
  }
  return true;
}

// Marks the blocks of lo .. hi whose points' box comes within sqrt(reach2)
// of the box (mn, mx): not the corners of the grown box, which no point of
// the band reaches.
void MarkNearBox(Blocks& marked, const Grid& grid, const int blocks[3], double reach2,
  const double mn[3], const double mx[3], const int lo[3], const int hi[3])
{
  const Vec3& o = grid.Origin;
  const Vec3& s = grid.Spacing;
  const auto gap = [&](int a, int b)
  {
    const double first = o[a] + s[a] * (Block * b);
    const double last = o[a] + s[a] * std::min(Block * b + Block - 1, grid.Dimensions[a] - 1);
    const double out = std::max(0.0, std::max(first - mx[a], mn[a] - last));
    return out * out;
  };
  for (int k = lo[2]; k <= hi[2]; ++k)
  {
    const double gk = gap(2, k);
    for (int j = lo[1]; j <= hi[1]; ++j)
    {
      const double gjk = gk + gap(1, j);
      if (!(gjk <= reach2))
      {
        continue;
      }
      const std::int64_t row = (static_cast<std::int64_t>(k) * blocks[1] + j) * blocks[0];
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        if (gjk + gap(0, i) <= reach2)
        {
          marked.Mark(row + i);
        }
      }
    }
  }
}

// Where the band can be: every block of Block³ grid points within reach of a
// piece of a triangle's box grown by the band. A triangle larger than a block
// is cut by longest-edge bisection first (the union of the pieces is the
// triangle), so that a large slanted face marks the blocks near it, not its
// whole box; pieces that do not come within the band of the grid are dropped
// (a face far larger than the grid is cut only where it crosses it).
Blocks MarkBandBlocks(
  const TriangleMesh& mesh, const Grid& grid, double band, const int blocks[3], int threads)
{
  Blocks marked(static_cast<std::int64_t>(blocks[0]) * blocks[1] * blocks[2]);
  const Vec3& s = grid.Spacing;
  const double blockSize = Block * std::min(s.x, std::min(s.y, s.z));
  const double piece2 = blockSize * blockSize;
  const double reach2 = MarkReach2(band);
  using Piece = std::array<Vec3, 3>;
  Parallel(threads, static_cast<std::int64_t>(mesh.Triangles.size()),
    [&](int, std::int64_t begin, std::int64_t end)
    {
      std::vector<Piece> pieces;
      for (std::int64_t t = begin; t < end; ++t)
      {
        const auto& tri = mesh.Triangles[static_cast<size_t>(t)];
        pieces.assign(1, { mesh.Points[static_cast<size_t>(tri[0])],
                           mesh.Points[static_cast<size_t>(tri[1])],
                           mesh.Points[static_cast<size_t>(tri[2])] });
        while (!pieces.empty())
        {
          const Piece piece = pieces.back();
          pieces.pop_back();
          double mn[3];
          double mx[3];
          for (int a = 0; a < 3; ++a)
          {
            mn[a] = std::min(piece[0][a], std::min(piece[1][a], piece[2][a]));
            mx[a] = std::max(piece[0][a], std::max(piece[1][a], piece[2][a]));
          }
          int lo[3];
          int hi[3];
          if (!BlocksReached(grid, band, mn, mx, lo, hi))
          {
            continue;
          }
          const Vec3 ab = piece[1] - piece[0];
          const Vec3 bc = piece[2] - piece[1];
          const Vec3 ca = piece[0] - piece[2];
          const double lab = Dot(ab, ab);
          const double lbc = Dot(bc, bc);
          const double lca = Dot(ca, ca);
          const double longest = std::max(lab, std::max(lbc, lca));
          const bool several = hi[0] > lo[0] + 1 || hi[1] > lo[1] + 1 || hi[2] > lo[2] + 1;
          if (longest > piece2 && several)
          {
            const int e = longest == lab ? 0 : (longest == lbc ? 1 : 2);
            const Vec3 m = 0.5 * (piece[static_cast<size_t>(e)] + piece[static_cast<size_t>((e + 1) % 3)]);
            Piece one = piece;
            Piece two = piece;
            one[static_cast<size_t>((e + 1) % 3)] = m;
            two[static_cast<size_t>(e)] = m;
            pieces.push_back(one);
            pieces.push_back(two);
            continue;
          }
          MarkNearBox(marked, grid, blocks, reach2, mn, mx, lo, hi);
        }
      }
    });
  return marked;
}

// The exact band from the tree: every grid point in a marked block gets the
// exact distance to the nearest triangle and which one it is, when that is
// within the band (the others are left to the far tier). The grid is walked
// in tiles of Tile³ points, a row of tiles at a time; each point first tries
// the triangle its predecessor in the tile found, which bounds its search
// from the start, and neighbouring points read the same part of the tree.
bool ExactBand(const fields::MeshTriangles& triangles, const TriangleTree& tree, const Grid& grid,
  double band, const Blocks& marked, const int blocks[3], int threads,
  const std::function<bool(double)>& progress, float* distance, std::vector<std::int32_t>& nearest)
{
  constexpr int Tile = 2 * Block;
  const int* dims = grid.Dimensions;
  const int tiles[3] = { (dims[0] + Tile - 1) / Tile, (dims[1] + Tile - 1) / Tile,
    (dims[2] + Tile - 1) / Tile };
  const double band2 = SearchReach2(band);
  return ForEachRow(threads, static_cast<std::int64_t>(tiles[1]) * tiles[2], progress,
    [&](std::int64_t tileRow)
    {
      const int j0 = static_cast<int>(tileRow % tiles[1]) * Tile;
      const int k0 = static_cast<int>(tileRow / tiles[1]) * Tile;
      for (int i0 = 0; i0 < dims[0]; i0 += Tile)
      {
        std::int32_t previous = -1;
        for (int k = k0; k < std::min(dims[2], k0 + Tile); ++k)
        {
          for (int j = j0; j < std::min(dims[1], j0 + Tile); ++j)
          {
            const std::int64_t blockRow = ((k / Block) * blocks[1] + j / Block) * blocks[0];
            for (int i = i0; i < std::min(dims[0], i0 + Tile); ++i)
            {
              if (!marked.Marked(blockRow + i / Block))
              {
                continue;
              }
              const Vec3 p = grid.Point(i, j, k);
              double best2 = band2;
              std::int32_t found = -1;
              const std::int64_t n = (static_cast<std::int64_t>(k) * dims[1] + j) * dims[0] + i;
              if (previous >= 0)
              {
                const double d2 = triangles.Distance2(p, previous);
                if (d2 < best2)
                {
                  best2 = d2;
                  found = previous;
                }
              }
              found = tree.Nearest(p, best2, found);
              previous = found >= 0 ? found : previous;
              if (found >= 0)
              {
                distance[n] = static_cast<float>(std::sqrt(best2));
                nearest[static_cast<size_t>(n)] = found;
              }
            }
          }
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

double DistanceFieldBand(const Grid& grid, double exactBand)
{
  const Vec3& s = grid.Spacing;
  const double cells = 3.0 * std::max(s.x, std::max(s.y, s.z));
  return std::isfinite(exactBand) ? std::max(cells, exactBand) : cells;
}

bool ComputeDistanceField(const TriangleMesh& mesh, const Grid& grid, std::vector<float>& distance,
  const std::function<bool(double)>& progress, const DistanceFieldOptions& options)
{
  const std::int64_t count =
    static_cast<std::int64_t>(grid.Dimensions[0]) * grid.Dimensions[1] * grid.Dimensions[2];
  distance.assign(static_cast<size_t>(std::max<std::int64_t>(count, 0)), Infinity);
  if (count <= 0)
  {
    return true;
  }
  if (!ComputeDistanceField(mesh, grid, distance.data(), progress, options))
  {
    if (!ValidateMesh(mesh).empty() ||
      mesh.Triangles.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
      mesh.Points.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    {
      distance.clear(); // refused: no field at all
    }
    return false;
  }
  return true;
}

bool ComputeDistanceField(const TriangleMesh& mesh, const Grid& grid, float* distance,
  const std::function<bool(double)>& progress, const DistanceFieldOptions& options)
{
  const int nx = grid.Dimensions[0];
  const int ny = grid.Dimensions[1];
  const int nz = grid.Dimensions[2];
  const std::int64_t count = static_cast<std::int64_t>(nx) * ny * nz;
  if (count <= 0)
  {
    return true;
  }
  const int threads = fields::PassThreads(options.Threads);
  Parallel(threads, count,
    [distance](int, std::int64_t begin, std::int64_t end)
    { std::fill(distance + begin, distance + end, Infinity); });
  if (!ValidateMesh(mesh).empty() ||
    mesh.Triangles.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
    mesh.Points.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    return false; // never read beyond the points
  }
  const double band = DistanceFieldBand(grid, options.ExactBand);
  // The passes' shares of the progress: the band, then the far tier.
  const auto share = [&progress](double from, double to)
  {
    return [&progress, from, to](double f) { return !progress || progress(from + (to - from) * f); };
  };
  const fields::MeshTriangles triangles(mesh);
  std::vector<std::int32_t> nearest(static_cast<size_t>(count), -1);
  // The triangle across each edge: the regions' and the sign's.
  std::vector<std::array<std::int32_t, 3>> across;
  {
    const int blocks[3] = { (nx + Block - 1) / Block, (ny + Block - 1) / Block,
      (nz + Block - 1) / Block };
    // The band from the triangles' regions where the triangles are small
    // and few to a cell (a volume's boundary): every point within it, which
    // are all in the blocks the tree's search would mark. From clusters of
    // triangles where they are not, when the clusters' regions are tight
    // (many small triangles to a cell, on a smooth surface). The tree's
    // search, in the marked blocks, where neither suits.
    const Vec3& s = grid.Spacing;
    const bool binned = options.BinTriangles &&
      fields::TrianglesBinInCells(mesh, grid, 0.5 * std::min(s.x, std::min(s.y, s.z)), threads);
    bool done = share(0.0, 0.05)(1.0);
    fields::BandOutcome outcome = fields::BandOutcome::Unsuited;
    if (done && binned)
    {
      outcome = fields::RegionBand(mesh, triangles, grid, SearchReach2(band), nullptr, blocks,
        threads, share(0.05, 0.8), distance, nearest, across);
      done = outcome != fields::BandOutcome::Aborted;
    }
    else if (done && options.BinTriangles)
    {
      outcome = fields::ClusterBand(mesh, triangles, grid, SearchReach2(band), ClusterTries,
        threads, share(0.05, 0.8), distance, nearest, across);
      done = outcome != fields::BandOutcome::Aborted;
    }
    if (done && outcome == fields::BandOutcome::Unsuited)
    {
      const auto marked = MarkBandBlocks(mesh, grid, band, blocks, threads);
      const TriangleTree tree(mesh, threads);
      done = ExactBand(triangles, tree, grid, band, marked, blocks, threads, share(0.05, 0.8),
        distance, nearest);
    }
    if (!done)
    {
      return false;
    }
  }
  std::unique_ptr<Sides> sides;
  if (options.Signed)
  {
    if (across.empty())
    {
      across = fields::AcrossEdges(mesh, fields::StarsOf(mesh), threads);
    }
    sides.reset(new Sides(mesh, std::move(across)));
    Parallel(threads, count,
      [&](int, std::int64_t begin, std::int64_t end)
      {
        for (std::int64_t n = begin; n < end; ++n)
        {
          const std::int32_t t = nearest[static_cast<size_t>(n)];
          if (t < 0 || !(distance[n] > 0.0f))
          {
            continue;
          }
          if (sides->Of(grid.Point(n), t) < 0.0)
          {
            distance[n] = -distance[n];
          }
        }
      });
  }
  return fields::FarTier(triangles, grid, distance, nearest, options.Signed,
    [&sides](const Vec3& p, std::int32_t t) { return sides ? sides->Of(p, t) : 1.0; },
    options.FarFromLattice, threads,
    share(0.8, 1.0));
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
    if (i == 0 || !SameVector(merged.Points.back(), p))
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
