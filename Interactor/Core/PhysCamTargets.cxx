// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamTargets.h"

#include <cmath>

namespace physcam
{
bool ModelAtRest(const Model& m, double length)
{
  if (Norm(m.GetLinearVelocity()) >= 1e-4 * length || Norm(m.GetAngularVelocity()) >= 1e-4 ||
    m.IsSettling())
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (std::fabs(m.GetSpringStretch(i)) >= 1e-6 * length || std::fabs(m.GetSpringAngle(i)) >= 1e-6)
    {
      return false;
    }
  }
  return true;
}

Vec3 OrbitEye(const Vec3& moved, const Vec3& before, const Quat& q0, const Quat& q1, const Vec3& pivot)
{
  const Quat turn = HandleTurn(q0, q1);
  const Vec3 arm = before - pivot;
  return moved + (Rotate(turn, arm) - arm);
}

Mat3 PropRotation(const double degrees[3])
{
  const double radians = 3.14159265358979323846 / 180.0;
  const double cx = std::cos(degrees[0] * radians), sx = std::sin(degrees[0] * radians);
  const double cy = std::cos(degrees[1] * radians), sy = std::sin(degrees[1] * radians);
  const double cz = std::cos(degrees[2] * radians), sz = std::sin(degrees[2] * radians);
  Mat3 r;
  r.m[0][0] = cz * cy - sz * sx * sy;
  r.m[0][1] = -sz * cx;
  r.m[0][2] = cz * sy + sz * sx * cy;
  r.m[1][0] = sz * cy + cz * sx * sy;
  r.m[1][1] = cz * cx;
  r.m[1][2] = sz * sy - cz * sx * cy;
  r.m[2][0] = -cx * sy;
  r.m[2][1] = sx;
  r.m[2][2] = cx * cy;
  return r;
}

void PropAngles(const Mat3& r, double degrees[3])
{
  const double degreesPerRadian = 180.0 / 3.14159265358979323846;
  const double cx = std::sqrt(r.m[0][1] * r.m[0][1] + r.m[1][1] * r.m[1][1]);
  const double x = std::atan2(r.m[2][1], cx);
  double y;
  double z;
  if (cx > 1e-12)
  {
    z = std::atan2(-r.m[0][1], r.m[1][1]);
    y = std::atan2(-r.m[2][0], r.m[2][2]);
  }
  else
  {
    // x = ±90°: R = Rx(±90°) turned about z by y ± z together; z = 0, and
    // then R(0,0) = cos y, R(0,2) = sin y.
    z = 0.0;
    y = std::atan2(r.m[0][2], r.m[0][0]);
  }
  degrees[0] = x * degreesPerRadian;
  degrees[1] = y * degreesPerRadian;
  degrees[2] = z * degreesPerRadian;
}

PropPose CarryProp(const Vec3& position0, const Mat3& rotation0, const Vec3& origin,
  const Vec3& centre0, const Quat& turn, const Vec3& centre)
{
  PropPose pose;
  // turn · rotation0, column by column: each column turned.
  const auto column = [&rotation0](int j)
  { return Vec3{ rotation0.m[0][j], rotation0.m[1][j], rotation0.m[2][j] }; };
  pose.Rotation =
    Mat3::FromColumns(Rotate(turn, column(0)), Rotate(turn, column(1)), Rotate(turn, column(2)));
  pose.Position = centre + Rotate(turn, position0 + origin - centre0) - origin;
  return pose;
}
} // namespace physcam
