// SPDX-License-Identifier: BSD-3-Clause
// The exact step of one axis (PhysCamAxisStep.h).
#include "PhysCamAxisStep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace physcam
{

namespace
{

// φ1(z) = (e^z - 1)/z, with its limit 1 at z = 0. expm1 keeps full precision near 0.
double Phi1(double z)
{
  if (std::fabs(z) < 1e-5)
  {
    return 1.0 + z * (0.5 + z / 6.0);
  }
  return std::expm1(z) / z;
}

// φ2(z) = (e^z - 1 - z)/z², with its limit 1/2 at z = 0. Below |z| = 0.1 the
// difference e^z - 1 - z cancels; there the series Σ z^k/(k+2)! to k = 10 is
// exact to rounding (the first term dropped is below 1e-20).
double Phi2(double z)
{
  if (std::fabs(z) < 0.1)
  {
    double term = 0.5;
    double sum = 0.5;
    for (int k = 1; k <= 10; ++k)
    {
      term *= z / (k + 2);
      sum += term;
    }
    return sum;
  }
  return (std::expm1(z) - z) / (z * z);
}

} // namespace

//------------------------------------------------------------------------------
AxisStep ViscousAxisStep(double v0, double force, double mass, double friction, double h)
{
  const double a = friction / mass;
  const double z = -a * h;
  const double e = std::exp(z);
  if (z > -1.0)
  {
    const double p1 = Phi1(z);
    const double fm = force / mass;
    return { v0 * e + fm * h * p1, v0 * h * p1 + fm * h * h * Phi2(z) };
  }
  // Strong friction (a·h >= 1): the same solution written with τ = m/c and the
  // terminal velocity F/c, which stay finite however large c/m is:
  // v = v0·e + (F/c)(1 - e), x = v0·τ(1 - e) + (F/c)(h - τ(1 - e)).
  const double oneMinusE = -std::expm1(z);
  const double tau = mass / friction;
  const double terminal = force / friction;
  return { v0 * e + terminal * oneMinusE, v0 * tau * oneMinusE + terminal * (h - tau * oneMinusE) };
}

//------------------------------------------------------------------------------
namespace
{
// P(h) = ∫0^h E1(t) dt for E1'' + a·E1' + b·E1 = 0, E1(0) = 0, E1'(0) = 1, by
// its Taylor series: E1 = Σ e_n t^n with e_0 = 0, e_1 = 1 and (from the ODE)
// (n + 2)(n + 1)·e_{n+2} = -a(n + 1)·e_{n+1} - b·e_n; P = Σ e_n h^{n+1}/(n + 1).
// Used where a·h <= 2 and b·h² is small (see SpringAxisStep), so the terms
// fall at least as fast as 2^n/n! and 40 of them are exact to rounding.
double SpringForceResponseSeries(double a, double b, double h)
{
  double previous = 0.0; // e_{n-1}·h^{n-1}, scaled by powers of h to stay in range
  double current = h;    // e_1·h
  double sum = 0.0;
  for (int n = 1; n < 40; ++n)
  {
    sum += current * h / (n + 1);
    const double next = (-a * h * n * current - b * h * h * previous) / ((n + 1.0) * n);
    previous = current;
    current = next;
  }
  return sum;
}
} // namespace

AxisStep SpringAxisStep(
  double s0, double v0, double force, double mass, double damping, double stiffness, double h)
{
  // d/dt (s, v) = A (s, v) + (0, f), A = [[0, 1], [-b, -a]], a = c/m, b = k/m,
  // f = F/m. A's eigenvalues are τ ± r with τ = -a/2 and r² = τ² - b, and
  // (Cayley-Hamilton) e^{Ah} = E0·I + E1·(A - τI) with E0 = e^{τh}·cosh(rh) and
  // E1 = e^{τh}·sinh(rh)/r; for r² < 0 the same with cos and sin of
  // ω = sqrt(-r²). A - τI = [[a/2, 1], [-b, -a/2]]. The constant input adds
  // ∫0^h e^{At}(0, f) dt = (P·f, E1·f) with P = ∫0^h E1 dt; and since
  // d/dt [e^{At}]_22 = -b·E1 - a·[e^{At}]_22, b·P = 1 - E0 - (a/2)·E1. So
  //   Δs = P·(f - b·s0) + E1·v0,   v1 = E1·(f - b·s0) + (E0 - (a/2)·E1)·v0,
  // which never divides by k: it holds for every stiffness, a denormal one
  // included, and tends to the viscous step as k → 0.
  const double a = damping / mass;
  const double b = stiffness / mass;
  const double tau = -0.5 * a;
  const double d2 = tau * tau - b;
  double e0;
  double e1;
  if (d2 < 0.0)
  {
    const double omega = std::sqrt(-d2);
    const double g = std::exp(tau * h);
    e0 = g * std::cos(omega * h);
    e1 = omega * h > 1e-8 ? g * std::sin(omega * h) / omega : g * h;
  }
  else
  {
    // Overdamped or critical (a > 0 here, so r - τ > 0). The slow eigenvalue
    // λ1 = τ + r cancels when b << a²; λ1 = -b/(r - τ) is the same number
    // without cancellation ((τ + r)(r - τ) = r² - τ² = -b).
    const double r = std::sqrt(d2);
    const double lambda2 = tau - r;
    const double lambda1 = -b / (r - tau);
    const double g1 = std::exp(lambda1 * h);
    const double g2 = std::exp(lambda2 * h);
    e0 = 0.5 * (g1 + g2);
    if (r * h > 0.5)
    {
      e1 = (g1 - g2) / (2.0 * r);
    }
    else
    {
      // e^{τh}·sinh(rh)/r = e^{λ2·h}·(e^{2rh} - 1)/(2r) = e^{λ2·h}·h·φ1(2rh): no 0/0 at r = 0.
      e1 = g2 * h * Phi1(2.0 * r * h);
    }
  }
  // P, three ways, each where it keeps full precision:
  // - b·P = 1 - E0 - (a/2)·E1 when that difference is not small: with
  //   P ≈ h²·φ2(-ah) (the spring's pull within the step is weak), the
  //   rounding of the difference is below 1e-12 of P once b·h²·φ2(-ah) >= 1e-4;
  // - overdamped with well separated eigenvalues (2rh > 0.5): E1 is
  //   (e^{λ1 t} - e^{λ2 t})/(λ1 - λ2), so P = h·(φ1(λ1·h) - φ1(λ2·h))/(λ1 - λ2),
  //   a difference of two numbers of different size;
  // - otherwise a·h and b·h² are small and the series converges at once.
  const double weakP = h * h * Phi2(-a * h);
  double P;
  if (b * weakP >= 1e-4)
  {
    P = (1.0 - e0 - 0.5 * a * e1) / b;
  }
  else if (d2 >= 0.0 && 2.0 * std::sqrt(d2) * h > 0.5)
  {
    const double r = std::sqrt(d2);
    const double lambda2 = tau - r;
    const double lambda1 = -b / (r - tau);
    P = h * (Phi1(lambda1 * h) - Phi1(lambda2 * h)) / (lambda1 - lambda2);
  }
  else
  {
    P = SpringForceResponseSeries(a, b, h);
  }
  const double drive = force / mass - b * s0;
  return { e1 * drive + (e0 - 0.5 * a * e1) * v0, P * drive + e1 * v0 };
}

//------------------------------------------------------------------------------
void AxisPropagator::Update(double mass, double damping, double stiffness, double h)
{
  if (mass == this->Mass && damping == this->Damping && stiffness == this->Stiffness &&
    h == this->TimeStep)
  {
    return;
  }
  this->Mass = mass;
  this->Damping = damping;
  this->Stiffness = stiffness;
  this->TimeStep = h;
  if (stiffness > 0.0)
  {
    const AxisStep s = SpringAxisStep(1.0, 0.0, 0.0, mass, damping, stiffness, h);
    const AxisStep v = SpringAxisStep(0.0, 1.0, 0.0, mass, damping, stiffness, h);
    const AxisStep f = SpringAxisStep(0.0, 0.0, 1.0, mass, damping, stiffness, h);
    this->Vs = s.Velocity;
    this->Xs = s.Displacement;
    this->Vv = v.Velocity;
    this->Xv = v.Displacement;
    this->Vf = f.Velocity;
    this->Xf = f.Displacement;
  }
  else
  {
    const AxisStep v = ViscousAxisStep(1.0, 0.0, mass, damping, h);
    const AxisStep f = ViscousAxisStep(0.0, 1.0, mass, damping, h);
    this->Vs = 0.0;
    this->Xs = 0.0;
    this->Vv = v.Velocity;
    this->Xv = v.Displacement;
    this->Vf = f.Velocity;
    this->Xf = f.Displacement;
  }
}

} // namespace physcam
