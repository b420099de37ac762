// SPDX-License-Identifier: BSD-3-Clause
// Whether the triangles of a mesh bin in the grid's cells (private to
// Interactor/Fields): each lies within half a cell of the cell its centroid
// is in, and the cells that hold triangles hold few on average, as a surface
// contoured from the grid's own values (a volume's boundary) does. Then the
// exact band comes from the triangles' regions (PhysCamRegionBand.h). A bit
// a cell while it looks.
#ifndef PhysCamCellBins_h
#define PhysCamCellBins_h

#include "PhysCamDistanceField.h"

namespace physcam
{
namespace fields
{
/// The most triangles a cell holds on average for the triangles to bin.
constexpr int MostInACell = 4;

/// Whether the triangles of mesh (ValidateMesh holds) bin in grid's cells:
/// no triangle reaches more than maxReach out of its centroid's cell, every
/// centroid is within a cell of the grid, and the cells that hold triangles
/// hold at most MostInACell on average.
bool TrianglesBinInCells(const TriangleMesh& mesh, const Grid& grid, double maxReach, int threads);

} // namespace fields
} // namespace physcam

#endif
