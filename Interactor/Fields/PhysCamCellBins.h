// SPDX-License-Identifier: BSD-3-Clause
// The triangles of a mesh binned by the grid cell their centroid is in, for
// the exact nearest triangle to a grid point (private to Interactor/Fields).
//
// A surface contoured from the grid's own values (a volume's boundary) puts
// each triangle in one cell, and a fine mesh puts it within a fraction of a
// cell of its centroid's. Then the triangles near a grid point are those of
// the cells near it. A search serves a block of 2³ points: it visits the
// cells in the order of their distance to the block, up to the farthest of
// the points' nearest triangles found so far: each cell's distance, less how
// far any triangle reaches out of its cell, bounds the distance to every
// triangle in it. A point reads a cell's triangles only when the box of
// them is nearer than its own nearest. The cells that hold triangles are one
// bit each, and the bits before each word are counted, so a cell's triangles
// are found with no table over the empty cells: about 0.2 bytes a cell, 24 an
// occupied cell (its triangles' box, which a search tries before them) and
// 16 a triangle.
#ifndef PhysCamCellBins_h
#define PhysCamCellBins_h

#include "PhysCamDistanceField.h"
#include "PhysCamTriangleDistance.h"

#include <cstdint>
#include <vector>

namespace physcam
{
namespace fields
{

class CellBins
{
public:
  /// The most triangles a cell holds on average for the bins to be kept: a
  /// search reads every triangle of the cells it visits.
  static constexpr int MostInACell = 4;

  /// Bins the triangles of mesh (ValidateMesh holds) on grid's cells, when
  /// no triangle reaches more than maxReach out of its centroid's cell,
  /// every centroid is within a cell of the grid, and the cells that hold
  /// triangles hold at most MostInACell on average; else Binned() is false
  /// (and the bins hold nothing). band: the farthest a search looks.
  CellBins(const TriangleMesh& mesh, const Grid& grid, double band, double maxReach, int threads);

  bool Binned() const { return this->Ready; }

  /// The cells that hold triangles, and the box of cell c's triangles
  /// (lowest corner, then highest; floats rounded outward): c from 0 to
  /// OccupiedCells() - 1.
  std::size_t OccupiedCells() const { return this->Start.empty() ? 0 : this->Start.size() - 1; }
  const float* CellBox(std::size_t c) const { return &this->Box[6 * c]; }

  /// The nearest triangles to count (at most 8) grid points p of the block
  /// of 2³ points whose first is (i, j, k): for each p[m], the triangle
  /// nearer than sqrt(bound2[m]) (at most the band) in found[m] and its
  /// squared distance in bound2[m], both unchanged when there is none (found[m]
  /// then keeps its hint, or -1); of triangles at the same distance, the
  /// lowest, as TriangleTree::Nearest. One walk over the cells near the block
  /// serves all its points, up to the farthest nearest triangle among them.
  void NearestOfBlock(int i, int j, int k, int count, const Vec3* p, double* bound2,
    std::int32_t* found) const;

private:
  struct Offset // a cell from a block's first point, and its least squared distance to the block
  {
    int D[3];
    double Min2;
  };

  bool Bin(const TriangleMesh& mesh, double maxReach, int threads,
    std::vector<std::uint64_t>& keys, std::vector<std::int32_t>& ids, double& slack) const;
  void Fill(const TriangleMesh& mesh, const std::vector<std::uint64_t>& keys,
    const std::vector<std::int32_t>& ids, std::uint64_t cells, std::size_t occupied);
  void Order(double band, double slack);

  const std::vector<Vec3>& Points;
  Grid Cells;
  bool Ready = false;
  std::int64_t Padded[3] = { 0, 0, 0 }; // cells -1 .. n - 1 along each axis
  std::vector<std::uint64_t> Occupied;    // a bit a padded cell
  std::vector<std::uint32_t> Before;      // the occupied cells before each word
  std::vector<std::uint32_t> Start;       // each occupied cell's first slot, and the end
  std::vector<float> Box;                 // each occupied cell's triangles' box (6 floats, outward)
  std::vector<TriangleSlot> Slots;                // by cell
  std::vector<Offset> Near;               // from a block of 2³ points, by their distance
};

} // namespace fields
} // namespace physcam

#endif
