// SPDX-License-Identifier: BSD-3-Clause
/**
 * Small fixed-size vector, quaternion and matrix types for the physics core.
 *
 * Plain C++ with no VTK include, so that the model is tested and benchmarked
 * without a window. Everything is inline, so that a step of the model stays a
 * matter of nanoseconds (its figures: BENCHMARKS.md).
 */
#ifndef PhysCamMath_h
#define PhysCamMath_h

#include <cmath>
#include <utility>

namespace physcam
{

struct Vec3
{
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  constexpr Vec3() = default;
  constexpr Vec3(double a, double b, double c)
    : x(a)
    , y(b)
    , z(c)
  {
  }
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

// Whether a and b are the same vector, coordinate by coordinate (== on each:
// 0 and -0 alike, a NaN never the same).
inline bool SameVector(const Vec3& a, const Vec3& b)
{
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a.x + b.x, a.y + b.y, a.z + b.z };
}
inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
inline Vec3 operator-(const Vec3& a)
{
  return { -a.x, -a.y, -a.z };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a.x, s * a.y, s * a.z };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
inline bool IsFinite(const Vec3& a)
{
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}
/// Unit vector along a; the zero vector for a zero or non-finite input. Where
/// the squared length would overflow or underflow (components beyond about
/// 1e150 or below 1e-150), a is first divided by its largest component.
inline Vec3 Normalized(const Vec3& a)
{
  const double n2 = Dot(a, a);
  if (n2 > 1e-300 && n2 < 1e300)
  {
    return (1.0 / std::sqrt(n2)) * a;
  }
  const double m = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
  if (!(m > 0.0) || !std::isfinite(m))
  {
    return {};
  }
  const Vec3 s{ a.x / m, a.y / m, a.z / m }; // largest component ±1
  return (1.0 / Norm(s)) * s;
}

/// Row-major 3x3 matrix.
struct Mat3
{
  double m[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };

  static Mat3 Diagonal(const Vec3& d)
  {
    Mat3 r;
    r.m[0][0] = d.x;
    r.m[1][1] = d.y;
    r.m[2][2] = d.z;
    return r;
  }
  static Mat3 FromColumns(const Vec3& c0, const Vec3& c1, const Vec3& c2)
  {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
    {
      r.m[i][0] = c0[i];
      r.m[i][1] = c1[i];
      r.m[i][2] = c2[i];
    }
    return r;
  }
  Vec3 Column(int j) const { return { m[0][j], m[1][j], m[2][j] }; }
  bool IsDiagonal() const
  {
    return m[0][1] == 0.0 && m[0][2] == 0.0 && m[1][0] == 0.0 && m[1][2] == 0.0 && m[2][0] == 0.0 &&
      m[2][1] == 0.0;
  }
};

inline Vec3 operator*(const Mat3& a, const Vec3& v)
{
  return { a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
    a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
    a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z };
}

/// Transpose times vector: for a rotation matrix, world to local.
inline Vec3 TransposeTimes(const Mat3& a, const Vec3& v)
{
  return { a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z,
    a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
    a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z };
}

/**
 * Solves a·x = b by Gaussian elimination with partial pivoting.
 * Returns false when a is singular to working precision.
 */
inline bool Solve3(Mat3 a, Vec3 b, Vec3& x)
{
  for (int col = 0; col < 3; ++col)
  {
    int pivot = col;
    for (int r = col + 1; r < 3; ++r)
    {
      if (std::fabs(a.m[r][col]) > std::fabs(a.m[pivot][col]))
      {
        pivot = r;
      }
    }
    if (!(std::fabs(a.m[pivot][col]) > 0.0))
    {
      return false;
    }
    if (pivot != col)
    {
      for (int c = 0; c < 3; ++c)
      {
        std::swap(a.m[col][c], a.m[pivot][c]);
      }
      std::swap(b[col], b[pivot]);
    }
    for (int r = col + 1; r < 3; ++r)
    {
      const double f = a.m[r][col] / a.m[col][col];
      for (int c = col; c < 3; ++c)
      {
        a.m[r][c] -= f * a.m[col][c];
      }
      b[r] -= f * b[col];
    }
  }
  for (int r = 2; r >= 0; --r)
  {
    double s = b[r];
    for (int c = r + 1; c < 3; ++c)
    {
      s -= a.m[r][c] * x[c];
    }
    x[r] = s / a.m[r][r];
  }
  return IsFinite(x);
}

/// The inverse of a (nonsingular, e.g. SPD) matrix, a column at a time with Solve3.
inline Mat3 InverseByColumns(const Mat3& a)
{
  Mat3 inverse;
  for (int j = 0; j < 3; ++j)
  {
    Vec3 e;
    e[j] = 1.0;
    Vec3 column;
    Solve3(a, e, column);
    for (int i = 0; i < 3; ++i)
    {
      inverse.m[i][j] = column[i];
    }
  }
  return inverse;
}

/**
 * Solves a·x = b by Cramer's rule: no branches and one division, for the
 * small, well-conditioned systems of Newton's method (a close to an SPD
 * tensor). Returns false when the determinant vanishes.
 */
inline bool SolveCramer3(const Mat3& a, const Vec3& b, Vec3& x)
{
  const auto& m = a.m;
  const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
  const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
  if (!(std::fabs(det) > 0.0))
  {
    return false;
  }
  const double inv = 1.0 / det;
  // x = adj(a)·b / det, adj(a) the transposed cofactor matrix.
  const double c10 = m[0][2] * m[2][1] - m[0][1] * m[2][2];
  const double c11 = m[0][0] * m[2][2] - m[0][2] * m[2][0];
  const double c12 = m[0][1] * m[2][0] - m[0][0] * m[2][1];
  const double c20 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
  const double c21 = m[0][2] * m[1][0] - m[0][0] * m[1][2];
  const double c22 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  x = { (c00 * b.x + c10 * b.y + c20 * b.z) * inv, (c01 * b.x + c11 * b.y + c21 * b.z) * inv,
    (c02 * b.x + c12 * b.y + c22 * b.z) * inv };
  return IsFinite(x);
}

/// Unit quaternion w + (x, y, z); maps body to world.
struct Quat
{
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

inline Quat operator*(const Quat& a, const Quat& b)
{
  return { a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w };
}

inline double Norm(const Quat& q)
{
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

inline Quat Normalized(const Quat& q)
{
  const double s = 1.0 / Norm(q);
  return { q.w * s, q.x * s, q.y * s, q.z * s };
}

/// Rotates v by the unit quaternion q (v' = q v q*), without building a matrix.
inline Vec3 Rotate(const Quat& q, const Vec3& v)
{
  const Vec3 u{ q.x, q.y, q.z };
  const Vec3 t = 2.0 * Cross(u, v);
  return v + q.w * t + Cross(u, t);
}

/// The rotation matrix of q: its columns are the body axes in world coordinates.
inline Mat3 ToMatrix(const Quat& q)
{
  return Mat3::FromColumns(Rotate(q, { 1, 0, 0 }), Rotate(q, { 0, 1, 0 }), Rotate(q, { 0, 0, 1 }));
}

/**
 * Exponential map: the unit quaternion of a rotation by the rotation vector r
 * (axis r/|r|, angle |r|). Below 0.01 rad (every step of a camera turning
 * slower than 2.4 rad/s at 240 Hz) the half-angle cosine and sin(a/2)/a are
 * their Taylor series to a⁶: the first term left out is below 1e-21, so they
 * are exact to rounding, free of the 0/0 at r = 0 and cheaper than sin and cos.
 */
inline Quat ExpMap(const Vec3& r)
{
  const double a2 = Dot(r, r);
  double c;
  double sOverA; // sin(a/2)/a
  if (a2 < 1e-4)
  {
    c = 1.0 + a2 * (-1.0 / 8.0 + a2 * (1.0 / 384.0 + a2 * (-1.0 / 46080.0)));
    sOverA = 0.5 + a2 * (-1.0 / 48.0 + a2 * (1.0 / 3840.0 + a2 * (-1.0 / 645120.0)));
  }
  else
  {
    const double a = std::sqrt(a2);
    c = std::cos(0.5 * a);
    sOverA = std::sin(0.5 * a) / a;
  }
  return { c, sOverA * r.x, sOverA * r.y, sOverA * r.z };
}

/// Quaternion of a proper rotation matrix (Shepperd's method: the largest pivot).
inline Quat FromMatrix(const Mat3& r)
{
  const double t = r.m[0][0] + r.m[1][1] + r.m[2][2];
  Quat q;
  if (t > r.m[0][0] && t > r.m[1][1] && t > r.m[2][2])
  {
    const double s = 2.0 * std::sqrt(1.0 + t);
    q = { 0.25 * s, (r.m[2][1] - r.m[1][2]) / s, (r.m[0][2] - r.m[2][0]) / s,
      (r.m[1][0] - r.m[0][1]) / s };
  }
  else if (r.m[0][0] > r.m[1][1] && r.m[0][0] > r.m[2][2])
  {
    const double s = 2.0 * std::sqrt(1.0 + r.m[0][0] - r.m[1][1] - r.m[2][2]);
    q = { (r.m[2][1] - r.m[1][2]) / s, 0.25 * s, (r.m[0][1] + r.m[1][0]) / s,
      (r.m[0][2] + r.m[2][0]) / s };
  }
  else if (r.m[1][1] > r.m[2][2])
  {
    const double s = 2.0 * std::sqrt(1.0 + r.m[1][1] - r.m[0][0] - r.m[2][2]);
    q = { (r.m[0][2] - r.m[2][0]) / s, (r.m[0][1] + r.m[1][0]) / s, 0.25 * s,
      (r.m[1][2] + r.m[2][1]) / s };
  }
  else
  {
    const double s = 2.0 * std::sqrt(1.0 + r.m[2][2] - r.m[0][0] - r.m[1][1]);
    q = { (r.m[1][0] - r.m[0][1]) / s, (r.m[0][2] + r.m[2][0]) / s, (r.m[1][2] + r.m[2][1]) / s,
      0.25 * s };
  }
  return Normalized(q);
}

} // namespace physcam

#endif
