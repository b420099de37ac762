// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamField.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace physcam
{

namespace
{
template <typename T>
inline double Load(const void* data, std::int64_t index)
{
  return static_cast<double>(static_cast<const T*>(data)[index]);
}

inline double LoadValue(ScalarField::ValueType type, const void* data, std::int64_t index)
{
  switch (type)
  {
    case ScalarField::ValueType::Float64:
      return Load<double>(data, index);
    case ScalarField::ValueType::Float32:
      return Load<float>(data, index);
    case ScalarField::ValueType::Int8:
      return Load<std::int8_t>(data, index);
    case ScalarField::ValueType::UInt8:
      return Load<std::uint8_t>(data, index);
    case ScalarField::ValueType::Int16:
      return Load<std::int16_t>(data, index);
    case ScalarField::ValueType::UInt16:
      return Load<std::uint16_t>(data, index);
    case ScalarField::ValueType::Int32:
      return Load<std::int32_t>(data, index);
    case ScalarField::ValueType::UInt32:
      return Load<std::uint32_t>(data, index);
    case ScalarField::ValueType::Int64:
      return Load<std::int64_t>(data, index);
    case ScalarField::ValueType::UInt64:
      return Load<std::uint64_t>(data, index);
  }
  return 0.0;
}

// The eight corners of the cell whose first point is v (offsets: the steps
// to the next point along each axis, in points), for one value type, in
// CornerValues' order (bit 0: +i, bit 1: +j, bit 2: +k).
template <typename T>
void Corners(const T* v, std::int64_t stride, const std::int64_t offsets[3], double out[8])
{
  const std::int64_t dx = offsets[0] * stride;
  const std::int64_t dy = offsets[1] * stride;
  const std::int64_t dz = offsets[2] * stride;
  out[0] = static_cast<double>(v[0]);
  out[1] = static_cast<double>(v[dx]);
  out[2] = static_cast<double>(v[dy]);
  out[3] = static_cast<double>(v[dy + dx]);
  out[4] = static_cast<double>(v[dz]);
  out[5] = static_cast<double>(v[dz + dx]);
  out[6] = static_cast<double>(v[dz + dy]);
  out[7] = static_cast<double>(v[dz + dy + dx]);
}

// The corners for the field's value type: one dispatch for the eight.
void GatherCorners(ScalarField::ValueType type, const void* data, std::int64_t first,
  std::int64_t stride, const std::int64_t offsets[3], double out[8])
{
  switch (type)
  {
    case ScalarField::ValueType::Float64:
      return Corners(static_cast<const double*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::Float32:
      return Corners(static_cast<const float*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::Int8:
      return Corners(static_cast<const std::int8_t*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::UInt8:
      return Corners(static_cast<const std::uint8_t*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::Int16:
      return Corners(static_cast<const std::int16_t*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::UInt16:
      return Corners(static_cast<const std::uint16_t*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::Int32:
      return Corners(static_cast<const std::int32_t*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::UInt32:
      return Corners(static_cast<const std::uint32_t*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::Int64:
      return Corners(static_cast<const std::int64_t*>(data) + first, stride, offsets, out);
    case ScalarField::ValueType::UInt64:
      return Corners(static_cast<const std::uint64_t*>(data) + first, stride, offsets, out);
  }
  std::fill(out, out + 8, 0.0);
}

// Trilinear interpolation of a cell's corners with fractions t.
double Trilinear(const double v[8], const double t[3])
{
  const double c00 = v[0] + t[0] * (v[1] - v[0]);
  const double c10 = v[2] + t[0] * (v[3] - v[2]);
  const double c01 = v[4] + t[0] * (v[5] - v[4]);
  const double c11 = v[6] + t[0] * (v[7] - v[6]);
  const double c0 = c00 + t[1] * (c10 - c00);
  const double c1 = c01 + t[1] * (c11 - c01);
  return c0 + t[2] * (c1 - c0);
}
} // namespace

void ScalarField::SetValues(std::vector<double> values)
{
  auto owned = std::make_shared<std::vector<double>>(std::move(values));
  this->Data = owned->data();
  this->Type = ValueType::Float64;
  this->Stride = 1;
  this->Keep = owned;
}

double ScalarField::GetValue(std::int64_t n) const
{
  return LoadValue(this->Type, this->Data, n * this->Stride);
}

std::string ScalarField::Validate()
{
  static const char* const axes[3] = { "i", "j", "k" };
  for (int i = 0; i < 3; ++i)
  {
    if (this->Dimensions[i] < 1)
    {
      return std::string("the field has no points along ") + axes[i] + " (an empty extent)";
    }
    // From 1e-30 to 1e30 scene units: a finer grid's world-to-index entries
    // (up to 1/spacing) overflow on the way to the grid from where a camera
    // may be, or are infinite (a spacing of 5e-308 gave NaN samples, and the
    // camera stopped without a word).
    if (!(this->Spacing[i] >= MinimumSpacing && this->Spacing[i] <= MaximumSpacing))
    {
      char given[32];
      std::snprintf(given, sizeof(given), "%.6g", this->Spacing[i]);
      return std::string("the field's spacing along ") + axes[i] + " is " + given +
        (std::isfinite(this->Spacing[i]) && this->Spacing[i] > 0.0
            ? ": a cell's size must be from 1e-30 to 1e30 scene units"
            : ", not a positive number");
    }
    if (!std::isfinite(this->Origin[i]))
    {
      return std::string("the field's origin along ") + axes[i] + " is not finite";
    }
  }
  if (!this->Data)
  {
    return "the field has no values";
  }
  if (this->Stride < 1)
  {
    return "the field's value stride is not positive";
  }
  // World to index: (Direction·diag(Spacing))⁻¹, column by column.
  Mat3 indexToWorld;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      indexToWorld.m[i][j] = this->Direction.m[i][j] * this->Spacing[j];
    }
  }
  for (int j = 0; j < 3; ++j)
  {
    Vec3 e;
    e[j] = 1.0;
    Vec3 column;
    if (!Solve3(indexToWorld, e, column) ||
      !(std::isfinite(column[0]) && std::isfinite(column[1]) && std::isfinite(column[2])))
    {
      return "the field's direction matrix is singular";
    }
    for (int i = 0; i < 3; ++i)
    {
      this->WorldToIndex.m[i][j] = column[i];
    }
  }
  const std::int64_t n = this->GetNumberOfPoints();
  for (std::int64_t p = 0; p < n; ++p)
  {
    const double v = this->GetValue(p);
    if (!std::isfinite(v) || (v < 0.0 && !this->AllowNegative))
    {
      const std::int64_t nx = this->Dimensions[0];
      const std::int64_t ny = this->Dimensions[1];
      return "the field's value at point (" + std::to_string(p % nx) + ", " +
        std::to_string((p / nx) % ny) + ", " + std::to_string(p / (nx * ny)) + ") is " +
        std::to_string(v) + (this->AllowNegative ? ": values must be finite"
                                                 : ": values must be finite and >= 0");
    }
  }
  this->Steepest = std::numeric_limits<double>::infinity();
  if (this->AllowNegative)
  {
    const std::int64_t nx = this->Dimensions[0];
    const std::int64_t ny = this->Dimensions[1];
    const std::int64_t nz = this->Dimensions[2];
    const std::int64_t step[3] = { 1, nx, nx * ny };
    double largest[3] = { 0.0, 0.0, 0.0 };
    for (std::int64_t k = 0; k < nz; ++k)
    {
      for (std::int64_t j = 0; j < ny; ++j)
      {
        for (std::int64_t i = 0; i < nx; ++i)
        {
          const std::int64_t p = i + nx * (j + ny * k);
          const double v = this->GetValue(p);
          const bool next[3] = { i + 1 < nx, j + 1 < ny, k + 1 < nz };
          for (int a = 0; a < 3; ++a)
          {
            if (next[a])
            {
              largest[a] = std::max(largest[a], std::fabs(this->GetValue(p + step[a]) - v));
            }
          }
        }
      }
    }
    this->Steepest = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const Vec3 row{ this->WorldToIndex.m[a][0], this->WorldToIndex.m[a][1],
        this->WorldToIndex.m[a][2] };
      this->Steepest += largest[a] * Norm(row);
    }
    if (!std::isfinite(this->Steepest))
    {
      this->Steepest = std::numeric_limits<double>::infinity();
    }
  }
  if (this->Outside == OutsidePolicy::Default &&
    (!std::isfinite(this->OutsideValue) || (this->OutsideValue < 0.0 && !this->AllowNegative)))
  {
    return "the field's outside value " + std::to_string(this->OutsideValue) +
      " is negative or not finite";
  }
  return {};
}

#if defined(__GNUC__)
#define PHYSCAM_UNLIKELY(condition) __builtin_expect(!!(condition), 0)
#else
#define PHYSCAM_UNLIKELY(condition) (condition)
#endif

namespace
{
// The index coordinate of a row whose terms of opposite signs overflowed (a
// position some 1e278 from a rotated grid of the finest spacing), or of a NaN
// position: the same row scaled by 2^-960, exactly, tells the side; a NaN
// goes to 0.
double Overflowed(const Mat3& worldToIndex, int i, const Vec3& offset)
{
  const double side = std::ldexp(worldToIndex.m[i][0], -960) * offset.x +
    std::ldexp(worldToIndex.m[i][1], -960) * offset.y +
    std::ldexp(worldToIndex.m[i][2], -960) * offset.z;
  return side > 0.0 ? std::numeric_limits<double>::infinity()
                    : -std::numeric_limits<double>::infinity();
}
} // namespace

bool ScalarField::Locate(
  const Vec3& position, std::int64_t base[3], double t[3], bool inside[3]) const
{
  const Vec3 offset = position - this->Origin;
  Vec3 u = this->WorldToIndex * offset;
  const bool outsideIsDefault = this->Outside == OutsidePolicy::Default;
#if defined(__GNUC__)
#pragma GCC unroll 3
#endif
  for (int i = 0; i < 3; ++i)
  {
    if (PHYSCAM_UNLIKELY(std::isnan(u[i])))
    {
      u[i] = Overflowed(this->WorldToIndex, i, offset);
    }
    const int n = this->Dimensions[i];
    const double last = static_cast<double>(n - 1);
    // Inside within 1e-9 of a cell: a point on the border, mapped to index
    // space and back, is still on it.
    if (outsideIsDefault && !(u[i] >= -1e-9 && u[i] <= last + 1e-9))
    {
      return false;
    }
    // Clamped to the grid (a NaN position clamps to 0); the last point is the
    // end of the last cell, with weight 1. An axis clamped to the border has
    // no slope there.
    inside[i] = n > 1 && u[i] >= 0.0 && u[i] <= last;
    const double c = std::min(std::max(u[i], 0.0), last);
    std::int64_t cell = static_cast<std::int64_t>(c);
    if (cell >= n - 1)
    {
      cell = std::max(n - 2, 0);
    }
    base[i] = cell;
    t[i] = n > 1 ? c - static_cast<double>(cell) : 0.0;
  }
  return true;
}

double ScalarField::Sample(const Vec3& position) const
{
  std::int64_t base[3];
  double t[3];
  bool inside[3];
  if (!this->Locate(position, base, t, inside))
  {
    return this->OutsideValue;
  }
  double v[8];
  this->CornerValues(base, v);
  return Trilinear(v, t);
}

double ScalarField::SampleWithGradient(const Vec3& position, Vec3& gradient) const
{
  std::int64_t base[3];
  double t[3];
  bool inside[3];
  if (!this->Locate(position, base, t, inside))
  {
    gradient = {};
    return this->OutsideValue;
  }
  double v[8];
  this->CornerValues(base, v);
  return this->CellValueAndGradient(v, t, inside, gradient);
}

double ScalarField::CellValueAndGradient(
  const double v[8], const double t[3], const bool inside[3], Vec3& gradient) const
{
  const double v000 = v[0], v100 = v[1], v010 = v[2], v110 = v[3];
  const double v001 = v[4], v101 = v[5], v011 = v[6], v111 = v[7];
  const double x = t[0], y = t[1], z = t[2];
  // The partial derivatives of the trilinear form in index units.
  Vec3 d;
  d.x = (1 - y) * (1 - z) * (v100 - v000) + y * (1 - z) * (v110 - v010) +
    (1 - y) * z * (v101 - v001) + y * z * (v111 - v011);
  d.y = (1 - x) * (1 - z) * (v010 - v000) + x * (1 - z) * (v110 - v100) +
    (1 - x) * z * (v011 - v001) + x * z * (v111 - v101);
  d.z = (1 - x) * (1 - y) * (v001 - v000) + x * (1 - y) * (v101 - v100) +
    (1 - x) * y * (v011 - v010) + x * y * (v111 - v110);
  for (int i = 0; i < 3; ++i)
  {
    if (!inside[i])
    {
      d[i] = 0.0;
    }
  }
  // index = W·(world - Origin), so grad_world = Wᵀ·grad_index.
  gradient = TransposeTimes(this->WorldToIndex, d);
  return Trilinear(v, t);
}

void ScalarField::CornerValues(const std::int64_t base[3], double v[8]) const
{
  const std::int64_t nx = this->Dimensions[0];
  const std::int64_t nxy = nx * this->Dimensions[1];
  // A flat axis (one point) has its cell's two corners in one place.
  const std::int64_t offsets[3] = { this->Dimensions[0] > 1 ? 1 : 0,
    this->Dimensions[1] > 1 ? nx : 0, this->Dimensions[2] > 1 ? nxy : 0 };
  const std::int64_t first = (base[0] + nx * base[1] + nxy * base[2]) * this->Stride;
  GatherCorners(this->Type, this->Data, first, this->Stride, offsets, v);
}

} // namespace physcam
