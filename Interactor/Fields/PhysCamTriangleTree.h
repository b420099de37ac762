// SPDX-License-Identifier: BSD-3-Clause
// The triangles of a mesh in a tree of boxes, for the exact distance from a
// point to the nearest of them (private to Interactor/Fields).
//
// The triangles are put in the order of their centroids along a Morton
// curve (a radix sort of the curve's 48-bit keys), and the tree is built over
// that order: each node splits its run where the keys' highest differing bit
// changes (the middle of the run when all keys are alike), down to leaves of
// at most LeafSize triangles. The boxes are floats rounded outward, so that
// a box is never nearer to a point than the triangles in it: the search
// skips a box only when nothing in it can be nearer, and the nearest it finds
// is the exact nearest (the triangles themselves are read in double, from
// the mesh's own points: the tree holds 16 bytes a triangle and a node of 32
// bytes for every two leaves).
#ifndef PhysCamTriangleTree_h
#define PhysCamTriangleTree_h

#include "PhysCamDistanceField.h"
#include "PhysCamTriangleDistance.h"

#include <cstdint>
#include <vector>

namespace physcam
{
namespace fields
{

/// The triangles in the order of their centroids along a space-filling
/// curve through the mesh's box (16 bits an axis, interleaved): ids, with
/// their keys in keys.
void CurveOrder(const TriangleMesh& mesh, int threads, std::vector<std::uint64_t>& keys,
  std::vector<std::int32_t>& ids);

class TriangleTree
{
public:
  static constexpr int LeafSize = 4;

  /// Over every triangle of mesh (ValidateMesh holds, and the mesh has
  /// fewer than 2³¹ points), which the tree reads while it lives; threads
  /// for the keys.
  TriangleTree(const TriangleMesh& mesh, int threads);

  /// The triangle nearest to p among those nearer than sqrt(bound2), and its
  /// squared distance in bound2 (unchanged, and hint returned, when none is).
  /// Of triangles at the same distance, the lowest (below hint, the one
  /// already at bound2, when given): the answer does not depend on the
  /// tree's shape.
  std::int32_t Nearest(const Vec3& p, double& bound2, std::int32_t hint = -1) const;

private:
  struct Node // 32 bytes: two to a cache line
  {
    float Low[3];
    float High[3];
    std::int32_t Index; // an inner node: its second child (the first is next); a leaf: its first slot
    std::int32_t Count; // a leaf: its triangles (0: an inner node)
  };

  std::int32_t Build(std::int64_t begin, std::int64_t end, const std::vector<std::uint64_t>& keys,
    int depth);
  double BoxDistance2(const Node& node, const Vec3& p) const;


  const std::vector<Vec3>& Points;
  std::vector<Node> Nodes;
  std::vector<TriangleSlot> Slots;      // the triangles in the curve's order
};

} // namespace fields
} // namespace physcam

#endif
