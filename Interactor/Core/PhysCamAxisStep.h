// SPDX-License-Identifier: BSD-3-Clause
/**
 * The exact step of one axis: the dynamic regime (viscous friction) and the
 * static one (the damped mount spring) solved in closed form over a fixed
 * step, and the propagator that keeps their coefficients while they do not
 * change. Derivations: Documentation/PHYSICS.md, "Time stepping". Plain C++.
 */
#ifndef PhysCamAxisStep_h
#define PhysCamAxisStep_h

#include <cmath>

namespace physcam
{

/// Result of one step of a single axis: new velocity and the distance travelled.
struct AxisStep
{
  double Velocity;
  double Displacement;
};

/**
 * One step of a single axis with constant coefficients is linear in the
 * spring's stretch s0, the velocity v0 and the force F:
 *   v1 = Vs·s0 + Vv·v0 + Vf·F,   Δx = Xs·s0 + Xv·v0 + Xf·F.
 * The six coefficients come from the exact solutions (ViscousAxisStep,
 * SpringAxisStep) applied to unit inputs, and are kept until the mass, the
 * damping, the stiffness or the step changes: a step then costs a few
 * multiplications instead of exponentials.
 */
struct AxisPropagator
{
  void Update(double mass, double damping, double stiffness, double h);
  AxisStep Apply(double s0, double v0, double force) const
  {
    return { this->Vs * s0 + this->Vv * v0 + this->Vf * force,
      this->Xs * s0 + this->Xv * v0 + this->Xf * force };
  }

private:
  double Mass = -1.0;
  double Damping = -1.0;
  double Stiffness = -1.0;
  double TimeStep = -1.0;
  double Vs = 0.0, Vv = 0.0, Vf = 0.0, Xs = 0.0, Xv = 0.0, Xf = 0.0;
};

/**
 * Exact step of m·dv/dt = F - c·v over h (the dynamic regime, c >= 0).
 * Solution: v(h) = v0·e^{-ah} + (F/m)·h·φ1(-ah), x(h) = v0·h·φ1(-ah) + (F/m)·h²·φ2(-ah)
 * with a = c/m, φ1(z) = (e^z - 1)/z and φ2(z) = (e^z - 1 - z)/z².
 */
AxisStep ViscousAxisStep(double v0, double force, double mass, double friction, double h);

/**
 * Exact step of the damped mount spring m·dv/dt = F - c·v - k·s, ds/dt = v
 * (the static regime, k > 0, c >= 0) from (s0, v0) over h.
 */
AxisStep SpringAxisStep(
  double s0, double v0, double force, double mass, double damping, double stiffness, double h);

} // namespace physcam

#endif
