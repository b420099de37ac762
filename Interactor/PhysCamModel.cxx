// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamModel.h"
#include "PhysCamParameterTable.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace physcam
{

namespace
{

const char* const AxisNames[3] = { "x", "y", "z" };

// Values as given, to the last digit; limits as written in ParameterLimits.
std::string FormatValue(double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

std::string FormatLimit(double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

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

std::string CheckRange(const char* name, double v, double lo, double hi)
{
  if (!std::isfinite(v) || v < lo || v > hi)
  {
    return std::string(name) + " = " + FormatValue(v) + " is outside [" + FormatLimit(lo) + ", " +
      FormatLimit(hi) + "]";
  }
  return {};
}

std::string CheckAxes(const char* name, const Vec3& v, double lo, double hi)
{
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(v[i]) || v[i] < lo || v[i] > hi)
    {
      return std::string(name) + "[" + AxisNames[i] + "] = " + FormatValue(v[i]) + " is outside [" +
        FormatLimit(lo) + ", " + FormatLimit(hi) + "]";
    }
  }
  return {};
}

// e^{Ah} of an n×n matrix (n <= 7) by scaling and squaring with a degree-18
// Taylor polynomial: ||A·h/2^s|| <= 1/2 makes the truncation error below 1e-22.
constexpr int MaxExpSize = 7;
struct SmallMatrix
{
  int n = 0;
  double a[MaxExpSize][MaxExpSize] = {};
};

SmallMatrix Multiply(const SmallMatrix& x, const SmallMatrix& y)
{
  SmallMatrix r;
  r.n = x.n;
  for (int i = 0; i < x.n; ++i)
  {
    for (int k = 0; k < x.n; ++k)
    {
      const double xik = x.a[i][k];
      for (int j = 0; j < x.n; ++j)
      {
        r.a[i][j] += xik * y.a[k][j];
      }
    }
  }
  return r;
}

// The largest row sum of absolute values (the matrix norm induced by max).
double InfinityNorm(const SmallMatrix& m)
{
  double norm = 0.0;
  for (int i = 0; i < m.n; ++i)
  {
    double row = 0.0;
    for (int j = 0; j < m.n; ++j)
    {
      row += std::fabs(m.a[i][j]);
    }
    norm = std::max(norm, row);
  }
  return norm;
}

SmallMatrix Exponential(const SmallMatrix& m)
{
  const double norm = InfinityNorm(m);
  int squarings = 0;
  if (norm > 0.5)
  {
    squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  }
  SmallMatrix x = m;
  const double scale = std::ldexp(1.0, -squarings);
  for (int i = 0; i < m.n; ++i)
  {
    for (int j = 0; j < m.n; ++j)
    {
      x.a[i][j] *= scale;
    }
  }
  // Horner: I + X(I + X/2(I + X/3(...))).
  SmallMatrix result;
  result.n = m.n;
  for (int i = 0; i < m.n; ++i)
  {
    result.a[i][i] = 1.0;
  }
  for (int k = 18; k >= 1; --k)
  {
    SmallMatrix t = Multiply(x, result);
    for (int i = 0; i < m.n; ++i)
    {
      for (int j = 0; j < m.n; ++j)
      {
        result.a[i][j] = (i == j ? 1.0 : 0.0) + t.a[i][j] / k;
      }
    }
  }
  for (int s = 0; s < squarings; ++s)
  {
    result = Multiply(result, result);
  }
  return result;
}

// Solves a·x = b for x (n <= 7) by Gaussian elimination with partial
// pivoting; b is overwritten with x. Returns false when a is singular.
bool SolveInPlace(SmallMatrix a, SmallMatrix& b)
{
  const int n = a.n;
  for (int col = 0; col < n; ++col)
  {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
    {
      if (std::fabs(a.a[r][col]) > std::fabs(a.a[pivot][col]))
      {
        pivot = r;
      }
    }
    if (!(std::fabs(a.a[pivot][col]) > 0.0))
    {
      return false;
    }
    for (int c = 0; c < n; ++c)
    {
      std::swap(a.a[col][c], a.a[pivot][c]);
      std::swap(b.a[col][c], b.a[pivot][c]);
    }
    for (int r = col + 1; r < n; ++r)
    {
      const double f = a.a[r][col] / a.a[col][col];
      for (int c = 0; c < n; ++c)
      {
        a.a[r][c] -= f * a.a[col][c];
        b.a[r][c] -= f * b.a[col][c];
      }
    }
  }
  for (int r = n - 1; r >= 0; --r)
  {
    for (int c = 0; c < n; ++c)
    {
      double s = b.a[r][c];
      for (int k = r + 1; k < n; ++k)
      {
        s -= a.a[r][k] * b.a[k][c];
      }
      b.a[r][c] = s / a.a[r][r];
    }
  }
  return true;
}

// The step matrix of dz/dt = A·z over one step (A already times h). While
// ||A·h|| <= 16 the exponential by scaling and squaring is exact to rounding
// (at most 5 squarings). Beyond, the mount is so stiff that the squarings
// would amplify rounding in its oscillating modes, and no step of h can follow
// them anyway; there the backward Euler step (I - A)⁻¹ is used: for a passive
// system it is a contraction in the energy norm at any step size, and it
// brings the stiff modes to rest within the step, as the exact flow does.
SmallMatrix StepMatrix(const SmallMatrix& m)
{
  if (InfinityNorm(m) <= 16.0)
  {
    return Exponential(m);
  }
  SmallMatrix lhs;
  SmallMatrix rhs;
  lhs.n = rhs.n = m.n;
  for (int i = 0; i < m.n; ++i)
  {
    for (int j = 0; j < m.n; ++j)
    {
      const double identity = i == j ? 1.0 : 0.0;
      lhs.a[i][j] = identity - m.a[i][j];
      rhs.a[i][j] = identity;
    }
  }
  SolveInPlace(lhs, rhs);
  return rhs;
}

} // namespace

//------------------------------------------------------------------------------
bool IsSymmetricPositiveDefinite(const Mat3& m)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (!std::isfinite(m.m[i][j]))
      {
        return false;
      }
    }
  }
  if (m.m[0][1] != m.m[1][0] || m.m[0][2] != m.m[2][0] || m.m[1][2] != m.m[2][1])
  {
    return false;
  }
  // Cholesky: every pivot must be positive.
  double l[3][3] = {};
  for (int j = 0; j < 3; ++j)
  {
    double d = m.m[j][j];
    for (int k = 0; k < j; ++k)
    {
      d -= l[j][k] * l[j][k];
    }
    if (!(d > 0.0))
    {
      return false;
    }
    l[j][j] = std::sqrt(d);
    for (int i = j + 1; i < 3; ++i)
    {
      double s = m.m[i][j];
      for (int k = 0; k < j; ++k)
      {
        s -= l[i][k] * l[j][k];
      }
      l[i][j] = s / l[j][j];
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool SameParameters(const ModelParameters& a, const ModelParameters& b)
{
  auto same = [](const Vec3& u, const Vec3& v) { return u.x == v.x && u.y == v.y && u.z == v.z; };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (a.Inertia.m[i][j] != b.Inertia.m[i][j])
      {
        return false;
      }
    }
    if (a.TranslationLock[i] != b.TranslationLock[i] || a.RotationLock[i] != b.RotationLock[i])
    {
      return false;
    }
  }
  for (const AxisParameter& q : AxisParameters)
  {
    if (!same(a.*q.Member, b.*q.Member))
    {
      return false;
    }
  }
  return a.Mass == b.Mass && a.KeepHorizon == b.KeepHorizon && a.KeepHeight == b.KeepHeight &&
    same(a.WorldUp, b.WorldUp) && a.TimeStep == b.TimeStep;
}

//------------------------------------------------------------------------------
std::string ValidateParameters(const ModelParameters& p)
{
  using L = ParameterLimits;
  std::string e;
  if (!(e = CheckRange("Mass", p.Mass, L::MinMass, L::MaxMass)).empty())
  {
    return e;
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (!std::isfinite(p.Inertia.m[i][j]))
      {
        return "Inertia[" + std::to_string(i) + "][" + std::to_string(j) +
          "] = " + FormatValue(p.Inertia.m[i][j]) + " is not finite";
      }
    }
  }
  if (!IsSymmetricPositiveDefinite(p.Inertia))
  {
    std::string tensor;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        tensor += FormatValue(p.Inertia.m[i][j]) + (j < 2 ? " " : (i < 2 ? "; " : ""));
      }
    }
    return "Inertia = [" + tensor + "] is not a symmetric positive definite tensor";
  }
  for (int i = 0; i < 3; ++i)
  {
    if (p.Inertia.m[i][i] < L::MinMass || p.Inertia.m[i][i] > L::MaxMass)
    {
      return std::string("Inertia[") + AxisNames[i] + "] = " + FormatValue(p.Inertia.m[i][i]) +
        " is outside [" + FormatLimit(L::MinMass) + ", " + FormatLimit(L::MaxMass) + "]";
    }
  }
  for (const AxisParameter& a : AxisParameters)
  {
    if (!(e = CheckAxes(a.Name, p.*a.Member, 0.0, a.Max)).empty())
    {
      return e;
    }
  }
  // Any finite direction is one: Normalized scales before it divides, so a
  // tiny (even denormal) or a huge vector keeps its direction.
  if (!IsFinite(p.WorldUp) || Norm(Normalized(p.WorldUp)) == 0.0)
  {
    const std::string value = "WorldUp = (" + FormatValue(p.WorldUp.x) + ", " +
      FormatValue(p.WorldUp.y) + ", " + FormatValue(p.WorldUp.z) + ")";
    return value + (IsFinite(p.WorldUp) ? " is the zero vector: it has no direction"
                                        : " has a component that is not finite");
  }
  return CheckRange("TimeStep", p.TimeStep, L::MinTimeStep, L::MaxTimeStep);
}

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

//------------------------------------------------------------------------------
const std::vector<std::string>& PresetNames()
{
  static const std::vector<std::string> names = { "velocity", "acceleration", "position", "walk",
    "flying-vehicle", "tripod", "dolly", "rail", "explore", "inspect" };
  return names;
}

namespace
{
// Velocity control on every axis: terminal speed `speed` (in units of L per
// second) reached with time constant tau = m/k_vd.
void SetVelocityControl(Preset& p, double mass, double tau, double speed, double inertia,
  double angularTau, double angularSpeed, double L)
{
  p.Model.Mass = mass;
  p.Model.Inertia = Mat3::Diagonal({ inertia, inertia, inertia });
  const double k = mass / tau;
  const double kr = inertia / angularTau;
  p.Model.ViscousFriction = { k, k, k };
  p.Model.AngularViscousFriction = { kr, kr, kr };
  p.MaxForce = k * speed * L;
  p.MaxTorque = kr * angularSpeed;
}

// Static friction with a mount spring: the axis is held below `fraction` of the
// full input; at the threshold the spring is deflected by `deflection` (in L),
// critically damped (k_vs = 2·sqrt(k_ss·m)).
void SetStaticFriction(Preset& p, double fraction, double speedFraction, double deflection,
  double angularDeflection, double L)
{
  const double fs = fraction * p.MaxForce;
  const double ts = fraction * p.MaxTorque;
  const double kss = fs / (deflection * L);
  const double kssRot = ts / angularDeflection;
  const double speed = p.MaxForce / std::max(p.Model.ViscousFriction.x, 1e-300);
  const double angularSpeed = p.MaxTorque / std::max(p.Model.AngularViscousFriction.x, 1e-300);
  const double inertia = p.Model.Inertia.m[0][0];
  for (int i = 0; i < 3; ++i)
  {
    p.Model.ThresholdForce[i] = fs;
    p.Model.ThresholdTorque[i] = ts;
    p.Model.ThresholdVelocity[i] = speedFraction * speed;
    p.Model.ThresholdAngularVelocity[i] = speedFraction * angularSpeed;
    p.Model.StaticStiffness[i] = kss;
    p.Model.AngularStaticStiffness[i] = kssRot;
    p.Model.StaticDamping[i] = 2.0 * std::sqrt(kss * p.Model.Mass);
    p.Model.AngularStaticDamping[i] = 2.0 * std::sqrt(kssRot * inertia);
  }
}
} // namespace

//------------------------------------------------------------------------------
bool MakePreset(const std::string& name, double L, Preset& out)
{
  if (!std::isfinite(L) || !(L > 0.0))
  {
    return false;
  }
  Preset p;
  p.Model.WorldUp = out.Model.WorldUp;
  p.Model.TimeStep = out.Model.TimeStep;
  if (name == "velocity")
  {
    // Velocity control: friction dominates (tau = 0.125 s), a quarter of the
    // scene per second at full input, one radian per second turning.
    SetVelocityControl(p, 1.0, 0.125, 0.25, 1.0, 0.125, 1.0, L);
  }
  else if (name == "acceleration")
  {
    // Mass only: full input accelerates by L/4 per s², turns by 0.5 rad/s².
    p.MaxForce = 0.25 * L;
    p.MaxTorque = 0.5;
  }
  else if (name == "position")
  {
    // A threshold never reached and a soft spring: deflection proportional to
    // the push (a tenth of the scene, 0.35 rad at full input), back at release.
    p.MaxForce = L;
    p.MaxTorque = 1.0;
    const double kss = p.MaxForce / (0.1 * L);
    const double kssRot = p.MaxTorque / 0.35;
    for (int i = 0; i < 3; ++i)
    {
      p.Model.ThresholdForce[i] = 1e9 * p.MaxForce;
      p.Model.ThresholdVelocity[i] = 1e9 * L;
      p.Model.StaticStiffness[i] = kss;
      p.Model.StaticDamping[i] = 2.0 * std::sqrt(kss * p.Model.Mass);
      p.Model.ThresholdTorque[i] = 1e9 * p.MaxTorque;
      p.Model.ThresholdAngularVelocity[i] = 1e9;
      p.Model.AngularStaticStiffness[i] = kssRot;
      p.Model.AngularStaticDamping[i] = 2.0 * std::sqrt(kssRot * p.Model.Inertia.m[0][0]);
    }
  }
  else if (name == "walk")
  {
    // A walking person's eye: 6% of the scene per second (1.5 m/s in a 25 m
    // building), level head, a little static friction to stop and look around.
    SetVelocityControl(p, 1.0, 1.0 / 6.0, 0.06, 1.0, 1.0 / 6.0, 0.8, L);
    SetStaticFriction(p, 0.05, 0.02, 0.002, 0.01, L);
    p.Model.KeepHeight = true;
    p.Model.KeepHorizon = true;
  }
  else if (name == "flying-vehicle")
  {
    // Only forward translation, with momentum (tau = 0.67 s), free to turn.
    SetVelocityControl(p, 1.0, 2.0 / 3.0, 0.3, 1.0, 0.25, 0.7, L);
    p.Model.TranslationLock[0] = true;
    p.Model.TranslationLock[1] = true;
  }
  else if (name == "tripod")
  {
    // All translation locked; a fluid head that pans and tilts, never rolls.
    SetVelocityControl(p, 1.0, 0.125, 0.0, 1.0, 0.125, 0.8, L);
    p.MaxForce = 0.0;
    for (bool& lock : p.Model.TranslationLock)
    {
      lock = true;
    }
    p.Model.KeepHorizon = true;
  }
  else if (name == "dolly")
  {
    // A camera on a dolly: moves in the horizontal plane, pans and tilts.
    SetVelocityControl(p, 1.0, 0.25, 0.1, 1.0, 0.2, 0.6, L);
    p.Model.KeepHeight = true;
    p.Model.KeepHorizon = true;
  }
  else if (name == "rail")
  {
    // One axis: forward and back along the view direction, nothing else.
    SetVelocityControl(p, 1.0, 0.25, 0.15, 1.0, 0.2, 0.0, L);
    p.MaxTorque = 0.0;
    p.Model.TranslationLock[0] = true;
    p.Model.TranslationLock[1] = true;
    for (bool& lock : p.Model.RotationLock)
    {
      lock = true;
    }
  }
  else if (name == "explore")
  {
    // High mass, low friction: long smooth moves (tau = 5 s) for surveying.
    SetVelocityControl(p, 4.0, 5.0, 0.5, 2.0, 0.5, 0.6, L);
  }
  else if (name == "inspect")
  {
    // Low mass, high viscosity (tau = 0.02 s), slow and precise, with a small
    // threshold so that one axis moves at a time and a spring that pops back.
    SetVelocityControl(p, 0.2, 0.02, 0.05, 0.2, 0.05, 0.5, L);
    SetStaticFriction(p, 0.15, 0.01, 0.002, 0.01, L);
  }
  else
  {
    return false;
  }
  out = p;
  return true;
}

//------------------------------------------------------------------------------
namespace
{
double BlendPositive(double a, double b, double t)
{
  if (a > 0.0 && b > 0.0)
  {
    return std::exp((1.0 - t) * std::log(a) + t * std::log(b));
  }
  return (1.0 - t) * a + t * b;
}
Vec3 BlendPositive(const Vec3& a, const Vec3& b, double t)
{
  return { BlendPositive(a.x, b.x, t), BlendPositive(a.y, b.y, t), BlendPositive(a.z, b.z, t) };
}
} // namespace

Preset BlendPresets(const Preset& a, const Preset& b, double t)
{
  t = std::isfinite(t) ? std::min(1.0, std::max(0.0, t)) : 0.0;
  Preset r = t < 0.5 ? a : b;
  r.Model.WorldUp = a.Model.WorldUp;
  r.Model.TimeStep = a.Model.TimeStep;
  r.MaxForce = BlendPositive(a.MaxForce, b.MaxForce, t);
  r.MaxTorque = BlendPositive(a.MaxTorque, b.MaxTorque, t);
  const ModelParameters& pa = a.Model;
  const ModelParameters& pb = b.Model;
  ModelParameters& p = r.Model;
  p.Mass = BlendPositive(pa.Mass, pb.Mass, t);
  if (pa.Inertia.IsDiagonal() && pb.Inertia.IsDiagonal())
  {
    for (int i = 0; i < 3; ++i)
    {
      p.Inertia.m[i][i] = BlendPositive(pa.Inertia.m[i][i], pb.Inertia.m[i][i], t);
    }
  }
  else
  {
    // A convex combination of SPD tensors is SPD; log space would not keep that.
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        p.Inertia.m[i][j] = (1.0 - t) * pa.Inertia.m[i][j] + t * pb.Inertia.m[i][j];
      }
    }
  }
  for (const AxisParameter& q : AxisParameters)
  {
    p.*q.Member = BlendPositive(pa.*q.Member, pb.*q.Member, t);
  }
  return r;
}

//------------------------------------------------------------------------------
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
  for (int j = 0; j < 3; ++j)
  {
    Vec3 e;
    e[j] = 1.0;
    Vec3 column;
    Solve3(I, e, column);
    for (int i = 0; i < 3; ++i)
    {
      this->InertiaInverse.m[i][j] = column[i];
    }
  }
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
  static const char* const names[NumberOfFieldTargets] = { "ViscousFriction",
    "AngularViscousFriction", "Mass", "ThresholdForce", "ThresholdVelocity", "ThresholdTorque",
    "ThresholdAngularVelocity" };
  const int i = static_cast<int>(target);
  return i >= 0 && i < NumberOfFieldTargets ? names[i] : "unknown";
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

// The static-friction rule (Documentation/PHYSICS.md, "Regimes"), the one
// place it is written: an axis enters the static regime when both the speed
// and the driving force (torque) are below their thresholds, with a relaxed
// spring; it stays while the force is below its threshold, whatever the
// spring's own motion; it leaves, dropping the spring, once the force reaches
// the threshold.
namespace
{
void UpdateRegime(bool& isStatic, double& spring, bool inputBelowThreshold, bool speedBelowThreshold)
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
} // namespace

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
      double friction =
        this->Effective(FieldTarget::ViscousFriction, p.ViscousFriction[i]);
      if (this->BrakeFactor > 1.0)
      {
        friction = this->BrakeFactor * std::max(friction, mass);
      }
      this->TranslationAxes[i].Update(mass, friction, 0.0, h);
      r = this->TranslationAxes[i].Apply(0.0, v[i], f);
    }
    v[i] = r.Velocity;
    moved[i] = r.Displacement;
  }
  this->Position = this->Position + frame * moved;
  this->Velocity = frame * v;
}

void Model::StepRotation()
{
  const ModelParameters& p = this->Params;
  const double h = p.TimeStep;
  Vec3& w = this->AngularVelocity;
  bool held[3];
  Vec3 damping;
  Vec3 stiffness;
  for (int i = 0; i < 3; ++i)
  {
    if (IsRotationConstrained(p, i))
    {
      held[i] = true;
      this->RotationStatic[i] = false;
      this->SpringAngle[i] = 0.0;
      continue;
    }
    // The same static-friction rule as for translation, with torques.
    const double t = this->Torque[i];
    UpdateRegime(this->RotationStatic[i], this->SpringAngle[i], this->BelowTorqueThreshold(i),
      this->BelowAngularVelocityThreshold(i, w[i]));
    held[i] = this->RotationStatic[i] && p.AngularStaticStiffness[i] == 0.0;
    if (held[i])
    {
      continue;
    }
    if (this->RotationStatic[i])
    {
      damping[i] = p.AngularStaticDamping[i];
      stiffness[i] = p.AngularStaticStiffness[i];
    }
    else
    {
      double friction =
        this->Effective(FieldTarget::AngularViscousFriction, p.AngularViscousFriction[i]);
      if (this->BrakeFactor > 1.0)
      {
        friction = this->BrakeFactor * std::max(friction, p.Inertia.m[i][i]);
      }
      damping[i] = friction;
      stiffness[i] = 0.0;
    }
  }

  this->RemoveAngularVelocity(held);
  this->GyroscopicStep(held);

  Vec3 turned;
  if (this->InertiaIsDiagonal)
  {
    // Principal axes: the friction, spring and torque of each axis act on that
    // axis alone, I_ii·dw_i/dt = T_i - c_i·w_i - k_i·θ_i, solved exactly.
    for (int i = 0; i < 3; ++i)
    {
      if (held[i])
      {
        continue;
      }
      const double inertia = p.Inertia.m[i][i];
      AxisStep r;
      if (stiffness[i] > 0.0)
      {
        this->RotationAxes[i].Update(inertia, damping[i], stiffness[i], h);
        r = this->RotationAxes[i].Apply(this->SpringAngle[i], w[i], this->Torque[i]);
        this->SpringAngle[i] += r.Displacement;
      }
      else
      {
        this->RotationAxes[i].Update(inertia, damping[i], 0.0, h);
        r = this->RotationAxes[i].Apply(0.0, w[i], this->Torque[i]);
      }
      w[i] = r.Velocity;
      turned[i] = r.Displacement;
    }
  }
  else
  {
    this->CoupledAngularStep(held, damping, stiffness, turned);
  }
  this->UpdateOrientation(turned);
}

void Model::RemoveAngularVelocity(const bool axes[3])
{
  // Holding an axis is an impulsive constraint: a torque impulse J along the
  // held axes, I·(w' - w) = J, that makes w'_i = 0 on them. With a diagonal
  // tensor that is just w'_i = 0. With a full tensor the impulse also changes
  // the other axes: J = -((I⁻¹)_HH)⁻¹·w_H, w' = w + I⁻¹·J. This is the
  // projection of w in the inertia metric, so it never adds kinetic energy
  // (zeroing the components alone could).
  Vec3& w = this->AngularVelocity;
  if (!this->InertiaIsDiagonal && (axes[0] || axes[1] || axes[2]))
  {
    const Mat3& inverse = this->InertiaInverse;
    // (I⁻¹)_HH·J_H = -w_H, as a 3x3 system with identity rows off H.
    Mat3 system;
    Vec3 rhs;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        system.m[i][j] = axes[i] ? (axes[j] ? inverse.m[i][j] : 0.0) : (i == j ? 1.0 : 0.0);
      }
      rhs[i] = axes[i] ? -w[i] : 0.0;
    }
    Vec3 impulse;
    if (Solve3(system, rhs, impulse))
    {
      w = w + inverse * impulse;
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    if (axes[i])
    {
      w[i] = 0.0;
    }
  }
}

void Model::GyroscopicStep(const bool held[3])
{
  // The torque-free part of Euler's equation, I·dw/dt = -w × (I·w), restricted
  // to the free axes (a held axis keeps w_i = 0 through its constraint torque).
  // Implicit midpoint: w1 = w0 + h·f((w0 + w1)/2). It conserves every quadratic
  // invariant of the flow exactly, here the energy ½·wᵀIw and, with no held
  // axis, |I·w|², which an explicit update (or the first-order quaternion
  // integration of the paper) does not. Solved by Newton's method.
  if (this->InertiaIsIsotropic)
  {
    return; // w × (λw) = 0
  }
  const Vec3 w0 = this->AngularVelocity;
  if (Dot(w0, w0) == 0.0)
  {
    return;
  }
  const Mat3& I = this->Params.Inertia;
  const double h = this->Params.TimeStep;
  // I restricted to the free axes, identity on the held ones.
  Mat3 reduced = I;
  for (int i = 0; i < 3; ++i)
  {
    if (held[i])
    {
      for (int j = 0; j < 3; ++j)
      {
        reduced.m[i][j] = reduced.m[j][i] = 0.0;
      }
      reduced.m[i][i] = 1.0;
    }
  }
  // Start from the explicit step: it is within O(h²) of the solution, so
  // Newton converges in one or two iterations.
  Vec3 w1 = w0;
  {
    Vec3 g = -Cross(w0, I * w0);
    for (int i = 0; i < 3; ++i)
    {
      g[i] = held[i] ? 0.0 : g[i];
    }
    Vec3 dw;
    if (!(held[0] || held[1] || held[2]))
    {
      w1 = w0 + h * (this->InertiaInverse * g);
    }
    else if (Solve3(reduced, g, dw))
    {
      w1 = w0 + h * dw;
    }
  }
  bool converged = false;
  for (int iteration = 0; iteration < 30; ++iteration)
  {
    const Vec3 mid = 0.5 * (w0 + w1);
    const Vec3 Im = I * mid;
    Vec3 g = -Cross(mid, Im);
    // d(m × Im)/dm = [m]× I - [Im]×; the residual's Jacobian is
    // 1 - (h/2)·reduced⁻¹·Dg with Dg = -([m]× I - [Im]×), held rows zero.
    Mat3 dg;
    for (int j = 0; j < 3; ++j)
    {
      Vec3 e;
      e[j] = 1.0;
      const Vec3 column = -(Cross(e, Im) + Cross(mid, I * e));
      for (int i = 0; i < 3; ++i)
      {
        dg.m[i][j] = held[i] ? 0.0 : column[i];
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      if (held[i])
      {
        g[i] = 0.0;
      }
    }
    // residual R = reduced·(w1 - w0) - h·g, Jacobian J = reduced - (h/2)·Dg.
    Vec3 residual;
    const Vec3 dw = w1 - w0;
    const Vec3 rdw = reduced * dw;
    Mat3 jacobian;
    for (int i = 0; i < 3; ++i)
    {
      residual[i] = rdw[i] - h * g[i];
      for (int j = 0; j < 3; ++j)
      {
        jacobian.m[i][j] = reduced.m[i][j] - 0.5 * h * dg.m[i][j];
      }
    }
    Vec3 delta;
    if (!SolveCramer3(jacobian, -residual, delta))
    {
      break;
    }
    w1 = w1 + delta;
    if (!IsFinite(w1))
    {
      break;
    }
    // Newton converges quadratically: after a correction of relative size
    // 1e-8 the remaining error is about its square, below rounding.
    if (Norm(delta) <= 1e-8 * Norm(w1))
    {
      converged = true;
      break;
    }
  }
  if (converged)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (held[i])
      {
        w1[i] = 0.0;
      }
    }
    // Newton stops within an ulp or so of the midpoint solution; never let
    // that rounding add energy.
    const double e0 = Dot(w0, I * w0);
    const double e1 = Dot(w1, I * w1);
    if (e1 > e0 && e1 > 0.0)
    {
      w1 = std::sqrt(e0 / e1) * w1;
    }
    this->AngularVelocity = w1;
  }
  // Not converged (h·|w| far beyond any real use): the gyroscopic coupling is
  // skipped for this step, which keeps the energy and the state finite.
}

void Model::CoupledAngularStep(
  const bool held[3], const Vec3& damping, const Vec3& stiffness, Vec3& turned)
{
  // A full inertia tensor couples the axes: M·dw/dt = T - C·w - K·θ, dθ/dt = w
  // on the free axes, with C and K diagonal. With the constant torque folded in
  // as an extra state that stays 1, the step is the matrix exponential of the
  // augmented linear system z = (θ_f, w_f, 1) (see StepMatrix for stiff mounts).
  const ModelParameters& p = this->Params;
  int free[3] = { 0, 0, 0 };
  int n = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (!held[i])
    {
      free[n++] = i;
    }
  }
  if (n == 0)
  {
    return;
  }
  Mat3 m;
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      m.m[a][b] = (a < n && b < n) ? p.Inertia.m[free[a]][free[b]] : (a == b ? 1.0 : 0.0);
    }
  }
  // Columns of M⁻¹ (restricted to the free block).
  Mat3 minv;
  for (int j = 0; j < 3; ++j)
  {
    Vec3 e;
    e[j] = 1.0;
    Vec3 column;
    Solve3(m, e, column);
    for (int i = 0; i < 3; ++i)
    {
      minv.m[i][j] = column[i];
    }
  }
  const double h = p.TimeStep;
  SmallMatrix A;
  A.n = 2 * n + 1;
  for (int a = 0; a < n; ++a)
  {
    A.a[a][n + a] = h; // dθ/dt = w
    for (int b = 0; b < n; ++b)
    {
      const int j = free[b];
      A.a[n + a][b] = -h * minv.m[a][b] * stiffness[j];
      A.a[n + a][n + b] = -h * minv.m[a][b] * damping[j];
      A.a[n + a][2 * n] += h * minv.m[a][b] * this->Torque[j];
    }
  }
  const SmallMatrix E = StepMatrix(A);
  double z0[MaxExpSize] = {};
  for (int a = 0; a < n; ++a)
  {
    z0[a] = stiffness[free[a]] > 0.0 ? this->SpringAngle[free[a]] : 0.0;
    z0[n + a] = this->AngularVelocity[free[a]];
  }
  z0[2 * n] = 1.0;
  for (int a = 0; a < n; ++a)
  {
    double theta = 0.0;
    double omega = 0.0;
    for (int b = 0; b <= 2 * n; ++b)
    {
      theta += E.a[a][b] * z0[b];
      omega += E.a[n + a][b] * z0[b];
    }
    const int i = free[a];
    turned[i] = theta - z0[a];
    if (stiffness[i] > 0.0)
    {
      this->SpringAngle[i] = theta;
    }
    this->AngularVelocity[i] = omega;
  }
}

// Keep-horizon, in one place: the roll axis is held (IsRotationConstrained),
// and the orientation turns by turned (the body rotation vector of a step)
// without rolling relative to world up.
namespace
{
Quat TurnKeepingHorizon(const Quat& orientation, const Vec3& turned, const Vec3& up,
  bool& pitchStopped)
{
  // Yaw about world up (a world-frame rotation, applied on the
  // left), pitch about the camera's right axis (body frame, on the right), no
  // roll. Both turns keep the right vector perpendicular to world up, so a
  // level camera stays level up to rounding; the frame is rebuilt from the
  // view direction (right = forward × up) only when it is not level to 1e-14:
  // at the first step of a rolled camera, and now and then against rounding.
  // The pitch stays within ±89°: past the vertical the horizon would turn
  // upside down.
  Quat q = Normalized(ExpMap(turned.y * up) * orientation * ExpMap({ turned.x, 0.0, 0.0 }));
  Vec3 forward = Rotate(q, { 0, 0, -1 });
  constexpr double maxSine = 0.99984769515639124;    // sin 89°
  constexpr double maxCosine = 0.017452406437283513; // cos 89°
  const double sine = Dot(forward, up);
  const bool tooSteep = std::fabs(sine) > maxSine;
  if (!tooSteep && std::fabs(Dot(Rotate(q, { 1, 0, 0 }), up)) <= 1e-14)
  {
    return q;
  }
  Vec3 right = Cross(forward, up);
  if (Norm(right) < 1e-9)
  {
    const Vec3 oldRight = Rotate(orientation, { 1, 0, 0 });
    right = oldRight - Dot(oldRight, up) * up;
  }
  right = Normalized(right);
  if (tooSteep)
  {
    const Vec3 heading = Cross(up, right);
    const double s = sine > 0.0 ? maxSine : -maxSine;
    forward = maxCosine * heading + s * up;
    pitchStopped = true; // the pitch speed goes: the camera stops at the limit
  }
  forward = Normalized(forward);
  const Vec3 camUp = Normalized(Cross(right, forward));
  return FromMatrix(Mat3::FromColumns(right, camUp, -forward));
}
} // namespace

void Model::UpdateOrientation(const Vec3& turned)
{
  const ModelParameters& p = this->Params;
  if (!p.KeepHorizon)
  {
    // The exponential map of the body rotation vector, then renormalize: exact
    // for a rotation about a fixed axis, and |q| = 1 to rounding at any h
    // (a first-order q += ½·q·w·h update would grow |q| and need it anyway).
    this->Orientation = Normalized(this->Orientation * ExpMap(turned));
    return;
  }
  bool pitchStopped = false;
  this->Orientation = TurnKeepingHorizon(this->Orientation, turned, p.WorldUp, pitchStopped);
  if (pitchStopped)
  {
    const bool pitch[3] = { true, false, false };
    this->RemoveAngularVelocity(pitch);
  }
}

} // namespace physcam

namespace physcam
{
const AxisParameter* FindAxisParameter(const char* name)
{
  if (!name)
  {
    return nullptr;
  }
  for (const AxisParameter& q : AxisParameters)
  {
    if (std::string(q.Name) == name)
    {
      return &q;
    }
  }
  return nullptr;
}
} // namespace physcam
