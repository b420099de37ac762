// SPDX-License-Identifier: BSD-3-Clause
/**
 * The eight sliders of the physical camera's parameters, as applications show
 * them (the walkthrough's HUD, the ParaView plugin's panel): mass, viscous
 * friction, threshold force and stiffness, and their rotational
 * counterparts, each the same on three axes or scaling its three axes
 * together. A slider spans four decades around the value it was centred on,
 * logarithmically; for the thresholds and stiffnesses its left end is zero
 * ("none").
 *
 * Header only, over vtkPhysicalCameraParameters; not wrapped.
 */
#ifndef PhysCamSliders_h
#define PhysCamSliders_h

#include "vtkPhysicalCameraParameters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace physcam
{
namespace sliders
{
using Parameters = vtkPhysicalCameraParameters;

/// A valuator: a parameter, the same on three axes or per axis. The per-axis
/// ones are named as in the parameter table (their unit comes from there);
/// mass and the moments of inertia are read and set on their own.
struct Spec
{
  const char* Name;
  const char* Parameter; ///< the table's name, or nullptr (mass, inertia)
  bool ZeroMeansNone;    ///< the left end sets 0 ("none")
  double (*Default)(Parameters*); ///< where the scale is centred when the value is 0
  const char* OwnUnit = nullptr;  ///< mass and inertia
};

inline const Spec Specs[] = {
  { "mass", nullptr, false, [](Parameters*) { return 1.0; }, "kg" },
  { "viscous friction", "ViscousFriction", false, [](Parameters* p) { return p->GetMass(); } },
  { "threshold force", "ThresholdForce", true,
    [](Parameters* p) { return 0.1 * p->GetMaximumForce(); } },
  { "stiffness", "StaticStiffness", true, [](Parameters* p) { return 10.0 * p->GetMass(); } },
  { "moment of inertia", nullptr, false, [](Parameters*) { return 1.0; }, "kg m2" },
  { "rotational friction", "AngularViscousFriction", false,
    [](Parameters* p) { return p->GetInertia()[0]; } },
  { "threshold torque", "ThresholdTorque", true,
    [](Parameters* p) { return 0.1 * p->GetMaximumTorque(); } },
  { "rotational stiffness", "AngularStaticStiffness", true,
    [](Parameters* p) { return 10.0 * p->GetInertia()[0]; } },
};
constexpr int Count = sizeof(Specs) / sizeof(Specs[0]);
constexpr double Decades = 4.0;       ///< the span of a slider
constexpr double ZeroPosition = 0.02; ///< left of this: zero, where allowed

inline void GetValue(const Spec& spec, Parameters* p, double v[3])
{
  if (spec.Parameter)
  {
    p->GetAxisParameter(spec.Parameter, v);
  }
  else if (spec.OwnUnit == std::string("kg"))
  {
    v[0] = v[1] = v[2] = p->GetMass();
  }
  else
  {
    p->GetInertia(v);
  }
}

inline void SetValue(const Spec& spec, Parameters* p, const double v[3])
{
  if (spec.Parameter)
  {
    p->SetAxisParameter(spec.Parameter, v);
  }
  else if (spec.OwnUnit == std::string("kg"))
  {
    p->SetMass(v[0]);
  }
  else
  {
    p->SetInertia(v);
  }
}

inline const char* UnitOf(const Spec& spec)
{
  if (!spec.Parameter)
  {
    return spec.OwnUnit;
  }
  for (int i = 0; i < Parameters::GetNumberOfAxisParameters(); ++i)
  {
    if (std::string(Parameters::GetAxisParameterName(i)) == spec.Parameter)
    {
      return Parameters::GetAxisParameterUnit(i);
    }
  }
  return "";
}

inline double Largest(const double v[3])
{
  return std::max({ v[0], v[1], v[2] });
}

/// The value as a slider's title shows it ("none" for 0).
inline std::string FormatValue(double v)
{
  char text[64];
  if (v == 0.0)
  {
    return "none";
  }
  std::snprintf(text, sizeof(text), v >= 1000.0 || v < 0.01 ? "%.2g" : "%.3g", v);
  return text;
}

/// "name  value unit", the slider's title.
inline std::string Title(const Spec& spec, Parameters* p)
{
  double v[3];
  GetValue(spec, p, v);
  const double value = Largest(v);
  return std::string(spec.Name) + "  " + FormatValue(value) +
    (value > 0.0 ? std::string(" ") + UnitOf(spec) : std::string());
}

/// Where a slider's four decades are: log10 of the value in its middle.
struct Scale
{
  double Centre = 0.0;
  bool Centred = false;

  /// Centred on the parameter's value now (on its default when it is 0).
  void CentreOn(const Spec& spec, Parameters* p)
  {
    double v[3];
    GetValue(spec, p, v);
    const double value = Largest(v);
    this->Centre = std::log10(value > 0.0 ? value : std::max(1e-9, spec.Default(p)));
    this->Centred = true;
  }

  /// The position in [0, 1] of value (centred again when it is off the scale).
  double PositionOf(double value)
  {
    if (value <= 0.0)
    {
      return 0.0;
    }
    const double logValue = std::log10(value);
    if (!this->Centred || logValue < this->Centre - 0.5 * Decades ||
      logValue > this->Centre + 0.5 * Decades)
    {
      this->Centre = logValue;
      this->Centred = true;
    }
    return (logValue - this->Centre) / Decades + 0.5;
  }

  double ValueAt(const Spec& spec, double position) const
  {
    if (spec.ZeroMeansNone && position < ZeroPosition)
    {
      return 0.0;
    }
    return std::pow(10.0, this->Centre + (position - 0.5) * Decades);
  }
};

/// A slider moved to position: all axes scaled together (their ratios kept),
/// or all set when they were all zero. A refused value leaves the parameters
/// as they were.
inline void Apply(const Spec& spec, const Scale& scale, Parameters* p, double position)
{
  const double target = scale.ValueAt(spec, position);
  double v[3];
  GetValue(spec, p, v);
  const double largest = Largest(v);
  double next[3];
  for (int i = 0; i < 3; ++i)
  {
    next[i] = largest > 0.0 ? v[i] * (target / largest) : target;
  }
  SetValue(spec, p, next);
}

} // namespace sliders
} // namespace physcam

#endif
