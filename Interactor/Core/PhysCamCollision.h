// SPDX-License-Identifier: BSD-3-Clause
/**
 * Contact of the camera's body with the scene, given as a distance field
 * (Documentation/PHYSICS.md, "The body"). Plain C++, no VTK include.
 *
 * The field is sampled trilinearly, as the parameter fields are. Along a
 * straight segment, inside one grid cell, the trilinear form is a cubic in
 * the segment's parameter (each index coordinate is linear in it, and the
 * form is multilinear). FreeFraction walks the cells the segment crosses and
 * finds, in each, the first root of that cubic minus the threshold exactly
 * (between the roots of its derivative the cubic is monotone, so a sign
 * change brackets the first crossing and regula falsi closes it from the
 * side where the field is above the threshold). So a sphere
 * centre moved along its step can never pass a place where the sampled
 * distance is below the body's radius, whatever the speed and the step: no
 * tunnelling, a one-cell wall included.
 */
#ifndef PhysCamCollision_h
#define PhysCamCollision_h

#include "PhysCamField.h"
#include "PhysCamMath.h"

#include <limits>
#include <vector>

namespace physcam
{

/**
 * The largest fraction s in [0, 1] such that the field stays >= threshold
 * at every point of the segment from start to start + s·displacement
 * (1: nothing is met). A start already below the threshold gives 0. Outside
 * the grid the field is what Sample gives there (the border's value, or the
 * outside value).
 */
double FreeFraction(
  const ScalarField& field, const Vec3& start, const Vec3& displacement, double threshold);

/**
 * The body: spheres of one radius whose centres sit at offsets from the eye
 * (world frame). A sphere at the eye without gravity; with gravity a vertical
 * capsule from the step height above the floor up to the eye, as a column of
 * spheres no more than half a radius apart (BodySpheres).
 */
struct Body
{
  double Radius = 0.0;
  std::vector<Vec3> Offsets{ Vec3{} };
};

/**
 * The centres of the capsule of radius r whose lowest point is stepHeight
 * above the floor when the eye is eyeHeight above it (up: world up, unit):
 * the eye's centre, then down to eyeHeight - stepHeight - r below it, at most
 * r/2 apart and at most MaxBodySpheres in all. Between two neighbours the
 * union of the spheres is at least sqrt(1 - 1/16) = 0.968 r wide, so a
 * surface can reach at most 3.2% of r into the capsule, and only between
 * centres.
 */
constexpr int MaxBodySpheres = 64;
std::vector<Vec3> CapsuleOffsets(double r, double eyeHeight, double stepHeight, const Vec3& up);

/**
 * The field's value and gradient at each sphere's centre where a move left
 * the body, as SampleWithGradient gives them, taken from the cells the
 * spheres' casts ended in (Known per sphere): the next move's start, while
 * the eye has not moved since and the field and the body are the same.
 */
struct BodySamples
{
  int Count = 0; ///< 0: none known
  double Values[MaxBodySpheres];
  Vec3 Gradients[MaxBodySpheres];
  bool Known[MaxBodySpheres];
};

/// What one step's move did.
struct BodyMove
{
  Vec3 Displacement; ///< what the eye moved
  Vec3 Velocity;     ///< the velocity after the contacts
  bool Hit = false;  ///< a surface stopped or turned the move
  Vec3 Normal;       ///< the last surface's normal (the field's gradient), when Hit
  /// Where the eye ended, as the spheres were placed (eye + Displacement to
  /// rounding): BodyClearance there is the body's clearance after the move.
  Vec3 End;
  /// No sphere's centre is where the field is below this at End: the least
  /// of the thresholds their casts kept (to the first order of a resting
  /// contact, far below 1e-6 r).
  double Lowest = -std::numeric_limits<double>::infinity();
};

/**
 * Moves the body from eye along displacement, with velocity v, against the
 * field (a distance, 1-Lipschitz in the scene unit):
 * - every sphere advances while the distance stays >= r - 1e-9 r, or, for a
 *   sphere that starts more than that margin inside its radius, >= its
 *   distance at the start - 1e-9 r (its distance itself, from 8e-9 r to
 *   1e-6 r inside: in a fold of the walls, where it could not be put back):
 *   it never crosses a surface, and a body that started too close can only
 *   move out; each contact may take a sphere's threshold a margin lower, four
 *   margins in a step at most;
 * - at a contact, the surface normal n is the field's gradient there; the
 *   velocity's and the rest of the move's component into the surface (along
 *   -n) is removed, and their tangential part loses at most μ times the
 *   normal speed removed (Coulomb): |v| never grows;
 * - the rest of the move then slides along the surface; met again further on,
 *   turned less than 25° into the slide, the surface is the same one curving,
 *   and the rest of the slide follows the curve (on the chord of a circle of
 *   the curvature the two normals give, no tighter than r); after the fourth
 *   contact in one step, or against a fourth surface, the rest is dropped
 *   (and against a fourth surface, the velocity too).
 * A sphere more than 1.5e-9 r and less than 1e-6 r inside its radius at the
 * start is first put back on it along n, when that brings the deepest sphere
 * nearer its radius (this only undoes the rounding of earlier contacts; one
 * that a contact left on its threshold stays). A body
 * resting on a surface and pushed into it meets it without a cast when, to
 * first order, its first sphere reaches its threshold within 1e-6 r of the
 * move: where a cast would stop (Documentation/PHYSICS.md, "Contact: walls,
 * floors and stairs").
 *
 * samples, when not null: on entry, the spheres' samples at eye that the
 * move before this one left (those Known are not sampled again); on return,
 * those at End (Count 0 when the move ended on a contact). It may be the
 * same object both ways. A kept sample that is not finite (NaN, an infinity,
 * a gradient whose square overflows) is sampled again, as one not Known.
 */
BodyMove MoveBody(const ScalarField& field, const Body& body, double wallFriction,
  const Vec3& eye, const Vec3& displacement, const Vec3& velocity,
  BodySamples* samples = nullptr);

/// min over the body's spheres of the field's value - r at eye.
double BodyClearance(const ScalarField& field, const Body& body, const Vec3& eye);

} // namespace physcam

#endif
