// SPDX-License-Identifier: BSD-3-Clause
// The model's rotation: the regimes about each axis, the gyroscopic and the
// coupled steps (with the matrix exponential), the orientation update and
// keep-horizon. Members of physcam::Model (PhysCamModel.h).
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
      damping[i] = this->Braked(
        this->Effective(FieldTarget::AngularViscousFriction, p.AngularViscousFriction[i]),
        p.Inertia.m[i][i]);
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
  const Mat3 minv = InverseByColumns(m);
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
void Model::TurnKeepingHorizon(const Vec3& turned)
{
  const Vec3& up = this->Params.WorldUp;
  // Yaw about world up (a world-frame rotation, applied on the
  // left), pitch about the camera's right axis (body frame, on the right), no
  // roll. Both turns keep the right vector perpendicular to world up, so a
  // level camera stays level up to rounding; the frame is rebuilt from the
  // view direction (right = forward × up) only when it is not level to 1e-14:
  // at the first step of a rolled camera, and now and then against rounding.
  // The pitch stays within ±89°: past the vertical the horizon would turn
  // upside down.
  Quat q = Normalized(ExpMap(turned.y * up) * this->Orientation * ExpMap({ turned.x, 0.0, 0.0 }));
  Vec3 forward = Rotate(q, { 0, 0, -1 });
  constexpr double maxSine = 0.99984769515639124;    // sin 89°
  constexpr double maxCosine = 0.017452406437283513; // cos 89°
  const double sine = Dot(forward, up);
  const bool tooSteep = std::fabs(sine) > maxSine;
  if (!tooSteep && std::fabs(Dot(Rotate(q, { 1, 0, 0 }), up)) <= 1e-14)
  {
    this->Orientation = q;
    return;
  }
  Vec3 right = Cross(forward, up);
  if (Norm(right) < 1e-9)
  {
    const Vec3 oldRight = Rotate(this->Orientation, { 1, 0, 0 });
    right = oldRight - Dot(oldRight, up) * up;
  }
  right = Normalized(right);
  if (tooSteep)
  {
    const Vec3 heading = Cross(up, right);
    const double s = sine > 0.0 ? maxSine : -maxSine;
    forward = maxCosine * heading + s * up;
    const bool pitch[3] = { true, false, false };
    this->RemoveAngularVelocity(pitch); // the pitch speed goes: the camera stops at the limit
  }
  forward = Normalized(forward);
  const Vec3 camUp = Normalized(Cross(right, forward));
  this->Orientation = FromMatrix(Mat3::FromColumns(right, camUp, -forward));
}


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
  this->TurnKeepingHorizon(turned);
}

} // namespace physcam
