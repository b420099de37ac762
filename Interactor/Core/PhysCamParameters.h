// SPDX-License-Identifier: BSD-3-Clause
/**
 * The parameters of the physical camera model: their ranges, the fields a
 * parameter field can drive, which axes the constraints hold, and the checks
 * (validation, equality, the inertia tensor). The per-axis parameters are
 * listed once, in PhysCamParameterTable.h. Plain C++, no VTK include; the
 * model and its derivations: Documentation/PHYSICS.md.
 */
#ifndef PhysCamParameters_h
#define PhysCamParameters_h

#include "PhysCamMath.h"

#include <string>

namespace physcam
{

/**
 * The parameters a parameter field can drive (Documentation/PHYSICS.md,
 * "Parameter fields"), the one enum of them: vtkPhysicalCameraParameters'
 * FieldParameter constants are its values, checked at compile time.
 */
enum class FieldTarget : int
{
  ViscousFriction = 0,
  AngularViscousFriction,
  Mass,
  ThresholdForce,
  ThresholdVelocity,
  ThresholdTorque,
  ThresholdAngularVelocity
};
constexpr int NumberOfFieldTargets = 7;

/// The target's name, as the setters spell it ("ViscousFriction", ...), or "unknown".
const char* FieldTargetName(FieldTarget target);

/// Limits of the valid parameter ranges (the model is stable over all of them:
/// Documentation/PHYSICS.md).
struct ParameterLimits
{
  static constexpr double MinMass = 1e-9;             ///< kg, and kg·m² for inertia moments
  static constexpr double MaxMass = 1e9;              ///< kg, and kg·m² for inertia moments
  static constexpr double MaxCoefficient = 1e12;      ///< friction, damping, stiffness
  static constexpr double MaxThreshold = 1e30;        ///< threshold forces, torques, speeds
  static constexpr double MinTimeStep = 1e-5;         ///< s
  static constexpr double MaxTimeStep = 0.1;          ///< s
  static constexpr double MaxAdvanceSeconds = 3600.0; ///< s, one call of Model::Advance
  /// N, N·m, m/s and rad/s: the largest component of a driving force or torque
  /// or of a velocity set directly. With it, an hour's push on the lightest body
  /// (1e30 N on 1e-9 kg) moves it 6e45 m: far inside the range of doubles.
  static constexpr double MaxInput = 1e30;
};

/**
 * Every parameter of the model. Per-axis quantities are indexed by body axis
 * (x, y, z). Units are SI with the scene unit as the metre. The comments give
 * the paper's symbols (k_vd, k_vs, k_ss); Documentation/PHYSICS.md writes
 * them c_i, d_i, k_i, and its table "Symbols: the code's names and the
 * paper's" maps them all.
 */
struct ModelParameters
{
  double Mass = 1.0;                                ///< m, kg
  Mat3 Inertia = Mat3::Diagonal({ 1.0, 1.0, 1.0 }); ///< I, body frame, SPD, kg·m²
  Vec3 ViscousFriction;                             ///< k_vd (c_i in PHYSICS.md), N·s/m (dynamic regime)
  Vec3 ThresholdForce;                              ///< F_s, N: static only while |F_d| < F_s
  Vec3 ThresholdVelocity;                           ///< v_s, m/s: enters static below it
  Vec3 StaticDamping;                               ///< k_vs (d_i), N·s/m: damper of the mount spring
  Vec3 StaticStiffness;                             ///< k_ss (k_i), N/m: the mount spring (0: rigid)
  Vec3 AngularViscousFriction;                      ///< k_vd_rot, N·m·s/rad
  Vec3 ThresholdTorque;                             ///< T_s, N·m
  Vec3 ThresholdAngularVelocity;                    ///< w_s, rad/s
  Vec3 AngularStaticDamping;                        ///< k_vs_rot, N·m·s/rad
  Vec3 AngularStaticStiffness;                      ///< k_ss_rot, N·m/rad
  bool TranslationLock[3] = { false, false, false };
  bool RotationLock[3] = { false, false, false };
  bool KeepHorizon = false;      ///< no roll about the view axis relative to WorldUp
  bool KeepHeight = false;       ///< no motion along WorldUp
  Vec3 WorldUp{ 0.0, 1.0, 0.0 }; ///< a property of the scene, normalized on validation
  double TimeStep = 1.0 / 240.0; ///< h, s: the fixed internal step

  /// The body (Documentation/PHYSICS.md, "The body"); it collides with a
  /// collision field only. Listed once, with their ranges, in
  /// PhysCamParameterTable.h (BodyParameters).
  double CollisionRadius = 0.0; ///< r, m: the body's radius; 0, no collision
  double WallFriction = 0.0;    ///< μ: Coulomb friction of the walls
  double Gravity = 0.0;         ///< g, m/s², along -WorldUp; 0, none
  double EyeHeight = 0.0;       ///< m: where the legs hold the eye above the floor
  double StepHeight = 0.0;      ///< m: the highest rise the legs climb (<= EyeHeight)
  double LegFrequency = 40.0;   ///< ω, rad/s: the legs' critically damped spring
};

/// v in full precision ("%.17g"), as messages about parameters name values.
std::string FormatExact(double v);

/// Returns "" when p is valid, else a message that names the first bad parameter and its value.
std::string ValidateParameters(const ModelParameters& p);

///@{
/**
 * Whether the model holds an axis fixed whatever the input: a translation axis
 * when locked, or y (vertical travel) under KeepHeight or gravity (gravity and
 * the legs move it, never a push); a rotation axis when
 * locked, or z (roll) under KeepHorizon. Such an axis is in neither regime.
 */
inline bool IsTranslationConstrained(const ModelParameters& p, int axis)
{
  return axis >= 0 && axis < 3 &&
    (p.TranslationLock[axis] || ((p.KeepHeight || p.Gravity > 0.0) && axis == 1));
}
inline bool IsRotationConstrained(const ModelParameters& p, int axis)
{
  return axis >= 0 && axis < 3 && (p.RotationLock[axis] || (p.KeepHorizon && axis == 2));
}
///@}

/// True when every parameter of a equals that of b.
bool SameParameters(const ModelParameters& a, const ModelParameters& b);

/// True when m is symmetric and positive definite (Cholesky succeeds).
bool IsSymmetricPositiveDefinite(const Mat3& m);

} // namespace physcam

#endif
