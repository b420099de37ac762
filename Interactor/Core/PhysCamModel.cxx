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
  this->GetClearance(); // of the body that made the last step
  this->LowestKnown = false;
  this->BodyShape.Radius = this->Params.CollisionRadius;
  this->BodyShape.Offsets = this->Params.Gravity > 0.0
    ? CapsuleOffsets(this->Params.CollisionRadius, this->Params.EyeHeight, this->Params.StepHeight,
        this->Params.WorldUp)
    : std::vector<Vec3>{ Vec3{} };
  this->SphereSpacing = 0.0;
  for (std::size_t i = 1; i < this->BodyShape.Offsets.size(); ++i)
  {
    this->SphereSpacing = std::max(
      this->SphereSpacing, Norm(this->BodyShape.Offsets[i] - this->BodyShape.Offsets[i - 1]));
  }
  this->FloorMeasured = false;
  return {};
}

std::string Model::SetCollisionField(const ScalarField* field)
{
  if (!field)
  {
    this->SetValidatedCollisionField(nullptr);
    return {};
  }
  auto copy = std::make_shared<ScalarField>(*field);
  copy->AllowNegative = true;
  std::string error = copy->Validate();
  if (!error.empty())
  {
    return error;
  }
  this->SetValidatedCollisionField(std::move(copy));
  return {};
}

void Model::SetValidatedCollisionField(std::shared_ptr<const ScalarField> field)
{
  this->Collision = std::move(field);
  this->FloorMeasured = false;
  this->InContact = false;
  this->Clearance = std::numeric_limits<double>::infinity();
  this->ClearanceKnown = true;
  this->LowestKnown = false;
  this->OnFloor = false;
  this->FloorDistance = std::numeric_limits<double>::infinity();
}

double Model::GetClearance() const
{
  if (!this->ClearanceKnown)
  {
    this->Clearance = BodyClearance(*this->Collision, this->BodyShape, this->ClearanceAt);
    this->ClearanceKnown = true;
  }
  return this->Clearance;
}

bool Model::IsSettling() const
{
  if (!this->GravityActs())
  {
    return false;
  }
  if (!this->OnFloor)
  {
    return true;
  }
  // Standing: until the legs hold the eye at its height.
  return std::fabs(this->FloorDistance - this->Params.EyeHeight) > 1e-6 * this->Params.EyeHeight;
}

void Model::SetPose(const Vec3& position, const Quat& orientation)
{
  this->Position = position;
  this->Orientation = Normalized(orientation);
  this->FloorMeasured = false;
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
  if (!this->Params.KeepHeight && !(this->Params.Gravity > 0.0))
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

bool Model::WhereTheLastMoveLeftIt() const
{
  return this->LowestKnown && SameVector(this->LowestAt, this->Position);
}

double Model::MeasureFloor() const
{
  // The foot: a sphere of half the body's radius dropped from the eye along
  // -up until it meets a surface. Its centre then is its radius (the field's
  // value there) above the floor, so the eye's height is the drop plus that.
  // A round foot rolls over the noses of stairs and the edges of ledges: the
  // floor it finds is continuous, and a stair's rise comes over half a radius.
  const ModelParameters& p = this->Params;
  const ScalarField& field = *this->Collision;
  const double foot = 0.5 * p.CollisionRadius;
  const double reach = 2.0 * p.EyeHeight + p.StepHeight + p.CollisionRadius;
  const double threshold = std::min(foot, field.Sample(this->Position)) - 1e-9 * foot;
  // Where the last step's move left the body, its spheres' centres are where
  // the field is at least its least threshold (BodyMove::Lowest), and any
  // point of the column between two of them within half their spacing h of
  // one: the field there is at least that less B·h (B: the field's steepest
  // change, PhysCamField.h). When that is above the foot's threshold by more
  // than 1e-6 r, the foot is dropped from the lowest centre.
  const std::vector<Vec3>& column = this->BodyShape.Offsets;
  double from = 0.0;
  if (this->WhereTheLastMoveLeftIt() && column.size() > 1)
  {
    const double steepest = field.GetSteepest();
    const double lowest = Norm(column.back());
    if (std::isfinite(steepest) && lowest < reach &&
      this->Lowest - 0.5 * this->SphereSpacing * steepest >= threshold + 1e-6 * p.CollisionRadius)
    {
      from = lowest;
    }
  }
  const double s = FreeFraction(
    field, this->Position - from * p.WorldUp, -(reach - from) * p.WorldUp, threshold);
  if (!(s < 1.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  return from + s * (reach - from) + threshold;
}

void Model::UpdateFloor()
{
  // Standing while the eye is not above its height; a body already standing
  // keeps its feet on the floor up to 1e-6 of the eye height above it, so the
  // rounding of a settled stance does not lift it off.
  const double contact = this->OnFloor ? 1e-6 * this->Params.EyeHeight : 0.0;
  this->FloorDistance = this->MeasureFloor();
  this->OnFloor = this->FloorDistance - this->Params.EyeHeight <= contact;
  this->FloorMeasured = true;
}

AxisStep Model::StepVertical(double v)
{
  const ModelParameters& p = this->Params;
  const double h = p.TimeStep;
  if (!this->FloorMeasured)
  {
    this->UpdateFloor();
  }
  const double e = this->FloorDistance - p.EyeHeight;
  if (!this->OnFloor)
  {
    // Falling (no floor within the legs' reach): v' = -g exactly, no friction.
    return { v - p.Gravity * h, v * h - 0.5 * p.Gravity * h * h };
  }
  // Standing: the legs carry the weight and are a critically damped spring
  // on the eye's height, e'' = -w² e - 2 w e' (k = m w², c = 2 m w), solved
  // exactly over the step. From below (a stair's rise, a landing) it returns
  // to the eye height without overshoot unless it moves up faster than w·|e|.
  const double m = this->EffectiveMass;
  const double w = p.LegFrequency;
  if (std::fabs(e) <= 1e-9 * p.EyeHeight && std::fabs(v) <= 1e-9 * p.EyeHeight * w)
  {
    // Settled to rounding: the legs hold the eye exactly, and stop.
    return { 0.0, -e };
  }
  this->Legs.Update(m, 2.0 * m * w, m * w * w, h);
  return this->Legs.Apply(e, v, 0.0);
}

void Model::StepTranslation()
{
  const ModelParameters& p = this->Params;
  const double h = p.TimeStep;
  const Mat3 frame = this->TranslationFrame();
  Vec3 v = TransposeTimes(frame, this->Velocity);
  const double mass = this->EffectiveMass;
  const bool gravity = this->GravityActs();
  Vec3 moved;
  for (int i = 0; i < 3; ++i)
  {
    if (gravity && i == 1)
    {
      // Under gravity the frame's y is world up, and gravity and the legs own it.
      const AxisStep r = this->StepVertical(v[1]);
      v[1] = r.Velocity;
      moved[1] = r.Displacement;
      continue;
    }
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
  const Vec3 displacement = frame * moved;
  if (!this->HasBody())
  {
    this->Position = this->Position + displacement;
    this->Velocity = frame * v;
    return;
  }
  // The body: the free move of the step, then what the surfaces allow of it
  // (PhysCamCollision.h). Rotation does not change the body (a sphere, or a
  // vertical capsule), so contacts never touch it.
  // The last move's samples start this one while the eye is where it left
  // the body (a new body or field forgets that move: LowestKnown).
  if (!this->WhereTheLastMoveLeftIt())
  {
    this->Samples.Count = 0;
  }
  const BodyMove move = MoveBody(*this->Collision, this->BodyShape, p.WallFriction, this->Position,
    displacement, frame * v, &this->Samples);
  if (move.Hit)
  {
    // A mount spring stretches only by what the body really moved.
    const Vec3 blocked = TransposeTimes(frame, displacement - move.Displacement);
    for (int i = 0; i < 3; ++i)
    {
      if (this->TranslationStatic[i])
      {
        this->SpringStretch[i] -= blocked[i];
      }
    }
  }
  this->Position = this->Position + move.Displacement;
  this->Velocity = move.Velocity;
  // The samples hold at End: at the eye when it is End to the bit.
  if (!SameVector(move.End, this->Position))
  {
    this->Samples.Count = 0;
  }
  // A move that met a surface is in contact: its clearance waits until it is
  // asked for (GetClearance), which saves sampling every sphere again at every
  // step of a slide.
  this->ClearanceAt = move.End;
  this->ClearanceKnown = false;
  this->Lowest = move.Lowest;
  this->LowestAt = this->Position;
  this->LowestKnown = true;
  this->InContact = move.Hit || this->GetClearance() <= 1e-6 * p.CollisionRadius;
  if (this->InContact)
  {
    this->ContactNormal = move.Normal;
  }
  if (gravity)
  {
    // The floor where the step ended: what the next step's legs stand on, and
    // what GetOnFloor tells now.
    this->UpdateFloor();
  }
}

} // namespace physcam
