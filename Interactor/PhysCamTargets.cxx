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
