// SPDX-License-Identifier: BSD-3-Clause
// The ten checks of Documentation/PHYSICS.md, each with its derivation, each at several step
// sizes. Only the plain C++ core is used: no VTK, no window.
#include "PhysCamField.h"
#include "PhysCamModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace physcam;

namespace
{
// Step sizes every check runs at: a slow frame, the default, a fine step and
// the largest step allowed.
const double StepSizes[] = { 1.0 / 30.0, 1.0 / 240.0, 1.0 / 1000.0, 0.1 };

ModelParameters Bare(double h)
{
  ModelParameters p;
  p.TimeStep = h;
  return p;
}

// Runs n steps exactly (no accumulator rounding involved).
void Steps(Model& m, long long n)
{
  for (long long i = 0; i < n; ++i)
  {
    m.Step();
  }
}

long long StepsFor(double seconds, double h)
{
  return std::llround(seconds / h);
}

double TotalEnergy(const Model& m)
{
  return m.GetKineticEnergy() + m.GetPotentialEnergy();
}
} // namespace

//------------------------------------------------------------------------------
// Check 1. Free body, force only. m·dv/dt = F with v(0) = 0, x(0) = 0 gives
// v = F·t/m and x = F·t²/(2m). The dynamic step with c = 0 has φ1 = 1, φ2 = 1/2:
// v += (F/m)·h, x += v·h + (F/m)·h²/2, the exact flow, so the sum of steps is
// exact up to rounding.
TEST(PhysicsChecks, FreeBodyForceOnly)
{
  for (double h : StepSizes)
  {
    Model m;
    ModelParameters p = Bare(h);
    p.Mass = 2.0;
    ASSERT_EQ(m.SetParameters(p), "");
    m.SetDrivingForce({ 3.0, -1.0, 0.5 });
    const long long n = StepsFor(3.0, h);
    Steps(m, n);
    const double t = n * h;
    const Vec3 F{ 3.0, -1.0, 0.5 };
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(m.GetLinearVelocity()[i], F[i] * t / 2.0, 1e-12 * std::fabs(F[i] * t)) << h;
      EXPECT_NEAR(m.GetPosition()[i], F[i] * t * t / 4.0, 1e-11 * std::fabs(F[i] * t * t)) << h;
    }
  }
}

//------------------------------------------------------------------------------
// Check 2. Viscous only. m·dv/dt = F - k·v, v(0) = 0 has the solution
// v(t) = (F/k)(1 - e^{-kt/m}): the terminal velocity is F/k, and at t = m/k
// the exponent is -1, so v = (1 - 1/e)·F/k.
TEST(PhysicsChecks, ViscousTerminalVelocity)
{
  for (double h : StepSizes)
  {
    Model m;
    ModelParameters p = Bare(h);
    p.Mass = 2.0;
    p.ViscousFriction = { 4.0, 4.0, 4.0 };
    ASSERT_EQ(m.SetParameters(p), "");
    m.SetDrivingForce({ 0.0, 0.0, -3.0 });
    // t = m/k = 0.5 s, a whole number of steps at every step size here.
    Steps(m, StepsFor(0.5, h));
    const double terminal = -3.0 / 4.0;
    EXPECT_NEAR(m.GetLinearVelocity().z, (1.0 - std::exp(-1.0)) * terminal, 1e-14) << h;
    // After 40 time constants the remainder e^{-40} is below rounding. The
    // rounding floor of any fixed-step integrator: each step changes v - F/k
    // by (1 - e^{-ah})·|v - F/k| ≈ a·h·|v - F/k|, which is lost once it drops
    // under half an ulp of F/k; v settles within ulp(F/k)/(2ah) of F/k.
    Steps(m, StepsFor(20.0, h));
    const double floor = std::fabs(terminal) * 2.3e-16 / (2.0 * (4.0 / 2.0) * h);
    EXPECT_NEAR(m.GetLinearVelocity().z, terminal, std::max(1e-15, floor)) << h;
  }
}

//------------------------------------------------------------------------------
// Check 3. Coasting. m·dv/dt = -k·v from v0: v = v0·e^{-kt/m}, and the distance
// ∫0^∞ v dt = m·v0/k.
TEST(PhysicsChecks, CoastingDistance)
{
  for (double h : StepSizes)
  {
    Model m;
    ModelParameters p = Bare(h);
    p.Mass = 2.0;
    p.ViscousFriction = { 4.0, 4.0, 4.0 };
    ASSERT_EQ(m.SetParameters(p), "");
    m.SetLinearVelocity({ 2.0, 0.0, 0.0 });
    Steps(m, StepsFor(25.0, h)); // 50 time constants
    EXPECT_NEAR(m.GetPosition().x, 2.0 * 2.0 / 4.0, 1e-13) << h;
    EXPECT_EQ(m.GetPosition().y, 0.0);
  }
}

//------------------------------------------------------------------------------
// Check 4. Static threshold. In the static regime m·dv/dt = F - k_vs·v - k_ss·s:
// a constant F < F_s has the equilibrium s = F/k_ss, reached as the damped
// oscillator decays (critical damping k_vs = 2·sqrt(k_ss·m): rate sqrt(k_ss/m)).
// Released, F = 0 and the equilibrium is s = 0: the start. F >= F_s leaves
// the static regime and the camera moves on under viscous friction.
TEST(PhysicsChecks, StaticThresholdSpringsBack)
{
  for (double h : StepSizes)
  {
    Model m;
    ModelParameters p = Bare(h);
    p.Mass = 1.0;
    p.ViscousFriction = { 1.0, 1.0, 1.0 };
    p.ThresholdForce = { 1.0, 1.0, 1.0 };
    p.ThresholdVelocity = { 0.1, 0.1, 0.1 };
    p.StaticStiffness = { 4.0, 4.0, 4.0 };
    p.StaticDamping = { 4.0, 4.0, 4.0 };
    ASSERT_EQ(m.SetParameters(p), "");
    m.SetPose({ 1.0, 2.0, 3.0 }, Quat{});

    m.SetDrivingForce({ 0.5, 0.0, 0.0 });
    Steps(m, StepsFor(20.0, h)); // 40 decay times of rate 2/s
    EXPECT_TRUE(m.IsTranslationStatic(0));
    EXPECT_NEAR(m.GetPosition().x, 1.0 + 0.5 / 4.0, 1e-12) << h;
    EXPECT_NEAR(m.GetPotentialEnergy(), 0.5 * 4.0 * 0.125 * 0.125, 1e-12);

    m.SetDrivingForce({ 0.0, 0.0, 0.0 });
    Steps(m, StepsFor(20.0, h));
    EXPECT_TRUE(m.IsTranslationStatic(0));
    EXPECT_NEAR(m.GetPosition().x, 1.0, 1e-12) << h;

    m.SetDrivingForce({ 1.5, 0.0, 0.0 });
    Steps(m, StepsFor(2.0, h));
    EXPECT_FALSE(m.IsTranslationStatic(0));
    // Dynamic from rest with F = 1.5, k = 1, m = 1: x = 1.5·(t - (1 - e^{-t})).
    EXPECT_NEAR(m.GetPosition().x, 1.0 + 1.5 * (2.0 - (1.0 - std::exp(-2.0))), 1e-12) << h;
    // The other axes never left their rest position.
    EXPECT_EQ(m.GetPosition().y, 2.0);
    EXPECT_EQ(m.GetPosition().z, 3.0);
  }
}

// Without a spring the static mount is rigid: a force below F_s does nothing.
TEST(PhysicsChecks, StaticThresholdRigidMount)
{
  for (double h : StepSizes)
  {
    Model m;
    ModelParameters p = Bare(h);
    p.ViscousFriction = { 1.0, 1.0, 1.0 };
    p.ThresholdForce = { 1.0, 1.0, 1.0 };
    p.ThresholdVelocity = { 0.1, 0.1, 0.1 };
    ASSERT_EQ(m.SetParameters(p), "");
    m.SetDrivingForce({ 0.99, -0.99, 0.5 });
    Steps(m, StepsFor(3.0, h));
    EXPECT_EQ(m.GetPosition().x, 0.0);
    EXPECT_EQ(m.GetPosition().y, 0.0);
    EXPECT_EQ(m.GetPosition().z, 0.0);
    // Pushing past the threshold on x releases x alone.
    m.SetDrivingForce({ 1.0, -0.99, 0.5 });
    Steps(m, StepsFor(1.0, h));
    EXPECT_GT(m.GetPosition().x, 0.1);
    EXPECT_EQ(m.GetPosition().y, 0.0);
    EXPECT_EQ(m.GetPosition().z, 0.0);
    EXPECT_FALSE(m.IsTranslationStatic(0));
    EXPECT_TRUE(m.IsTranslationStatic(1));
  }
}

//------------------------------------------------------------------------------
// Check 5. Locks. A locked translational axis has v_i = 0 and no travel; the
// position update adds frame·Δ with Δ_i = 0, so with the body frame equal to
// the world frame the coordinate is untouched to the bit. A rotation locked on
// x and z leaves only rotations about y: q stays (cos, 0, sin, 0).
TEST(PhysicsChecks, LocksHoldExactly)
{
  for (double h : StepSizes)
  {
    Model m;
    ModelParameters p = Bare(h);
    p.TranslationLock[1] = true;
    p.RotationLock[0] = true;
    p.RotationLock[2] = true;
    p.Inertia = Mat3::Diagonal({ 1.0, 2.0, 3.0 });
    p.ViscousFriction = { 0.5, 0.5, 0.5 };
    ASSERT_EQ(m.SetParameters(p), "");
    m.SetPose({ 0.0, 1.25, 0.0 }, Quat{});
    m.SetLinearVelocity({ 1.0, 7.0, 0.0 });
    m.SetDrivingForce({ 5.0, 1e6, -3.0 });
    m.SetDrivingTorque({ 0.0, 0.0, 0.0 });
    Steps(m, StepsFor(2.0, h));
    EXPECT_EQ(m.GetPosition().y, 1.25) << h;
    EXPECT_EQ(m.GetLinearVelocity().y, 0.0);
    EXPECT_GT(m.GetPosition().x, 1.0);

    // Now turn: torques on every axis; the locked ones never turn.
    m.SetDrivingForce({ 0.0, 0.0, 0.0 });
    m.SetDrivingTorque({ 10.0, 1.0, -10.0 });
    Steps(m, StepsFor(2.0, h));
    const Quat q = m.GetOrientation();
    EXPECT_EQ(q.x, 0.0) << h;
    EXPECT_EQ(q.z, 0.0) << h;
    EXPECT_GT(std::fabs(q.y), 0.1);
    EXPECT_EQ(m.GetAngularVelocity().x, 0.0);
    EXPECT_EQ(m.GetAngularVelocity().z, 0.0);
  }
}

// Keep-horizon: right ⟂ world up after any torques, for a tilted world up.
// Keep-height: no motion along world up, whatever the force and the pitch.
TEST(PhysicsChecks, KeepHorizonAndKeepHeight)
{
  const Vec3 up = Normalized(Vec3{ 0.2, 0.3, 0.9 });
  for (double h : StepSizes)
  {
    Model m;
    ModelParameters p = Bare(h);
    p.KeepHorizon = true;
    p.KeepHeight = true;
    p.WorldUp = up;
    p.Inertia = Mat3::Diagonal({ 1.0, 2.0, 3.0 });
    p.ViscousFriction = { 1.0, 1.0, 1.0 };
    p.AngularViscousFriction = { 0.5, 0.5, 0.5 };
    ASSERT_EQ(m.SetParameters(p), "");
    // Start rolled and pitched: the first step levels the horizon.
    m.SetPose({ 3.0, -2.0, 5.0 }, Normalized(Quat{ 0.9, 0.3, 0.2, 0.25 }));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double height = 0.0;
    for (int k = 0; k < 40; ++k)
    {
      m.SetDrivingForce({ 5 * u(random), 5 * u(random), 5 * u(random) });
      m.SetDrivingTorque({ 3 * u(random), 3 * u(random), 3 * u(random) });
      Steps(m, std::max<long long>(1, StepsFor(0.05, h)));
      const Vec3 right = Rotate(m.GetOrientation(), { 1, 0, 0 });
      const Vec3 camUp = Rotate(m.GetOrientation(), { 0, 1, 0 });
      EXPECT_NEAR(Dot(right, up), 0.0, 1e-14) << h;
      EXPECT_GT(Dot(camUp, up), 0.0); // never upside down
      if (k == 0)
      {
        height = Dot(m.GetPosition(), up);
      }
      EXPECT_NEAR(Dot(m.GetPosition(), up), height, 1e-13) << h;
      EXPECT_NEAR(Dot(m.GetLinearVelocity(), up), 0.0, 1e-13);
    }
  }
}

//------------------------------------------------------------------------------
// Check 6. Passivity. With no input the power of every force is -c·v² <= 0
// (dampers, viscous friction), the springs and the gyroscopic term exchange or
// keep energy, the rotation of the frame keeps |v|, entering the static regime
// starts a relaxed spring and leaving it drops the spring's energy, a rigid
// mount sets v to 0. So E = KE + PE never grows. Exact flows compose to a
// passive step; only rounding (1e-14 relative) may show.
TEST(PhysicsChecks, PassiveWithoutInput)
{
  for (double h : StepSizes)
  {
    Model m;
    ModelParameters p = Bare(h);
    p.Mass = 1.5;
    p.Inertia = Mat3::Diagonal({ 1.0, 2.0, 3.0 });
    // x: dynamic viscous; y: static with an undamped spring; z: a rigid mount
    // once slow. Rotation: y spins freely (gyroscopic coupling), x is held by a
    // damped spring, z viscous.
    p.ViscousFriction = { 0.3, 0.0, 0.8 };
    p.ThresholdForce = { 0.0, 1e30, 1.0 };
    p.ThresholdVelocity = { 0.0, 1e30, 0.5 };
    p.StaticStiffness = { 0.0, 9.0, 0.0 };
    p.AngularViscousFriction = { 0.0, 0.0, 0.2 };
    p.ThresholdTorque = { 1e30, 0.0, 0.0 };
    p.ThresholdAngularVelocity = { 1e30, 0.0, 0.0 };
    p.AngularStaticStiffness = { 5.0, 0.0, 0.0 };
    p.AngularStaticDamping = { 0.5, 0.0, 0.0 };
    ASSERT_EQ(m.SetParameters(p), "");
    m.SetLinearVelocity({ 2.0, -1.0, 3.0 });
    m.SetAngularVelocity({ 0.7, 2.0, 0.3 });
    double previous = TotalEnergy(m);
    const double start = previous;
    for (long long k = 0; k < StepsFor(10.0, h); ++k)
    {
      m.Step();
      const double e = TotalEnergy(m);
      ASSERT_LE(e, previous * (1.0 + 1e-13) + 1e-300) << "h " << h << " step " << k;
      previous = e;
    }
    EXPECT_LT(previous, start);
    EXPECT_TRUE(m.IsTranslationStatic(1));
    EXPECT_TRUE(m.IsRotationStatic(0));
  }
}

//------------------------------------------------------------------------------
// Check 7. Torque-free asymmetric body, I = diag(1, 2, 3), spun about the
// intermediate axis with a small perturbation. Euler's equations conserve
// E = ½·wᵀIw and |L| = |I·w|; the implicit midpoint rule conserves both (they
// are quadratic invariants). Linearized about w = (0, Ω, 0), the perturbations
// grow as e^{λt} with λ = Ω·sqrt((I2 - I1)(I3 - I2)/(I1·I3)) = Ω/sqrt(3): the
// spin axis flips (w_y changes sign) after about ln(1/ε)/λ.
TEST(PhysicsChecks, IntermediateAxisFlips)
{
  for (double h : { 1.0 / 60.0, 1.0 / 240.0, 1.0 / 1000.0 })
  {
    Model m;
    ModelParameters p = Bare(h);
    p.Inertia = Mat3::Diagonal({ 1.0, 2.0, 3.0 });
    ASSERT_EQ(m.SetParameters(p), "");
    m.SetAngularVelocity({ 1e-3, 2.0, 1e-3 });
    const double e0 = m.GetKineticEnergy();
    const double l0 = Norm(m.GetAngularMomentum());
    bool flipped = false;
    const long long n = StepsFor(20.0, h);
    for (long long k = 0; k < n; ++k)
    {
      m.Step();
      flipped = flipped || m.GetAngularVelocity().y < 0.0;
    }
    EXPECT_TRUE(flipped) << h;
    EXPECT_NEAR(m.GetKineticEnergy(), e0, 1e-11 * e0) << h;
    EXPECT_NEAR(Norm(m.GetAngularMomentum()), l0, 1e-11 * l0) << h;
    EXPECT_NEAR(Norm(m.GetOrientation()), 1.0, 1e-15);
  }
}

//------------------------------------------------------------------------------
// Check 8. Frame-rate independence. The state after N fixed steps depends only
// on the inputs over those steps; Advance only decides how many steps a frame
// holds. So schedules of 30, 60 and 144 Hz and a jittered one, fed the same
// input timeline, must give the same bits.
namespace
{
struct Snapshot
{
  double Values[13];
  bool operator==(const Snapshot& o) const
  {
    return std::memcmp(this->Values, o.Values, sizeof(this->Values)) == 0;
  }
};

Snapshot Take(const Model& m)
{
  const Vec3 x = m.GetPosition();
  const Quat q = m.GetOrientation();
  const Vec3 v = m.GetLinearVelocity();
  const Vec3 w = m.GetAngularVelocity();
  return { { x.x, x.y, x.z, q.w, q.x, q.y, q.z, v.x, v.y, v.z, w.x, w.y, w.z } };
}

// The input changes at whole seconds; each schedule fills each second with frames.
Snapshot RunSchedule(double h, const std::vector<double>& frames)
{
  Model m;
  ModelParameters p = Bare(h);
  p.Mass = 1.3;
  p.Inertia = Mat3::Diagonal({ 1.0, 1.5, 2.0 });
  p.ViscousFriction = { 0.8, 0.8, 0.8 };
  p.AngularViscousFriction = { 1.0, 1.0, 1.0 };
  p.ThresholdForce = { 0.2, 0.2, 0.2 };
  p.ThresholdVelocity = { 0.05, 0.05, 0.05 };
  p.StaticStiffness = { 3.0, 3.0, 3.0 };
  p.StaticDamping = { 1.0, 1.0, 1.0 };
  m.SetParameters(p);
  const Vec3 forces[3] = { { 1.0, 0.1, -2.0 }, { 0.0, 0.0, 0.0 }, { -0.5, 0.3, 0.0 } };
  const Vec3 torques[3] = { { 0.2, 0.5, 0.0 }, { 0.0, -0.4, 0.1 }, { 0.0, 0.0, 0.0 } };
  for (int second = 0; second < 3; ++second)
  {
    m.SetDrivingForce(forces[second]);
    m.SetDrivingTorque(torques[second]);
    for (double dt : frames)
    {
      m.Advance(dt);
    }
  }
  return Take(m);
}

std::vector<double> Uniform(double rate)
{
  return std::vector<double>(static_cast<size_t>(rate), 1.0 / rate);
}

std::vector<double> Jittered(unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.002, 0.05);
  std::vector<double> frames;
  double sum = 0.0;
  while (true)
  {
    const double dt = u(random);
    if (sum + dt >= 1.0)
    {
      frames.push_back(1.0 - sum);
      break;
    }
    frames.push_back(dt);
    sum += dt;
  }
  return frames;
}
} // namespace

TEST(PhysicsChecks, FrameRateIndependent)
{
  for (double h : { 1.0 / 240.0, 1.0 / 1000.0, 0.1, 0.01 })
  {
    const Snapshot reference = RunSchedule(h, Uniform(60));
    EXPECT_TRUE(RunSchedule(h, Uniform(30)) == reference) << h;
    EXPECT_TRUE(RunSchedule(h, Uniform(144)) == reference) << h;
    EXPECT_TRUE(RunSchedule(h, Jittered(1)) == reference) << h;
    EXPECT_TRUE(RunSchedule(h, Jittered(2)) == reference) << h;
    EXPECT_TRUE(RunSchedule(h, { 1.0 }) == reference) << h;
  }
}

//------------------------------------------------------------------------------
// Check 9. Stability sweep. Exact integration of each linear part makes the
// step contractive for any coefficients; the sweep takes the extremes of the
// valid ranges and the largest step, with an initial motion and no input:
// the state stays finite and the energy never grows.
TEST(PhysicsChecks, StabilitySweep)
{
  const double masses[] = { 1e-9, 1e-3, 1.0, 1e9 };
  const double coefficients[] = { 0.0, 1e-6, 1.0, 1e6, 1e12 };
  const double thresholds[] = { 0.0, 1.0, 1e30 };
  const double steps[] = { 1e-5, 1.0 / 240.0, 0.1 };
  int cases = 0;
  for (double mass : masses)
  {
    for (double friction : coefficients)
    {
      for (double stiffness : coefficients)
      {
        for (double threshold : thresholds)
        {
          for (double h : steps)
          {
            for (int tensor = 0; tensor < 2; ++tensor)
            {
              Model m;
              ModelParameters p = Bare(h);
              p.Mass = mass;
              // Asymmetric (gyroscopic coupling), within the valid range.
              p.Inertia =
                Mat3::Diagonal({ mass, std::min(2 * mass, 1e9), std::min(3 * mass, 1e9) });
              if (tensor)
              {
                // A full tensor: couples the axes.
                p.Inertia.m[0][1] = p.Inertia.m[1][0] = 0.4 * mass;
                p.Inertia.m[1][2] = p.Inertia.m[2][1] = -0.3 * mass;
              }
              p.ViscousFriction = { friction, 0.0, friction };
              p.AngularViscousFriction = { friction, friction, 0.0 };
              p.StaticStiffness = { stiffness, stiffness, 0.0 };
              p.StaticDamping = { friction, 0.0, friction };
              p.AngularStaticStiffness = { stiffness, 0.0, stiffness };
              p.AngularStaticDamping = { 0.0, friction, friction };
              p.ThresholdForce = { threshold, threshold, threshold };
              p.ThresholdVelocity = { threshold, 1e30, threshold };
              p.ThresholdTorque = { threshold, threshold, threshold };
              p.ThresholdAngularVelocity = { 1e30, threshold, threshold };
              ASSERT_EQ(m.SetParameters(p), "");
              m.SetLinearVelocity({ 3.0, -2.0, 1.0 });
              m.SetAngularVelocity({ 0.5, 1.5, -0.7 });
              double previous = TotalEnergy(m);
              for (int k = 0; k < 200; ++k)
              {
                m.Step();
                const double e = TotalEnergy(m);
                ASSERT_TRUE(std::isfinite(e) && IsFinite(m.GetPosition()) &&
                  IsFinite(m.GetLinearVelocity()) && IsFinite(m.GetAngularVelocity()))
                  << "m " << mass << " c " << friction << " k " << stiffness << " h " << h;
                ASSERT_LE(e, previous * (1.0 + 1e-12) + 1e-300)
                  << "m " << mass << " c " << friction << " k " << stiffness << " s " << threshold
                  << " h " << h << " tensor " << tensor << " step " << k;
                previous = e;
              }
              EXPECT_NEAR(Norm(m.GetOrientation()), 1.0, 1e-14);
              ++cases;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 4 * 5 * 5 * 3 * 3 * 2);
}

//------------------------------------------------------------------------------
// Check 10. Viscosity field. (a) Trilinear interpolation reproduces any
// function a + b·x + c·y + d·z exactly (it is linear in each coordinate on each
// cell): every grid point and random inner points give the function's value.
TEST(PhysicsChecks, LinearFieldSampledExactly)
{
  ScalarField field;
  field.Dimensions[0] = 5;
  field.Dimensions[1] = 4;
  field.Dimensions[2] = 3;
  field.Origin = { -1.0, 2.0, 0.5 };
  field.Spacing = { 0.5, 0.25, 2.0 };
  auto f = [](const Vec3& x) { return 7.0 + 0.5 * x.x - 1.25 * x.y + 0.75 * x.z; };
  std::vector<double> values;
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 5; ++i)
      {
        values.push_back(f({ -1.0 + 0.5 * i, 2.0 + 0.25 * j, 0.5 + 2.0 * k }));
      }
    }
  }
  field.SetValues(values);
  ASSERT_EQ(field.Validate(), "");
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 5; ++i)
      {
        const Vec3 x{ -1.0 + 0.5 * i, 2.0 + 0.25 * j, 0.5 + 2.0 * k };
        EXPECT_NEAR(field.Sample(x), f(x), 1e-14);
      }
    }
  }
  std::mt19937 random(3);
  std::uniform_real_distribution<double> ux(-1.0, 1.0), uy(2.0, 2.75), uz(0.5, 4.5);
  for (int n = 0; n < 1000; ++n)
  {
    const Vec3 x{ ux(random), uy(random), uz(random) };
    EXPECT_NEAR(field.Sample(x), f(x), 1e-13);
  }
}

// (b) Coasting toward an object through a proximity field. With the field's
// multiplier s constant over the path, the friction is s·k and the coasting
// distance m·v0/(s·k): s times shorter than without the field.
TEST(PhysicsChecks, ProximityFieldStopsSooner)
{
  for (double h : StepSizes)
  {
    ScalarField field;
    field.Dimensions[0] = field.Dimensions[1] = field.Dimensions[2] = 2;
    field.Origin = { -10.0, -10.0, -10.0 };
    field.Spacing = { 20.0, 20.0, 20.0 };
    field.SetValues(std::vector<double>(8, 4.0)); // four times the friction near the object
    ModelParameters p = Bare(h);
    p.Mass = 2.0;
    p.ViscousFriction = { 1.0, 1.0, 1.0 };

    Model free;
    ASSERT_EQ(free.SetParameters(p), "");
    free.SetLinearVelocity({ 0.0, 0.0, -1.0 });
    Model slowed;
    ASSERT_EQ(slowed.SetParameters(p), "");
    ASSERT_EQ(slowed.SetViscosityField(&field), "");
    slowed.SetLinearVelocity({ 0.0, 0.0, -1.0 });
    Steps(free, StepsFor(60.0, h));
    Steps(slowed, StepsFor(60.0, h));
    EXPECT_NEAR(-free.GetPosition().z, 2.0 * 1.0 / 1.0, 1e-12) << h;
    EXPECT_NEAR(-slowed.GetPosition().z, 2.0 * 1.0 / 4.0, 1e-12) << h;
    EXPECT_DOUBLE_EQ(slowed.GetViscosityFieldValue(), 4.0);
  }
}
