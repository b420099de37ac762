// SPDX-License-Identifier: BSD-3-Clause
// Validation and equality of the model's parameters (PhysCamParameters.h).
#include "PhysCamParameters.h"
#include "PhysCamParameterTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace physcam
{

namespace
{

const char* const AxisNames[3] = { "x", "y", "z" };

// Values as given, to the last digit; limits as written in ParameterLimits.
std::string FormatLimit(double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

std::string CheckRange(const char* name, double v, double lo, double hi)
{
  if (!std::isfinite(v) || v < lo || v > hi)
  {
    return std::string(name) + " = " + FormatExact(v) + " is outside [" + FormatLimit(lo) + ", " +
      FormatLimit(hi) + "]";
  }
  return {};
}

std::string CheckAxes(const char* name, const Vec3& v, double lo, double hi)
{
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(v[i]) || v[i] < lo || v[i] > hi)
    {
      return std::string(name) + "[" + AxisNames[i] + "] = " + FormatExact(v[i]) + " is outside [" +
        FormatLimit(lo) + ", " + FormatLimit(hi) + "]";
    }
  }
  return {};
}

} // namespace

//------------------------------------------------------------------------------
std::string FormatExact(double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

//------------------------------------------------------------------------------
const char* FieldTargetName(FieldTarget target)
{
  static const char* const names[NumberOfFieldTargets] = { "ViscousFriction",
    "AngularViscousFriction", "Mass", "ThresholdForce", "ThresholdVelocity", "ThresholdTorque",
    "ThresholdAngularVelocity" };
  const int i = static_cast<int>(target);
  return i >= 0 && i < NumberOfFieldTargets ? names[i] : "unknown";
}

//------------------------------------------------------------------------------
bool IsSymmetricPositiveDefinite(const Mat3& m)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (!std::isfinite(m.m[i][j]))
      {
        return false;
      }
    }
  }
  if (m.m[0][1] != m.m[1][0] || m.m[0][2] != m.m[2][0] || m.m[1][2] != m.m[2][1])
  {
    return false;
  }
  // Cholesky: every pivot must be positive.
  double l[3][3] = {};
  for (int j = 0; j < 3; ++j)
  {
    double d = m.m[j][j];
    for (int k = 0; k < j; ++k)
    {
      d -= l[j][k] * l[j][k];
    }
    if (!(d > 0.0))
    {
      return false;
    }
    l[j][j] = std::sqrt(d);
    for (int i = j + 1; i < 3; ++i)
    {
      double s = m.m[i][j];
      for (int k = 0; k < j; ++k)
      {
        s -= l[i][k] * l[j][k];
      }
      l[i][j] = s / l[j][j];
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool SameParameters(const ModelParameters& a, const ModelParameters& b)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (a.Inertia.m[i][j] != b.Inertia.m[i][j])
      {
        return false;
      }
    }
    if (a.TranslationLock[i] != b.TranslationLock[i] || a.RotationLock[i] != b.RotationLock[i])
    {
      return false;
    }
  }
  for (const AxisParameter& q : AxisParameters)
  {
    if (!SameVector(a.*q.Member, b.*q.Member))
    {
      return false;
    }
  }
  for (const BodyParameter& q : BodyParameters)
  {
    if (!(a.*q.Member == b.*q.Member))
    {
      return false;
    }
  }
  return a.Mass == b.Mass && a.KeepHorizon == b.KeepHorizon && a.KeepHeight == b.KeepHeight &&
    SameVector(a.WorldUp, b.WorldUp) && a.TimeStep == b.TimeStep;
}

//------------------------------------------------------------------------------
std::string ValidateParameters(const ModelParameters& p)
{
  using L = ParameterLimits;
  std::string e;
  if (!(e = CheckRange("Mass", p.Mass, L::MinMass, L::MaxMass)).empty())
  {
    return e;
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (!std::isfinite(p.Inertia.m[i][j]))
      {
        return "Inertia[" + std::to_string(i) + "][" + std::to_string(j) +
          "] = " + FormatExact(p.Inertia.m[i][j]) + " is not finite";
      }
    }
  }
  if (!IsSymmetricPositiveDefinite(p.Inertia))
  {
    std::string tensor;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        tensor += FormatExact(p.Inertia.m[i][j]) + (j < 2 ? " " : (i < 2 ? "; " : ""));
      }
    }
    return "Inertia = [" + tensor + "] is not a symmetric positive definite tensor";
  }
  for (int i = 0; i < 3; ++i)
  {
    if (p.Inertia.m[i][i] < L::MinMass || p.Inertia.m[i][i] > L::MaxMass)
    {
      return std::string("Inertia[") + AxisNames[i] + "] = " + FormatExact(p.Inertia.m[i][i]) +
        " is outside [" + FormatLimit(L::MinMass) + ", " + FormatLimit(L::MaxMass) + "]";
    }
  }
  for (const AxisParameter& a : AxisParameters)
  {
    if (!(e = CheckAxes(a.Name, p.*a.Member, 0.0, a.Max)).empty())
    {
      return e;
    }
  }
  // Any finite direction is one: Normalized scales before it divides, so a
  // tiny (even denormal) or a huge vector keeps its direction.
  if (!IsFinite(p.WorldUp) || Norm(Normalized(p.WorldUp)) == 0.0)
  {
    const std::string value = "WorldUp = (" + FormatExact(p.WorldUp.x) + ", " +
      FormatExact(p.WorldUp.y) + ", " + FormatExact(p.WorldUp.z) + ")";
    return value + (IsFinite(p.WorldUp) ? " is the zero vector: it has no direction"
                                        : " has a component that is not finite");
  }
  for (const BodyParameter& b : BodyParameters)
  {
    if (!(e = CheckRange(b.Name, p.*b.Member, b.Min, b.Max)).empty())
    {
      return e;
    }
  }
  if (p.StepHeight > p.EyeHeight)
  {
    return "StepHeight = " + FormatExact(p.StepHeight) + " is above EyeHeight = " +
      FormatExact(p.EyeHeight) + ": the legs cannot climb higher than the eye";
  }
  return CheckRange("TimeStep", p.TimeStep, L::MinTimeStep, L::MaxTimeStep);
}

//------------------------------------------------------------------------------
const AxisParameter* FindAxisParameter(const char* name)
{
  if (!name)
  {
    return nullptr;
  }
  for (const AxisParameter& q : AxisParameters)
  {
    if (std::string(q.Name) == name)
    {
      return &q;
    }
  }
  return nullptr;
}

const BodyParameter* FindBodyParameter(const char* name)
{
  if (!name)
  {
    return nullptr;
  }
  for (const BodyParameter& q : BodyParameters)
  {
    if (std::string(q.Name) == name)
    {
      return &q;
    }
  }
  return nullptr;
}

} // namespace physcam
