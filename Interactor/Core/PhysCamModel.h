// SPDX-License-Identifier: BSD-3-Clause
/**
 * The physical camera model: a rigid body driven by forces and torques, with
 * per-axis viscous friction, static friction (threshold force and velocity), a
 * damped spring that holds it at rest, exact locks and world constraints.
 *
 * Plain C++, no VTK include: vtkInteractorStylePhysicalCamera is a thin
 * adapter over this class. The model, its regime rules and its time stepping
 * are documented in Documentation/PHYSICS.md; the comments here give the derivations.
 *
 * Frames: the body frame is VTK's eye frame (+x right, +y up, +z toward the
 * viewer; the view direction is -z). The orientation q maps body to world.
 */
#ifndef PhysCamModel_h
#define PhysCamModel_h

#include "PhysCamAxisStep.h"
#include "PhysCamCollision.h"
#include "PhysCamField.h"
#include "PhysCamMath.h"
#include "PhysCamParameters.h"
#include "PhysCamPresets.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace physcam
{

/**
 * The static-friction rule for one axis (Documentation/PHYSICS.md,
 * "Regimes"), the one place it is written: given whether the driving force
 * (torque) and the speed are below their thresholds, the axis enters or
 * leaves the static regime, and its spring (stretch or angle) is dropped when
 * it does.
 */
inline void UpdateRegime(
  bool& isStatic, double& spring, bool inputBelowThreshold, bool speedBelowThreshold)
{
  if (!isStatic && inputBelowThreshold && speedBelowThreshold)
  {
    isStatic = true;
    spring = 0.0;
  }
  else if (isStatic && !inputBelowThreshold)
  {
    isStatic = false;
    spring = 0.0;
  }
}

/**
 * The rigid body and its integrator.
 *
 * Time stepping: a fixed step h; Advance() adds real time, in integer ticks,
 * to an accumulator and runs the whole steps it holds, inputs held constant
 * over each step. Any split of the same total time into calls gives the same
 * ticks, so the same steps: bit-identical for any frame schedule.
 */
class Model
{
public:
  Model();

  /// Replaces the parameters from the next step on. Returns "" or the validation error
  /// (parameters unchanged).
  std::string SetParameters(const ModelParameters& p);
  const ModelParameters& GetParameters() const { return this->Params; }

  /// Places the body; q is normalized. Velocities and regimes are kept.
  void SetPose(const Vec3& position, const Quat& orientation);
  const Vec3& GetPosition() const { return this->Position; }
  const Quat& GetOrientation() const { return this->Orientation; }

  /// Driving force (body frame, N) and torque (body frame, N·m), held until changed.
  /// A value that is not finite or has a component beyond ParameterLimits::MaxInput
  /// is refused (returns false, the previous input stays).
  bool SetDrivingForce(const Vec3& f);
  bool SetDrivingTorque(const Vec3& t);
  const Vec3& GetDrivingForce() const { return this->Force; }
  const Vec3& GetDrivingTorque() const { return this->Torque; }

  /**
   * Brake: while factor > 1 the viscous friction of every axis (linear and
   * angular) is factor·max(k_vd, m / 1 s), so the brake also stops a body that
   * has no friction of its own (time constant 1 s / factor). 1 releases it.
   */
  bool SetBrakeFactor(double factor);
  double GetBrakeFactor() const { return this->BrakeFactor; }


  /// How a field's value acts on its parameter.
  enum class FieldMode
  {
    Multiplier, ///< parameter(X) = parameter·field(X)
    Absolute    ///< parameter(X) = field(X), on every axis
  };

  /// The parameters a field can drive: physcam::FieldTarget (the one enum of them).
  using FieldTarget = physcam::FieldTarget;
  static constexpr int NumberOfFieldTargets = physcam::NumberOfFieldTargets;
  /// The parameter's name, as the setters spell it ("ViscousFriction", ...).
  static const char* GetFieldTargetName(FieldTarget target);

  /**
   * A field that drives a parameter, sampled at the position where every step
   * starts; null removes it. The field is copied (its values are shared, not
   * copied) and validated: returns "" or what is wrong with it, and then the
   * previous field is kept. A sample that is not finite or negative (values
   * changed behind the field's back) keeps the last good value; a mass is
   * never taken below ParameterLimits::MinMass.
   */
  std::string SetParameterField(
    FieldTarget target, const ScalarField* field, FieldMode mode = FieldMode::Multiplier);
  /// As SetParameterField, for a field whose Validate() returned "" (it is not
  /// checked again, nor copied: the caller must not change it afterwards).
  void SetValidatedParameterField(
    FieldTarget target, std::shared_ptr<const ScalarField> field, FieldMode mode);
  const ScalarField* GetParameterField(FieldTarget target) const
  {
    return this->Fields[static_cast<int>(target)].Field.get();
  }
  FieldMode GetParameterFieldMode(FieldTarget target) const
  {
    return this->Fields[static_cast<int>(target)].Mode;
  }
  /// The field's value at the last step (1 when there is no field).
  double GetParameterFieldValue(FieldTarget target) const
  {
    return this->Fields[static_cast<int>(target)].Value;
  }

  /// The viscosity field: SetParameterField(FieldTarget::ViscousFriction, ...).
  std::string SetViscosityField(const ScalarField* field, FieldMode mode = FieldMode::Multiplier)
  {
    return this->SetParameterField(FieldTarget::ViscousFriction, field, mode);
  }
  double GetViscosityFieldValue() const
  {
    return this->GetParameterFieldValue(FieldTarget::ViscousFriction);
  }

  /**
   * The scene the body collides with: a distance field (scene units, signed
   * or not; 1-Lipschitz, as an exact distance is), or null for none. Copied
   * and validated as SetParameterField does: returns "" or what is wrong
   * (the previous field kept). The body collides while CollisionRadius > 0
   * and the field is set; gravity and the legs need it too (its floors).
   */
  std::string SetCollisionField(const ScalarField* field);
  /// As SetCollisionField, for a field validated with AllowNegative (not copied).
  void SetValidatedCollisionField(std::shared_ptr<const ScalarField> field);
  const ScalarField* GetCollisionField() const { return this->Collision.get(); }
  /// Whether the body collides: a collision field and a radius.
  bool HasBody() const { return this->Collision && this->Params.CollisionRadius > 0.0; }

  /// A surface stopped or turned the last step's move, or the body touches one
  /// (its clearance is within 1e-6 r).
  bool GetInContact() const { return this->InContact; }
  /// The normal of the last surface touched (unit, world), when GetInContact().
  const Vec3& GetContactNormal() const { return this->ContactNormal; }
  /// The body's clearance at the last step: min over its spheres of distance - r
  /// (+inf without a body). After a step whose move met a surface it is
  /// sampled at the first call (a Model is not to be read from two threads
  /// while one of them asks for it).
  double GetClearance() const;
  /// Under gravity: whether the legs stood on a floor at the last step, and the
  /// eye's height above that floor (+inf when none is within reach).
  bool GetOnFloor() const { return this->OnFloor; }
  double GetFloorDistance() const { return this->FloorDistance; }
  /// Whether gravity moves the body: it falls, or its legs have not settled.
  bool IsSettling() const;

  /// Initial conditions for scripted motion and tests. Values that are not finite or
  /// beyond ParameterLimits::MaxInput are refused.
  bool SetLinearVelocity(const Vec3& worldVelocity);
  bool SetAngularVelocity(const Vec3& bodyAngularVelocity);

  /// One step of h seconds.
  void Step();

  /**
   * Simulates seconds (finite, in [0, ParameterLimits::MaxAdvanceSeconds]) of
   * real time: runs every whole step the accumulator then holds and keeps the
   * remainder for the next call. beforeStep, when given, is called before
   * each step with the number of steps taken so far (inputs set there hold
   * for that step). Returns the number of steps, or -1 for an invalid
   * duration (nothing changes).
   */
  long long Advance(double seconds, const std::function<void(long long)>& beforeStep = nullptr);
  /// Time accumulated but not yet simulated, in [0, h).
  double GetPendingTime() const;

  /**
   * The clock of Advance: 705 600 000 ticks a second (a "flick"), so that
   * the frame periods of 24, 25, 30, 48, 50, 60, 90, 100, 120, 144 and 240 Hz
   * and the usual steps (1/240 s, 1/1000 s) are whole numbers of ticks. A
   * duration is rounded to the nearest tick (at most 0.7 ns).
   */
  static constexpr long long TicksPerSecond = 705600000LL;
  /// seconds (in [0, MaxAdvanceSeconds]) as ticks; a time step as ticks (at least 1).
  static long long SecondsToTicks(double seconds);
  static long long StepTicks(double timeStep);
  long long GetStepCount() const { return this->StepCount; }
  /// Steps whose result left the range of doubles, undone (the body stopped where it was).
  long long GetOverflowCount() const { return this->Overflows; }

  Vec3 GetLinearVelocity() const { return this->Velocity; }         ///< world frame
  Vec3 GetAngularVelocity() const { return this->AngularVelocity; } ///< body frame
  Vec3 GetAngularMomentum() const;                                  ///< body frame, I·w
  double GetKineticEnergy() const;
  double GetPotentialEnergy() const; ///< the static springs
  ///@{
  /**
   * The regime of an axis at the last step. Before the first step since the
   * motion was reset, the regime the first step will find: an axis below its
   * force and velocity thresholds (at rest, unpushed, with static friction)
   * is static; a locked or kept axis is not.
   */
  bool IsTranslationStatic(int axis) const;
  bool IsRotationStatic(int axis) const;
  ///@}
  /// Stretch of a static axis's mount spring (0 in the dynamic regime).
  double GetSpringStretch(int axis) const;
  double GetSpringAngle(int axis) const;

  /// The frame the translation axes use: the body frame, or under KeepHeight the
  /// heading frame (x right, y world up, z horizontal backward). Columns in world.
  Mat3 TranslationFrame() const;

  /// Stops all motion: velocities zero, springs relaxed, no pending time; the
  /// regimes are left to the next step (see IsTranslationStatic). The pose and
  /// the inputs are kept.
  void ResetMotion();

private:
  // The brake, in one place: while it is on, the viscous friction of an axis
  // is the brake factor times the larger of its friction and its inertia (mass,
  // or moment), so that braking also stops a body that had no friction.
  double Braked(double friction, double inertia) const
  {
    return this->BrakeFactor > 1.0 ? this->BrakeFactor * std::max(friction, inertia) : friction;
  }

  // The two tests of the static-friction rule (Documentation/PHYSICS.md) on an axis: the
  // driving force (torque) below its threshold, the speed along (about) it
  // below its own; both with the fields' values at the last step.
  bool BelowForceThreshold(int axis) const
  {
    return std::fabs(this->Force[axis]) <
      this->Effective(FieldTarget::ThresholdForce, this->Params.ThresholdForce[axis]);
  }
  bool BelowVelocityThreshold(int axis, double speed) const
  {
    return std::fabs(speed) <
      this->Effective(FieldTarget::ThresholdVelocity, this->Params.ThresholdVelocity[axis]);
  }
  bool BelowTorqueThreshold(int axis) const
  {
    return std::fabs(this->Torque[axis]) <
      this->Effective(FieldTarget::ThresholdTorque, this->Params.ThresholdTorque[axis]);
  }
  bool BelowAngularVelocityThreshold(int axis, double speed) const
  {
    return std::fabs(speed) < this->Effective(
      FieldTarget::ThresholdAngularVelocity, this->Params.ThresholdAngularVelocity[axis]);
  }
  void StepTranslation();
  // The vertical axis under gravity: free fall, or the legs (velocity along
  // world up, and what the step moves along it).
  AxisStep StepVertical(double velocity);
  // The eye's height above the floor under the foot (+inf when none is within reach).
  double MeasureFloor() const;
  // Whether the eye is where the last step's move left the body (to the bit):
  // what that move left (Lowest, Samples) still holds.
  bool WhereTheLastMoveLeftIt() const;
  // Measures the floor at the position and decides whether the legs stand on it.
  void UpdateFloor();
  bool GravityActs() const { return this->HasBody() && this->Params.Gravity > 0.0; }
  void StepRotation();
  void RemoveAngularVelocity(const bool axes[3]);
  void GyroscopicStep(const bool held[3]);
  void UpdateOrientation(const Vec3& turned);
  // Keep-horizon, the one function of it: turns by turned without rolling
  // relative to world up (PhysCamRotation.cxx).
  void TurnKeepingHorizon(const Vec3& turned);
  void CoupledAngularStep(
    const bool held[3], const Vec3& damping, const Vec3& stiffness, Vec3& turned);

  ModelParameters Params;
  bool InertiaIsDiagonal = true;
  bool InertiaIsIsotropic = true;
  Mat3 InertiaInverse = Mat3::Diagonal({ 1.0, 1.0, 1.0 });

  Vec3 Position;
  Quat Orientation;
  Vec3 Velocity;        // world frame
  Vec3 AngularVelocity; // body frame
  Vec3 Force;
  Vec3 Torque;
  double BrakeFactor = 1.0;

  struct FieldBinding
  {
    std::shared_ptr<const ScalarField> Field;
    FieldMode Mode = FieldMode::Multiplier;
    double Value = 1.0;
  };
  FieldBinding Fields[NumberOfFieldTargets];
  void SampleFields();
  // A parameter as the fields make it here: base·value, or value.
  double Effective(FieldTarget target, double base) const
  {
    const FieldBinding& b = this->Fields[static_cast<int>(target)];
    if (!b.Field)
    {
      return base;
    }
    return b.Mode == FieldMode::Absolute ? b.Value : base * b.Value;
  }
  double EffectiveMass = 1.0;

  bool TranslationStatic[3] = { false, false, false };
  bool RotationStatic[3] = { false, false, false };
  bool Stepped = false; // a step since the motion was reset: the flags above hold
  Vec3 SpringStretch; // s_i, along the translation frame axes
  Vec3 SpringAngle;   // theta_i, about the body axes

  long long PendingTicks = 0; // within a step's tolerance below 0, and below a step, after Advance
  long long StepCount = 0;
  long long Overflows = 0;

  AxisPropagator TranslationAxes[3];
  AxisPropagator RotationAxes[3];

  std::shared_ptr<const ScalarField> Collision;
  Body BodyShape;
  double SphereSpacing = 0.0; // the most between two neighbouring spheres' centres
  bool InContact = false;
  Vec3 ContactNormal;
  // The clearance, computed when first asked for after a step (from the
  // place the body's move ended at).
  mutable double Clearance = std::numeric_limits<double>::infinity();
  mutable bool ClearanceKnown = true;
  Vec3 ClearanceAt;
  // The least value of the field at the body's spheres' centres where the
  // last step's move left it (BodyMove::Lowest), for the foot, and the
  // spheres' samples there, for the next move's start (BodySamples): both
  // hold while the eye is still there (WhereTheLastMoveLeftIt).
  double Lowest = 0.0;
  Vec3 LowestAt;
  bool LowestKnown = false;
  BodySamples Samples;
  bool OnFloor = false;
  double FloorDistance = std::numeric_limits<double>::infinity();
  bool FloorMeasured = false; // FloorDistance and OnFloor hold for the position
  AxisPropagator Legs;
};

} // namespace physcam

#endif
