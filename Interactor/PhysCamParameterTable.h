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

} // namespace physcam

#endif
