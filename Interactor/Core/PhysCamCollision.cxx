// SPDX-License-Identifier: BSD-3-Clause
// The body against a distance field (PhysCamCollision.h).
#include "PhysCamCollision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace physcam
{

namespace
{
// A polynomial of degree <= 3 in the piece's parameter, c[0] + c[1]·σ + ...
struct Cubic
{
  double c[4] = { 0.0, 0.0, 0.0, 0.0 };
  double operator()(double s) const { return ((c[3] * s + c[2]) * s + c[1]) * s + c[0]; }
};

Cubic Linear(double a, double b)
{
  Cubic r;
  r.c[0] = a;
  r.c[1] = b;
  return r;
}

// The cell's trilinear form (corners v, in CornerValues' order) minus the
// threshold along a piece whose local coordinates are X = x0 + σ·dx, ...
// (the linear forms in local): with the form's monomials
// a + ax x + ay y + az z + axy xy + axz xz + ayz yz + axyz xyz, the cubic's
// coefficients are its value at σ = 0, its gradient along (dx, dy, dz), the
// mixed second partials at σ = 0 times the products of two of dx, dy, dz,
// and axyz dx dy dz.
Cubic AlongPiece(const double v[8], double threshold, const Cubic local[3])
{
  const double ax = v[1] - v[0];
  const double ay = v[2] - v[0];
  const double az = v[4] - v[0];
  const double axy = v[3] - v[1] - v[2] + v[0];
  const double axz = v[5] - v[1] - v[4] + v[0];
  const double ayz = v[6] - v[2] - v[4] + v[0];
  const double axyz = v[7] - v[3] - v[5] - v[6] + v[1] + v[2] + v[4] - v[0];
  const double x = local[0].c[0], dx = local[0].c[1];
  const double y = local[1].c[0], dy = local[1].c[1];
  const double z = local[2].c[0], dz = local[2].c[1];
  const double bxy = axy + axyz * z;
  const double bxz = axz + axyz * y;
  const double byz = ayz + axyz * x;
  Cubic g;
  g.c[0] = v[0] - threshold + ax * x + ay * y + az * z + (axy * y + axz * z) * x + byz * y * z;
  g.c[1] = (ax + axy * y + bxz * z) * dx + (ay + bxy * x + ayz * z) * dy +
    (az + axz * x + byz * y) * dz;
  g.c[2] = bxy * dx * dy + bxz * dx * dz + byz * dy * dz;
  g.c[3] = axyz * dx * dy * dz;
  return g;
}

// Roots of c1 + 2 c2 s + 3 c3 s² in (0, length), ascending: where the cubic
// turns. Between them (and the ends) it is monotone.
int TurningPoints(const Cubic& g, double length, double out[2])
{
  const double a = 3.0 * g.c[3];
  const double b = 2.0 * g.c[2];
  const double c = g.c[1];
  double roots[2];
  int n = 0;
  if (a == 0.0)
  {
    if (b != 0.0)
    {
      roots[n++] = -c / b;
    }
  }
  else
  {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0)
    {
      // The stable form: no cancellation between -b and the root.
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      if (q != 0.0)
      {
        roots[n++] = q / a;
        roots[n++] = c / q;
      }
      else
      {
        roots[n++] = 0.0;
      }
    }
  }
  int m = 0;
  for (int i = 0; i < n; ++i)
  {
    if (roots[i] > 0.0 && roots[i] < length)
    {
      out[m++] = roots[i];
    }
  }
  if (m == 2 && out[0] > out[1])
  {
    std::swap(out[0], out[1]);
  }
  return m;
}

// The first σ in [0, length] where g < 0, closed from below: returns the
// largest evaluated σ with g >= 0 before it, or -1 when g >= 0 on the piece.
// g(0) >= 0 on entry. A σ whose g is within tolerance above 0 is close
// enough: the contact is then that near the threshold.
double FirstCrossing(const Cubic& g, double length, double tolerance)
{
  // Already at the threshold and going down: the crossing is here.
  if (g(0.0) <= tolerance && g.c[1] < 0.0)
  {
    return 0.0;
  }
  double turns[2];
  const int n = TurningPoints(g, length, turns);
  double points[4];
  int count = 0;
  points[count++] = 0.0;
  for (int i = 0; i < n; ++i)
  {
    points[count++] = turns[i];
  }
  points[count++] = length;
  for (int k = 0; k + 1 < count; ++k)
  {
    const double gEnd = g(points[k + 1]);
    if (gEnd < 0.0)
    {
      // Monotone (decreasing) on [lo, hi], g(lo) >= 0 > g(hi): regula falsi
      // with the Illinois rule (the kept end's value halved when the same
      // end moves twice), bisection when a secant point falls outside.
      double lo = points[k];
      double hi = points[k + 1];
      double gLo = g(lo);
      double gHi = gEnd;
      int side = 0;
      for (int it = 0; it < 100 && gLo > tolerance; ++it)
      {
        double mid = lo + gLo * (hi - lo) / (gLo - gHi);
        if (!(mid > lo && mid < hi))
        {
          mid = 0.5 * (lo + hi);
          if (!(mid > lo && mid < hi))
          {
            break;
          }
        }
        const double gMid = g(mid);
        if (gMid >= 0.0)
        {
          lo = mid;
          gLo = gMid;
          if (side == 1)
          {
            gHi *= 0.5;
          }
          side = 1;
        }
        else
        {
          hi = mid;
          gHi = gMid;
          if (side == -1)
          {
            gLo *= 0.5;
          }
          side = -1;
        }
      }
      return lo;
    }
  }
  return -1.0;
}

// The next parameter after s where coordinate u0 + s·du crosses an integer
// of [0, n - 1] (or +inf): the grid's cell faces, where the trilinear form
// changes its cubic.
double NextFace(double u0, double du, double s, int n)
{
  if (du == 0.0 || n < 2)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double u = u0 + s * du;
  const double last = static_cast<double>(n - 1);
  double k;
  if (du > 0.0)
  {
    if (u >= last)
    {
      return std::numeric_limits<double>::infinity();
    }
    k = u < 0.0 ? 0.0 : std::floor(u) + 1.0;
  }
  else
  {
    if (u <= 0.0)
    {
      return std::numeric_limits<double>::infinity();
    }
    k = u > last ? last : std::ceil(u) - 1.0;
  }
  double t = (k - u0) / du;
  if (!(t > s))
  {
    // Rounding put u on the face itself: the one after it.
    k += du > 0.0 ? 1.0 : -1.0;
    if (k < 0.0 || k > last)
    {
      return std::numeric_limits<double>::infinity();
    }
    t = (k - u0) / du;
  }
  return t > s ? t : std::numeric_limits<double>::infinity();
}

// The exact walk of a move along one index axis a, the other two coordinates
// constant and inside the grid (a foot dropped to the floor, a slide along a
// wall of the grid's axes): in each cell the trilinear form is then linear
// along the move, between its bilinear values on the cell's two faces, so a
// piece is free when its end is, and its crossing is that line's. The answer
// from s on, or -1 with s where the move leaves the grid along a (the walk
// of every piece goes on from there).
double AlongAnAxis(const ScalarField& f, const Vec3& u0, const Vec3& du, int a, double tolerance,
  double threshold, double& s)
{
  std::int64_t base[3];
  double t[3] = { 0.0, 0.0, 0.0 };
  for (int b = 0; b < 3; ++b)
  {
    const int n = f.Dimensions[b];
    if (n < 2)
    {
      return -1.0;
    }
    if (b != a)
    {
      if (!(u0[b] >= 0.0 && u0[b] <= n - 1))
      {
        return -1.0;
      }
      base[b] = std::min<std::int64_t>(static_cast<std::int64_t>(u0[b]), n - 2);
      t[b] = u0[b] - static_cast<double>(base[b]);
    }
  }
  const int n = f.Dimensions[a];
  const double u = u0[a] + s * du[a];
  if (!(u >= 0.0 && u <= n - 1))
  {
    return -1.0;
  }
  const bool up = du[a] > 0.0;
  std::int64_t k = up ? static_cast<std::int64_t>(std::floor(u))
                      : static_cast<std::int64_t>(std::ceil(u)) - 1;
  k = std::min<std::int64_t>(std::max<std::int64_t>(k, 0), n - 2);
  // The corners of a cell whose index along a is 0 (the lower face) or 1.
  const int bit = 1 << a;
  const int b1 = 1 << (a == 0 ? 1 : 0);
  const int c1 = 1 << (a == 2 ? 1 : 2);
  const double tb = t[a == 0 ? 1 : 0];
  const double tc = t[a == 2 ? 1 : 2];
  const auto face = [&](const double v[8], int side)
  {
    const double low = v[side] + tb * (v[side + b1] - v[side]);
    const double high = v[side + c1] + tb * (v[side + b1 + c1] - v[side + c1]);
    return low + tc * (high - low);
  };
  for (; k >= 0 && k <= n - 2; k += up ? 1 : -1)
  {
    const double knot = static_cast<double>(up ? k + 1 : k);
    const double end = std::min(1.0, (knot - u0[a]) / du[a]);
    const double length = end - s;
    if (length > 0.0)
    {
      base[a] = k;
      double v[8];
      f.CornerValues(base, v);
      const double lower = face(v, 0);
      const double upper = face(v, bit);
      const double tau = std::min(1.0, std::max(0.0, u0[a] + s * du[a] - static_cast<double>(k)));
      const Cubic g = Linear(lower + tau * (upper - lower) - threshold, du[a] * (upper - lower));
      if (!(g(0.0) >= 0.0))
      {
        return s;
      }
      if (g(length) < 0.0)
      {
        const double hit = FirstCrossing(g, length, tolerance);
        return hit >= 0.0 ? std::min(1.0, s + hit) : s;
      }
      s = end;
      if (s >= 1.0)
      {
        return 1.0;
      }
    }
  }
  return -1.0;
}

// The exact walk of the cells a move crosses from s on, each piece's cubic
// (AlongPiece) in turn.
double WalkPieces(const ScalarField& f, const Vec3& u0, const Vec3& du, double s, double threshold,
  double tolerance)
{
  // A segment crosses at most n - 1 faces along each axis inside the grid;
  // outside it the clamped coordinate is constant. The bound only guards
  // against rounding.
  const long long maxPieces =
    static_cast<long long>(f.Dimensions[0]) + f.Dimensions[1] + f.Dimensions[2] + 16;
  for (long long piece = 0; piece < maxPieces && s < 1.0; ++piece)
  {
    double next = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      next = std::min(next, NextFace(u0[a], du[a], s, f.Dimensions[a]));
    }
    if (piece + 1 == maxPieces)
    {
      next = 1.0;
    }
    const double length = next - s;
    const double mid = s + 0.5 * length;
    // The piece's cell and each coordinate's local value as a linear function
    // of σ = parameter - s (constant where the coordinate is clamped).
    Cubic local[3];
    std::int64_t base[3];
    bool outside = false;
    for (int a = 0; a < 3; ++a)
    {
      const int n = f.Dimensions[a];
      const double um = u0[a] + mid * du[a];
      if (!(um >= -1e-9 && um <= n - 1 + 1e-9))
      {
        outside = true;
      }
      if (n < 2)
      {
        base[a] = 0;
        local[a] = Linear(0.0, 0.0);
        continue;
      }
      const double last = static_cast<double>(n - 1);
      if (um <= 0.0)
      {
        base[a] = 0;
        local[a] = Linear(0.0, 0.0);
      }
      else if (um >= last)
      {
        base[a] = n - 2;
        local[a] = Linear(1.0, 0.0);
      }
      else
      {
        base[a] = std::min<std::int64_t>(static_cast<std::int64_t>(um), n - 2);
        local[a] = Linear(u0[a] + s * du[a] - static_cast<double>(base[a]), du[a]);
      }
    }
    if (outside && f.Outside == ScalarField::OutsidePolicy::Default)
    {
      if (!(f.OutsideValue >= threshold))
      {
        return s;
      }
      s = next;
      continue;
    }
    double v[8];
    f.CornerValues(base, v);
    const Cubic g = AlongPiece(v, threshold, local);
    // Free when even the most the cubic can fall over the piece leaves it
    // at or above 0: no turning points or roots to look for (a slide along
    // a flat wall, the most common piece in contact).
    const double fall = std::max(0.0, -g.c[1]) * length +
      (std::fabs(g.c[2]) + std::fabs(g.c[3]) * length) * length * length;
    if (g.c[0] - fall >= 0.0)
    {
      s = next;
      continue;
    }
    if (!(g(0.0) >= 0.0))
    {
      return s;
    }
    const double hit = FirstCrossing(g, length, tolerance);
    if (hit >= 0.0)
    {
      return std::min(1.0, s + hit);
    }
    s = next;
  }
  return 1.0;
}

// The exact walk from s on: along one index axis (axis >= 0) by the cells'
// lines while it stays inside the grid, and by the pieces' cubics from where
// it leaves it, or from s for any other move.
double Walk(const ScalarField& f, const Vec3& u0, const Vec3& du, int axis, double s,
  double threshold, double tolerance)
{
  if (axis >= 0)
  {
    const double along = AlongAnAxis(f, u0, du, axis, tolerance, threshold, s);
    if (along >= 0.0)
    {
      return along;
    }
  }
  return WalkPieces(f, u0, du, s, threshold, tolerance);
}

// The index axis along which alone a move's index coordinates change, or -1.
int OnlyAxis(const Vec3& du)
{
  int moving = -1;
  for (int a = 0; a < 3; ++a)
  {
    if (du[a] != 0.0)
    {
      if (moving >= 0)
      {
        return -1;
      }
      moving = a;
    }
  }
  return moving;
}
} // namespace

//------------------------------------------------------------------------------
double FreeFraction(
  const ScalarField& f, const Vec3& start, const Vec3& displacement, double threshold)
{
  // The contact's tolerance: 1e-3 of the margin a body keeps (MoveBody).
  const double tolerance = 1e-12 * std::max(std::fabs(threshold), 1e-300);
  const Mat3& W = f.GetWorldToIndex();
  const Vec3 u0 = W * (start - f.Origin);
  const Vec3 du = W * displacement;
  const bool finite = IsFinite(u0) && IsFinite(du);
  const int axis = finite ? OnlyAxis(du) : -1;
  // A move of at most a cell along each index axis (a slide along a wall, at
  // each step): its walk reads the cell the start is in and tells from it
  // whether the start is below the threshold, so neither a sample of the
  // start nor a jump comes first.
  if (finite && std::fabs(du.x) <= 1.0 && std::fabs(du.y) <= 1.0 && std::fabs(du.z) <= 1.0)
  {
    return Walk(f, u0, du, axis, 0.0, threshold, tolerance);
  }
  const double here = f.Sample(start);
  if (!(here >= threshold))
  {
    return 0.0;
  }
  // Far enough: the field drops by at most B·|D| along the move (B =
  // GetSteepest(), PhysCamField.h), so a start that much above the threshold
  // meets nothing. Nearer, the part of the move shorter than (value -
  // threshold)/B is free too: a few such safe advances (sphere tracing)
  // bring a long cast, as the foot's down to the floor, close to where it
  // meets something; the cells are walked exactly from there.
  const double length = Norm(displacement);
  const double steepest = f.GetSteepest();
  double advanced = 0.0;
  double gap = here - threshold;
  for (int jump = 0; jump < 8 && std::isfinite(steepest) && steepest > 0.0; ++jump)
  {
    const double free = gap / steepest; // world length
    if (advanced * length + free >= length)
    {
      return 1.0;
    }
    if (free < 0.05 * length)
    {
      break; // near a surface: the exact walk is cheaper than more jumps
    }
    advanced += free / length;
    gap = f.Sample(start + advanced * displacement) - threshold;
    if (!(gap >= 0.0))
    {
      // Rounding of the bound's own sample: walk from the last safe place.
      advanced -= free / length;
      break;
    }
  }
  if (!finite)
  {
    return 0.0;
  }
  // The exact walk goes on from the last safe advance.
  return Walk(f, u0, du, axis, advanced, threshold, tolerance);
}

//------------------------------------------------------------------------------
std::vector<Vec3> CapsuleOffsets(double r, double eyeHeight, double stepHeight, const Vec3& up)
{
  std::vector<Vec3> offsets{ Vec3{} };
  const double length = eyeHeight - stepHeight - r;
  if (!(r > 0.0) || !(length > 0.0) || !std::isfinite(length))
  {
    return offsets;
  }
  const int intervals =
    std::min(MaxBodySpheres - 1, std::max(1, static_cast<int>(std::ceil(length / (0.5 * r)))));
  for (int i = 1; i <= intervals; ++i)
  {
    offsets.push_back(-(length * i / intervals) * up);
  }
  return offsets;
}

double BodyClearance(const ScalarField& field, const Body& body, const Vec3& eye)
{
  double clearance = std::numeric_limits<double>::infinity();
  for (const Vec3& o : body.Offsets)
  {
    clearance = std::min(clearance, field.Sample(eye + o) - body.Radius);
  }
  return clearance;
}

namespace
{
// Removes from w its component into the surfaces seen this step (w·n < 0),
// keeping it on the intersection of their tangent planes: one normal, the
// plane; two, their common line; three, nothing.
Vec3 Tangential(const Vec3& w, const Vec3* normals, int count)
{
  Vec3 r = w;
  const Vec3& last = normals[count - 1];
  if (Dot(r, last) < 0.0)
  {
    r = r - Dot(r, last) * last;
  }
  for (int i = 0; i + 1 < count; ++i)
  {
    if (Dot(r, normals[i]) < -1e-12 * Norm(r))
    {
      if (count >= 3)
      {
        return {};
      }
      const Vec3 line = Cross(normals[i], last);
      const double n2 = Dot(line, line);
      if (n2 < 1e-24)
      {
        return {};
      }
      return (Dot(w, line) / n2) * line;
    }
  }
  return r;
}

// The contacts of one step: the surfaces met (at most three normals), and
// what each does to the velocity and to the rest of the move.
struct Contacts
{
  Vec3 Normals[3];
  int Count = 0;

  // A contact with the surface of normal n: false when it is a fourth
  // surface, a corner that holds the body (the rest and the velocity go).
  bool Meet(const Vec3& n, double mu, Vec3& velocity, Vec3& rest)
  {
    bool known = false;
    for (int i = 0; i < this->Count; ++i)
    {
      if (Dot(this->Normals[i], n) > 1.0 - 1e-9)
      {
        // The same surface again: its normal goes last, the one projected first.
        std::swap(this->Normals[i], this->Normals[this->Count - 1]);
        known = true;
        break;
      }
    }
    if (!known)
    {
      if (this->Count == 3)
      {
        rest = {};
        velocity = {};
        return false;
      }
      this->Normals[this->Count++] = n;
    }
    // The velocity: its normal part into the surface goes; the tangential part
    // loses at most mu times the normal speed removed (and never reverses).
    const double vn = Dot(velocity, n);
    const Vec3 tangential = Tangential(velocity, this->Normals, this->Count);
    double keep = 1.0;
    if (vn < 0.0 && mu > 0.0)
    {
      const double vt = Norm(tangential);
      keep = vt > 0.0 ? std::max(0.0, 1.0 - mu * (-vn) / vt) : 0.0;
    }
    velocity = keep * tangential;
    // The rest of the move slides the same way.
    rest = keep * Tangential(rest, this->Normals, this->Count);
    return true;
  }
};
// The sphere of a body at rest on a surface that the move brings first to its
// threshold, to first order (its gap over its speed into the surface, from
// the gradients at the start), when it gets there within 1e-6 r of the move;
// -1 otherwise. fraction: the part of the move to that contact, short of the
// threshold by a cast's tolerance, as a cast stops, so that a sphere as far
// from the surface is not left below its own threshold by the rounding of
// the move. Over so short a move the field departs from its first order by
// far less than that tolerance, so no sphere comes below its threshold: each
// one's first-order gap stays >= 0, the fraction being the smallest.
int RestingContact(const double* values, const double* thresholds, const Vec3* gradients,
  int count, const Vec3& move, double r, double& fraction)
{
  double first = std::numeric_limits<double>::infinity();
  double firstInto = 0.0;
  int which = -1;
  for (int i = 0; i < count; ++i)
  {
    const double gap = values[i] - thresholds[i];
    const double into = -Dot(move, gradients[i]);
    if (into > 0.0 && gap < first * into)
    {
      first = gap / into;
      firstInto = into;
      which = i;
    }
  }
  if (which < 0 || !(first * Norm(move) <= 1e-6 * r))
  {
    return -1;
  }
  const double tolerance = 1e-12 * std::max(std::fabs(thresholds[which]), 1e-300);
  fraction = std::max(0.0, (values[which] - thresholds[which] - tolerance) / firstInto);
  return which;
}
} // namespace

BodyMove MoveBody(const ScalarField& field, const Body& body, double mu, const Vec3& eye,
  const Vec3& displacement, const Vec3& velocity)
{
  BodyMove out;
  out.Velocity = velocity;
  const double r = body.Radius;
  const double margin = 1e-9 * r;
  Vec3 p = eye;
  const int count = std::min<int>(static_cast<int>(body.Offsets.size()), MaxBodySpheres);

  // Each sphere's distance and gradient at the start. The sphere deepest
  // inside its radius, by no more than 1e-6 r, goes back onto it first: this
  // undoes the rounding of earlier contacts.
  double values[MaxBodySpheres];
  Vec3 gradients[MaxBodySpheres];
  {
    double worst = 0.0;
    Vec3 normal;
    for (int i = 0; i < count; ++i)
    {
      values[i] = field.SampleWithGradient(p + body.Offsets[i], gradients[i]);
      const double d = values[i] - r;
      if (d < worst && d > -1e-6 * r && Norm(gradients[i]) > 0.0)
      {
        worst = d;
        normal = Normalized(gradients[i]);
      }
    }
    if (worst < 0.0)
    {
      p = p + (-worst) * normal;
      for (int i = 0; i < count; ++i)
      {
        values[i] = field.Sample(p + body.Offsets[i]);
      }
    }
  }

  // The thresholds: a sphere that starts inside its radius may not go deeper.
  double thresholds[MaxBodySpheres];
  for (int i = 0; i < count; ++i)
  {
    thresholds[i] = std::min(r, values[i]) - margin;
  }

  Vec3 rest = displacement;
  Contacts contacts;
  int contact = 0;
  // The sphere that touched, at p, with the surface's normal n: it goes on
  // from where it stopped, its threshold following its value there (a
  // margin lower), so that sliding along the surface is not stopped by the
  // rounding of the contact itself; the contact turns the velocity and the
  // rest of the move (false: a corner that holds the body).
  const auto touched = [&](int which, const Vec3& n)
  {
    out.Hit = true;
    out.Normal = n;
    thresholds[which] = std::min(thresholds[which], field.Sample(p + body.Offsets[which]) - margin);
    return contacts.Meet(n, mu, out.Velocity, rest);
  };
  // A body resting on a surface and pushed into it (a slide along a wall, at
  // every step of it) meets it at once: without casting every sphere to find
  // that, the body moves the fraction of the move that RestingContact finds,
  // and the rest slides.
  {
    double fraction = 0.0;
    const int which = RestingContact(values, thresholds, gradients, count, rest, r, fraction);
    if (which >= 0)
    {
      p = p + fraction * rest;
      rest = (1.0 - fraction) * rest;
      ++contact;
      touched(which, Normalized(gradients[which]));
    }
  }

  for (; contact < 4 && Dot(rest, rest) > 0.0; ++contact)
  {
    // Each sphere is cast first only as far as the first contact found so
    // far: a later sphere can only take its place by meeting a surface
    // before it, and only then is it cast the whole way, for its fraction.
    double best = 1.0;
    int which = -1;
    for (int i = 0; i < count && best > 0.0; ++i)
    {
      const Vec3 start = p + body.Offsets[i];
      if (best < 1.0 && !(FreeFraction(field, start, best * rest, thresholds[i]) < 1.0))
      {
        continue;
      }
      double s = FreeFraction(field, start, rest, thresholds[i]);
      if (s == 0.0)
      {
        // A sphere that the move so far brought onto its surface with
        // another (a capsule flat against a wall): on its threshold to the
        // rounding of that move, it goes on from where it is, as the sphere
        // that touched does, and stops only where it would go deeper.
        const double here = field.Sample(start);
        if (std::fabs(here - thresholds[i]) <= margin)
        {
          thresholds[i] = std::min(thresholds[i], here - margin);
          s = FreeFraction(field, start, rest, thresholds[i]);
        }
      }
      if (s < best)
      {
        best = s;
        which = i;
      }
    }
    p = p + best * rest;
    if (which < 0)
    {
      rest = {};
      break;
    }
    Vec3 g;
    field.SampleWithGradient(p + body.Offsets[which], g);
    const Vec3 n = Norm(g) > 0.0 ? Normalized(g) : -Normalized(rest);
    rest = (1.0 - best) * rest;
    if (!touched(which, n))
    {
      break;
    }
  }
  out.Displacement = p - eye;
  out.End = p;
  out.Lowest = *std::min_element(thresholds, thresholds + count);
  return out;
}

} // namespace physcam
