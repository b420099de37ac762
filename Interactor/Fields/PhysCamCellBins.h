// SPDX-License-Identifier: BSD-3-Clause
// The triangles of a mesh binned by the grid cell their centroid is in
// (private to Interactor/Fields): whether they are small and few to a cell,
// as a surface contoured from the grid's own values (a volume's boundary)
// is, and the box of each occupied cell's triangles, from which the band's
// blocks are marked: there are about half as many occupied cells as
// triangles. 24 bytes an occupied cell, and 12 a triangle while they are
// sorted.
#ifndef PhysCamCellBins_h
#define PhysCamCellBins_h

#include "PhysCamDistanceField.h"

#include <cstdint>
#include <vector>

namespace physcam
{
namespace fields
{

class CellBins
{
public:
  /// The most triangles a cell holds on average for the bins to be kept.
  static constexpr int MostInACell = 4;

  /// Bins the triangles of mesh (ValidateMesh holds) on grid's cells, when
  /// no triangle reaches more than maxReach out of its centroid's cell,
  /// every centroid is within a cell of the grid, and the cells that hold
  /// triangles hold at most MostInACell on average; else Binned() is false
  /// (and the bins hold nothing).
  CellBins(const TriangleMesh& mesh, const Grid& grid, double maxReach, int threads);

  bool Binned() const { return this->Ready; }

  /// The cells that hold triangles, and the box of cell c's triangles
  /// (lowest corner, then highest; floats rounded outward): c from 0 to
  /// OccupiedCells() - 1.
  std::size_t OccupiedCells() const { return this->Box.size() / 6; }
  const float* CellBox(std::size_t c) const { return &this->Box[6 * c]; }

private:
  bool Bin(const TriangleMesh& mesh, double maxReach, int threads,
    std::vector<std::uint64_t>& keys, std::vector<std::int32_t>& ids) const;
  void Fill(const TriangleMesh& mesh, const std::vector<std::uint64_t>& keys,
    const std::vector<std::int32_t>& ids, std::size_t occupied);

  Grid Cells;
  bool Ready = false;
  std::int64_t Padded[3] = { 0, 0, 0 }; // cells -1 .. n - 1 along each axis
  std::vector<float> Box;                 // each occupied cell's triangles' box (6 floats, outward)
};

} // namespace fields
} // namespace physcam

#endif
