// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamField.h"

#include <algorithm>
#include <cmath>

namespace physcam
{

std::string ScalarField::Validate() const
{
  static const char* const axes[3] = { "x", "y", "z" };
  long long count = 1;
  for (int i = 0; i < 3; ++i)
  {
    if (this->Dimensions[i] < 1)
    {
      return std::string("the field has no points along ") + axes[i];
    }
    if (!std::isfinite(this->Spacing[i]) || !(this->Spacing[i] > 0.0))
    {
      return std::string("the field's spacing along ") + axes[i] + " is not a positive number";
    }
    if (!std::isfinite(this->Origin[i]))
    {
      return std::string("the field's origin along ") + axes[i] + " is not finite";
    }
    count *= this->Dimensions[i];
  }
  if (static_cast<long long>(this->Values.size()) != count)
  {
    return "the field has " + std::to_string(this->Values.size()) + " values for " +
      std::to_string(count) + " points";
  }
  for (size_t i = 0; i < this->Values.size(); ++i)
  {
    if (!std::isfinite(this->Values[i]) || this->Values[i] < 0.0)
    {
      return "the field's value at point " + std::to_string(i) + " is negative or not finite";
    }
  }
  if (this->Outside == OutsidePolicy::Default &&
    (!std::isfinite(this->OutsideValue) || this->OutsideValue < 0.0))
  {
    return "the field's outside value is negative or not finite";
  }
  return {};
}

double ScalarField::Sample(const Vec3& position) const
{
  int base[3];
  double t[3];
  for (int i = 0; i < 3; ++i)
  {
    const int n = this->Dimensions[i];
    const double u = (position[i] - this->Origin[i]) / this->Spacing[i];
    if (!(u >= 0.0 && u <= n - 1))
    {
      if (this->Outside == OutsidePolicy::Default)
      {
        return this->OutsideValue;
      }
    }
    // Clamp to the grid; the last cell takes u = n - 1 with weight 1.
    const double c = std::min(std::max(u, 0.0), static_cast<double>(n - 1));
    int cell = static_cast<int>(c);
    if (cell >= n - 1)
    {
      cell = std::max(n - 2, 0);
    }
    base[i] = cell;
    t[i] = n > 1 ? c - cell : 0.0;
  }
  const long long nx = this->Dimensions[0];
  const long long nxy = nx * this->Dimensions[1];
  const long long dx = this->Dimensions[0] > 1 ? 1 : 0;
  const long long dy = this->Dimensions[1] > 1 ? nx : 0;
  const long long dz = this->Dimensions[2] > 1 ? nxy : 0;
  const double* v = this->Values.data() + base[0] + nx * base[1] + nxy * base[2];
  const double c00 = v[0] + t[0] * (v[dx] - v[0]);
  const double c10 = v[dy] + t[0] * (v[dy + dx] - v[dy]);
  const double c01 = v[dz] + t[0] * (v[dz + dx] - v[dz]);
  const double c11 = v[dz + dy] + t[0] * (v[dz + dy + dx] - v[dz + dy]);
  const double c0 = c00 + t[1] * (c10 - c00);
  const double c1 = c01 + t[1] * (c11 - c01);
  return c0 + t[2] * (c1 - c0);
}

} // namespace physcam
