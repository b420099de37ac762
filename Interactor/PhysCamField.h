// SPDX-License-Identifier: BSD-3-Clause
/**
 * A scalar parameter field on a regular grid, sampled trilinearly.
 *
 * Plain C++: the physics core samples it at the camera's position every step,
 * so a sample is a few multiplications and eight loads, with no allocation.
 */
#ifndef PhysCamField_h
#define PhysCamField_h

#include "PhysCamMath.h"

#include <string>
#include <vector>

namespace physcam
{

struct ScalarField
{
  /// What a sample outside the grid's bounds gives.
  enum class OutsidePolicy
  {
    Clamp,  ///< the value at the nearest point of the grid's border
    Default ///< OutsideValue
  };

  int Dimensions[3] = { 0, 0, 0 }; ///< points along x, y, z (1 for a flat axis)
  Vec3 Origin;                     ///< world position of point (0, 0, 0)
  Vec3 Spacing{ 1.0, 1.0, 1.0 };   ///< distance between points, > 0 on every axis
  std::vector<double> Values;      ///< point values, x fastest, then y, then z
  OutsidePolicy Outside = OutsidePolicy::Clamp;
  double OutsideValue = 1.0;

  /// "" when the field can be sampled, else what is wrong with it.
  std::string Validate() const;

  /// Trilinear interpolation at a world position (the field must be valid).
  double Sample(const Vec3& position) const;
};

} // namespace physcam

#endif
