// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamModel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace physcam
{

namespace
{
// Inputs and initial conditions: a vector that is not finite, or has a
// component beyond ParameterLimits::MaxInput, is refused, the old one kept.
bool AssignBounded(Vec3& target, const Vec3& value)
{
  for (int i = 0; i < 3; ++i)
  {
    if (!(std::fabs(value[i]) <= ParameterLimits::MaxInput))
    {
      return false;
    }
  }
  target = value;
  return true;
}
} // namespace

Model::Model()
{
  this->SetParameters(ModelParameters{});
}

std::string Model::SetParameters(const ModelParameters& p)
{
  std::string error = ValidateParameters(p);
  if (!error.empty())
  {
    return error;
  }
  this->Params = p;
  this->Params.WorldUp = Normalized(p.WorldUp);
  this->EffectiveMass =
    std::max(this->Effective(FieldTarget::Mass, this->Params.Mass), ParameterLimits::MinMass);
  const Mat3& I = this->Params.Inertia;
  this->InertiaIsDiagonal = I.IsDiagonal();
  this->InertiaIsIsotropic =
    this->InertiaIsDiagonal && I.m[0][0] == I.m[1][1] && I.m[1][1] == I.m[2][2];
  this->InertiaInverse = InverseByColumns(I);
  return {};
}

void Model::SetPose(const Vec3& position, const Quat& orientation)
{
  this->Position = position;
  this->Orientation = Normalized(orientation);
}

bool Model::SetDrivingForce(const Vec3& f)
{
  return AssignBounded(this->Force, f);
}

bool Model::SetDrivingTorque(const Vec3& t)
{
  return AssignBounded(this->Torque, t);
}

bool Model::SetBrakeFactor(double factor)
{
  if (!std::isfinite(factor) || factor < 1.0 || factor > 1e6)
  {
    return false;
  }
  this->BrakeFactor = factor;
  return true;
}

const char* Model::GetFieldTargetName(FieldTarget target)
{
  return FieldTargetName(target);
}

std::string Model::SetParameterField(FieldTarget target, const ScalarField* field, FieldMode mode)
{
  const int index = static_cast<int>(target);
  if (index < 0 || index >= NumberOfFieldTargets)
  {
    return "no parameter " + std::to_string(index) + " can take a field";
  }
  FieldBinding binding;
  binding.Mode = mode;
  if (field)
  {
    auto copy = std::make_shared<ScalarField>(*field);
    std::string error = copy->Validate();
    if (!error.empty())
    {
      return error;
    }
    binding.Field = std::move(copy);
    binding.Value = binding.Field->Sample(this->Position);
  }
  this->Fields[index] = std::move(binding);
  return {};
}

void Model::SetValidatedParameterField(
  FieldTarget target, std::shared_ptr<const ScalarField> field, FieldMode mode)
{
  const int index = static_cast<int>(target);
  if (index < 0 || index >= NumberOfFieldTargets)
  {
    return;
  }
  FieldBinding& b = this->Fields[index];
  if (b.Field == field && b.Mode == mode)
  {
    return;
  }
  b.Field = std::move(field);
  b.Mode = mode;
  b.Value = b.Field ? b.Field->Sample(this->Position) : 1.0;
}

void Model::SampleFields()
{
  for (FieldBinding& b : this->Fields)
  {
    if (b.Field)
    {
      const double v = b.Field->Sample(this->Position);
      if (std::isfinite(v) && v >= 0.0)
      {
        b.Value = v;
      }
    }
  }
  this->EffectiveMass =
    std::max(this->Effective(FieldTarget::Mass, this->Params.Mass), ParameterLimits::MinMass);
}

bool Model::SetLinearVelocity(const Vec3& v)
{
  return AssignBounded(this->Velocity, v);
}

bool Model::SetAngularVelocity(const Vec3& w)
{
  return AssignBounded(this->AngularVelocity, w);
}

Vec3 Model::GetAngularMomentum() const
{
  return this->Params.Inertia * this->AngularVelocity;
}

double Model::GetKineticEnergy() const
{
  return 0.5 * this->EffectiveMass * Dot(this->Velocity, this->Velocity) +
    0.5 * Dot(this->AngularVelocity, this->GetAngularMomentum());
}

double Model::GetPotentialEnergy() const
{
  double e = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    if (this->TranslationStatic[i])
    {
      e += 0.5 * this->Params.StaticStiffness[i] * this->SpringStretch[i] * this->SpringStretch[i];
    }
    if (this->RotationStatic[i])
    {
      e +=
        0.5 * this->Params.AngularStaticStiffness[i] * this->SpringAngle[i] * this->SpringAngle[i];
    }
  }
  return e;
}

bool Model::IsTranslationStatic(int axis) const
{
  if (axis < 0 || axis >= 3)
  {
    return false;
  }
  if (this->Stepped)
  {
    return this->TranslationStatic[axis];
  }
  // What the first step's rule (StepTranslation) will decide for a dynamic axis.
  if (IsTranslationConstrained(this->Params, axis))
  {
    return false;
  }
  const Vec3 v = TransposeTimes(this->TranslationFrame(), this->Velocity);
  return this->BelowForceThreshold(axis) && this->BelowVelocityThreshold(axis, v[axis]);
}

bool Model::IsRotationStatic(int axis) const
{
  if (axis < 0 || axis >= 3)
  {
    return false;
  }
  if (this->Stepped)
  {
    return this->RotationStatic[axis];
  }
  // What the first step's rule (StepRotation) will decide for a dynamic axis.
  if (IsRotationConstrained(this->Params, axis))
  {
    return false;
  }
  return this->BelowTorqueThreshold(axis) &&
    this->BelowAngularVelocityThreshold(axis, this->AngularVelocity[axis]);
}

double Model::GetSpringStretch(int axis) const
{
  return axis >= 0 && axis < 3 ? this->SpringStretch[axis] : 0.0;
}

double Model::GetSpringAngle(int axis) const
{
  return axis >= 0 && axis < 3 ? this->SpringAngle[axis] : 0.0;
}

void Model::ResetMotion()
{
  this->Velocity = {};
  this->AngularVelocity = {};
  this->SpringStretch = {};
  this->SpringAngle = {};
  for (int i = 0; i < 3; ++i)
  {
    this->TranslationStatic[i] = false;
    this->RotationStatic[i] = false;
  }
  this->Stepped = false;
  this->PendingTicks = 0;
}

//------------------------------------------------------------------------------
long long Model::Advance(double seconds, const std::function<void(long long)>& beforeStep)
{
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > ParameterLimits::MaxAdvanceSeconds)
  {
    return -1;
  }
  // Whole steps only, counted in integer ticks (TicksPerSecond): any split of
  // the same total into calls adds the same integer, so it takes the same
  // steps and gives the same trajectory bit for bit. A step is taken when the
  // ticks fall short of it by at most 1e-4 of a step (0.4 µs at 240 Hz): the
  // frames of a schedule that add up to a whole number of steps in real
  // numbers, each rounded to a double and then to a tick, land within that.
  const long long step = StepTicks(this->Params.TimeStep);
  const long long tolerance = step / 10000;
  this->PendingTicks += SecondsToTicks(seconds);
  long long steps = 0;
  while (this->PendingTicks >= step - tolerance)
  {
    if (beforeStep)
    {
      beforeStep(this->StepCount);
    }
    this->Step();
    this->PendingTicks -= step;
    ++steps;
  }
  return steps;
}

long long Model::SecondsToTicks(double seconds)
{
  // seconds is within [0, MaxAdvanceSeconds] here: at most 2.5e12 ticks.
  return std::llround(seconds * static_cast<double>(TicksPerSecond));
}

long long Model::StepTicks(double timeStep)
{
  // h is within [MinTimeStep, MaxTimeStep]: 7 056 to 70 560 000 ticks.
  return std::max(1LL, SecondsToTicks(timeStep));
}

double Model::GetPendingTime() const
{
  return static_cast<double>(std::max(0LL, this->PendingTicks)) /
    static_cast<double>(TicksPerSecond);
}

void Model::Step()
{
  this->SampleFields();
  // Lie splitting: translation with the orientation at the start of the step,
  // then rotation. Each part is exact for its own equations with the inputs
  // held constant, and each is passive on its own, so the step is.
  const Vec3 position = this->Position;
  const Quat orientation = this->Orientation;
  this->StepTranslation();
  this->StepRotation();
  if (!IsFinite(this->Position) || !IsFinite(this->Velocity) ||
    !IsFinite(this->AngularVelocity) ||
    !(std::isfinite(this->Orientation.w) && std::isfinite(this->Orientation.x) &&
      std::isfinite(this->Orientation.y) && std::isfinite(this->Orientation.z)))
  {
    // The inputs are bounded (MaxInput), so only a body pushed at the limit
    // for ages could leave the range of doubles: the pose stays where it was
    // and the motion stops, rather than becoming infinite or NaN.
    this->Position = position;
    this->Orientation = orientation;
    this->Velocity = {};
    this->AngularVelocity = {};
    this->SpringStretch = {};
    this->SpringAngle = {};
    ++this->Overflows;
  }
  this->Stepped = true;
  ++this->StepCount;
}

Mat3 Model::TranslationFrame() const
{
  if (!this->Params.KeepHeight)
  {
    return ToMatrix(this->Orientation);
  }
  // The heading frame: y is world up, z the horizontal backward direction of the
  // view, x = y × z the horizontal right. Looking straight up or down, the
  // camera's own up vector gives the heading instead.
  const Vec3& up = this->Params.WorldUp;
  Vec3 back = Rotate(this->Orientation, { 0, 0, 1 });
  Vec3 horizontal = back - Dot(back, up) * up;
  if (Norm(horizontal) < 1e-9)
  {
    const Vec3 camUp = Rotate(this->Orientation, { 0, 1, 0 });
    horizontal = -(camUp - Dot(camUp, up) * up);
  }
  const Vec3 z = Normalized(horizontal);
  return Mat3::FromColumns(Cross(up, z), up, z);
}

void Model::StepTranslation()
{
  const ModelParameters& p = this->Params;
  const double h = p.TimeStep;
  const Mat3 frame = this->TranslationFrame();
  Vec3 v = TransposeTimes(frame, this->Velocity);
  const double mass = this->EffectiveMass;
  Vec3 moved;
  for (int i = 0; i < 3; ++i)
  {
    if (IsTranslationConstrained(p, i))
    {
      // Exact lock: no velocity, no travel along the axis.
      v[i] = 0.0;
      this->TranslationStatic[i] = false;
      this->SpringStretch[i] = 0.0;
      continue;
    }
    const double f = this->Force[i];
    UpdateRegime(this->TranslationStatic[i], this->SpringStretch[i], this->BelowForceThreshold(i),
      this->BelowVelocityThreshold(i, v[i]));
    AxisStep r;
    if (this->TranslationStatic[i])
    {
      if (p.StaticStiffness[i] == 0.0)
      {
        // A rigid mount: the velocity is zero and the driving force cancelled.
        v[i] = 0.0;
        continue;
      }
      this->TranslationAxes[i].Update(mass, p.StaticDamping[i], p.StaticStiffness[i], h);
      r = this->TranslationAxes[i].Apply(this->SpringStretch[i], v[i], f);
      this->SpringStretch[i] += r.Displacement;
    }
    else
    {
      const double friction =
        this->Braked(this->Effective(FieldTarget::ViscousFriction, p.ViscousFriction[i]), mass);
      this->TranslationAxes[i].Update(mass, friction, 0.0, h);
      r = this->TranslationAxes[i].Apply(0.0, v[i], f);
    }
    v[i] = r.Velocity;
    moved[i] = r.Displacement;
  }
  this->Position = this->Position + frame * moved;
  this->Velocity = frame * v;
}

} // namespace physcam
