// SPDX-License-Identifier: BSD-3-Clause
/**
 * A scalar parameter field on a regular grid, sampled trilinearly.
 *
 * Plain C++: the physics core samples it at the camera's position every step,
 * so a sample is a matrix-vector product, eight loads and seven blends, with no
 * allocation. The values are read in place from the caller's array (any
 * numeric type), which the field keeps alive through Keep.
 */
#ifndef PhysCamField_h
#define PhysCamField_h

#include "PhysCamMath.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace physcam
{

struct ScalarField
{
  /// What a sample outside the grid's bounds gives.
  enum class OutsidePolicy
  {
    Clamp,  ///< the value at the nearest point of the grid (its border)
    Default ///< OutsideValue
  };

  /// The numeric types the values may have.
  enum class ValueType
  {
    Float64,
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64
  };

  /// The range of a cell's size, in scene units, that Validate accepts: a
  /// finer grid's world-to-index transform overflows between the grid and
  /// where a camera may be; a coarser one's far corner can (2^31 points).
  static constexpr double MinimumSpacing = 1e-30;
  static constexpr double MaximumSpacing = 1e30;

  int Dimensions[3] = { 0, 0, 0 }; ///< points along the grid's i, j, k axes
  Vec3 Origin;                     ///< world position of point (0, 0, 0)
  Vec3 Spacing{ 1.0, 1.0, 1.0 };   ///< distance between points, [MinimumSpacing, MaximumSpacing]
  /// Index axes in world (columns), as vtkImageData's direction matrix:
  /// world = Origin + Direction·(Spacing ⊙ index).
  Mat3 Direction = Mat3::Diagonal({ 1.0, 1.0, 1.0 });
  OutsidePolicy Outside = OutsidePolicy::Clamp;
  double OutsideValue = 1.0;
  /// Whether values may be negative (a signed distance); parameter fields may not.
  bool AllowNegative = false;

  /// The values, point i + nx·(j + ny·k) at Data[(i + nx·(j + ny·k))·Stride].
  const void* Data = nullptr;
  ValueType Type = ValueType::Float64;
  std::int64_t Stride = 1;
  /// Keeps Data alive (an owned vector, or the caller's array).
  std::shared_ptr<const void> Keep;

  /// Owns a copy of values (x fastest) as the field's data.
  void SetValues(std::vector<double> values);

  /**
   * "" when the field can be sampled, else what is wrong with it: no points,
   * a spacing or origin that is not a positive finite number, a singular
   * direction, a negative or non-finite value (the first one is named).
   * Prepares the world-to-index transform.
   */
  std::string Validate();

  /// Trilinear interpolation at a world position (the field must be valid).
  double Sample(const Vec3& position) const;

  /**
   * The trilinear value and its gradient (world frame) at a world position.
   * On a face between cells the gradient is the one of the cell Sample
   * reads; along an axis where the position is outside the grid (clamped) its
   * component is 0. Outside the grid under OutsidePolicy::Default: the
   * outside value and a zero gradient.
   */
  double SampleWithGradient(const Vec3& position, Vec3& gradient) const;

  /**
   * What SampleWithGradient gives from a cell's corners v (CornerValues'
   * order), the fractions t within it, and whether each axis is inside the
   * grid (a clamped axis has no slope): for a walk that holds the corners of
   * the cell it ends in.
   */
  double CellValueAndGradient(
    const double v[8], const double t[3], const bool inside[3], Vec3& gradient) const;

  /**
   * The values at the 8 corners of the cell whose first point is base, corner
   * c at base + (c & 1, (c >> 1) & 1, (c >> 2) & 1): v000, v100, v010, v110,
   * v001, v101, v011, v111.
   */
  void CornerValues(const std::int64_t base[3], double v[8]) const;

  /// The world-to-index transform that Validate prepared: index = W·(world - Origin).
  const Mat3& GetWorldToIndex() const { return this->WorldToIndex; }

  /**
   * A bound on how fast the trilinear field changes along any world
   * direction (per scene unit), for a field validated with AllowNegative (a
   * distance: about 1); +infinity for other fields. Each partial derivative
   * along an index axis a is a blend of differences of neighbouring samples,
   * at most Δ_a = max |v(i + e_a) - v(i)|; the world gradient is Wᵀ times
   * those partials, so its length is at most Σ_a Δ_a·|row a of W|.
   */
  double GetSteepest() const { return this->Steepest; }

  /// The number of points.
  std::int64_t GetNumberOfPoints() const
  {
    return static_cast<std::int64_t>(this->Dimensions[0]) * this->Dimensions[1] *
      this->Dimensions[2];
  }
  /// Value of point n (no bounds check).
  double GetValue(std::int64_t n) const;

private:
  // The cell of a world position (its first point's index per axis), the
  // fractions within it, and whether each axis is inside the grid (not
  // clamped); false outside the grid under OutsidePolicy::Default.
  bool Locate(const Vec3& position, std::int64_t base[3], double t[3], bool inside[3]) const;

  Mat3 WorldToIndex = Mat3::Diagonal({ 1.0, 1.0, 1.0 });
  double Steepest = 0.0;
};

} // namespace physcam

#endif
