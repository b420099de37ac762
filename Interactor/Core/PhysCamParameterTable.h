// SPDX-License-Identifier: BSD-3-Clause
/**
 * The one table of the model's per-axis parameters: for each, its name (as
 * its setter spells it, SetViscousFriction), its key in the parameter file,
 * where its value lives in ModelParameters, its range and its unit. Every
 * place that lists these parameters walks this table instead: validation,
 * equality, blending, the vtk class's setters and PrintSelf, Save and Load,
 * and the walkthrough's sliders. Plain C++, no VTK.
 */
#ifndef PhysCamParameterTable_h
#define PhysCamParameterTable_h

#include "PhysCamParameters.h"

#include <cstddef>

namespace physcam
{

struct AxisParameter
{
  const char* Name;               ///< "ViscousFriction"
  const char* Key;                ///< "viscousFriction", in the parameter file
  Vec3 ModelParameters::*Member;  ///< where the value lives
  double Max;                     ///< the range is [0, Max]
  const char* Unit;               ///< SI, the scene unit as the metre (plain text, for labels)
  bool Rotational;                ///< of the rotation (torques, angular speeds)
};

/// The ten per-axis parameters, in the order of the parameter file.
inline constexpr AxisParameter AxisParameters[] = {
  { "ViscousFriction", "viscousFriction", &ModelParameters::ViscousFriction,
    ParameterLimits::MaxCoefficient, "N s/m", false },
  { "ThresholdForce", "thresholdForce", &ModelParameters::ThresholdForce,
    ParameterLimits::MaxThreshold, "N", false },
  { "ThresholdVelocity", "thresholdVelocity", &ModelParameters::ThresholdVelocity,
    ParameterLimits::MaxThreshold, "m/s", false },
  { "StaticDamping", "staticDamping", &ModelParameters::StaticDamping,
    ParameterLimits::MaxCoefficient, "N s/m", false },
  { "StaticStiffness", "staticStiffness", &ModelParameters::StaticStiffness,
    ParameterLimits::MaxCoefficient, "N/m", false },
  { "AngularViscousFriction", "angularViscousFriction", &ModelParameters::AngularViscousFriction,
    ParameterLimits::MaxCoefficient, "N m s", true },
  { "ThresholdTorque", "thresholdTorque", &ModelParameters::ThresholdTorque,
    ParameterLimits::MaxThreshold, "N m", true },
  { "ThresholdAngularVelocity", "thresholdAngularVelocity",
    &ModelParameters::ThresholdAngularVelocity, ParameterLimits::MaxThreshold, "rad/s", true },
  { "AngularStaticDamping", "angularStaticDamping", &ModelParameters::AngularStaticDamping,
    ParameterLimits::MaxCoefficient, "N m s", true },
  { "AngularStaticStiffness", "angularStaticStiffness", &ModelParameters::AngularStaticStiffness,
    ParameterLimits::MaxCoefficient, "N m/rad", true },
};

inline constexpr std::size_t NumberOfAxisParameters =
  sizeof(AxisParameters) / sizeof(AxisParameters[0]);

/// The table's entry of a name ("ViscousFriction"), or nullptr.
const AxisParameter* FindAxisParameter(const char* name);

/// The body's scalar parameters (Documentation/PHYSICS.md, "The body").
struct BodyParameter
{
  const char* Name;                ///< "CollisionRadius"
  const char* Key;                 ///< "collisionRadius", in the parameter file
  double ModelParameters::*Member; ///< where the value lives
  double Min;                      ///< the range is [Min, Max]
  double Max;
  double Default;                  ///< for files that predate the body
  const char* Unit;
  bool ScalesWithLength;           ///< a length or an acceleration: presets scale it with L
};

/// The six body parameters, in the order of the parameter file.
inline constexpr BodyParameter BodyParameters[] = {
  { "CollisionRadius", "collisionRadius", &ModelParameters::CollisionRadius, 0.0, 1e15, 0.0, "m",
    true },
  { "WallFriction", "wallFriction", &ModelParameters::WallFriction, 0.0, 1e3, 0.0, "", false },
  { "Gravity", "gravity", &ModelParameters::Gravity, 0.0, 1e15, 0.0, "m/s2", true },
  { "EyeHeight", "eyeHeight", &ModelParameters::EyeHeight, 0.0, 1e15, 0.0, "m", true },
  { "StepHeight", "stepHeight", &ModelParameters::StepHeight, 0.0, 1e15, 0.0, "m", true },
  { "LegFrequency", "legFrequency", &ModelParameters::LegFrequency, 1e-3, 1e4, 40.0, "rad/s",
    false },
};

inline constexpr std::size_t NumberOfBodyParameters =
  sizeof(BodyParameters) / sizeof(BodyParameters[0]);

/// The table's entry of a name ("Gravity"), or nullptr.
const BodyParameter* FindBodyParameter(const char* name);

} // namespace physcam

#endif
