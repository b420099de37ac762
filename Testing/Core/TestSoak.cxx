// SPDX-License-Identifier: BSD-3-Clause
// Soak: 10⁷ steps of the model with random bounded inputs and random
// parameter changes within the valid ranges. At every step: no NaN or
// infinity, the orientation a unit quaternion to 1e-12, a locked axis without
// velocity and without travel, keep-horizon level; in the phases without
// input the energy never grows.
#include "PhysCamModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace physcam;

namespace
{
struct Soak
{
  std::mt19937_64 Random{ 20261212 };

  double Uniform(double lo, double hi)
  {
    return std::uniform_real_distribution<double>(lo, hi)(this->Random);
  }
  // Zero a quarter of the time, else log-uniform in [lo, hi].
  double Coefficient(double lo, double hi)
  {
    if (this->Uniform(0.0, 1.0) < 0.25)
    {
      return 0.0;
    }
    return std::exp(this->Uniform(std::log(lo), std::log(hi)));
  }
  bool Chance(double p) { return this->Uniform(0.0, 1.0) < p; }

  ModelParameters Parameters()
  {
    ModelParameters p;
    p.Mass = std::exp(this->Uniform(std::log(1e-3), std::log(1e3)));
    const double i0 = std::exp(this->Uniform(std::log(1e-3), std::log(1e3)));
    p.Inertia = Mat3::Diagonal({ i0, i0 * this->Uniform(0.5, 2.0), i0 * this->Uniform(0.5, 2.0) });
    if (this->Chance(0.02))
    {
      // A full tensor now and then (the coupled path is the slow one).
      const double c = 0.2 * i0;
      p.Inertia.m[0][1] = p.Inertia.m[1][0] = c;
    }
    for (int i = 0; i < 3; ++i)
    {
      p.ViscousFriction[i] = this->Coefficient(1e-3, 1e4);
      p.ThresholdForce[i] = this->Chance(0.1) ? 1e30 : this->Coefficient(1e-3, 10.0);
      p.ThresholdVelocity[i] = this->Coefficient(1e-3, 10.0);
      p.StaticDamping[i] = this->Coefficient(1e-3, 1e4);
      p.StaticStiffness[i] = this->Coefficient(1e-3, 1e6);
      p.AngularViscousFriction[i] = this->Coefficient(1e-3, 1e4);
      p.ThresholdTorque[i] = this->Coefficient(1e-3, 10.0);
      p.ThresholdAngularVelocity[i] = this->Coefficient(1e-3, 10.0);
      p.AngularStaticDamping[i] = this->Coefficient(1e-3, 1e4);
      p.AngularStaticStiffness[i] = this->Coefficient(1e-3, 1e6);
      p.TranslationLock[i] = this->Chance(0.15);
      p.RotationLock[i] = this->Chance(0.15);
    }
    p.KeepHorizon = this->Chance(0.3);
    p.KeepHeight = this->Chance(0.3);
    p.WorldUp = Normalized(Vec3{ this->Uniform(-0.3, 0.3), 1.0, this->Uniform(-0.3, 0.3) });
    const double steps[] = { 1.0 / 1000.0, 1.0 / 240.0, 1.0 / 60.0, 0.1 };
    p.TimeStep = steps[std::uniform_int_distribution<int>(0, 3)(this->Random)];
    return p;
  }
};
} // namespace

TEST(Soak, TenMillionSteps)
{
  Soak soak;
  Model m;
  const long long total = 10000000;
  const long long phase = 10000;
  long long steps = 0;
  long long passivePhases = 0;
  double worstNorm = 0.0;
  while (steps < total)
  {
    const ModelParameters p = soak.Parameters();
    ASSERT_EQ(m.SetParameters(p), "");
    const bool input = soak.Chance(0.6);
    passivePhases += input ? 0 : 1;
    const Vec3 force =
      input ? Vec3{ soak.Uniform(-10, 10), soak.Uniform(-10, 10), soak.Uniform(-10, 10) } : Vec3{};
    const Vec3 torque =
      input ? Vec3{ soak.Uniform(-5, 5), soak.Uniform(-5, 5), soak.Uniform(-5, 5) } : Vec3{};
    m.SetDrivingForce(force);
    m.SetDrivingTorque(torque);
    m.SetBrakeFactor(soak.Chance(0.1) ? 8.0 : 1.0);
    double energy = m.GetKineticEnergy() + m.GetPotentialEnergy();
    for (long long k = 0; k < phase; ++k, ++steps)
    {
      const Mat3 frame = m.TranslationFrame();
      const Vec3 before = m.GetPosition();
      m.Step();
      const Vec3 x = m.GetPosition();
      const Vec3 v = m.GetLinearVelocity();
      const Vec3 w = m.GetAngularVelocity();
      ASSERT_TRUE(IsFinite(x) && IsFinite(v) && IsFinite(w)) << "step " << steps;
      const double norm = Norm(m.GetOrientation());
      worstNorm = std::max(worstNorm, std::fabs(norm - 1.0));
      ASSERT_LE(std::fabs(norm - 1.0), 1e-12) << "step " << steps;
      // Locks: no velocity along a locked axis, no travel along it.
      const Vec3 moved = TransposeTimes(frame, x - before);
      const Vec3 vt = TransposeTimes(frame, v);
      for (int i = 0; i < 3; ++i)
      {
        if (p.TranslationLock[i] || (p.KeepHeight && i == 1))
        {
          ASSERT_LE(std::fabs(moved[i]), 1e-12 * (1.0 + Norm(x))) << "step " << steps;
          ASSERT_LE(std::fabs(vt[i]), 1e-12 * (1.0 + Norm(v))) << "step " << steps;
        }
        if (p.RotationLock[i] || (p.KeepHorizon && i == 2))
        {
          ASSERT_EQ(w[i], 0.0) << "step " << steps;
        }
      }
      if (p.KeepHorizon)
      {
        ASSERT_LE(std::fabs(Dot(Rotate(m.GetOrientation(), { 1, 0, 0 }), p.WorldUp)), 1e-13)
          << "step " << steps;
      }
      if (!input)
      {
        const double e = m.GetKineticEnergy() + m.GetPotentialEnergy();
        ASSERT_LE(e, energy * (1.0 + 1e-12) + 1e-300) << "step " << steps;
        energy = e;
      }
    }
    // Keep the numbers in range over the whole run: start each phase near the origin.
    if (Norm(m.GetPosition()) > 1e6)
    {
      m.SetPose({}, m.GetOrientation());
    }
  }
  EXPECT_EQ(steps, total);
  EXPECT_GT(passivePhases, 100);
  RecordProperty("worst_quaternion_norm_error", std::to_string(worstNorm));
}
