// SPDX-License-Identifier: BSD-3-Clause
// The core beyond the ten checks: refused inputs, presets, blending, the brake,
// per-axis regimes, the full inertia tensor, keep-horizon limits.
#include "PhysCamModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using namespace physcam;

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();

void Steps(Model& m, long long n)
{
  for (long long i = 0; i < n; ++i)
  {
    m.Step();
  }
}
} // namespace

//------------------------------------------------------------------------------
TEST(ModelValidation, RefusesEveryBadParameterAndKeepsThePrevious)
{
  struct Case
  {
    const char* Name;
    void (*Spoil)(ModelParameters&);
  };
  const Case cases[] = {
    { "Mass", [](ModelParameters& p) { p.Mass = NaN; } },
    { "Mass", [](ModelParameters& p) { p.Mass = 0.0; } },
    { "Mass", [](ModelParameters& p) { p.Mass = -1.0; } },
    { "Mass", [](ModelParameters& p) { p.Mass = Inf; } },
    { "Inertia", [](ModelParameters& p) { p.Inertia.m[1][1] = -2.0; } },
    { "Inertia", [](ModelParameters& p) { p.Inertia.m[0][2] = 0.5; } }, // not symmetric
    { "Inertia",
      [](ModelParameters& p)
      {
        p.Inertia.m[0][1] = p.Inertia.m[1][0] = 3.0; // symmetric, not positive definite
      } },
    { "Inertia", [](ModelParameters& p) { p.Inertia.m[2][2] = NaN; } },
    { "ViscousFriction", [](ModelParameters& p) { p.ViscousFriction.y = -0.1; } },
    { "ViscousFriction", [](ModelParameters& p) { p.ViscousFriction.x = NaN; } },
    { "ThresholdForce", [](ModelParameters& p) { p.ThresholdForce.z = -1.0; } },
    { "ThresholdForce", [](ModelParameters& p) { p.ThresholdForce.z = Inf; } },
    { "ThresholdVelocity", [](ModelParameters& p) { p.ThresholdVelocity.x = -1.0; } },
    { "StaticDamping", [](ModelParameters& p) { p.StaticDamping.x = -1.0; } },
    { "StaticStiffness", [](ModelParameters& p) { p.StaticStiffness.y = -5.0; } },
    { "StaticStiffness", [](ModelParameters& p) { p.StaticStiffness.y = 1e13; } },
    { "AngularViscousFriction", [](ModelParameters& p) { p.AngularViscousFriction.z = -1.0; } },
    { "ThresholdTorque", [](ModelParameters& p) { p.ThresholdTorque.x = NaN; } },
    { "ThresholdAngularVelocity", [](ModelParameters& p) { p.ThresholdAngularVelocity.y = -1.0; } },
    { "AngularStaticDamping", [](ModelParameters& p) { p.AngularStaticDamping.z = -3.0; } },
    { "AngularStaticStiffness", [](ModelParameters& p) { p.AngularStaticStiffness.x = -3.0; } },
    { "WorldUp",
      [](ModelParameters& p) {
        p.WorldUp = { 0.0, 0.0, 0.0 };
      } },
    { "WorldUp",
      [](ModelParameters& p) {
        p.WorldUp = { NaN, 1.0, 0.0 };
      } },
    { "TimeStep", [](ModelParameters& p) { p.TimeStep = 0.0; } },
    { "TimeStep", [](ModelParameters& p) { p.TimeStep = 0.2; } },
    { "TimeStep", [](ModelParameters& p) { p.TimeStep = NaN; } },
  };
  for (const Case& c : cases)
  {
    Model m;
    ModelParameters good;
    good.Mass = 3.0;
    ASSERT_EQ(m.SetParameters(good), "");
    ModelParameters bad = good;
    c.Spoil(bad);
    const std::string error = m.SetParameters(bad);
    EXPECT_NE(error.find(c.Name), std::string::npos) << "'" << error << "' should name " << c.Name;
    EXPECT_TRUE(SameParameters(m.GetParameters(), good)) << c.Name;
  }
}

TEST(ModelValidation, RefusesNonFiniteInputsAndDurations)
{
  Model m;
  m.SetDrivingForce({ 1.0, 0.0, 0.0 });
  EXPECT_FALSE(m.SetDrivingForce({ NaN, 0.0, 0.0 }));
  EXPECT_FALSE(m.SetDrivingTorque({ 0.0, Inf, 0.0 }));
  EXPECT_FALSE(m.SetLinearVelocity({ 0.0, 0.0, NaN }));
  EXPECT_FALSE(m.SetAngularVelocity({ -Inf, 0.0, 0.0 }));
  EXPECT_FALSE(m.SetBrakeFactor(0.5));
  EXPECT_FALSE(m.SetBrakeFactor(NaN));
  EXPECT_EQ(m.GetDrivingForce().x, 1.0);
  EXPECT_EQ(m.Advance(-0.1), -1);
  EXPECT_EQ(m.Advance(NaN), -1);
  EXPECT_EQ(m.Advance(Inf), -1);
  EXPECT_EQ(m.Advance(ParameterLimits::MaxAdvanceSeconds * 2), -1);
  EXPECT_EQ(m.GetStepCount(), 0);
  EXPECT_EQ(m.GetPendingTime(), 0.0);
  EXPECT_EQ(m.Advance(1.0), 240);
}

TEST(ModelValidation, RefusesBadFields)
{
  Model m;
  ScalarField good;
  good.Dimensions[0] = good.Dimensions[1] = good.Dimensions[2] = 2;
  good.SetValues(std::vector<double>(8, 2.0));
  ASSERT_EQ(m.SetViscosityField(&good), "");

  ScalarField field;
  EXPECT_NE(m.SetViscosityField(&field).find("no points"), std::string::npos);
  field.Dimensions[0] = field.Dimensions[1] = field.Dimensions[2] = 2;
  EXPECT_NE(m.SetViscosityField(&field).find("no values"), std::string::npos);
  field.SetValues(std::vector<double>(8, 1.0));
  field.Spacing = { 1.0, 0.0, 1.0 };
  EXPECT_NE(m.SetViscosityField(&field).find("spacing along j"), std::string::npos);
  // Beyond 1e-30 to 1e30 scene units (a spacing of 5e-308 was taken, and a
  // rotated grid's samples were NaN), and a direction matrix whose inverse
  // overflows.
  for (double spacing : { 5e-308, 1e-31, 1e31, 1e300, std::numeric_limits<double>::denorm_min() })
  {
    field.Spacing = { 1.0, 1.0, spacing };
    const std::string message = m.SetViscosityField(&field);
    EXPECT_NE(message.find("spacing along k is "), std::string::npos) << message;
    EXPECT_NE(message.find("from 1e-30 to 1e30 scene units"), std::string::npos) << message;
  }
  field.Spacing = { 1.0, 1.0, 1e-30 };
  EXPECT_EQ(m.SetViscosityField(&field), "");
  field.Spacing = { 1e30, 1.0, 1.0 };
  EXPECT_EQ(m.SetViscosityField(&field), "");
  ASSERT_EQ(m.SetViscosityField(&good), "");
  field.Spacing = { 1.0, 1.0, 1.0 };
  field.Direction.m[2][2] = 1e-310;
  EXPECT_NE(m.SetViscosityField(&field).find("singular"), std::string::npos);
  field.Direction.m[2][2] = 0.0;
  EXPECT_NE(m.SetViscosityField(&field).find("singular"), std::string::npos);
  field.Direction.m[2][2] = 1.0;
  std::vector<double> values(8, 1.0);
  values[3] = -1.0;
  field.SetValues(values);
  EXPECT_NE(m.SetViscosityField(&field).find("point (1, 1, 0)"), std::string::npos);
  values[3] = NaN;
  field.SetValues(values);
  EXPECT_NE(m.SetViscosityField(&field).find("point (1, 1, 0)"), std::string::npos);
  // The previous field is kept.
  ASSERT_NE(m.GetParameterField(Model::FieldTarget::ViscousFriction), nullptr);
  EXPECT_EQ(m.GetParameterField(Model::FieldTarget::ViscousFriction)->GetValue(0), 2.0);
  ASSERT_EQ(m.SetViscosityField(nullptr), "");
  EXPECT_EQ(m.GetParameterField(Model::FieldTarget::ViscousFriction), nullptr);
}

// A world up of any finite length is a direction: huge components neither
// overflow to a zero vector nor pass as valid and break the model.
TEST(ModelValidation, HugeWorldUpIsNormalized)
{
  Model m;
  ModelParameters p;
  p.WorldUp = { 0.0, 0.0, 1e300 };
  ASSERT_EQ(m.SetParameters(p), "");
  EXPECT_EQ(m.GetParameters().WorldUp.z, 1.0);
  p.WorldUp = { 3e200, 4e200, 0.0 };
  ASSERT_EQ(m.SetParameters(p), "");
  EXPECT_NEAR(m.GetParameters().WorldUp.x, 0.6, 1e-15);
  EXPECT_NEAR(m.GetParameters().WorldUp.y, 0.8, 1e-15);
}

//------------------------------------------------------------------------------
// A field outside its bounds: clamped to the border, or the default value.
TEST(Field, OutsidePolicies)
{
  ScalarField f;
  f.Dimensions[0] = 2;
  f.Dimensions[1] = 1;
  f.Dimensions[2] = 1;
  f.SetValues({ 2.0, 6.0 });
  ASSERT_EQ(f.Validate(), "");
  EXPECT_DOUBLE_EQ(f.Sample({ 0.25, 0.0, 0.0 }), 3.0);
  EXPECT_DOUBLE_EQ(f.Sample({ -5.0, 3.0, 9.0 }), 2.0);
  EXPECT_DOUBLE_EQ(f.Sample({ 7.0, 0.0, 0.0 }), 6.0);
  f.Outside = ScalarField::OutsidePolicy::Default;
  f.OutsideValue = 1.5;
  ASSERT_EQ(f.Validate(), "");
  EXPECT_DOUBLE_EQ(f.Sample({ 7.0, 0.0, 0.0 }), 1.5);
  EXPECT_DOUBLE_EQ(f.Sample({ 0.5, 0.0, 0.0 }), 4.0);
  EXPECT_DOUBLE_EQ(f.Sample({ 0.5, 0.1, 0.0 }), 1.5); // off the flat j axis
}

// A rotated grid of the finest spacing, sampled from 1e290 away: the
// world-to-index terms overflow with opposite signs (inf - inf), and the
// sample was NaN. It is the border's value on the side the position is.
TEST(Field, FarFromAFineRotatedGridIsItsBorder)
{
  ScalarField f;
  f.Dimensions[0] = f.Dimensions[1] = f.Dimensions[2] = 5;
  f.Spacing = { 1e-30, 1e-30, 1e-30 };
  const double c = std::sqrt(0.5);
  f.Direction = Mat3::FromColumns({ c, c, 0 }, { -c, c, 0 }, { 0, 0, 1 });
  std::vector<double> values(125);
  for (int n = 0; n < 125; ++n)
  {
    values[static_cast<size_t>(n)] = 3.0 + n;
  }
  f.SetValues(values);
  ASSERT_EQ(f.Validate(), "");
  // i along (c, c), j along (-c, c): (1e290, 2e290) is far along +i and +j,
  // (2e290, 1e290) along +i and -j.
  EXPECT_EQ(f.Sample({ 1e290, 2e290, 0.0 }), 3.0 + 4 + 5 * 4);
  EXPECT_EQ(f.Sample({ 2e290, 1e290, 0.0 }), 3.0 + 4);
  EXPECT_EQ(f.Sample({ -2e290, -1e290, 0.0 }), 3.0 + 5 * 4);
  Vec3 g;
  EXPECT_EQ(f.SampleWithGradient({ 1e290, 2e290, 0.0 }, g), 3.0 + 4 + 5 * 4);
  EXPECT_EQ(g.x, 0.0);
  EXPECT_EQ(g.y, 0.0);
  f.Outside = ScalarField::OutsidePolicy::Default;
  f.OutsideValue = 1.5;
  ASSERT_EQ(f.Validate(), "");
  EXPECT_EQ(f.Sample({ 1e290, 2e290, 0.0 }), 1.5);
}

// Any numeric type, read in place with a stride; a rotated grid (direction matrix).
TEST(Field, TypesStrideAndDirection)
{
  const std::uint16_t data[] = { 10, 99, 20, 99, 30, 99, 40, 99 }; // every other value
  ScalarField f;
  f.Dimensions[0] = 2;
  f.Dimensions[1] = 2;
  f.Dimensions[2] = 1;
  f.Data = data;
  f.Type = ScalarField::ValueType::UInt16;
  f.Stride = 2;
  f.Origin = { 1.0, 1.0, 0.0 };
  f.Spacing = { 2.0, 4.0, 1.0 };
  // i runs along world +y, j along world -x.
  f.Direction = Mat3::FromColumns({ 0, 1, 0 }, { -1, 0, 0 }, { 0, 0, 1 });
  ASSERT_EQ(f.Validate(), "");
  EXPECT_DOUBLE_EQ(f.Sample({ 1.0, 1.0, 0.0 }), 10.0);  // point (0, 0)
  EXPECT_DOUBLE_EQ(f.Sample({ 1.0, 3.0, 0.0 }), 20.0);  // point (1, 0): origin + 2·(+y)
  EXPECT_DOUBLE_EQ(f.Sample({ -3.0, 1.0, 0.0 }), 30.0); // point (0, 1): origin + 4·(-x)
  EXPECT_DOUBLE_EQ(f.Sample({ -1.0, 2.0, 0.0 }), 25.0); // the cell's centre
}

// Fields drive other parameters too: a mass field in absolute mode.
TEST(Field, DrivesMassAndThresholds)
{
  ScalarField heavy;
  heavy.Dimensions[0] = heavy.Dimensions[1] = heavy.Dimensions[2] = 2;
  heavy.Origin = { -100.0, -100.0, -100.0 };
  heavy.Spacing = { 200.0, 200.0, 200.0 };
  heavy.SetValues(std::vector<double>(8, 4.0));
  Model m;
  ASSERT_EQ(m.SetParameterField(Model::FieldTarget::Mass, &heavy, Model::FieldMode::Absolute), "");
  m.SetDrivingForce({ 2.0, 0.0, 0.0 });
  m.Advance(1.0);
  // m = 4 kg from the field: v = F·t/m.
  EXPECT_NEAR(m.GetLinearVelocity().x, 2.0 * 1.0 / 4.0, 1e-12);

  ScalarField sticky = heavy;
  sticky.SetValues(std::vector<double>(8, 10.0));
  Model s;
  ModelParameters p;
  p.ThresholdForce = { 0.1, 0.1, 0.1 };
  p.ThresholdVelocity = { 0.1, 0.1, 0.1 };
  ASSERT_EQ(s.SetParameters(p), "");
  ASSERT_EQ(s.SetParameterField(Model::FieldTarget::ThresholdForce, &sticky), "");
  s.SetDrivingForce({ 0.5, 0.0, 0.0 }); // above 0.1 but below 10·0.1
  s.Advance(1.0);
  EXPECT_EQ(s.GetPosition().x, 0.0);
  EXPECT_TRUE(s.IsTranslationStatic(0));
}

//------------------------------------------------------------------------------
TEST(Presets, EveryPresetIsValidAndScalesWithTheScene)
{
  ASSERT_EQ(PresetNames().size(), 11u);
  for (const std::string& name : PresetNames())
  {
    Preset small;
    Preset large;
    small.Model.WorldUp = { 0.0, 0.0, 1.0 };
    small.Model.TimeStep = 0.01;
    large = small;
    ASSERT_TRUE(MakePreset(name, 1.0, small)) << name;
    ASSERT_TRUE(MakePreset(name, 1000.0, large)) << name;
    EXPECT_EQ(ValidateParameters(small.Model), "") << name;
    EXPECT_EQ(ValidateParameters(large.Model), "") << name;
    // Scene properties are kept.
    EXPECT_EQ(small.Model.WorldUp.z, 1.0) << name;
    EXPECT_EQ(small.Model.TimeStep, 0.01) << name;
    // Forces, threshold forces and threshold speeds scale with L; masses,
    // frictions, torques and angles do not.
    EXPECT_NEAR(large.MaxForce, 1000.0 * small.MaxForce, 1e-9 * large.MaxForce) << name;
    EXPECT_NEAR(large.Model.ThresholdForce.x, 1000.0 * small.Model.ThresholdForce.x,
      1e-9 * large.Model.ThresholdForce.x)
      << name;
    EXPECT_EQ(large.Model.Mass, small.Model.Mass) << name;
    EXPECT_EQ(large.Model.ViscousFriction.z, small.Model.ViscousFriction.z) << name;
    EXPECT_EQ(large.MaxTorque, small.MaxTorque) << name;
  }
  Preset p;
  EXPECT_FALSE(MakePreset("warp", 1.0, p));
  EXPECT_FALSE(MakePreset("walk", 0.0, p));
  EXPECT_FALSE(MakePreset("walk", NaN, p));
}

// The orbit preset is a turntable for the scene in hand: full input turns at
// MaxTorque / c = 1.2 rad/s and pans at MaxForce / k = L/4 per second at
// their terminal speeds, with time constants I/c = m/k = 0.15 s; the horizon
// is kept and there is no body (the scene turns; nothing collides).
TEST(Presets, OrbitIsATurntable)
{
  Preset p;
  ASSERT_TRUE(MakePreset("orbit", 20.0, p));
  EXPECT_NEAR(p.MaxTorque / p.Model.AngularViscousFriction.y, 1.2, 1e-12);
  EXPECT_NEAR(p.MaxForce / p.Model.ViscousFriction.x, 0.25 * 20.0, 1e-12);
  EXPECT_NEAR(p.Model.Inertia.m[1][1] / p.Model.AngularViscousFriction.y, 0.15, 1e-12);
  EXPECT_NEAR(p.Model.Mass / p.Model.ViscousFriction.z, 0.15, 1e-12);
  EXPECT_TRUE(p.Model.KeepHorizon);
  EXPECT_FALSE(p.Model.KeepHeight);
  EXPECT_EQ(p.Model.CollisionRadius, 0.0);
  EXPECT_EQ(p.Model.Gravity, 0.0);
  EXPECT_EQ(ValidateParameters(p.Model), "");
}

// The metaphors do what their names say.
TEST(Presets, MetaphorsBehave)
{
  // Velocity control: full input reaches a quarter of the scene per second.
  Preset v;
  ASSERT_TRUE(MakePreset("velocity", 20.0, v));
  Model m;
  ASSERT_EQ(m.SetParameters(v.Model), "");
  m.SetDrivingForce({ 0.0, 0.0, -v.MaxForce });
  m.Advance(3.0); // 24 time constants
  EXPECT_NEAR(m.GetLinearVelocity().z, -0.25 * 20.0, 1e-9);

  // Walk: level, no vertical motion even pushed upward while looking down.
  Preset w;
  ASSERT_TRUE(MakePreset("walk", 20.0, w));
  Model walker;
  ASSERT_EQ(walker.SetParameters(w.Model), "");
  const Quat lookDown = ExpMap({ -0.4, 0.0, 0.0 });
  walker.SetPose({ 0.0, 1.7, 0.0 }, lookDown);
  walker.SetDrivingForce({ 0.0, w.MaxForce, -w.MaxForce });
  walker.Advance(2.0);
  EXPECT_EQ(walker.GetPosition().y, 1.7);
  EXPECT_LT(walker.GetPosition().z, -1.0);

  // Tripod: torques turn it, forces never move it.
  Preset t;
  ASSERT_TRUE(MakePreset("tripod", 20.0, t));
  Model tripod;
  ASSERT_EQ(tripod.SetParameters(t.Model), "");
  tripod.SetDrivingForce({ 100.0, 100.0, 100.0 });
  tripod.SetDrivingTorque({ 0.0, t.MaxTorque, 0.0 });
  tripod.Advance(1.0);
  EXPECT_EQ(tripod.GetPosition().x, 0.0);
  EXPECT_EQ(tripod.GetPosition().y, 0.0);
  EXPECT_EQ(tripod.GetPosition().z, 0.0);
  EXPECT_GT(std::fabs(tripod.GetOrientation().y), 0.1);

  // Position control: deflection proportional to the push, back at release.
  Preset p;
  ASSERT_TRUE(MakePreset("position", 20.0, p));
  Model pos;
  ASSERT_EQ(pos.SetParameters(p.Model), "");
  pos.SetDrivingForce({ 0.5 * p.MaxForce, 0.0, 0.0 });
  pos.Advance(10.0);
  EXPECT_NEAR(pos.GetPosition().x, 0.5 * 0.1 * 20.0, 1e-9);
  pos.SetDrivingForce({ 0.0, 0.0, 0.0 });
  pos.Advance(10.0);
  EXPECT_NEAR(pos.GetPosition().x, 0.0, 1e-9);

  // Rail: only along the view axis; no turning.
  Preset r;
  ASSERT_TRUE(MakePreset("rail", 20.0, r));
  Model rail;
  ASSERT_EQ(rail.SetParameters(r.Model), "");
  rail.SetDrivingForce({ 5.0, 5.0, -r.MaxForce });
  rail.SetDrivingTorque({ 1.0, 1.0, 1.0 });
  rail.Advance(1.0);
  EXPECT_EQ(rail.GetPosition().x, 0.0);
  EXPECT_EQ(rail.GetPosition().y, 0.0);
  EXPECT_LT(rail.GetPosition().z, -0.5);
  EXPECT_EQ(rail.GetOrientation().w, 1.0);
}

TEST(Presets, BlendInterpolatesInLogSpace)
{
  Preset a;
  Preset b;
  ASSERT_TRUE(MakePreset("explore", 10.0, a));
  ASSERT_TRUE(MakePreset("inspect", 10.0, b));
  const Preset start = BlendPresets(a, b, 0.0);
  const Preset end = BlendPresets(a, b, 1.0);
  EXPECT_TRUE(SameParameters(start.Model, a.Model));
  EXPECT_NEAR(end.Model.Mass, b.Model.Mass, 1e-15);
  EXPECT_NEAR(end.Model.ViscousFriction.x, b.Model.ViscousFriction.x, 1e-12);
  const Preset half = BlendPresets(a, b, 0.5);
  // Log space: the geometric mean.
  EXPECT_NEAR(half.Model.Mass, std::sqrt(a.Model.Mass * b.Model.Mass), 1e-12);
  EXPECT_NEAR(half.Model.ViscousFriction.y,
    std::sqrt(a.Model.ViscousFriction.y * b.Model.ViscousFriction.y), 1e-12);
  // A quantity that is zero on one side blends linearly.
  EXPECT_NEAR(half.Model.ThresholdForce.x, 0.5 * b.Model.ThresholdForce.x, 1e-12);
  EXPECT_EQ(ValidateParameters(half.Model), "");
  // Flags come from the nearer end.
  Preset walk;
  ASSERT_TRUE(MakePreset("walk", 10.0, walk));
  EXPECT_FALSE(BlendPresets(walk, a, 0.7).Model.KeepHeight);
  EXPECT_TRUE(BlendPresets(walk, a, 0.3).Model.KeepHeight);
}

//------------------------------------------------------------------------------
// The brake multiplies the friction: coasting distance m·v0/(b·k) instead of
// m·v0/k (here k = 1 > m/1 s, so the friction itself is multiplied). With no
// friction of its own the body is braked by b·m per second: distance v0/b.
TEST(Brake, ShortensTheCoast)
{
  ModelParameters p;
  p.Mass = 0.5;
  p.ViscousFriction = { 1.0, 1.0, 1.0 };
  Model m;
  ASSERT_EQ(m.SetParameters(p), "");
  ASSERT_TRUE(m.SetBrakeFactor(8.0));
  m.SetLinearVelocity({ 4.0, 0.0, 0.0 });
  m.Advance(60.0);
  EXPECT_NEAR(m.GetPosition().x, 0.5 * 4.0 / 8.0, 1e-12);

  p.Mass = 2.0;
  p.ViscousFriction = { 0.0, 0.0, 0.0 };
  Model free;
  ASSERT_EQ(free.SetParameters(p), "");
  ASSERT_TRUE(free.SetBrakeFactor(4.0));
  free.SetLinearVelocity({ 4.0, 0.0, 0.0 });
  free.Advance(60.0);
  EXPECT_NEAR(free.GetPosition().x, 4.0 / 4.0, 1e-12);
}

//------------------------------------------------------------------------------
// A very large threshold force is a lock (the paper's way), stably, even with
// a stiff spring and the largest step.
TEST(Regimes, HugeThresholdActsAsLock)
{
  ModelParameters p;
  p.TimeStep = 0.1;
  p.ThresholdForce = { 1e30, 0.0, 0.0 };
  p.ThresholdVelocity = { 1e30, 0.0, 0.0 };
  p.StaticStiffness = { 1e12, 0.0, 0.0 };
  p.StaticDamping = { 0.0, 0.0, 0.0 };
  Model m;
  ASSERT_EQ(m.SetParameters(p), "");
  m.SetDrivingForce({ 1e6, 1.0, 0.0 });
  Steps(m, 1000);
  EXPECT_LT(std::fabs(m.GetPosition().x), 2e-6 + 1e-12);
  EXPECT_TRUE(m.IsTranslationStatic(0));
  EXPECT_TRUE(std::isfinite(m.GetKineticEnergy()));
  EXPECT_GT(m.GetPosition().y, 1000.0); // y was free: accelerates
}

// Before the first step the regime is the one that step will find, and the
// step agrees: at rest with static friction an axis is static, without it or
// pushed past its threshold dynamic, locked or kept never static.
TEST(Regimes, BeforeTheFirstStepTheRegimeIsTheFirstStepOne)
{
  ModelParameters p;
  p.ThresholdForce = { 0.5, 0.0, 0.5 };
  p.ThresholdVelocity = { 0.1, 0.0, 0.1 };
  p.ThresholdTorque = { 0.5, 0.5, 0.5 };
  p.ThresholdAngularVelocity = { 0.1, 0.1, 0.1 };
  p.KeepHorizon = true;
  Model m;
  ASSERT_EQ(m.SetParameters(p), "");
  m.SetDrivingForce({ 0.0, 0.0, 0.7 }); // z pushed past its threshold
  m.SetDrivingTorque({ 0.2, 0.0, 0.0 }); // pitch pushed below it
  const bool translation[3] = { true, false, false };
  const bool rotation[3] = { true, true, false }; // roll is kept level
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_EQ(m.IsTranslationStatic(i), translation[i]) << "pass " << pass << " axis " << i;
      EXPECT_EQ(m.IsRotationStatic(i), rotation[i]) << "pass " << pass << " axis " << i;
    }
    m.Advance(m.GetParameters().TimeStep); // one step: it finds the same
  }
  // After ResetMotion, again the next step's regime; an angular velocity
  // past the threshold makes that axis dynamic.
  m.ResetMotion();
  ASSERT_TRUE(m.SetAngularVelocity({ 0.0, 0.3, 0.0 }));
  EXPECT_TRUE(m.IsRotationStatic(0));
  EXPECT_FALSE(m.IsRotationStatic(1));
  m.Advance(m.GetParameters().TimeStep);
  EXPECT_TRUE(m.IsRotationStatic(0));
  EXPECT_FALSE(m.IsRotationStatic(1));
}

// Rotation regimes are per axis too: a torque past the threshold on yaw does
// not release pitch or roll.
TEST(Regimes, RotationAxesAreIndependent)
{
  ModelParameters p;
  p.AngularViscousFriction = { 1.0, 1.0, 1.0 };
  p.ThresholdTorque = { 0.5, 0.5, 0.5 };
  p.ThresholdAngularVelocity = { 0.1, 0.1, 0.1 };
  Model m;
  ASSERT_EQ(m.SetParameters(p), "");
  m.SetDrivingTorque({ 0.4, 0.6, -0.4 });
  m.Advance(1.0);
  EXPECT_TRUE(m.IsRotationStatic(0));
  EXPECT_FALSE(m.IsRotationStatic(1));
  EXPECT_TRUE(m.IsRotationStatic(2));
  const Quat q = m.GetOrientation();
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.z, 0.0);
  EXPECT_GT(q.y, 0.05);
}

//------------------------------------------------------------------------------
// A full tensor I = R·D·Rᵀ is the diagonal D seen in a rotated frame. Without
// friction, Euler's equation is covariant: with the torque R·T the angular
// velocity is R times that of the diagonal body with torque T. The coupled
// (matrix exponential) path must agree with the per-axis path.
TEST(Inertia, FullTensorMatchesRotatedDiagonal)
{
  const Mat3 R = ToMatrix(Normalized(Quat{ 0.8, 0.3, -0.4, 0.2 }));
  const Vec3 d{ 1.0, 2.0, 3.0 };
  Mat3 full;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        s += R.m[i][k] * d[k] * R.m[j][k];
      }
      full.m[i][j] = s;
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = i + 1; j < 3; ++j)
    {
      full.m[j][i] = full.m[i][j]; // exactly symmetric
    }
  }
  for (double h : { 1.0 / 240.0, 1.0 / 60.0 })
  {
    ModelParameters pd;
    pd.TimeStep = h;
    pd.Inertia = Mat3::Diagonal(d);
    ModelParameters pf = pd;
    pf.Inertia = full;
    Model diagonal;
    Model coupled;
    ASSERT_EQ(diagonal.SetParameters(pd), "");
    ASSERT_EQ(coupled.SetParameters(pf), "");
    const Vec3 torque{ 0.3, -0.2, 0.5 };
    const Vec3 w0{ 0.5, 1.0, -0.3 };
    diagonal.SetDrivingTorque(torque);
    coupled.SetDrivingTorque(R * torque);
    diagonal.SetAngularVelocity(w0);
    coupled.SetAngularVelocity(R * w0);
    Steps(diagonal, 200);
    Steps(coupled, 200);
    const Vec3 expected = R * diagonal.GetAngularVelocity();
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(coupled.GetAngularVelocity()[i], expected[i], 1e-9) << h;
    }
    EXPECT_NEAR(coupled.GetKineticEnergy(), diagonal.GetKineticEnergy(), 1e-9);
  }
}

//------------------------------------------------------------------------------
// Keep-horizon keeps the pitch within ±89°: past the vertical the horizon
// would flip. A long pitch-up push ends at 89°.
TEST(KeepHorizon, PitchStopsShortOfTheVertical)
{
  ModelParameters p;
  p.KeepHorizon = true;
  p.AngularViscousFriction = { 1.0, 1.0, 1.0 };
  Model m;
  ASSERT_EQ(m.SetParameters(p), "");
  m.SetDrivingTorque({ 2.0, 0.0, 0.0 });
  m.Advance(5.0);
  const Vec3 forward = Rotate(m.GetOrientation(), { 0, 0, -1 });
  EXPECT_NEAR(std::asin(Dot(forward, p.WorldUp)) * 180.0 / M_PI, 89.0, 1e-6);
  EXPECT_GT(Dot(Rotate(m.GetOrientation(), { 0, 1, 0 }), p.WorldUp), 0.0);
  EXPECT_NEAR(Dot(Rotate(m.GetOrientation(), { 1, 0, 0 }), p.WorldUp), 0.0, 1e-15);
}

// ResetMotion stops everything and keeps the pose.
TEST(ModelState, ResetMotion)
{
  Model m;
  m.SetDrivingForce({ 1.0, 2.0, 3.0 });
  m.Advance(0.5);
  const Vec3 x = m.GetPosition();
  m.Advance(0.001);
  m.ResetMotion();
  EXPECT_EQ(m.GetKineticEnergy(), 0.0);
  EXPECT_EQ(m.GetPendingTime(), 0.0);
  EXPECT_NE(m.GetPosition().x, 0.0);
  EXPECT_GE(std::fabs(m.GetPosition().x), std::fabs(x.x));
}
