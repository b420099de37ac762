// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the physical camera's body moves besides the camera itself: the
 * geometry of its targets (Documentation/PHYSICS.md, "Targets"). Plain C++,
 * no VTK include; vtkPhysicalCameraController reads and writes the VTK objects.
 *
 * - A carried object (a light, a prop) hangs from a handle: a body whose
 *   position is the object's centre and whose orientation starts as the
 *   view's (the camera's eye frame). The handle's turn since then,
 *   dR = q · q0*, turns the object about its centre, and the object's centre
 *   follows the handle's position. Forces and torques given in the view's
 *   frame reach the handle's body frame through ViewToHandle.
 * - The orbit: the camera is the body, and after each step its eye is put
 *   where the pivot keeps its coordinates in the eye frame under the step's
 *   turn, so a pure torque turns the scene about the pivot.
 */
#ifndef PhysCamTargets_h
#define PhysCamTargets_h

#include "PhysCamMath.h"
#include "PhysCamModel.h"

namespace physcam
{
/// A body's pose: its position and its orientation (body to world).
struct Pose
{
  Vec3 Position;
  Quat Orientation;
};

/**
 * Whether a body is at rest for a scene of characteristic length L: speeds
 * below 1e-4 L per second and 1e-4 rad/s, not settling under gravity, and
 * its springs relaxed (below 1e-6 L and 1e-6 rad).
 */
bool ModelAtRest(const Model& model, double length);

/// The conjugate (for a unit quaternion, the inverse rotation).
inline Quat Conjugate(const Quat& q)
{
  return { q.w, -q.x, -q.y, -q.z };
}

/// A vector given in the view's frame (view: camera orientation), in the handle's body frame.
inline Vec3 ViewToHandle(const Quat& view, const Quat& handle, const Vec3& v)
{
  return Rotate(Conjugate(handle), Rotate(view, v));
}

/// The turn of a handle from its first orientation handle0 to handle, in world: handle · handle0*.
inline Quat HandleTurn(const Quat& handle0, const Quat& handle)
{
  return Normalized(handle * Conjugate(handle0));
}

/**
 * The eye after an orbit step: the step moved the eye from before to moved
 * (its translation) and turned it from q0 to q1. The turn dR = q1 q0* is
 * applied about the pivot as well, so that the pivot's coordinates in the
 * eye frame change only by the translation:
 * eye = moved + (dR - I)(before - pivot).
 */
Vec3 OrbitEye(const Vec3& moved, const Vec3& before, const Quat& q0, const Quat& q1, const Vec3& pivot);

/**
 * A prop's pose as VTK composes it, M = T(P + O) R S T(-O) U (position P,
 * origin O, rotation R, scale S, user matrix U), carried by a handle: the
 * prop was at position0 with rotation0 when the handle's centre was centre0;
 * the handle has since turned by turn and its centre is at centre. The new
 * rotation is turn · rotation0 and the new position keeps every point of the
 * prop where M' = T(centre) turn T(-centre0) M puts it:
 * P' = centre + turn (P0 + O - centre0) - O. S and U are not needed.
 */
struct PropPose
{
  Vec3 Position;
  Mat3 Rotation;
};
/**
 * A prop's rotation from its Orientation (x, y, z in degrees) as vtkProp3D
 * composes it: RotateY(y), then RotateX(x), then RotateZ(z), that is
 * R = Rz(z) Rx(x) Ry(y); and the angles back from R. With cx = cos x >= 0:
 * R(2,1) = sin x, R(0,1) = -sin z cos x, R(1,1) = cos z cos x,
 * R(2,0) = -cos x sin y, R(2,2) = cos x cos y; at cos x = 0 (x = ±90°) only
 * y ± z is defined, and z is taken as 0.
 */
Mat3 PropRotation(const double degrees[3]);
void PropAngles(const Mat3& rotation, double degrees[3]);

PropPose CarryProp(const Vec3& position0, const Mat3& rotation0, const Vec3& origin,
  const Vec3& centre0, const Quat& turn, const Vec3& centre);
} // namespace physcam

#endif
