// SPDX-License-Identifier: BSD-3-Clause
// The body against a distance field (PhysCamCollision.h).
#include "PhysCamCollision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <type_traits>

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

// Where a cast's walk ended, in the cell it ended in: what
// SampleWithGradient gives there, when Known.
struct EndSample
{
  bool Known = false;
  double Value = 0.0;
  Vec3 Gradient;
};

// The end of a walk in the cell of corners v at fractions t, kept as
// SampleWithGradient would give it. Left unknown within 1e-9 of a cell's
// face, where rounding may put the same place in the next cell (whose
// gradient differs) or outside the grid (no slope there).
void KeepEnd(const ScalarField& f, const double v[8], const double t[3], EndSample* end)
{
  if (!end)
  {
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(t[a] > 1e-9 && t[a] < 1.0 - 1e-9))
    {
      return;
    }
  }
  const bool inside[3] = { true, true, true };
  end->Value = f.CellValueAndGradient(v, t, inside, end->Gradient);
  end->Known = true;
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
  double threshold, double& s, EndSample* atEnd)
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
        t[a] = u0[a] + du[a] - static_cast<double>(k);
        KeepEnd(f, v, t, atEnd);
        return 1.0;
      }
    }
  }
  return -1.0;
}

// The exact walk of the cells a move crosses from s on, each piece's cubic
// (AlongPiece) in turn.
double WalkPieces(const ScalarField& f, const Vec3& u0, const Vec3& du, double s, double threshold,
  double tolerance, EndSample* atEnd)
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
    if (!(g.c[0] - fall >= 0.0))
    {
      if (!(g(0.0) >= 0.0))
      {
        return s;
      }
      const double hit = FirstCrossing(g, length, tolerance);
      if (hit >= 0.0)
      {
        return std::min(1.0, s + hit);
      }
    }
    if (next >= 1.0)
    {
      const double t[3] = { local[0](length), local[1](length), local[2](length) };
      KeepEnd(f, v, t, atEnd);
    }
    s = next;
  }
  return 1.0;
}

// The exact walk from s on: along one index axis (axis >= 0) by the cells'
// lines while it stays inside the grid, and by the pieces' cubics from where
// it leaves it, or from s for any other move.
double Walk(const ScalarField& f, const Vec3& u0, const Vec3& du, int axis, double s,
  double threshold, double tolerance, EndSample* atEnd)
{
  if (axis >= 0)
  {
    const double along = AlongAnAxis(f, u0, du, axis, tolerance, threshold, s, atEnd);
    if (along >= 0.0)
    {
      return along;
    }
  }
  return WalkPieces(f, u0, du, s, threshold, tolerance, atEnd);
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

// FreeFraction, and where the walk of a move it found free ended (atEnd,
// when not null: Known when the walk's last cell holds the end).
double Cast(const ScalarField& f, const Vec3& start, const Vec3& displacement, double threshold,
  EndSample* atEnd)
{
  if (atEnd)
  {
    atEnd->Known = false;
  }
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
    return Walk(f, u0, du, axis, 0.0, threshold, tolerance, atEnd);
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
  return Walk(f, u0, du, axis, advanced, threshold, tolerance, atEnd);
}
} // namespace

//------------------------------------------------------------------------------
double FreeFraction(
  const ScalarField& f, const Vec3& start, const Vec3& displacement, double threshold)
{
  return Cast(f, start, displacement, threshold, nullptr);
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
// The contacts' scale, in fractions of the body's radius r. A margin: how far
// below r a sphere's threshold is held, so that the rounding of a contact does
// not stop the slide that follows it. Within ReachOfRadius: a sphere inside
// its radius by no more than that is one a contact left there, put back onto
// its radius at the start of a step (deeper, in a fold of the walls, it goes
// no deeper; deeper still, a body put into a wall, it only moves out), and a
// resting body meets the surface it is pushed into when its first sphere gets
// to its threshold within that much of the move.
constexpr double MarginOfRadius = 1e-9;
constexpr double ReachOfRadius = 1e-6;

// Room for one T for each sphere of a body, of which only the first count
// are made (value-initialized): a body has a few of the MaxBodySpheres it may
// have, and a step does not clear the room of all of them.
template <typename T>
class PerSphere
{
public:
  explicit PerSphere(int count)
  {
    static_assert(std::is_trivially_destructible<T>::value, "nothing to destroy");
    for (int i = 0; i < count; ++i)
    {
      ::new (static_cast<void*>(this->Storage + i * sizeof(T))) T();
    }
  }
  PerSphere(const PerSphere&) = delete;
  PerSphere& operator=(const PerSphere&) = delete;
  T* Data() { return std::launder(reinterpret_cast<T*>(this->Storage)); }

private:
  alignas(T) unsigned char Storage[sizeof(T) * MaxBodySpheres];
};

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
  // again: the surface of the last contact, met further along its curve.
  bool Meet(const Vec3& n, double mu, Vec3& velocity, Vec3& rest, bool again)
  {
    bool known = false;
    if (again && this->Count > 0)
    {
      // The last surface met again further along its curve: its normal
      // there takes the place of the one before.
      this->Normals[this->Count - 1] = n;
      known = true;
    }
    for (int i = 0; i < this->Count && !known; ++i)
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
  if (which < 0 || !(first * Norm(move) <= ReachOfRadius * r))
  {
    return -1;
  }
  const double tolerance = 1e-12 * std::max(std::fabs(thresholds[which]), 1e-300);
  fraction = std::max(0.0, (values[which] - thresholds[which] - tolerance) / firstInto);
  return which;
}

// Each sphere's distance and gradient at the start (those the last move left
// in samples, else sampled). The sphere deepest inside its radius, by more
// than one and a half margins and no more than 1e-6 r, goes back onto it
// first, and p with it: this undoes the rounding of earlier contacts. One
// that a contact left on its threshold (a margin inside, to a cast's
// tolerance) stays there: its threshold holds it, and it needs no move, nor
// every sphere sampled again after it, at every step of a slide. True when
// the body was put back.
bool StartSamples(const ScalarField& field, const Body& body, int count, const BodySamples* samples,
  Vec3& p, double* values, Vec3* gradients)
{
  const double r = body.Radius;
  const double margin = MarginOfRadius * r;
  double worst = -1.5 * margin;
  Vec3 normal;
  const bool known = samples && samples->Count == count;
  for (int i = 0; i < count; ++i)
  {
    // A kept sample that is not finite did not come from a move (a field's
    // values are): it is sampled again.
    if (known && samples->Known[i] && std::isfinite(samples->Values[i]) &&
      std::isfinite(Dot(samples->Gradients[i], samples->Gradients[i])))
    {
      values[i] = samples->Values[i];
      gradients[i] = samples->Gradients[i];
    }
    else
    {
      values[i] = field.SampleWithGradient(p + body.Offsets[i], gradients[i]);
    }
    const double d = values[i] - r;
    if (d < worst && d > -ReachOfRadius * r && Norm(gradients[i]) > 0.0)
    {
      worst = d;
      normal = Normalized(gradients[i]);
    }
  }
  if (!(worst < -1.5 * margin))
  {
    return false;
  }
  // Kept only when it brings the deepest of the spheres nearer their radius:
  // in a fold of the wall, where the field changes slower than the distance,
  // the gradient of the cell a sphere is in may lead deeper.
  const Vec3 at = p + (-worst) * normal;
  double moved[MaxBodySpheres];
  double deepest = std::numeric_limits<double>::infinity();
  double before = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i)
  {
    moved[i] = field.Sample(at + body.Offsets[i]);
    deepest = std::min(deepest, moved[i]);
    before = std::min(before, values[i]);
  }
  if (!(deepest > before))
  {
    return false;
  }
  p = at;
  std::copy(moved, moved + count, values);
  return true;
}

// One round of casts of every sphere from p along rest: the sphere that
// meets a surface first (-1: none), and best, the fraction of rest free
// before it. ends: where each whole cast ended.
int CastRound(const ScalarField& field, const Body& body, int count, const Vec3& p,
  const Vec3& rest, double* thresholds, const double* floors, EndSample* ends, double& best)
{
  const double margin = MarginOfRadius * body.Radius;
  // Each sphere is cast first only as far as the first contact found so
  // far: a later sphere can only take its place by meeting a surface
  // before it, and only then is it cast the whole way, for its fraction.
  best = 1.0;
  int which = -1;
  for (int i = 0; i < count && best > 0.0; ++i)
  {
    const Vec3 start = p + body.Offsets[i];
    if (best < 1.0 && !(FreeFraction(field, start, best * rest, thresholds[i]) < 1.0))
    {
      continue;
    }
    double s = Cast(field, start, rest, thresholds[i], &ends[i]);
    if (s == 0.0)
    {
      // A sphere that the move so far brought onto its surface with
      // another (a capsule flat against a wall): on its threshold to the
      // rounding of that move, it goes on from where it is, as the sphere
      // that touched does, and stops only where it would go deeper.
      const double here = field.Sample(start);
      const double lower = std::max(floors[i], std::min(thresholds[i], here - margin));
      if (std::fabs(here - thresholds[i]) <= margin && lower < thresholds[i])
      {
        thresholds[i] = lower;
        s = Cast(field, start, rest, thresholds[i], &ends[i]);
      }
    }
    if (s < best)
    {
      best = s;
      which = i;
    }
  }
  return which;
}

// The curvature into the slide of a surface met again: the slide left the
// contact of normal from along the unit direction dir and met the surface,
// travelled later, with normal to. A surface that curves into the slide
// (the wall of a round room seen from inside) turns its normal against the
// slide, to = from - κ·travelled·dir to first order: κ > 0. The sampled
// surface also turns at a kink, where the trilinear field's gradient jumps
// at a cell's face: the same surface, its κ the kink's angle over the
// distance. 0 for anything else: a surface turning the other way, or a
// corner (normals more than 25° apart), which the contacts take as two
// surfaces.
double CurvatureIntoTheSlide(const Vec3& from, const Vec3& to, const Vec3& dir, double travelled)
{
  if (!(travelled > 0.0) || !(Dot(from, to) > 0.9))
  {
    return 0.0;
  }
  const double kappa = -Dot(to - from, dir) / travelled;
  return kappa > 0.0 && std::isfinite(kappa) ? kappa : 0.0;
}

// The rest of a slide along a surface that curves into it with curvature
// kappa, bent from its tangent at the contact (normal n) onto the chord of
// that curve: on a circle of that curvature the chord ends as far from the
// surface as it starts, and stays farther from it between, so that the slide
// goes the whole of its length where the tangent would meet the surface
// again after √(2·margin/κ). dir: the slide's direction before the contact,
// along which kappa was measured.
Vec3 AlongTheCurve(const Vec3& rest, const Vec3& n, const Vec3& dir, double kappa)
{
  const double length = Norm(rest);
  if (!(length > 0.0))
  {
    return rest;
  }
  const Vec3 w = (1.0 / length) * rest;
  const double along = Dot(w, dir);
  const double phi = 0.5 * kappa * along * along * length;
  return length * (std::cos(phi) * w + std::sin(phi) * n);
}
} // namespace

BodyMove MoveBody(const ScalarField& field, const Body& body, double mu, const Vec3& eye,
  const Vec3& displacement, const Vec3& velocity, BodySamples* samples)
{
  BodyMove out;
  out.Velocity = velocity;
  const double r = body.Radius;
  const double margin = MarginOfRadius * r;
  Vec3 p = eye;
  const int count = std::min<int>(static_cast<int>(body.Offsets.size()), MaxBodySpheres);
  double values[MaxBodySpheres];
  PerSphere<Vec3> gradientsRoom(count);
  Vec3* const gradients = gradientsRoom.Data();
  const bool pushed = StartSamples(field, body, count, samples, p, values, gradients);

  // The thresholds: a margin below the radius, for a sphere outside it or at
  // most a margin inside (where the last contact left it); a sphere deeper
  // inside may not go deeper than a margin below where it is. The floors: how
  // far the contacts of this step may take each threshold, four margins below
  // it. A sphere more than eight margins and less than 1e-6 r inside, which
  // could not be put back (in a fold of the wall), goes no deeper than where
  // it is, so that what the contacts leave does not add up from step to step;
  // one deeper still (a body put into a wall) only moves out.
  double thresholds[MaxBodySpheres];
  double floors[MaxBodySpheres];
  for (int i = 0; i < count; ++i)
  {
    const double v = values[i];
    const bool fold = v < r - 8.0 * margin && v > r - ReachOfRadius * r;
    thresholds[i] = v >= r - margin ? r - margin : (fold ? v : v - margin);
    floors[i] = fold ? v : thresholds[i] - 4.0 * margin;
  }

  Vec3 rest = displacement;
  Contacts contacts;
  int contact = 0;
  // The sphere that touched, at p, with the surface's normal n: it goes on
  // from where it stopped, its threshold following its value there (a
  // margin lower), so that sliding along the surface is not stopped by the
  // rounding of the contact itself; the contact turns the velocity and the
  // rest of the move (false: a corner that holds the body). here: the
  // sphere's value at p when it is known, else NaN. again: the surface of
  // the last contact, met again further on.
  const auto touched = [&](int which, const Vec3& n, double here, bool again)
  {
    out.Hit = true;
    out.Normal = n;
    if (std::isnan(here))
    {
      here = field.Sample(p + body.Offsets[which]);
    }
    thresholds[which] = std::max(floors[which], std::min(thresholds[which], here - margin));
    return contacts.Meet(n, mu, out.Velocity, rest, again);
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
      // Already on its threshold (the slide of the step before left it
      // there), the body does not move, and the sphere's value is the one
      // sampled at the start.
      const double here =
        fraction == 0.0 ? values[which] : std::numeric_limits<double>::quiet_NaN();
      p = p + fraction * rest;
      rest = (1.0 - fraction) * rest;
      ++contact;
      touched(which, Normalized(gradients[which]), here, false);
    }
  }

  // Where each sphere's whole cast of the last round ended: the samples
  // the next move starts from, when that round met nothing.
  PerSphere<EndSample> endsRoom(count);
  EndSample* const ends = endsRoom.Data();
  bool free = false;
  for (; contact < 4 && Dot(rest, rest) > 0.0; ++contact)
  {
    double best = 1.0;
    const int which = CastRound(field, body, count, p, rest, thresholds, floors, ends, best);
    p = p + best * rest;
    if (which < 0)
    {
      rest = {};
      free = true;
      break;
    }
    Vec3 g;
    field.SampleWithGradient(p + body.Offsets[which], g);
    const Vec3 n = Norm(g) > 0.0 ? Normalized(g) : -Normalized(rest);
    // The surface of the last contact met again, curving into the slide,
    // while it is the only one: the rest of the slide follows its curve (in
    // a fold or a corner, the contacts keep each surface's plane).
    const Vec3 dir = Normalized(rest);
    const double kappa = out.Hit && contacts.Count == 1
      ? CurvatureIntoTheSlide(out.Normal, n, dir, best * Norm(rest))
      : 0.0;
    rest = (1.0 - best) * rest;
    if (!touched(which, n, std::numeric_limits<double>::quiet_NaN(), kappa > 0.0))
    {
      break;
    }
    if (kappa > 0.0)
    {
      // Bent no more than along a curve of the body's radius: a kink is
      // followed along the surface after it.
      rest = AlongTheCurve(rest, n, dir, std::min(kappa, 1.0 / r));
    }
  }
  out.Displacement = p - eye;
  out.End = p;
  out.Lowest = *std::min_element(thresholds, thresholds + count);
  if (samples)
  {
    // Every sphere was cast the whole of the last round's move, from p less
    // that move to p, and met nothing: its cast's end is its centre at p.
    // A body that did not move at all ends where its samples were taken.
    const bool still = !pushed && SameVector(p, eye);
    samples->Count = free || still ? count : 0;
    for (int i = 0; samples->Count && i < count; ++i)
    {
      samples->Known[i] = free ? ends[i].Known : true;
      samples->Values[i] = free ? ends[i].Value : values[i];
      samples->Gradients[i] = free ? ends[i].Gradient : gradients[i];
    }
  }
  return out;
}

} // namespace physcam
