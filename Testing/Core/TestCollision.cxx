// SPDX-License-Identifier: BSD-3-Clause
// The body against the scene (Documentation/PHYSICS.md, "The body"): walls,
// thin walls, passivity, stairs, ledges and frame schedules, each with the
// derivation of what it expects. Plain C++ core only.
#include "PhysCamCollision.h"
#include "BruteForceDistance.h"
#include "PhysCamCellBins.h"
#include "PhysCamClusterBand.h"
#include "PhysCamDistanceField.h"
#include "PhysCamMemory.h"
#include "PhysCamModel.h"
#include "PhysCamRegionBand.h"
#include "PhysCamTriangleDistance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace physcam;

namespace
{
const double StepSizes[] = { 1.0 / 30.0, 1.0 / 240.0, 1.0 / 1000.0, 0.1 };

// A field of the distance function d on a grid (world = origin + spacing·index).
ScalarField MakeField(const int dims[3], const Vec3& origin, double spacing,
  const std::function<double(const Vec3&)>& d)
{
  ScalarField f;
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        values.push_back(d(origin + Vec3{ spacing * i, spacing * j, spacing * k }));
      }
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    f.Dimensions[a] = dims[a];
  }
  f.Origin = origin;
  f.Spacing = { spacing, spacing, spacing };
  f.SetValues(std::move(values));
  f.AllowNegative = true;
  EXPECT_EQ(f.Validate(), "");
  return f;
}

// Exact distance from p to an axis-aligned box [lo, hi] (0 inside).
double BoxDistance(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
  Vec3 d;
  for (int a = 0; a < 3; ++a)
  {
    d[a] = std::max({ lo[a] - p[a], 0.0, p[a] - hi[a] });
  }
  return Norm(d);
}

struct Box
{
  Vec3 Lo, Hi;
};

double BoxesDistance(const Vec3& p, const std::vector<Box>& boxes)
{
  double d = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes)
  {
    d = std::min(d, BoxDistance(p, b.Lo, b.Hi));
  }
  return d;
}

// A body without friction or input: only the walls change its motion.
ModelParameters Ballistic(double h, double radius)
{
  ModelParameters p;
  p.TimeStep = h;
  p.CollisionRadius = radius;
  return p;
}

// Facing +x: the view direction (body -z) along world +x.
Quat FacingPlusX()
{
  return ExpMap({ 0.0, -0.5 * M_PI, 0.0 });
}

// A walker: velocity control horizontally (terminal speed F/k), gravity, legs.
ModelParameters Walker(double h)
{
  ModelParameters p;
  p.TimeStep = h;
  p.Mass = 1.0;
  p.ViscousFriction = { 6.0, 6.0, 6.0 };
  p.AngularViscousFriction = { 6.0, 6.0, 6.0 };
  p.KeepHeight = true;
  p.KeepHorizon = true;
  p.CollisionRadius = 0.25;
  p.Gravity = 9.81;
  p.EyeHeight = 1.7;
  p.StepHeight = 0.35;
  p.LegFrequency = 40.0;
  return p;
}
} // namespace

//------------------------------------------------------------------------------
// Walls. A wall fills x >= 2 and the field is the exact distance to it, 2 - x
// (0 inside). Sampled trilinearly it is exact: a linear function is its own
// interpolant. A sphere of radius r flown at it from a random start, in a
// random direction, at up to 100 m/s, must
// - never have its sampled distance below r (to 1e-6, the rounding the
//   contact leaves: PhysCamCollision.h), so never cross x = 2 - r;
// - once stopped, touch at r within 1e-6;
// - keep its velocity along y and z exactly (the wall's normal is x; with
//   μ = 0 only the normal component goes), and have none left into the wall.
TEST(Collision, WallsStopAtTheRadiusAndKeepTheTangentialVelocity)
{
  const int dims[3] = { 61, 101, 101 };
  const ScalarField wall =
    MakeField(dims, { -2.0, -5.0, -5.0 }, 0.1, [](const Vec3& p) { return std::max(0.0, 2.0 - p.x); });
  std::mt19937 random(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> speedOf(0.1, 100.0);
  const double r = 0.3;
  int contacts = 0;
  for (int trial = 0; trial < 1000; ++trial)
  {
    const double h = StepSizes[trial % 4];
    Model m;
    ASSERT_EQ(m.SetParameters(Ballistic(h, r)), "");
    ASSERT_EQ(m.SetCollisionField(&wall), "");
    Vec3 dir;
    do
    {
      dir = { unit(random), unit(random), unit(random) };
    } while (Norm(dir) < 0.1 || Norm(dir) > 1.0);
    dir = Normalized(dir);
    if (dir.x < 0.0)
    {
      dir.x = -dir.x; // toward the wall
    }
    const Vec3 v0 = speedOf(random) * dir;
    m.SetPose({ 0.5 * unit(random), 0.5 * unit(random), 0.5 * unit(random) }, Quat{});
    ASSERT_TRUE(m.SetLinearVelocity(v0));
    bool touched = false;
    // Long enough to reach the wall (at least 1.2 m away at >= 0.1·(x share) m/s),
    // bounded by the grid along y and z: the check stops there.
    for (int step = 0; step < 4000; ++step)
    {
      m.Step();
      const Vec3& x = m.GetPosition();
      ASSERT_GE(wall.Sample(x), r - 1e-6) << "trial " << trial << " step " << step;
      ASSERT_LT(x.x, 2.0 - r + 1e-6);
      if (m.GetInContact())
      {
        touched = true;
        EXPECT_NEAR(wall.Sample(x), r, 1e-6);
        const Vec3 v = m.GetLinearVelocity();
        EXPECT_LE(v.x, 1e-12 * Norm(v0)) << "no velocity into the wall is left";
        EXPECT_NEAR(v.y, v0.y, 1e-12 * Norm(v0));
        EXPECT_NEAR(v.z, v0.z, 1e-12 * Norm(v0));
        break;
      }
      if (std::fabs(x.y) > 4.7 || std::fabs(x.z) > 4.7)
      {
        break;
      }
    }
    contacts += touched ? 1 : 0;
  }
  // A direction reaches the wall (at most 2.2 m ahead) before the grid's side
  // (at least 4.2 m aside) when its x share is above about 0.45: most do.
  EXPECT_GT(contacts, 600);
}

// At 45°, v = s·(cos 45°, sin 45°, 0): the wall removes s·cos 45° along x and
// keeps s·sin 45° = s·cos 45° along y, exactly. With Coulomb friction μ the
// tangential speed loses μ times the normal speed removed: s·cos 45°·(1 - μ).
TEST(Collision, FortyFiveDegreesSlidesAtVCos45)
{
  const int dims[3] = { 61, 61, 21 };
  const ScalarField wall =
    MakeField(dims, { -2.0, -2.0, -1.0 }, 0.1, [](const Vec3& p) { return std::max(0.0, 2.0 - p.x); });
  for (double mu : { 0.0, 0.25, 0.5 })
  {
    for (double h : StepSizes)
    {
      ModelParameters p = Ballistic(h, 0.4);
      p.WallFriction = mu;
      Model m;
      ASSERT_EQ(m.SetParameters(p), "");
      ASSERT_EQ(m.SetCollisionField(&wall), "");
      const double s = 10.0;
      const double c = std::cos(M_PI / 4.0);
      m.SetPose({ 0.0, -1.5, 0.0 }, Quat{});
      m.SetLinearVelocity({ s * c, s * c, 0.0 });
      for (int step = 0; step < 100000 && !m.GetInContact(); ++step)
      {
        m.Step();
      }
      ASSERT_TRUE(m.GetInContact());
      const Vec3 v = m.GetLinearVelocity();
      EXPECT_NEAR(v.x, 0.0, 1e-12 * s);
      EXPECT_NEAR(v.y, s * c * (1.0 - mu), 1e-12 * s) << "mu " << mu << " h " << h;
      // Sliding on: the tangential speed stays (no friction of the body's own).
      m.Step();
      EXPECT_NEAR(m.GetLinearVelocity().y, s * c * (1.0 - mu), 1e-9 * s)
        << "every step in contact with v·n = 0 removes nothing more (μ·0)";
    }
  }
}

//------------------------------------------------------------------------------
// A body resting on a wall and pushed into it: the contact is taken without
// casting every sphere (PhysCamCollision.h), where a cast takes it. The wall
// is tilted, x·cos 30° + y·sin 30° >= 2 (its normal n off the grid's axes),
// and the field its exact distance, which trilinear sampling keeps exactly,
// so a cast stops at the threshold t = r - 1e-9 r, short of it by its
// tolerance 1e-12 t, after the fraction f = (distance - t - 1e-12 t) / -(d·n)
// of the move d. A capsule of radius r
// stands against it (every sphere at r: a vertical wall) and is moved by d
// with velocity v, both partly into the wall. With Coulomb friction μ it ends
// at f·d + (1 - f)·k·d_t, with velocity k·v_t (w_t = w - (w·n)·n, k = max(0,
// 1 - μ·|v·n| / |v_t|)), to rounding; and one sphere or the capsule set
// 2e-6 r back from the wall, where the step's casts find the contact, end
// where that formula says for their own f (to the cast's tolerance), with
// the same velocity.
TEST(Collision, ARestingContactIsTakenWhereACastTakesIt)
{
  const double c = std::cos(M_PI / 6.0);
  const double sn = std::sin(M_PI / 6.0);
  const Vec3 n{ -c, -sn, 0.0 }; // the field's gradient: out of the wall
  const int dims[3] = { 61, 61, 41 };
  const ScalarField wall = MakeField(dims, { -2.0, -2.0, -2.0 }, 0.1,
    [&](const Vec3& p) { return std::max(0.0, 2.0 - (c * p.x + sn * p.y)); });
  const double r = 0.25;
  const double threshold = r - 1e-9 * r;
  Body capsule;
  capsule.Radius = r;
  capsule.Offsets = CapsuleOffsets(r, 1.7, 0.35, { 0.0, 0.0, 1.0 });
  ASSERT_GT(capsule.Offsets.size(), 5u);
  Body ball;
  ball.Radius = r;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    const double mu = 0.3 * (trial % 3);
    const Vec3 along{ -sn, c, 0.0 };
    const Vec3 eye = (2.0 - r) * Vec3{ c, sn, 0.0 } + 0.5 * unit(random) * along + Vec3{ 0.0, 0.0, 1.0 };
    Vec3 d{ unit(random), unit(random), 0.2 * unit(random) };
    Vec3 v{ unit(random), unit(random), 0.2 * unit(random) };
    d = Dot(d, n) > 0.0 ? d - 2.0 * Dot(d, n) * n : d; // into the wall
    v = Dot(v, n) > 0.0 ? v - 2.0 * Dot(v, n) * n : v;
    d = 0.01 * d;
    if (-Dot(d, n) < 1e-4 * Norm(d))
    {
      continue; // grazing: a cast would not meet the wall within the move
    }
    const Vec3 vt = v - Dot(v, n) * n;
    const double k = Norm(vt) > 0.0 ? std::max(0.0, 1.0 - mu * std::fabs(Dot(v, n)) / Norm(vt)) : 0.0;
    const auto ends = [&](const Vec3& from)
    {
      const double f = (wall.Sample(from) - threshold - 1e-12 * threshold) / -Dot(d, n);
      return from + f * d + (1.0 - f) * k * (d - Dot(d, n) * n);
    };
    const BodyMove resting = MoveBody(wall, capsule, mu, eye, d, v);
    ASSERT_TRUE(resting.Hit) << trial;
    EXPECT_LT(Norm(resting.Normal - n), 1e-12) << trial;
    EXPECT_LT(Norm(resting.Velocity - k * vt), 1e-12 * Norm(v)) << trial;
    EXPECT_LT(Norm(eye + resting.Displacement - ends(eye)), 1e-12) << trial;
    EXPECT_GE(BodyClearance(wall, capsule, resting.End), -1e-6 * r) << trial;
    EXPECT_LT(Norm(resting.End - (eye + resting.Displacement)), 1e-15) << trial;
    // Set back, one sphere and the capsule (its other spheres reach the
    // wall with the one that touched and slide on with it). The cast's root
    // is within its tolerance of the threshold in value, so within
    // 1e-12 t / -(d·n) of f: the end within that much of d's length.
    const Vec3 back = eye + 2e-6 * r * n;
    for (const Body* b : { &ball, &capsule })
    {
      const BodyMove cast = MoveBody(wall, *b, mu, back, d, v);
      ASSERT_TRUE(cast.Hit) << trial;
      EXPECT_LT(Norm(cast.Velocity - k * vt), 1e-12 * Norm(v)) << trial;
      EXPECT_LT(Norm(back + cast.Displacement - ends(back)),
        2e-12 * threshold * Norm(d) / -Dot(d, n) + 1e-14)
        << trial << " spheres " << b->Offsets.size();
    }
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

//------------------------------------------------------------------------------
// A capsule walked round the inside of a round room (a vertical cylinder of
// radius 2 m about z, off the grid's axes everywhere), pushed outward into
// its wall and along it, each step starting where the last one ended: the
// slide of a walker along a curved wall. The wall curves into the move, so
// the slide meets it again within the step, up to four times, and each
// contact may leave its sphere a margin (1e-9 r) deeper than its value
// there. What the contacts leave of their margins must not add up from step
// to step: a step starts with every sphere at most one and a half margins
// inside its radius (a sphere deeper is put back first), its resting contact
// goes at most a margin below that, and its three further contacts a margin
// each: no sphere ever comes more than 5.5 margins inside its radius, the
// 3000th step as the first. And the slide follows the curve: the body goes
// round at the speed of its push along the wall (no friction), where a slide
// along each contact's tangent met the wall again after √(2·margin·R) and
// kept a ninth of it.
TEST(Collision, ASlideRoundACurvedWallFollowsItAndKeepsItsMarginsFromAddingUp)
{
  const double R = 2.0;
  const int dims[3] = { 51, 51, 31 };
  const ScalarField room = MakeField(dims, { -2.5, -2.5, -1.5 }, 0.1,
    [&](const Vec3& p) { return std::max(0.0, R - std::hypot(p.x, p.y)); });
  const double r = 0.25;
  const double margin = 1e-9 * r;
  Body capsule;
  capsule.Radius = r;
  capsule.Offsets = CapsuleOffsets(r, 1.7, 0.35, { 0.0, 0.0, 1.0 });
  ASSERT_GT(capsule.Offsets.size(), 5u);
  Vec3 eye{ R - r, 0.0, 1.0 };
  double deepest = 0.0;
  double lastDeepest = 0.0;
  double turned = 0.0;
  const double push = 0.0018; // along the wall, each step
  const int steps = 3000;
  for (int step = 0; step < steps; ++step)
  {
    const Vec3 out = Normalized(Vec3{ eye.x, eye.y, 0.0 });
    const Vec3 along{ -out.y, out.x, 0.0 };
    const BodyMove move =
      MoveBody(room, capsule, 0.0, eye, push * along + 0.0005 * out, 0.43 * along + 0.12 * out);
    ASSERT_TRUE(move.Hit) << "step " << step;
    ASSERT_GT(Dot(move.End - eye, along), 0.0) << "step " << step;
    turned += std::atan2(Dot(move.End, along), Dot(move.End, out));
    eye = move.End;
    lastDeepest = 0.0;
    for (const Vec3& o : capsule.Offsets)
    {
      lastDeepest = std::min(lastDeepest, room.Sample(eye + o) - r);
    }
    deepest = std::min(deepest, lastDeepest);
    ASSERT_GE(lastDeepest, -5.5 * margin) << "step " << step;
  }
  std::printf("after %d steps: deepest %.3f margins, at the last step %.3f; turned %.4f rad\n",
    steps, deepest / margin, lastDeepest / margin, turned);
  // The slide follows the wall: the body goes round at its push along the
  // wall, each step's push an arc of push / (R - r) at the capsule's axis,
  // to 1%: at a cell's face the trilinear field's gradient jumps, and the
  // steps that meet such a kink more than four times keep the rest of their
  // move (0.3% here).
  const double expected = steps * push / (R - r);
  EXPECT_GT(turned, 0.99 * expected);
  EXPECT_LT(turned, 1.001 * expected);
}

//------------------------------------------------------------------------------
// A walker round the inside of a round room of radius 2 m, driven along the
// wall and a little into it, for 10 s at 240 Hz, against the same walker
// driven straight across an open floor by the same force along its way:
// without friction on the wall, the wall takes only the push into it, and the
// walker goes round at its walking speed. Its path is at least 98% of the
// open floor's (99.1% here; what the kinks of the sampled wall keep, as
// above); a slide along each contact's tangent went 4.5% of it.
TEST(Collision, AWalkerGoesRoundARoundRoomAtItsWalkingSpeed)
{
  const double R = 2.0;
  const int dims[3] = { 51, 31, 51 };
  const ScalarField room = MakeField(dims, { -2.5, -0.5, -2.5 }, 0.1,
    [&](const Vec3& p) { return std::max(0.0, std::min(R - std::hypot(p.x, p.z), p.y)); });
  const int floorDims[3] = { 141, 31, 11 };
  const ScalarField floor = MakeField(
    floorDims, { -2.0, -0.5, -0.5 }, 0.1, [&](const Vec3& x) { return std::max(0.0, x.y); });
  const ModelParameters p = Walker(1.0 / 240.0);
  const double force = 6.0 * 1.2; // 1.2 m/s on the open floor
  double paths[2] = { 0.0, 0.0 };
  int contacts = 0;
  for (int walled = 0; walled < 2; ++walled)
  {
    Model m;
    ASSERT_EQ(m.SetParameters(p), "");
    ASSERT_EQ(m.SetCollisionField(walled ? &room : &floor), "");
    m.SetPose({ walled ? R - p.CollisionRadius - 0.01 : -1.2, p.EyeHeight, 0.0 }, Quat{});
    Vec3 before = m.GetPosition();
    for (int step = 0; step < 2400; ++step)
    {
      const Vec3 x = m.GetPosition();
      const Vec3 out = Normalized(Vec3{ x.x, 0.0, x.z });
      const Vec3 along{ -out.z, 0.0, out.x };
      // The heading frame is the world's (the walker faces -z, level).
      m.SetDrivingForce(walled ? force * (along + 0.3 * out) : Vec3{ force, 0.0, 0.0 });
      m.Step();
      const Vec3 y = m.GetPosition();
      paths[walled] += std::hypot(y.x - before.x, y.z - before.z);
      before = y;
      if (walled)
      {
        ASSERT_LT(std::hypot(y.x, y.z), R - p.CollisionRadius + 1e-6) << "step " << step;
        contacts += m.GetInContact() ? 1 : 0;
      }
    }
  }
  std::printf("round the room %.3f m, across the floor %.3f m in 10 s; %d steps of 2400 in "
              "contact\n",
    paths[1], paths[0], contacts);
  EXPECT_GT(paths[1], 0.98 * paths[0]);
  EXPECT_LT(paths[1], 1.001 * paths[0]);
}

//------------------------------------------------------------------------------
// A ball pushed into the bottom of a V-shaped groove (two walls 40° apart,
// their line off the grid's axes) and along and across it, for 10 s at
// 240 Hz. Where the walls meet the sampled field folds: across the cells that
// straddle the line between their two halves its gradient is shorter than
// the distance's, and a sphere put back along it may go deeper instead. The
// ball is put back only when that brings it nearer its radius, and a sphere
// that could not be put back goes no deeper than where it is: it never comes
// more than 13 margins (1e-9 r each) inside its radius, however long it is
// pushed into the fold (without those two rules, 48 margins in these 10 s,
// and more the longer it is pushed).
TEST(Collision, ABallPushedIntoAFoldOfTheWallsGoesNoDeeper)
{
  const double half = 20.0 * M_PI / 180.0;
  // The groove opens along +y about its line, (x, z) = (0.013, 0.007), the
  // line along y; the walls' normals point into the groove.
  const Vec3 nLeft{ std::cos(half), std::sin(half), 0.0 };
  const Vec3 nRight{ -std::cos(half), std::sin(half), 0.0 };
  const Vec3 apex{ 0.013, -1.0, 0.0 };
  const int dims[3] = { 41, 41, 21 };
  const ScalarField groove = MakeField(dims, { -2.0, -1.5, -1.0 }, 0.1,
    [&](const Vec3& p)
    {
      const Vec3 q = p - apex;
      return std::max(0.0, std::min(Dot(q, nLeft), Dot(q, nRight)));
    });
  const double r = 0.2;
  const double margin = 1e-9 * r;
  Model m;
  ASSERT_EQ(m.SetParameters(Ballistic(1.0 / 240.0, r)), "");
  ASSERT_EQ(m.SetCollisionField(&groove), "");
  m.SetPose(apex + Vec3{ 0.0, 1.0, 0.0 }, Quat{});
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double deepest = 0.0;
  int contacts = 0;
  for (int step = 0; step < 2400; ++step)
  {
    if (step % 60 == 0)
    {
      // Down into the groove, and now along it, now across it.
      ASSERT_TRUE(m.SetDrivingForce({ 2.0 * unit(random), -6.0, 2.0 * unit(random) }));
    }
    m.Step();
    const double d = groove.Sample(m.GetPosition()) - r;
    deepest = std::min(deepest, d);
    contacts += m.GetInContact() ? 1 : 0;
    ASSERT_GE(d, -13.0 * margin) << "step " << step;
  }
  std::printf("in contact at %d steps of 2400; deepest %.3f margins\n", contacts, deepest / margin);
  EXPECT_GT(contacts, 1200);
}

//------------------------------------------------------------------------------
// The samples a move leaves (BodySamples) are the next move's start: each
// sphere's value and gradient at End that its cast's last cell gave, where
// SampleWithGradient would sample them again. Over chains of moves of a
// capsule and of a ball among boxes, short slides and long casts, every other
// one along a world axis, on a grid along the world's axes (where those walk
// one index axis) and on one turned off them: every sample kept is
// SampleWithGradient's at End to rounding (1e-12 in value, 1e-9 of the
// gradient), most of them are kept, and the chain that starts from them
// ends where the chain that samples every start ends.
TEST(Collision, TheSamplesAMoveLeavesAreTheFieldsAtItsEnd)
{
  const std::vector<Box> boxes{ { { -3.0, -3.0, -3.0 }, { 3.0, -1.2, 3.0 } },
    { { 0.9, -3.0, -3.0 }, { 3.0, 3.0, 3.0 } }, { { -0.4, -0.6, -0.3 }, { 0.1, -0.1, 0.2 } } };
  const int dims[3] = { 41, 41, 41 };
  ScalarField straight = MakeField(
    dims, { -2.0, -2.0, -2.0 }, 0.1, [&](const Vec3& p) { return BoxesDistance(p, boxes); });
  ScalarField turned = straight;
  turned.Direction = ToMatrix(ExpMap({ 0.35, 0.5, 0.0 }));
  turned.Origin = turned.Direction * straight.Origin;
  ASSERT_EQ(turned.Validate(), "");
  Body capsule;
  capsule.Radius = 0.2;
  capsule.Offsets = CapsuleOffsets(0.2, 1.2, 0.3, { 0.0, 1.0, 0.0 });
  Body ball;
  ball.Radius = 0.2;
  std::mt19937 random(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  long long kept = 0;
  long long spheres = 0;
  for (const ScalarField* field : { &straight, &turned })
  {
    for (int trial = 0; trial < 300; ++trial)
    {
      const Body& body = trial % 2 ? ball : capsule;
      Vec3 eye{ 0.4 * unit(random), 0.5 + 0.3 * unit(random), 0.8 * unit(random) };
      if (BodyClearance(*field, body, eye) < 0.0)
      {
        continue;
      }
      Vec3 sampled = eye;
      BodySamples samples;
      const double reach = trial % 3 == 0 ? 0.6 : 0.01;
      for (int step = 0; step < 20; ++step)
      {
        // Every other move along one of the world's axes: on the straight
        // grid, the walk of one index axis.
        Vec3 d = reach * Vec3{ unit(random), 0.3 * unit(random), unit(random) };
        if (step % 2 == 0)
        {
          const int axis = static_cast<int>(3.0 * (0.5 + 0.4999 * unit(random)));
          const double along = d[axis];
          d = {};
          d[axis] = along;
        }
        const Vec3 v = 10.0 * d;
        const BodyMove move = MoveBody(*field, body, 0.2, eye, d, v, &samples);
        const BodyMove fresh = MoveBody(*field, body, 0.2, sampled, d, v);
        ASSERT_LT(Norm(move.End - fresh.End), 1e-9) << trial << " step " << step;
        eye = move.End;
        sampled = fresh.End;
        ASSERT_TRUE(samples.Count == 0 || samples.Count == static_cast<int>(body.Offsets.size()));
        for (int i = 0; i < samples.Count; ++i)
        {
          ++spheres;
          if (!samples.Known[i])
          {
            continue;
          }
          ++kept;
          Vec3 g;
          const double value = field->SampleWithGradient(move.End + body.Offsets[i], g);
          ASSERT_NEAR(samples.Values[i], value, 1e-12) << trial << " step " << step;
          ASSERT_LT(Norm(samples.Gradients[i] - g), 1e-9 * (1.0 + Norm(g)))
            << trial << " step " << step << " sphere " << i;
        }
      }
    }
  }
  std::printf("%lld of %lld spheres' samples kept\n", kept, spheres);
  EXPECT_GT(kept, spheres / 2);
  EXPECT_GT(spheres, 20000);
}

//------------------------------------------------------------------------------
// Samples that did not come from a move: a caller's BodySamples whose kept
// values or gradients are NaN, infinite or overflow when squared are sampled
// again, so the move is the one that samples every start (its end, velocity
// and contact), for a capsule pushed along a wall and a ball driven into it.
TEST(Collision, SamplesThatAreNotFiniteAreSampledAgain)
{
  const std::vector<Box> boxes{ { { 0.9, -3.0, -3.0 }, { 3.0, 3.0, 3.0 } } };
  const int dims[3] = { 41, 41, 41 };
  const ScalarField field = MakeField(
    dims, { -2.0, -2.0, -2.0 }, 0.1, [&](const Vec3& p) { return BoxesDistance(p, boxes); });
  Body capsule;
  capsule.Radius = 0.2;
  capsule.Offsets = CapsuleOffsets(0.2, 1.2, 0.3, { 0.0, 1.0, 0.0 });
  Body ball;
  ball.Radius = 0.2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double big = 1e300;
  for (const Body* body : { &capsule, &ball })
  {
    const int count = static_cast<int>(body->Offsets.size());
    // From a little way off the wall, and from where a move into it left the
    // body resting on it (where the gradients kept decide the contact).
    const Vec3 off{ 0.69, 0.5, 0.0 };
    const Vec3 resting = MoveBody(field, *body, 0.2, off, { 0.3, 0.0, 0.0 }, {}).End;
    ASSERT_LT(BodyClearance(field, *body, resting), 1e-8 * body->Radius);
    for (int start = 0; start < 4; ++start)
    {
      const Vec3 eye = start < 2 ? off : resting;
      ASSERT_GE(BodyClearance(field, *body, eye), -1e-6 * body->Radius);
      const Vec3 d = start % 2 ? Vec3{ 0.3, 0.0, 0.0 } : Vec3{ 0.05, 0.0, 0.04 };
      const Vec3 v = 10.0 * d;
      const BodyMove fresh = MoveBody(field, *body, 0.2, eye, d, v);
      ASSERT_TRUE(fresh.Hit) << "start " << start;
      for (int poison = 0; poison < 5; ++poison)
      {
        BodySamples samples;
        samples.Count = count;
        for (int i = 0; i < count; ++i)
        {
          Vec3 g;
          samples.Values[i] = field.SampleWithGradient(eye + body->Offsets[i], g);
          samples.Gradients[i] = g;
          samples.Known[i] = true;
          switch (poison)
          {
            case 0: samples.Values[i] = nan; break;
            case 1: samples.Values[i] = -inf; break;
            case 2: samples.Gradients[i] = { nan, 0.0, 0.0 }; break;
            case 3: samples.Gradients[i] = { 0.0, inf, 0.0 }; break;
            default: samples.Gradients[i] = { big, big, big }; break;
          }
        }
        const BodyMove move = MoveBody(field, *body, 0.2, eye, d, v, &samples);
        EXPECT_LT(Norm(move.End - fresh.End), 1e-12) << "start " << start << " poison " << poison;
        EXPECT_LT(Norm(move.Velocity - fresh.Velocity), 1e-12)
          << "start " << start << " poison " << poison;
        EXPECT_EQ(move.Hit, fresh.Hit) << "start " << start << " poison " << poison;
        EXPECT_GE(BodyClearance(field, *body, move.End), -1e-6 * body->Radius)
          << "start " << start << " poison " << poison;
      }
    }
  }
}

//------------------------------------------------------------------------------
// Thin walls. The wall is one grid plane, i = 20 (x = 0): its points have
// distance 0 and the field grows by the spacing per point on either side. A
// sphere centre that crossed x = 0 would have passed through the sampled
// value 0 < threshold, which the exact search along the segment cannot miss
// (PhysCamCollision.h), at any speed and step.
TEST(Collision, ThinWallsAreNeverTunnelled)
{
  const int dims[3] = { 41, 21, 21 };
  const ScalarField sheet =
    MakeField(dims, { -2.0, -1.0, -1.0 }, 0.1, [](const Vec3& p) { return std::fabs(p.x); });
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double speed : { 1.0, 100.0, 1e4, 1e8 })
  {
    for (double h : StepSizes)
    {
      for (double r : { 0.01, 0.05, 0.25 })
      {
        Model m;
        ASSERT_EQ(m.SetParameters(Ballistic(h, r)), "");
        ASSERT_EQ(m.SetCollisionField(&sheet), "");
        m.SetPose({ -1.5, 0.3 * unit(random), 0.3 * unit(random) }, Quat{});
        m.SetLinearVelocity(speed * Normalized(Vec3{ 1.0, 0.2 * unit(random), 0.2 * unit(random) }));
        for (int step = 0; step < 200; ++step)
        {
          m.Step();
          ASSERT_LT(m.GetPosition().x, 0.0) << "speed " << speed << " h " << h << " r " << r;
          ASSERT_GE(sheet.Sample(m.GetPosition()), r - 1e-6);
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
// A move along one of the grid's axes (a foot dropped to the floor, a slide
// along a wall of the grid's axes) is walked by the cells' lines: along such
// a move the trilinear form is linear in each cell. Against random fields of
// random values, from starts inside the grid, on its cell faces and beyond
// its border, with moves along each axis both ways, out of the grid and back
// in, and thresholds at random and on a start's own value (less the margin a
// body keeps), under both
// outside policies, the fraction FreeFraction gives is
// - where the field, sampled at 4001 places along the move, first comes
//   below the threshold (to the sampling's step), or 1 when it never does;
// - never past it: the field at the fraction is at least the threshold, to
//   the rounding of Sample (1e-12), but where an outside value jumps at the
//   grid's border;
// - the fraction of the general walk, which a move takes when a second
//   component of it, of 1e-200 of its length, leaves it off the axis (to 1e-9).
TEST(Collision, AMoveAlongAGridAxisStopsWhereTheFieldFirstComesBelow)
{
  std::mt19937 random(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int crossings = 0;
  int free = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    ScalarField f;
    f.Dimensions[0] = 2 + trial % 5;
    f.Dimensions[1] = 2 + (trial / 5) % 4;
    f.Dimensions[2] = 2 + (trial / 20) % 3;
    f.Origin = { -0.3 * unit(random), 0.7 * unit(random), -2.0 * unit(random) };
    f.Spacing = { 0.1 + unit(random), 0.05 + unit(random), 0.2 + unit(random) };
    std::vector<double> values(static_cast<std::size_t>(f.GetNumberOfPoints()));
    for (double& v : values)
    {
      v = unit(random);
    }
    f.SetValues(std::move(values));
    f.AllowNegative = true;
    f.Outside = trial % 2 == 0 ? ScalarField::OutsidePolicy::Clamp
                               : ScalarField::OutsidePolicy::Default;
    f.OutsideValue = unit(random);
    ASSERT_EQ(f.Validate(), "");
    const int a = trial % 3;
    // A start in index units: anywhere, on a face (an integer), or beyond.
    Vec3 index;
    for (int b = 0; b < 3; ++b)
    {
      const double n = f.Dimensions[b] - 1;
      const int kind = static_cast<int>(4.0 * unit(random));
      index[b] = kind == 0 ? std::floor(unit(random) * (n + 1.0))
                           : (kind == 3 && b == a ? n * (1.2 + unit(random)) : n * unit(random));
    }
    const Vec3 start{ f.Origin.x + f.Spacing.x * index.x, f.Origin.y + f.Spacing.y * index.y,
      f.Origin.z + f.Spacing.z * index.z };
    Vec3 move;
    move[a] = (unit(random) < 0.5 ? -1.0 : 1.0) * (0.1 + 2.5 * unit(random)) *
      (f.Dimensions[a] - 1) * f.Spacing[a];
    const double here = f.Sample(start);
    // On the start's own value, less the margin a body keeps (MoveBody).
    const double threshold = trial % 7 == 0 ? here - 1e-9 : here * unit(random);
    const double s = FreeFraction(f, start, move, threshold);
    SCOPED_TRACE(::testing::Message()
      << "trial " << trial << (trial % 2 == 0 ? " clamped" : " outside value ")
      << (trial % 2 == 0 ? 0.0 : f.OutsideValue) << ", axis " << a << ", start at index ("
      << index.x << ", " << index.y << ", " << index.z << ") of (" << f.Dimensions[0] << ", "
      << f.Dimensions[1] << ", " << f.Dimensions[2] << "), move " << move[a] / f.Spacing[a]
      << " cells, threshold " << threshold << " where the start has " << here << ": " << s);
    ASSERT_GE(s, 0.0) << trial;
    ASSERT_LE(s, 1.0) << trial;
    // Under an outside value, the field jumps where the move comes into the
    // grid: a move stopped there stops on its border, as it comes in.
    const double at = (start[a] + s * move[a] - f.Origin[a]) / f.Spacing[a];
    const bool border = f.Outside == ScalarField::OutsidePolicy::Default &&
      (std::fabs(at) <= 1e-9 || std::fabs(at - (f.Dimensions[a] - 1)) <= 1e-9);
    if (!border)
    {
      EXPECT_GE(f.Sample(start + s * move), threshold - 1e-12) << trial;
    }
    constexpr int Samples = 4000;
    double first = 1.0;
    for (int i = 1; i <= Samples; ++i)
    {
      if (f.Sample(start + (static_cast<double>(i) / Samples) * move) < threshold - 1e-12)
      {
        first = static_cast<double>(i) / Samples;
        break;
      }
    }
    EXPECT_LE(s, first + 1e-12) << trial;
    if (first < 1.0)
    {
      ++crossings;
      EXPECT_GE(s, first - 1.0 / Samples - 1e-12) << trial;
    }
    else
    {
      ++free;
      EXPECT_EQ(s, 1.0) << trial;
    }
    Vec3 skew = move;
    skew[(a + 1) % 3] = 1e-200 * Norm(move);
    EXPECT_NEAR(FreeFraction(f, start, skew, threshold), s, 1e-9) << trial;
  }
  // Both outcomes were tried, many times.
  EXPECT_GT(crossings, 100);
  EXPECT_GT(free, 50);
}

//------------------------------------------------------------------------------
// Passive. Without input and friction the body's kinetic energy is constant in
// free flight (v' = 0); a contact only removes the velocity's normal part and
// shrinks the tangential one (|P v| <= |v|), so the energy can never rise:
// over random scenes of spheres and boxes and random throws it is
// non-increasing at every step (to rounding, 1e-12 relative).
TEST(Collision, ContactNeverAddsEnergy)
{
  std::mt19937 random(2026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int dims[3] = { 41, 41, 41 };
  for (int scene = 0; scene < 20; ++scene)
  {
    std::vector<Box> boxes;
    for (int b = 0; b < 6; ++b)
    {
      const Vec3 c{ 1.5 * unit(random), 1.5 * unit(random), 1.5 * unit(random) };
      const Vec3 e{ 0.1 + 0.4 * std::fabs(unit(random)), 0.1 + 0.4 * std::fabs(unit(random)),
        0.1 + 0.4 * std::fabs(unit(random)) };
      boxes.push_back({ c - e, c + e });
    }
    // The room's walls too: outside [-1.9, 1.9]³.
    boxes.push_back({ { -9, -9, -9 }, { -1.9, 9, 9 } });
    boxes.push_back({ { 1.9, -9, -9 }, { 9, 9, 9 } });
    boxes.push_back({ { -9, -9, -9 }, { 9, -1.9, 9 } });
    boxes.push_back({ { -9, 1.9, -9 }, { 9, 9, 9 } });
    boxes.push_back({ { -9, -9, -9 }, { 9, 9, -1.9 } });
    boxes.push_back({ { -9, -9, 1.9 }, { 9, 9, 9 } });
    const ScalarField field = MakeField(
      dims, { -2.0, -2.0, -2.0 }, 0.1, [&](const Vec3& p) { return BoxesDistance(p, boxes); });
    for (int throwing = 0; throwing < 5; ++throwing)
    {
      ModelParameters p = Ballistic(StepSizes[throwing % 4], 0.05 + 0.1 * std::fabs(unit(random)));
      p.WallFriction = throwing % 2 ? 0.3 : 0.0;
      Model m;
      ASSERT_EQ(m.SetParameters(p), "");
      ASSERT_EQ(m.SetCollisionField(&field), "");
      Vec3 start;
      do
      {
        start = { 1.6 * unit(random), 1.6 * unit(random), 1.6 * unit(random) };
      } while (field.Sample(start) < p.CollisionRadius + 0.01);
      m.SetPose(start, Quat{});
      m.SetLinearVelocity({ 20.0 * unit(random), 20.0 * unit(random), 20.0 * unit(random) });
      m.SetAngularVelocity({ unit(random), unit(random), unit(random) });
      double energy = m.GetKineticEnergy();
      int contacts = 0;
      for (int step = 0; step < 400; ++step)
      {
        m.Step();
        const double now = m.GetKineticEnergy();
        ASSERT_LE(now, energy * (1.0 + 1e-12) + 1e-300) << "scene " << scene << " step " << step;
        ASSERT_GE(field.Sample(m.GetPosition()), p.CollisionRadius - 1e-6);
        energy = now;
        contacts += m.GetInContact() ? 1 : 0;
      }
      EXPECT_GT(contacts, 0) << "a throw in a closed room meets its walls";
    }
  }
}

// Rotation is not touched by contact: the same spin with and without a wall.
TEST(Collision, ContactLeavesRotationAlone)
{
  const int dims[3] = { 41, 21, 21 };
  const ScalarField wall =
    MakeField(dims, { -2.0, -1.0, -1.0 }, 0.1, [](const Vec3& p) { return std::max(0.0, 1.0 - p.x); });
  ModelParameters p = Ballistic(1.0 / 240.0, 0.3);
  p.AngularViscousFriction = { 0.5, 0.5, 0.5 };
  Model with, without;
  with.SetParameters(p);
  without.SetParameters(p);
  ASSERT_EQ(with.SetCollisionField(&wall), "");
  for (Model* m : { &with, &without })
  {
    m->SetPose({ 0.0, 0.0, 0.0 }, Quat{});
    m->SetLinearVelocity({ 5.0, 1.0, 0.0 });
    m->SetAngularVelocity({ 0.3, -2.0, 1.0 });
    m->SetDrivingTorque({ 0.1, 0.2, -0.3 });
  }
  bool touched = false;
  for (int step = 0; step < 240; ++step)
  {
    with.Step();
    without.Step();
    touched = touched || with.GetInContact();
    const Quat a = with.GetOrientation();
    const Quat b = without.GetOrientation();
    ASSERT_TRUE(a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z);
  }
  EXPECT_TRUE(touched);
}

//------------------------------------------------------------------------------
// Stairs. A floor at y = 0 and, from x = 2, eight steps of 0.17 m risers and
// 0.28 m treads, then a landing at 1.36 m. The walker pushes forward at
// 1.2 m/s (F = k·v). Each rise (0.17 m) is below the step height (0.35 m):
// the capsule's lowest point clears the nose and the foot finds the higher
// tread. The legs are a critically damped spring that tracks the floor the
// foot sees: while climbing, the eye stays within 1 cm of its height above
// the tread under it (derivation: at 1.2 m/s a rise of 0.17 m comes over the
// foot's half radius, and with ω = 40 s⁻¹ the legs' error is about
// a/ω² plus the ramp's lag, a few millimetres, sampled where the foot is fully
// on a tread). Then the walker stands on the landing at the eye height.
// (The foot rolls over a nose: the floor it finds rises over half a radius,
// so the eye is lifted while the foot crosses the nose, not at once.)
TEST(Collision, StairsAreClimbedWithTheEyeHeightHeld)
{
  std::vector<Box> scene;
  scene.push_back({ { -3.0, -1.0, -3.0 }, { 12.0, 0.0, 3.0 } }); // the floor
  const double rise = 0.17;
  const double tread = 0.28;
  for (int s = 0; s < 8; ++s)
  {
    scene.push_back({ { 2.0 + s * tread, 0.0, -3.0 }, { 12.0, rise * (s + 1), 3.0 } });
  }
  const int dims[3] = { 201, 101, 41 };
  const ScalarField field = MakeField(
    dims, { -3.0, -1.0, -2.0 }, 0.05, [&](const Vec3& p) { return BoxesDistance(p, scene); });
  for (double h : { 1.0 / 240.0, 1.0 / 1000.0, 1.0 / 60.0 })
  {
    ModelParameters p = Walker(h);
    Model m;
    ASSERT_EQ(m.SetParameters(p), "");
    ASSERT_EQ(m.SetCollisionField(&field), "");
    m.SetPose({ 0.0, p.EyeHeight, 0.0 }, FacingPlusX());
    m.SetDrivingForce({ 0.0, 0.0, -6.0 * 1.2 });
    double worst = 0.0;
    int treadsChecked = 0;
    for (int step = 0; step < static_cast<int>(8.0 / h); ++step)
    {
      m.Step();
      const Vec3& x = m.GetPosition();
      // The tread under the eye, where the foot (r/2 = 0.125 m) is on it alone
      // (its front short of the next nose: within + 0.125 < 0.28) and the
      // legs have had 0.1 m at 1.2 m/s (3.3/ω) since the rise ended.
      const double along = x.x - 2.0;
      if (along > 0.0 && along < 8 * tread)
      {
        const int s = static_cast<int>(along / tread);
        const double within = along - s * tread;
        if (within > 0.12 && within < 0.155)
        {
          worst = std::max(worst, std::fabs(x.y - rise * (s + 1) - p.EyeHeight));
          ++treadsChecked;
        }
      }
    }
    EXPECT_GT(treadsChecked, 8) << "h " << h;
    EXPECT_LT(worst, 0.01) << "h " << h;
    const Vec3& x = m.GetPosition();
    EXPECT_GT(x.x, 2.0 + 8 * tread + 1.0) << "the walker reached the landing";
    EXPECT_NEAR(x.y, 8 * rise + p.EyeHeight, 1e-3) << "and stands on it";
    EXPECT_TRUE(m.GetOnFloor());
  }
}

// The foot is dropped from the capsule's lowest centre when the last move
// left every centre where the field is high enough (BodyMove::Lowest) for the
// column between them to be free; the floor it finds is the floor a foot
// dropped from the eye finds. A walker pushed about at random for 60 s among
// random boxes (steps it climbs, bars and slabs at every height, some of them
// between the capsule's spheres), with SetPose putting it now and then where
// a box is, half into it: at every step its floor distance is the one the
// whole drop from the eye gives (to 1e-9 m, both +inf when nothing is in
// reach), and on most steps the column was free, so the drop from the lowest
// centre was the one taken.
TEST(Collision, TheFootDroppedFromTheLowestSphereFindsTheFloorTheEyesDropFinds)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Box> scene;
  scene.push_back({ { -4.0, -1.0, -4.0 }, { 4.0, 0.0, 4.0 } }); // the floor
  for (int b = 0; b < 40; ++b)
  {
    // Half of them steps on the floor, up to the step height; the others
    // bars and slabs at any height.
    const bool step = b % 2 == 0;
    const Vec3 at{ -3.5 + 7.0 * unit(random), step ? 0.0 : 2.5 * unit(random),
      -3.5 + 7.0 * unit(random) };
    const Vec3 size{ 0.2 + 1.2 * unit(random), step ? 0.05 + 0.29 * unit(random) : 0.02 + 0.3 * unit(random),
      0.2 + 1.2 * unit(random) };
    scene.push_back({ at, at + size });
  }
  const int dims[3] = { 81, 41, 81 };
  const ScalarField field = MakeField(
    dims, { -4.0, -1.0, -4.0 }, 0.1, [&](const Vec3& p) { return BoxesDistance(p, scene); });
  const double h = 1.0 / 240.0;
  ModelParameters p = Walker(h);
  Model m;
  ASSERT_EQ(m.SetParameters(p), "");
  ASSERT_EQ(m.SetCollisionField(&field), "");
  m.SetPose({ 0.0, p.EyeHeight, 0.0 }, Quat{});
  const std::vector<Vec3> column =
    CapsuleOffsets(p.CollisionRadius, p.EyeHeight, p.StepHeight, p.WorldUp);
  const double foot = 0.5 * p.CollisionRadius;
  const double reach = 2.0 * p.EyeHeight + p.StepHeight + p.CollisionRadius;
  const double spacing = Norm(column[1] - column[0]);
  int steps = 0;
  int free = 0;
  int floors = 0;
  int raised = 0; // steps on a box, above the floor
  for (int step = 0; step < static_cast<int>(60.0 / h); ++step)
  {
    if (step % 240 == 0)
    {
      m.SetDrivingForce({ 12.0 * (unit(random) - 0.5), 0.0, 12.0 * (unit(random) - 0.5) });
    }
    if (step % 1500 == 700)
    {
      const Box& b = scene[1 + static_cast<std::size_t>(unit(random) * 39.0)];
      m.SetPose({ b.Lo.x, b.Lo.y + 0.5 * p.CollisionRadius, b.Lo.z }, Quat{});
    }
    m.Step();
    const Vec3 eye = m.GetPosition();
    const double threshold = std::min(foot, field.Sample(eye)) - 1e-9 * foot;
    const double s = FreeFraction(field, eye, -reach * p.WorldUp, threshold);
    const double expected =
      s < 1.0 ? s * reach + threshold : std::numeric_limits<double>::infinity();
    ++steps;
    if (std::isinf(expected))
    {
      ASSERT_TRUE(std::isinf(m.GetFloorDistance())) << step;
    }
    else
    {
      ++floors;
      raised += eye.y - expected > 0.04;
      ASSERT_NEAR(m.GetFloorDistance(), expected, 1e-9) << step;
    }
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& o : column)
    {
      lowest = std::min(lowest, field.Sample(eye + o));
    }
    free += lowest - 0.5 * spacing * field.GetSteepest() >= threshold + 1e-6 * p.CollisionRadius;
  }
  EXPECT_GT(floors, steps / 2);
  EXPECT_GT(raised, steps / 20) << "the walker stood on boxes";
  EXPECT_GT(free, steps / 2);
  EXPECT_LT(free, steps) << "some steps, next to a bar between the spheres, drop from the eye";
}

// A bar across the capsule's column, between two of its spheres, 0.117 m from
// its axis: the centres on either side are 0.13 m from it, above the foot's
// radius (0.125 m), but the column between them comes within 0.117 m, so a
// foot dropped from the eye stops on the bar. The spheres' least value (0.13)
// is too close to the foot's radius for the column to be free (it would need
// 0.125 + B·h, h half the spheres' spacing): the foot is dropped from the eye,
// and finds the bar (and then, as the legs lift the body, the floor the whole
// drop finds, step after step).
TEST(Collision, TheFootFindsABarBetweenTheCapsulesSpheres)
{
  const ModelParameters p = Walker(1.0 / 240.0);
  const std::vector<Vec3> column =
    CapsuleOffsets(p.CollisionRadius, p.EyeHeight, p.StepHeight, p.WorldUp);
  ASSERT_EQ(column.size(), 10u);
  const double middle = p.EyeHeight + 0.5 * (column[4].y + column[5].y);
  std::vector<Box> scene;
  scene.push_back({ { -1.0, -1.0, -1.0 }, { 1.0, 0.0, 1.0 } }); // the floor
  scene.push_back({ { 0.117, middle - 0.005, -1.0 }, { 0.127, middle + 0.005, 1.0 } });
  const int dims[3] = { 101, 221, 21 };
  const ScalarField field = MakeField(
    dims, { -0.5, -0.2, -0.1 }, 0.01, [&](const Vec3& x) { return BoxesDistance(x, scene); });
  Model m;
  ASSERT_EQ(m.SetParameters(p), "");
  ASSERT_EQ(m.SetCollisionField(&field), "");
  m.SetPose({ 0.0, p.EyeHeight, 0.0 }, Quat{});
  for (const Vec3& o : column)
  {
    ASSERT_GT(field.Sample(m.GetPosition() + o), 0.5 * p.CollisionRadius + 1e-3);
  }
  const double foot = 0.5 * p.CollisionRadius;
  const double reach = 2.0 * p.EyeHeight + p.StepHeight + p.CollisionRadius;
  for (int step = 0; step < 3; ++step)
  {
    m.Step();
    const Vec3 eye = m.GetPosition();
    const double threshold = std::min(foot, field.Sample(eye)) - 1e-9 * foot;
    const double s = FreeFraction(field, eye, -reach * p.WorldUp, threshold);
    ASSERT_LT(s, 1.0);
    EXPECT_NEAR(m.GetFloorDistance(), s * reach + threshold, 1e-9) << step;
    if (step == 0)
    {
      // The foot on the bar: its centre at most its radius above the bar's.
      EXPECT_LT(m.GetFloorDistance(), eye.y - middle + foot + 0.01) << "the bar is the floor";
    }
  }
}

// A 0.5 m box is higher than the step height (0.35 m): the capsule, whose
// lowest point is 0.35 m above the floor, meets its side, so it is a wall.
// The walker stops against it, on the floor at its eye height.
TEST(Collision, AHalfMetreBoxIsAWall)
{
  std::vector<Box> scene;
  scene.push_back({ { -3.0, -1.0, -3.0 }, { 6.0, 0.0, 3.0 } });
  scene.push_back({ { 2.0, 0.0, -1.0 }, { 3.0, 0.5, 1.0 } });
  const int dims[3] = { 121, 61, 41 };
  const ScalarField field = MakeField(
    dims, { -3.0, -1.0, -2.0 }, 0.05, [&](const Vec3& p) { return BoxesDistance(p, scene); });
  ModelParameters p = Walker(1.0 / 240.0);
  Model m;
  ASSERT_EQ(m.SetParameters(p), "");
  ASSERT_EQ(m.SetCollisionField(&field), "");
  m.SetPose({ 0.0, p.EyeHeight, 0.0 }, FacingPlusX());
  m.SetDrivingForce({ 0.0, 0.0, -6.0 * 1.2 });
  bool contact = false;
  for (int step = 0; step < 240 * 5; ++step)
  {
    m.Step();
    contact = contact || m.GetInContact();
  }
  EXPECT_TRUE(contact);
  // The capsule's lowest sphere (centre StepHeight + r = 0.6 m above the
  // floor) meets the box's top edge (0.5 m) first: it stops where that edge
  // is r from its centre, x = 2 - sqrt(r² - 0.1²).
  // (The edge's normal leans up, so the push lifts the body a little against
  // its legs: the lowest centre's height is taken from the eye's.)
  const Vec3& x = m.GetPosition();
  const double r = p.CollisionRadius;
  const double lowest = x.y - p.EyeHeight + p.StepHeight + r;
  const double stop = 2.0 - std::sqrt(r * r - std::pow(lowest - 0.5, 2));
  // The sampled field holds the lowest sphere at r exactly; the exact edge
  // distance is a cone about the edge, which trilinear samples 0.05 m apart
  // follow to spacing²·κ/8 = 0.0025·4/8 = 1.25e-3 (κ = 1/r, its curvature
  // at r), so the stop is that close to the geometric one.
  const Vec3 lowestCentre{ x.x, lowest, x.z };
  EXPECT_NEAR(field.Sample(lowestCentre), r, 1e-6);
  EXPECT_NEAR(x.x, stop, 1.25e-3) << "it walked up to the box";
  EXPECT_NEAR(x.y, p.EyeHeight, 1e-3);
}

//------------------------------------------------------------------------------
// Ledge. Held at rest with the eye H = eyeHeight + h above a floor, the body
// falls freely: y = H - g t²/2 reaches the standing height after
// t = sqrt(2h/g). The landing (the first step that ends on the floor) comes
// within one step after it. The legs then stop the fall: critically damped from e = 0 with
// the landing speed v = sqrt(2gh), the eye dips by at most v/(ω·e) and comes
// back to the eye height; after 10/ω more (0.25 s at ω = 40 s⁻¹) plus the
// settling to rounding, it stands at the eye height, at rest.
TEST(Collision, OffALedgeItFallsLandsAndStands)
{
  std::vector<Box> scene;
  scene.push_back({ { -3.0, -1.0, -3.0 }, { 6.0, 0.0, 3.0 } });
  scene.push_back({ { -3.0, 0.0, -3.0 }, { 0.0, 1.0, 3.0 } }); // a 1 m ledge ends at x = 0
  const int dims[3] = { 91, 101, 41 };
  const ScalarField field = MakeField(
    dims, { -3.0, -1.0, -2.0 }, 0.1, [&](const Vec3& p) { return BoxesDistance(p, scene); });
  const double g = 9.81;
  for (double h : StepSizes)
  {
    ModelParameters p = Walker(h);
    if (h == 0.1)
    {
      continue; // a step longer than the legs' time constant: no settle time to check
    }
    Model m;
    ASSERT_EQ(m.SetParameters(p), "");
    ASSERT_EQ(m.SetCollisionField(&field), "");
    const double drop = 1.0;
    m.SetPose({ 1.5, p.EyeHeight + drop, 0.0 }, FacingPlusX());
    long long landed = -1;
    for (long long step = 1; step < static_cast<long long>(3.0 / h); ++step)
    {
      m.Step();
      if (landed < 0 && m.GetOnFloor())
      {
        landed = step;
      }
    }
    ASSERT_GT(landed, 0);
    const double expected = std::sqrt(2.0 * drop / g);
    EXPECT_GE(landed * h, expected - 1e-9) << "h " << h;
    EXPECT_LT(landed * h, expected + h) << "h " << h;
    EXPECT_NEAR(m.GetPosition().y, p.EyeHeight, 1e-6);
    EXPECT_FALSE(m.IsSettling());
    EXPECT_LT(Norm(m.GetLinearVelocity()), 1e-6);

    // Walking off the ledge: from the upper floor, forward, it falls the
    // metre, lands and stands on the ground at its eye height.
    Model w;
    ASSERT_EQ(w.SetParameters(p), "");
    ASSERT_EQ(w.SetCollisionField(&field), "");
    w.SetPose({ -1.0, 1.0 + p.EyeHeight, 0.0 }, FacingPlusX());
    w.SetDrivingForce({ 0.0, 0.0, -6.0 * 1.2 });
    bool fell = false;
    for (long long step = 0; step < static_cast<long long>(3.0 / h); ++step)
    {
      w.Step();
      fell = fell || !w.GetOnFloor();
    }
    w.SetDrivingForce({});
    for (long long step = 0; step < static_cast<long long>(2.0 / h); ++step)
    {
      w.Step();
    }
    EXPECT_TRUE(fell);
    EXPECT_GT(w.GetPosition().x, 0.0);
    EXPECT_NEAR(w.GetPosition().y, p.EyeHeight, 1e-6) << "h " << h;
  }
}

//------------------------------------------------------------------------------
// Schedules. Contact and floors are inside the fixed step, so Advance with
// any frame schedule (30, 60, 144 Hz, jittered) runs the same steps with the
// same inputs: the trajectory is bit-identical to stepping directly.
TEST(Collision, SameTrajectoryAtAnyFrameSchedule)
{
  std::vector<Box> scene;
  scene.push_back({ { -3.0, -1.0, -3.0 }, { 8.0, 0.0, 3.0 } });
  for (int s = 0; s < 4; ++s)
  {
    scene.push_back({ { 1.0 + 0.28 * s, 0.0, -3.0 }, { 8.0, 0.17 * (s + 1), 3.0 } });
  }
  scene.push_back({ { 3.0, 0.0, 0.5 }, { 4.0, 3.0, 3.0 } }); // a wall to slide along
  const int dims[3] = { 111, 81, 61 };
  const ScalarField field = MakeField(
    dims, { -3.0, -1.0, -3.0 }, 0.1, [&](const Vec3& p) { return BoxesDistance(p, scene); });
  ModelParameters p = Walker(1.0 / 240.0);
  auto start = [&](Model& m) {
    ASSERT_EQ(m.SetParameters(p), "");
    ASSERT_EQ(m.SetCollisionField(&field), "");
    m.SetPose({ -1.0, p.EyeHeight + 0.3, 0.0 }, ExpMap({ 0.0, -0.4 * M_PI, 0.0 }));
    m.SetDrivingForce({ 1.0, 0.0, -8.0 });
    m.SetDrivingTorque({ 0.0, 0.05, 0.0 });
  };
  // Reference: 6 s of direct steps.
  Model reference;
  start(reference);
  const long long steps = 6 * 240;
  for (long long i = 0; i < steps; ++i)
  {
    reference.Step();
  }
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(0.2, 1.8);
  for (double hz : { 30.0, 60.0, 144.0, 0.0 })
  {
    Model m;
    start(m);
    double remaining = 6.0;
    long long frames = 0;
    while (m.GetStepCount() < steps)
    {
      const double frame = hz > 0.0 ? 1.0 / hz : jitter(random) / 90.0;
      // The last frame stops at the same total (a schedule of whole steps).
      const double dt = std::min(frame, remaining);
      ASSERT_GE(m.Advance(dt), 0);
      remaining -= dt;
      if (remaining <= 0.0 && m.GetStepCount() < steps)
      {
        m.Advance((steps - m.GetStepCount()) * p.TimeStep);
      }
      ++frames;
    }
    ASSERT_EQ(m.GetStepCount(), steps) << hz;
    const Vec3 a = m.GetPosition();
    const Vec3 b = reference.GetPosition();
    EXPECT_EQ(0, std::memcmp(&a, &b, sizeof(Vec3))) << "hz " << hz << " frames " << frames;
    const Vec3 va = m.GetLinearVelocity();
    const Vec3 vb = reference.GetLinearVelocity();
    EXPECT_EQ(0, std::memcmp(&va, &vb, sizeof(Vec3)));
  }
  EXPECT_GT(reference.GetPosition().y, p.EyeHeight + 0.3) << "the path climbed";
}

//------------------------------------------------------------------------------
// Bad input: a collision field with a NaN, and body parameters out of range,
// are refused with what is wrong, and the model keeps what it had.
TEST(Collision, BadInputIsRefused)
{
  const int dims[3] = { 4, 4, 4 };
  ScalarField f = MakeField(dims, {}, 1.0, [](const Vec3& p) { return p.x; });
  std::vector<double> values(64, 1.0);
  values[5] = std::nan("");
  f.SetValues(values);
  Model m;
  const std::string e = m.SetCollisionField(&f);
  EXPECT_NE(e.find("is nan: values must be finite"), std::string::npos) << e;
  EXPECT_EQ(m.GetCollisionField(), nullptr);

  const auto refused = [](void (*change)(ModelParameters&), const char* name) {
    ModelParameters p;
    change(p);
    const std::string error = ValidateParameters(p);
    EXPECT_EQ(error.rfind(name, 0), 0u) << error;
  };
  refused([](ModelParameters& p) { p.CollisionRadius = -1.0; }, "CollisionRadius");
  refused([](ModelParameters& p) { p.CollisionRadius = std::nan(""); }, "CollisionRadius");
  refused([](ModelParameters& p) { p.Gravity = 1e300; }, "Gravity");
  refused([](ModelParameters& p) { p.WallFriction = -0.1; }, "WallFriction");
  refused([](ModelParameters& p) { p.LegFrequency = 0.0; }, "LegFrequency");
  refused([](ModelParameters& p) { p.EyeHeight = INFINITY; }, "EyeHeight");
  refused(
    [](ModelParameters& p) {
      p.EyeHeight = 1.0;
      p.StepHeight = 2.0;
    },
    "StepHeight");
  ModelParameters p;
  p.CollisionRadius = 4.9e-324; // a denormal radius is a radius
  EXPECT_EQ(ValidateParameters(p), "");
}

//------------------------------------------------------------------------------
// The distance field (PhysCamDistanceField.h) against brute force: every grid
// point's distance to every triangle. Within the exact band the field is the
// exact distance, up to the float it is stored in (relative 2⁻²⁴ = 6e-8);
// beyond it, never below the exact distance (it is the distance to a real
// triangle) and less than the half cell diagonal r above it.
namespace
{
struct Soup
{
  TriangleMesh Mesh;
  Grid Box;
};

// Appends count triangles of three random corners each, within size of a
// random centre in [-0.7, 0.7]³ (none shares a corner: a soup of open edges).
void AddRandomTriangles(TriangleMesh& mesh, int count, double size, std::mt19937& random)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int t = 0; t < count; ++t)
  {
    const Vec3 centre{ 0.7 * unit(random), 0.7 * unit(random), 0.7 * unit(random) };
    const std::int64_t b = static_cast<std::int64_t>(mesh.Points.size());
    for (int v = 0; v < 3; ++v)
    {
      mesh.Points.push_back(centre + size * Vec3{ unit(random), unit(random), unit(random) });
    }
    mesh.Triangles.push_back({ b, b + 1, b + 2 });
  }
}


// The two tiers' promise (PhysCamDistanceField.h): within the band (asked,
// and at least 3 cells) the exact distance to float precision; beyond it,
// never below the exact distance and less than r (the half cell diagonal)
// above it, for every point whose nearest surface point lies within the
// grid's box. Returns the worst error beyond the band, in r.
double CheckAgainstBruteForceDistance(const Soup& soup, double asked, const char* what)
{
  std::vector<float> field;
  DistanceFieldOptions options;
  options.ExactBand = asked;
  options.Threads = 2;
  EXPECT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, field, nullptr, options)) << what;
  const Grid& g = soup.Box;
  const double r = 0.5 * Norm(g.Spacing);
  const double band = DistanceFieldBand(g, asked);
  EXPECT_GE(band, 3.0 * std::max(g.Spacing.x, std::max(g.Spacing.y, g.Spacing.z))) << what;
  EXPECT_GE(band, asked) << what;
  const Vec3 last = g.Origin +
    Vec3{ g.Spacing.x * (g.Dimensions[0] - 1), g.Spacing.y * (g.Dimensions[1] - 1),
      g.Spacing.z * (g.Dimensions[2] - 1) };
  const BruteForceNearBound exactDistance(soup.Mesh);
  double worst = 0.0;
  std::int64_t n = 0;
  std::int64_t inBand = 0;
  std::int64_t beyond = 0;
  for (int k = 0; k < g.Dimensions[2]; ++k)
  {
    for (int j = 0; j < g.Dimensions[1]; ++j)
    {
      for (int i = 0; i < g.Dimensions[0]; ++i, ++n)
      {
        const Vec3 p = g.Origin + Vec3{ g.Spacing.x * i, g.Spacing.y * j, g.Spacing.z * k };
        const double got = field[static_cast<size_t>(n)];
        Vec3 foot;
        const double exact = exactDistance.Distance(p, got, &foot);
        if (exact <= band)
        {
          ++inBand;
          if (std::fabs(got - exact) > 1e-7 * std::max(1.0, exact))
          {
            ADD_FAILURE() << what << " point " << n << ": " << got << " in the band, exact " << exact;
            return worst;
          }
          continue;
        }
        // Beyond the band: a distance to a triangle of the mesh, never below.
        if (got < exact - 1e-7 * std::max(1.0, exact))
        {
          ADD_FAILURE() << what << " point " << n << ": " << got << " below the exact " << exact;
          return worst;
        }
        bool footInside = true;
        for (int a = 0; a < 3; ++a)
        {
          footInside = footInside && foot[a] >= g.Origin[a] && foot[a] <= last[a];
        }
        if (footInside)
        {
          ++beyond;
          worst = std::max(worst, (got - exact) / r);
        }
      }
    }
  }
  EXPECT_LT(worst, 1.0) << what << ": beyond the band, up to " << worst << " r above the exact";
  EXPECT_GT(inBand, 0) << what;
  EXPECT_GT(beyond, 0) << what;
  return worst;
}
} // namespace

TEST(DistanceField, ExactInTheBandAndCloseBeyondOnTriangleSoups)
{
  std::mt19937 random(5);
  double worst = 0.0;
  for (int trial = 0; trial < 12; ++trial)
  {
    Soup soup;
    // Large and small ones.
    AddRandomTriangles(soup.Mesh, 1 + trial * 4, trial % 3 == 0 ? 1.0 : 0.2, random);
    soup.Box.Dimensions[0] = 21 + trial % 3;
    soup.Box.Dimensions[1] = 19;
    soup.Box.Dimensions[2] = 23;
    soup.Box.Origin = { -1.2, -1.1, -1.3 };
    soup.Box.Spacing = { 0.12, 0.125, 0.115 };
    // The default band (3 cells) and the band of a body of radius 0.25
    // plus two cell diagonals.
    worst = std::max(worst,
      CheckAgainstBruteForceDistance(soup, 0.0, ("soup " + std::to_string(trial)).c_str()));
    worst = std::max(worst,
      CheckAgainstBruteForceDistance(
        soup, 0.25 + 2.0 * Norm(soup.Box.Spacing), ("soup (body's band) " + std::to_string(trial)).c_str()));
  }
  // Measured: 0.42 r at worst.
  RecordProperty("worst_beyond_band_in_r", std::to_string(worst));
}

// Closed surfaces folded around the grid's points: spheres with bumps (a
// radius 1 + a·sin(fθ)·sin(fφ) + (a/2)·cos(3θ + 1)·sin(2φ + 0.5) over θ, φ,
// as a mesh of rings). Seen from inside and just beyond the band, many
// hollows of the surface are nearly as near as the nearest, so a walk on the
// mesh can end in one that is not it: the field must still be within 0.1 r of
// brute force there (before the walk's last look around its triangle's
// corners and the rounds' walks from the neighbours' triangles, these were up
// to 0.73 r off, on hundreds of points each).
namespace
{
Soup BumpySphere(int rings, int points, double amplitude, int frequency)
{
  Soup soup;
  TriangleMesh& m = soup.Mesh;
  const double pi = 3.14159265358979323846;
  m.Points.push_back({ 0.0, 0.0, 1.0 });
  for (int i = 1; i < rings; ++i)
  {
    for (int j = 0; j < 2 * rings; ++j)
    {
      const double theta = pi * i / rings;
      const double phi = pi * j / rings;
      const double radius = 1.0 + amplitude * std::sin(frequency * theta) * std::sin(frequency * phi) +
        0.5 * amplitude * std::cos(3.0 * theta + 1.0) * std::sin(2.0 * phi + 0.5);
      m.Points.push_back({ radius * std::sin(theta) * std::cos(phi),
        radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta) });
    }
  }
  m.Points.push_back({ 0.0, 0.0, -1.0 });
  const auto at = [rings](int i, int j)
  { return static_cast<std::int64_t>(1 + (i - 1) * 2 * rings + j % (2 * rings)); };
  const std::int64_t south = static_cast<std::int64_t>(m.Points.size()) - 1;
  for (int j = 0; j < 2 * rings; ++j)
  {
    m.Triangles.push_back({ 0, at(1, j), at(1, j + 1) });
    m.Triangles.push_back({ south, at(rings - 1, j + 1), at(rings - 1, j) });
  }
  for (int i = 1; i + 1 < rings; ++i)
  {
    for (int j = 0; j < 2 * rings; ++j)
    {
      m.Triangles.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1) });
      m.Triangles.push_back({ at(i, j), at(i + 1, j + 1), at(i, j + 1) });
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    soup.Box.Dimensions[a] = points;
  }
  soup.Box.Origin = { -1.5, -1.5, -1.5 };
  const double spacing = 3.0 / (points - 1);
  soup.Box.Spacing = { spacing, spacing, spacing };
  return soup;
}
} // namespace

TEST(DistanceField, CloseBeyondTheBandOnFoldedClosedSurfaces)
{
  // Rings, grid points along each axis, amplitude, frequency: 3 480 to
  // 57 120 triangles, 32³ to 48³. The last three have folds whose nearest
  // hollow, seen from inside, is narrower than a cell. With the nearest band
  // point's triangle alone, the far tier was up to 0.91 r off on them; with
  // the face neighbours' too, up to 0.40 r.
  const int cases[6][2] = { { 30, 48 }, { 60, 32 }, { 80, 32 }, { 100, 40 }, { 100, 48 },
    { 120, 40 } };
  const double amplitude[6] = { 0.25, 0.3, 0.3, 0.3, 0.2, 0.35 };
  const int frequency[6] = { 4, 7, 9, 12, 11, 15 };
  double worst = 0.0;
  for (int c = 0; c < 6; ++c)
  {
    const Soup soup = BumpySphere(cases[c][0], cases[c][1], amplitude[c], frequency[c]);
    EXPECT_EQ(CheckClosed(soup.Mesh), "");
    worst = std::max(
      worst, CheckAgainstBruteForceDistance(soup, 0.0, ("bumpy sphere " + std::to_string(c)).c_str()));
  }
  RecordProperty("worst_beyond_band_in_r", std::to_string(worst));
}

// Far from the surface (40 half cell diagonals r and more), the far tier
// takes a point's distance from the lattice of every second point: the
// distance to the nearest foot of its cell's corners. Against the far tier
// that tries each point's own triangles, on surfaces with the features that
// could break it (a cube's sharp edges and corners, a bumpy sphere seen from
// outside, a sphere seen from inside around its centre, where the feet fan
// out, signed), and on grids with odd and even sides: every point whose
// value differs is never below brute force and at most 0.1 r above it
// beyond the worst error of its cell's corners, with the sign of the far
// tier's (measured: 0.018 r at most); and the field is the same to the bit
// on 1, 2 and 3 threads.
namespace
{
// The grid of points[a] points along each axis a over [-half, half]³.
Grid CentredGrid(double half, const std::array<int, 3>& points)
{
  Grid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.Dimensions[a] = points[static_cast<std::size_t>(a)];
    grid.Origin[a] = -half;
    grid.Spacing[a] = 2.0 * half / (points[static_cast<std::size_t>(a)] - 1);
  }
  return grid;
}

// A closed cube of half side half about the origin, on box.
Soup Cube(double half, const Grid& box)
{
  Soup soup;
  soup.Box = box;
  for (int c = 0; c < 8; ++c)
  {
    soup.Mesh.Points.push_back(
      { c & 1 ? half : -half, c & 2 ? half : -half, c & 4 ? half : -half });
  }
  // Each face's two triangles, turned outward.
  const std::int64_t faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& f : faces)
  {
    soup.Mesh.Triangles.push_back({ f[0], f[1], f[2] });
    soup.Mesh.Triangles.push_back({ f[0], f[2], f[3] });
  }
  return soup;
}

// The far tier from the lattice against the one without it, on soup: the
// number of points whose values differ.
std::int64_t CheckTheLattice(const Soup& soup, bool signedField, const char* what)
{
  DistanceFieldOptions options;
  options.Signed = signedField;
  options.Threads = 2;
  std::vector<float> lattice, own, one, three;
  EXPECT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, lattice, nullptr, options)) << what;
  options.Threads = 1;
  EXPECT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, one, nullptr, options)) << what;
  options.Threads = 3;
  EXPECT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, three, nullptr, options)) << what;
  options.FarFromLattice = false;
  EXPECT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, own, nullptr, options)) << what;
  EXPECT_EQ(DifferingValues(lattice, one), 0u) << what << ": 2 threads against 1";
  EXPECT_EQ(DifferingValues(lattice, three), 0u) << what << ": 2 threads against 3";
  const Grid& g = soup.Box;
  const double r = 0.5 * Norm(g.Spacing);
  const double band = DistanceFieldBand(g, 0.0);
  const BruteForceNearBound exactDistance(soup.Mesh);
  std::vector<double> exactAt(lattice.size(), -1.0);
  const auto exact = [&](std::int64_t n)
  {
    double& e = exactAt[static_cast<std::size_t>(n)];
    if (e < 0.0)
    {
      e = exactDistance.Distance(g.Point(n), std::fabs(own[static_cast<std::size_t>(n)]));
    }
    return e;
  };
  const std::int64_t nx = g.Dimensions[0];
  const std::int64_t plane = nx * g.Dimensions[1];
  std::int64_t differ = 0;
  std::int64_t beyond = 0;
  double worst = 0.0;
  for (std::int64_t n = 0; n < static_cast<std::int64_t>(lattice.size()); ++n)
  {
    const float got = lattice[static_cast<std::size_t>(n)];
    const float theirs = own[static_cast<std::size_t>(n)];
    beyond += std::fabs(theirs) > band ? 1 : 0;
    if (got == theirs)
    {
      continue;
    }
    ++differ;
    // The corners of the lattice's cell that the point is in: the bound is
    // 0.1 r above the worst of their own errors.
    const std::int64_t ijk[3] = { n % nx, (n / nx) % g.Dimensions[1], n / plane };
    std::int64_t low[3];
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min<std::int64_t>(ijk[a] / 2, (g.Dimensions[a] - 1) / 2 - 1) * 2;
    }
    double cornerError = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      const std::int64_t m = (low[0] + (c & 1 ? 2 : 0)) + nx * (low[1] + (c & 2 ? 2 : 0)) +
        plane * (low[2] + (c & 4 ? 2 : 0));
      cornerError = std::max(cornerError, std::fabs(lattice[static_cast<std::size_t>(m)]) - exact(m));
    }
    const double e = exact(n);
    if (!(std::fabs(got) >= e - 1e-7 * std::max(1.0, e)) || !(std::fabs(got) <= e + cornerError + 0.1 * r) ||
      (got < 0.0f) != (theirs < 0.0f))
    {
      ADD_FAILURE() << what << " point " << n << ": " << got << " from the lattice, " << theirs
                    << " from its triangles, exact " << e << ", its corners up to " << cornerError / r
                    << " r above";
      return differ;
    }
    worst = std::max(worst, (std::fabs(got) - e - cornerError) / r);
  }
  // Where the nearest foot is on the point's own nearest feature (a face's
  // plane, a vertex) the two values are the same float: the points that
  // differ are those where the lattice's foot is another.
  EXPECT_GT(differ, 1000) << what << ": " << differ << " of " << beyond << " far points";
  std::cout << what << ": " << differ << " of " << beyond << " far points from the lattice, at most "
            << worst << " r above their corners' worst" << std::endl;
  return differ;
}
} // namespace

TEST(DistanceField, FarFromTheSurfaceTheLatticeKeepsTheFarTiersBound)
{
  const Grid odd = CentredGrid(12.0, { 81, 81, 81 });
  CheckTheLattice(Cube(1.0, odd), false, "a cube");
  CheckTheLattice(Cube(1.3, CentredGrid(12.0, { 82, 79, 80 })), true,
    "a cube, signed, on a grid of even and odd sides");
  Soup bumpy = BumpySphere(30, 81, 0.25, 4);
  bumpy.Box = odd;
  CheckTheLattice(bumpy, false, "a bumpy sphere seen from outside");
  // A sphere of radius 10 seen from inside, on a grid of 106 points a side
  // (r = 0.17): within 3 of its centre, the corners are 40 r from it.
  Soup inside = BumpySphere(30, 106, 0.0, 1);
  for (Vec3& x : inside.Mesh.Points)
  {
    x = 10.0 * x;
  }
  inside.Box = CentredGrid(10.5, { 106, 106, 106 });
  CheckTheLattice(inside, true, "a sphere seen from inside, signed");
}

// An ExactBand wider than the grid puts every grid point in the band: each
// asks the tree for its nearest triangle. The band looks at abort and
// progress every 64 rows of the grid (32 × 32 rows here, on one thread: 16
// looks), and an abort asked at its first look is taken there: nothing
// reports after it.
// The boundary of a blob of cells (a union of random boxes of them), moved
// 0.3 of a cell along each axis: each square face between a cell in the blob
// and one out of it, two triangles, lies in one cell of the grid, as a
// volume's contoured boundary does, closed and turned outward.
Soup CellBlob(std::mt19937& random, const int dims[3])
{
  Soup soup;
  for (int a = 0; a < 3; ++a)
  {
    soup.Box.Dimensions[a] = dims[a];
  }
  soup.Box.Origin = { -0.7, 0.2, -1.1 };
  soup.Box.Spacing = { 0.1, 0.12, 0.09 };
  const auto index = [&](int i, int j, int k)
  { return (static_cast<std::int64_t>(k) * dims[1] + j) * dims[0] + i; };
  std::vector<char> inside(static_cast<size_t>(dims[0]) * dims[1] * dims[2], 0);
  // Boxes about one common cell, the blob's core.
  int core[3];
  for (int a = 0; a < 3; ++a)
  {
    core[a] = dims[a] / 2 + static_cast<int>(random() % 5u) - 2;
  }
  for (int box = 0; box < 4; ++box)
  {
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::max(2, core[a] - static_cast<int>(random() % 7u));
      hi[a] = std::min(dims[a] - 3, core[a] + static_cast<int>(random() % 7u));
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          inside[static_cast<size_t>(index(i, j, k))] = 1;
  }
  // A corner (i, j, k) of the cells, as a point of the mesh (one for each).
  std::vector<std::int64_t> point(static_cast<size_t>(dims[0] + 1) * (dims[1] + 1) * (dims[2] + 1), -1);
  const auto corner = [&](int i, int j, int k)
  {
    std::int64_t& id = point[static_cast<size_t>(
      (static_cast<std::int64_t>(k) * (dims[1] + 1) + j) * (dims[0] + 1) + i)];
    if (id < 0)
    {
      id = static_cast<std::int64_t>(soup.Mesh.Points.size());
      const Grid& g = soup.Box;
      soup.Mesh.Points.push_back({ g.Origin.x + g.Spacing.x * (i + 0.3),
        g.Origin.y + g.Spacing.y * (j + 0.3), g.Origin.z + g.Spacing.z * (k + 0.3) });
    }
    return id;
  };
  for (int k = 1; k < dims[2] - 1; ++k)
    for (int j = 1; j < dims[1] - 1; ++j)
      for (int i = 1; i < dims[0] - 1; ++i)
      {
        if (!inside[static_cast<size_t>(index(i, j, k))])
        {
          continue;
        }
        // The cell spans corners (i..i+1, j..j+1, k..k+1); each face to a
        // cell outside, its corners counter-clockwise seen from outside.
        const int c[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          for (int side = 0; side < 2; ++side)
          {
            int n[3] = { i, j, k };
            n[a] += side == 0 ? -1 : 1;
            if (inside[static_cast<size_t>(index(n[0], n[1], n[2]))])
            {
              continue;
            }
            const int b = (a + 1) % 3;
            const int d = (a + 2) % 3;
            int q[4][3];
            for (int v = 0; v < 4; ++v)
            {
              q[v][a] = c[a] + side;
              q[v][b] = c[b] + (v == 1 || v == 2 ? 1 : 0);
              q[v][d] = c[d] + (v >= 2 ? 1 : 0);
            }
            std::int64_t id[4];
            for (int v = 0; v < 4; ++v)
            {
              id[v] = corner(q[v][0], q[v][1], q[v][2]);
            }
            if (side == 1)
            {
              soup.Mesh.Triangles.push_back({ id[0], id[1], id[2] });
              soup.Mesh.Triangles.push_back({ id[0], id[2], id[3] });
            }
            else
            {
              soup.Mesh.Triangles.push_back({ id[0], id[2], id[1] });
              soup.Mesh.Triangles.push_back({ id[0], id[3], id[2] });
            }
          }
        }
      }
  return soup;
}

// Triangles that each lie in one cell, a few to a cell (a volume's boundary),
// are found by the cells near a point instead of by the tree: the same field,
// to the bit, exact in the band against brute force, signed (when the blob is
// a closed manifold) or not; a soup of large triangles is left to the tree.
TEST(DistanceField, TrianglesBinnedInTheirCellsGiveTheTreesField)
{
  std::mt19937 random(17);
  const int dims[3] = { 26, 22, 30 };
  int closedOnes = 0;
  for (int trial = 0; trial < 6; ++trial)
  {
    const Soup soup = CellBlob(random, dims);
    // Signed where the blob's boundary is a closed manifold (boxes that meet
    // along an edge alone make it not one).
    const bool closed = CheckClosed(soup.Mesh).empty();
    closedOnes += closed ? 1 : 0;
    EXPECT_TRUE(fields::TrianglesBinInCells(soup.Mesh, soup.Box, 0.05, 2)) << trial;
    for (const bool sign : { false, true })
    {
      if (sign && !closed)
      {
        continue;
      }
      std::vector<float> binned, tree;
      DistanceFieldOptions options;
      options.Threads = 2;
      options.Signed = sign;
      ASSERT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, binned, nullptr, options));
      options.BinTriangles = false;
      ASSERT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, tree, nullptr, options));
      ASSERT_EQ(binned.size(), tree.size());
      EXPECT_EQ(DifferingValues(binned, tree), 0u) << "trial " << trial << (sign ? " signed" : "");
    }
    CheckAgainstBruteForceDistance(soup, 0.0, ("blob " + std::to_string(trial)).c_str());
  }
  EXPECT_GE(closedOnes, 3);
  Soup large;
  AddRandomTriangles(large.Mesh, 20, 1.0, random);
  large.Box = CellBlob(random, dims).Box;
  EXPECT_FALSE(fields::TrianglesBinInCells(large.Mesh, large.Box, 0.05, 2));
}

// What a search's regions must not miss, added to a blob of cells (every
// triangle still within its cell): exact copies of triangles (ties at every
// point), fins along edges (three triangles on one edge), triangles with two
// corners at one place and with three on a line, triangles cut loose onto
// copies of their corners (open borders, vertices repeated at one place),
// and a flat patch on a plane of the grid's points (points on the surface,
// and points as near to a dozen triangles).
void AddAwkwardTriangles(Soup& soup, std::mt19937& random)
{
  TriangleMesh& m = soup.Mesh;
  const Grid& g = soup.Box;
  const std::size_t blob = m.Triangles.size();
  const auto any = [&]() { return m.Triangles[random() % blob]; };
  for (int n = 0; n < 4; ++n)
  {
    m.Triangles.push_back(any());
  }
  for (int n = 0; n < 4; ++n)
  {
    const auto t = any();
    const Vec3& a = m.Points[static_cast<size_t>(t[0])];
    const Vec3& b = m.Points[static_cast<size_t>(t[1])];
    Vec3 tip = 0.5 * (a + b);
    tip[static_cast<int>(random() % 3u)] += 0.3 * g.Spacing[static_cast<int>(random() % 3u)];
    m.Points.push_back(tip);
    m.Triangles.push_back({ t[0], t[1], static_cast<std::int64_t>(m.Points.size() - 1) });
  }
  for (int n = 0; n < 3; ++n)
  {
    const auto t = any();
    m.Triangles.push_back({ t[0], t[0], t[1] });
    m.Points.push_back(0.5 * (m.Points[static_cast<size_t>(t[1])] + m.Points[static_cast<size_t>(t[2])]));
    m.Triangles.push_back({ t[1], static_cast<std::int64_t>(m.Points.size() - 1), t[2] });
  }
  for (int n = 0; n < 4; ++n)
  {
    auto& t = m.Triangles[random() % blob];
    for (std::int64_t& v : t)
    {
      m.Points.push_back(m.Points[static_cast<size_t>(v)]);
      v = static_cast<std::int64_t>(m.Points.size() - 1);
    }
  }
  const int k = 3;
  for (int j = 1; j < 7; ++j)
  {
    for (int i = 1; i < 7; ++i)
    {
      const std::int64_t first = static_cast<std::int64_t>(m.Points.size());
      m.Points.push_back(g.Point(i, j, k));
      m.Points.push_back(g.Point(i + 1, j, k));
      m.Points.push_back(g.Point(i, j + 1, k));
      m.Points.push_back(g.Point(i + 1, j + 1, k));
      m.Triangles.push_back({ first, first + 1, first + 3 });
      m.Triangles.push_back({ first, first + 3, first + 2 });
    }
  }
}

// The points whose distance (to the bit) or nearest triangle differ.
std::int64_t CountDiffering(const std::vector<float>& distance,
  const std::vector<std::int32_t>& nearest, const std::vector<float>& expected,
  const std::vector<std::int32_t>& expectedNearest)
{
  std::int64_t wrong = 0;
  for (std::size_t n = 0; n < distance.size(); ++n)
  {
    wrong += nearest[n] != expectedNearest[n] ||
      std::memcmp(&distance[n], &expected[n], sizeof(float)) != 0;
  }
  return wrong;
}

TEST(DistanceField, EveryBandPointGetsItsNearestTriangleFromTheRegions)
{
  // The regions' band against every triangle tried at every grid point, to
  // the bit: the distance (the float of the root of the least squared
  // distance) and, of the triangles at that distance, the lowest.
  // The later blobs have their corners moved at random, up to a third of a
  // cell along each axis: faces, edges and vertices that lie every way, and
  // grid points whose feet lie inside faces and along edges. A blob's own
  // grid points all lie over its squares' diagonals, so its faces' prisms
  // and most of its edges' wedges could be cut short with no point the worse.
  std::mt19937 random(29);
  const int dims[3] = { 20, 18, 36 };
  for (int trial = 0; trial < 6; ++trial)
  {
    Soup soup = CellBlob(random, dims);
    const bool moved = trial >= 3;
    if (moved)
    {
      std::uniform_real_distribution<double> shift(-0.33, 0.33);
      for (Vec3& p : soup.Mesh.Points)
      {
        for (int a = 0; a < 3; ++a)
        {
          p[a] += shift(random) * soup.Box.Spacing[a];
        }
      }
    }
    AddAwkwardTriangles(soup, random);
    const Grid& g = soup.Box;
    ASSERT_TRUE(moved || fields::TrianglesBinInCells(soup.Mesh, g, 0.05, 2)) << trial;
    const double band = DistanceFieldBand(g, 0.0);
    const double reach2 = band * band * (1.0 + 1e-12);
    const fields::MeshTriangles triangles(soup.Mesh);
    const std::int64_t count = static_cast<std::int64_t>(dims[0]) * dims[1] * dims[2];
    const int blocks[3] = { dims[0] / 2, dims[1] / 2, dims[2] / 2 };
    fields::Blocks marked(static_cast<std::int64_t>(blocks[0]) * blocks[1] * blocks[2]);
    for (std::int64_t b = 0; b < static_cast<std::int64_t>(blocks[0]) * blocks[1] * blocks[2]; ++b)
    {
      marked.Mark(b);
    }
    std::vector<float> expected(static_cast<size_t>(count), std::numeric_limits<float>::infinity());
    std::vector<std::int32_t> expectedNearest(static_cast<size_t>(count), -1);
    std::int64_t inBand = 0;
    for (std::int64_t n = 0; n < count; ++n)
    {
      const Vec3 p = g.Point(n);
      double best2 = reach2;
      std::int32_t found = -1;
      for (std::size_t t = 0; t < soup.Mesh.Triangles.size(); ++t)
      {
        fields::TakeNearer(triangles.Distance2(p, static_cast<std::int32_t>(t)),
          static_cast<std::int32_t>(t), best2, found);
      }
      if (found >= 0)
      {
        expected[static_cast<size_t>(n)] = static_cast<float>(std::sqrt(best2));
        expectedNearest[static_cast<size_t>(n)] = found;
        ++inBand;
      }
    }
    EXPECT_GT(inBand, count / 10) << trial;
    for (const int threads : { 1, 3 })
    {
      std::vector<float> distance(static_cast<size_t>(count), std::numeric_limits<float>::infinity());
      std::vector<std::int32_t> nearest(static_cast<size_t>(count), -1);
      // Every block marked, or no blocks at all: the same band.
      std::vector<std::array<std::int32_t, 3>> across;
      ASSERT_EQ(fields::RegionBand(soup.Mesh, triangles, g, reach2, threads == 1 ? &marked : nullptr,
                  blocks, threads, nullptr, distance.data(), nearest, across),
        fields::BandOutcome::Done);
      EXPECT_EQ(across, fields::AcrossEdges(soup.Mesh, fields::StarsOf(soup.Mesh), 2));
      std::int64_t wrong = 0;
      std::int64_t first = -1;
      for (std::int64_t n = 0; n < count; ++n)
      {
        const bool same = nearest[static_cast<size_t>(n)] == expectedNearest[static_cast<size_t>(n)] &&
          std::memcmp(&distance[static_cast<size_t>(n)], &expected[static_cast<size_t>(n)], sizeof(float)) == 0;
        if (!same && wrong++ == 0)
        {
          first = n;
        }
      }
      EXPECT_EQ(wrong, 0) << "trial " << trial << ", " << threads << " threads; first at point " << first;
    }
    // The clusters' band, asked to run whatever its regions cost: the same
    // band to the bit.
    for (const int threads : { 1, 3 })
    {
      std::vector<float> distance(static_cast<size_t>(count), std::numeric_limits<float>::infinity());
      std::vector<std::int32_t> nearest(static_cast<size_t>(count), -1);
      std::vector<std::array<std::int32_t, 3>> across;
      ASSERT_EQ(fields::ClusterBand(soup.Mesh, triangles, g, reach2, std::numeric_limits<double>::infinity(),
                  threads, nullptr, distance.data(), nearest, across),
        fields::BandOutcome::Done);
      EXPECT_EQ(CountDiffering(distance, nearest, expected, expectedNearest), 0)
        << "clusters, trial " << trial << ", " << threads << " threads";
    }
  }
}

TEST(DistanceField, AVertexsConeHoldsEveryDirectionAtAnObtuseAngleToItsEdges)
{
  // Fans of 3 to 9 triangles about a vertex, closed, their far corners at
  // random heights: convex, bent in and out, saddles, nearly flat. The
  // directions of the cone (d·e <= 0 for every edge e), found by brute force
  // (the crosses of every pair of edges that hold every edge to their side,
  // and sums of them at random) and at random over the sphere, must all lie
  // in the round cone VertexConeOf gives; a cone it calls empty holds none.
  std::mt19937 random(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int empties = 0;
  int narrow = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const int k = 3 + trial % 7;
    const int kind = (trial / 7) % 4;
    TriangleMesh mesh;
    mesh.Points.push_back({ 0.0, 0.0, 0.0 });
    std::vector<double> angles;
    for (int i = 0; i < k; ++i)
    {
      angles.push_back(6.283185307179586 * unit(random));
    }
    std::sort(angles.begin(), angles.end());
    for (int i = 0; i < k; ++i)
    {
      const double reach = 0.3 + unit(random);
      double h = 0.0;
      switch (kind)
      {
        case 0: h = -0.05 - unit(random); break;               // a peak
        case 1: h = -0.3 + 0.29 * (unit(random) - 0.5); break; // bent in and out
        case 2: h = (i % 2 ? 1.0 : -1.0) * unit(random); break; // a saddle, mostly
        default: h = 1e-3 * (unit(random) - 0.7); break;        // nearly flat
      }
      mesh.Points.push_back({ reach * std::cos(angles[i]), reach * std::sin(angles[i]), h });
    }
    for (int i = 0; i < k; ++i)
    {
      mesh.Triangles.push_back({ 0, 1 + i, 1 + (i + 1) % k });
    }
    std::vector<Vec3> normals;
    std::vector<Vec3> edges;
    for (const auto& t : mesh.Triangles)
    {
      normals.push_back(Normalized(Cross(mesh.Points[static_cast<size_t>(t[1])] - mesh.Points[0],
        mesh.Points[static_cast<size_t>(t[2])] - mesh.Points[0])));
    }
    for (int i = 1; i <= k; ++i)
    {
      edges.push_back(Normalized(mesh.Points[static_cast<size_t>(i)]));
    }
    const auto inside = [&edges](const Vec3& d)
    {
      for (const Vec3& e : edges)
      {
        if (Dot(d, e) > 0.0)
        {
          return false;
        }
      }
      return true;
    };
    std::vector<Vec3> rays;
    for (int i = 0; i < k; ++i)
    {
      for (int j = i + 1; j < k; ++j)
      {
        const Vec3 c = Cross(edges[static_cast<size_t>(i)], edges[static_cast<size_t>(j)]);
        for (const Vec3& r : { c, -c })
        {
          // Held to the side by a hair, the rounding of the cross.
          bool holds = Norm(r) > 1e-9;
          for (const Vec3& e : edges)
          {
            holds = holds && Dot(r, e) <= 1e-12;
          }
          if (holds)
          {
            rays.push_back(Normalized(r));
          }
        }
      }
    }
    std::vector<Vec3> directions;
    for (const Vec3& r : rays)
    {
      directions.push_back(r);
    }
    for (int m = 0; m < 50 && !rays.empty(); ++m)
    {
      Vec3 d;
      for (const Vec3& r : rays)
      {
        d = d + unit(random) * r;
      }
      if (Norm(d) > 1e-9 && inside(Normalized(d)))
      {
        directions.push_back(Normalized(d));
      }
    }
    for (int m = 0; m < 2000; ++m)
    {
      const Vec3 d = Normalized(Vec3{ gauss(random), gauss(random), gauss(random) });
      if (inside(d))
      {
        directions.push_back(d);
      }
    }
    const fields::Stars stars = fields::StarsOf(mesh);
    fields::ConeScratch scratch;
    const fields::VertexCone cone = fields::VertexConeOf(mesh, stars, normals, 0, scratch);
    empties += cone.Empty ? 1 : 0;
    narrow += !cone.Empty && !cone.Wide && cone.Cos > 0.9 ? 1 : 0;
    std::size_t outside = 0;
    for (const Vec3& d : directions)
    {
      const bool held = !cone.Empty && (cone.Wide || std::abs(Dot(d, cone.Axis)) >= cone.Cos - 1e-9);
      outside += held ? 0 : 1;
    }
    EXPECT_EQ(outside, 0u) << "trial " << trial << " (" << k << " edges, kind " << kind << ")"
                           << (cone.Empty ? ": called empty" : "");
  }
  EXPECT_GT(empties, 20);
  EXPECT_GT(narrow, 50);
}

TEST(DistanceField, TheClustersBandIsTheTreesOnSpheresOfManyTrianglesToACell)
{
  // Rings, grid points along each axis, amplitude, frequency: a smooth
  // sphere (every vertex's fan convex) and two with bumps (saddles, hollows
  // and ridges), 7 to 20 triangles to a cell of the surface. The clusters'
  // band, asked to run whatever its regions cost, against the tree's field
  // over the whole grid: each point it gives is the tree's to the bit, and
  // each point the tree has within the band it gives.
  const int cases[3][2] = { { 60, 32 }, { 80, 32 }, { 100, 40 } };
  const double amplitude[3] = { 0.0, 0.3, 0.2 };
  const int frequency[3] = { 1, 9, 11 };
  for (int c = 0; c < 3; ++c)
  {
    const Soup soup = BumpySphere(cases[c][0], cases[c][1], amplitude[c], frequency[c]);
    const Grid& g = soup.Box;
    ASSERT_FALSE(fields::TrianglesBinInCells(soup.Mesh, g, 0.5 * g.Spacing.x, 2)) << c;
    DistanceFieldOptions options;
    options.Threads = 2;
    options.BinTriangles = false;
    std::vector<float> tree;
    ASSERT_TRUE(ComputeDistanceField(soup.Mesh, g, tree, nullptr, options));
    const double band = DistanceFieldBand(g, 0.0);
    const fields::MeshTriangles triangles(soup.Mesh);
    for (const int threads : { 1, 3 })
    {
      std::vector<float> distance(tree.size(), std::numeric_limits<float>::infinity());
      std::vector<std::int32_t> nearest(tree.size(), -1);
      std::vector<std::array<std::int32_t, 3>> across;
      ASSERT_EQ(fields::ClusterBand(soup.Mesh, triangles, g, band * band,
                  std::numeric_limits<double>::infinity(), threads, nullptr, distance.data(), nearest, across),
        fields::BandOutcome::Done)
        << c;
      std::int64_t wrong = 0;
      std::int64_t missed = 0;
      std::int64_t given = 0;
      for (std::size_t n = 0; n < tree.size(); ++n)
      {
        if (nearest[n] >= 0)
        {
          ++given;
          wrong += std::memcmp(&distance[n], &tree[n], sizeof(float)) != 0;
        }
        else
        {
          missed += tree[n] < 0.999 * band;
        }
      }
      EXPECT_GT(given, static_cast<std::int64_t>(tree.size()) / 10) << c;
      EXPECT_EQ(wrong, 0) << "sphere " << c << ", " << threads << " threads";
      EXPECT_EQ(missed, 0) << "sphere " << c << ", " << threads << " threads";
    }
  }
  // Two triangles on one another, each the other's across all three edges
  // (a pillow with nothing inside): each edge's wedge is the half of the
  // plane across it away from both, not the line of their normal. Against
  // every triangle tried at every point.
  {
    Soup pillow;
    pillow.Mesh.Points = { { 0.13, 0.21, 0.37 }, { 0.81, 0.27, 0.41 }, { 0.35, 0.77, 0.52 } };
    pillow.Mesh.Triangles = { { 0, 1, 2 }, { 0, 2, 1 } };
    pillow.Box.Dimensions[0] = pillow.Box.Dimensions[1] = pillow.Box.Dimensions[2] = 24;
    pillow.Box.Origin = { -0.6, -0.6, -0.6 };
    pillow.Box.Spacing = { 0.09, 0.09, 0.09 };
    const Grid& g = pillow.Box;
    const fields::MeshTriangles triangles(pillow.Mesh);
    const double band = DistanceFieldBand(g, 0.0);
    const std::size_t count = 24 * 24 * 24;
    std::vector<float> expected(count, std::numeric_limits<float>::infinity());
    std::vector<std::int32_t> expectedNearest(count, -1);
    for (std::size_t n = 0; n < count; ++n)
    {
      double best2 = band * band;
      std::int32_t found = -1;
      for (std::int32_t t = 0; t < 2; ++t)
      {
        fields::TakeNearer(triangles.Distance2(g.Point(static_cast<std::int64_t>(n)), t), t, best2, found);
      }
      if (found >= 0)
      {
        expected[n] = static_cast<float>(std::sqrt(best2));
        expectedNearest[n] = found;
      }
    }
    std::vector<float> distance(count, std::numeric_limits<float>::infinity());
    std::vector<std::int32_t> nearest(count, -1);
    std::vector<std::array<std::int32_t, 3>> across;
    ASSERT_EQ(fields::ClusterBand(pillow.Mesh, triangles, g, band * band,
                std::numeric_limits<double>::infinity(), 2, nullptr, distance.data(), nearest, across),
      fields::BandOutcome::Done);
    EXPECT_EQ(across[0][0], 1);
    EXPECT_EQ(CountDiffering(distance, nearest, expected, expectedNearest), 0) << "the pillow";
  }
  // Its progress, from the slabs, and an abort asked at the first report:
  // taken there, nothing reported after it.
  {
    const Soup soup = BumpySphere(60, 32, 0.0, 1);
    const fields::MeshTriangles triangles(soup.Mesh);
    const double band = DistanceFieldBand(soup.Box, 0.0);
    std::vector<float> distance(static_cast<size_t>(32 * 32 * 32), std::numeric_limits<float>::infinity());
    std::vector<std::int32_t> nearest(distance.size(), -1);
    std::vector<std::array<std::int32_t, 3>> across;
    std::vector<double> reports;
    ASSERT_EQ(fields::ClusterBand(soup.Mesh, triangles, soup.Box, band * band,
                std::numeric_limits<double>::infinity(), 1,
                [&reports](double f)
                {
                  reports.push_back(f);
                  return true;
                },
                distance.data(), nearest, across),
      fields::BandOutcome::Done);
    ASSERT_GE(reports.size(), 2u);
    EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
    EXPECT_GT(reports.front(), 0.0);
    EXPECT_LE(reports.back(), 1.0);
    int asked = 0;
    EXPECT_EQ(fields::ClusterBand(soup.Mesh, triangles, soup.Box, band * band,
                std::numeric_limits<double>::infinity(), 1,
                [&asked](double)
                {
                  ++asked;
                  return false;
                },
                distance.data(), nearest, across),
      fields::BandOutcome::Aborted);
    EXPECT_EQ(asked, 1);
  }
  // A smooth sphere of a few triangles to a cell: its clusters are tight
  // enough for the field to take them (fewer triangles to try than 24 for
  // each point of the band), and the field is the tree's to the bit, beyond
  // the band too.
  const Soup smooth = BumpySphere(40, 48, 0.0, 1);
  const fields::MeshTriangles triangles(smooth.Mesh);
  std::vector<float> distance(static_cast<size_t>(48 * 48 * 48), std::numeric_limits<float>::infinity());
  std::vector<std::int32_t> nearest(distance.size(), -1);
  std::vector<std::array<std::int32_t, 3>> across;
  const double band = DistanceFieldBand(smooth.Box, 0.0);
  EXPECT_EQ(fields::ClusterBand(smooth.Mesh, triangles, smooth.Box, band * band, 24.0, 2, nullptr,
              distance.data(), nearest, across),
    fields::BandOutcome::Done);
  for (const bool sign : { false, true })
  {
    DistanceFieldOptions options;
    options.Threads = 2;
    options.Signed = sign;
    std::vector<float> field, tree;
    ASSERT_TRUE(ComputeDistanceField(smooth.Mesh, smooth.Box, field, nullptr, options));
    options.BinTriangles = false;
    ASSERT_TRUE(ComputeDistanceField(smooth.Mesh, smooth.Box, tree, nullptr, options));
    EXPECT_EQ(DifferingValues(field, tree), 0u) << (sign ? "signed" : "unsigned");
  }
}

TEST(DistanceField, ABandTooWideForTheRegionsSlabsTakesTheTree)
{
  // Triangles that bin in their cells, a band wider than the grid: the
  // regions' slabs would be one, so the tree's search runs, with its
  // progress, and gives the field the tree gives (and the regions, 1e300
  // wide, would give too: every point exact). The progress is counted on
  // one thread: it comes from the calling thread alone, as it takes its
  // rows of tiles (29 reports on one), so on two the count is the share of
  // the rows that the scheduler gives that thread (12 to 21 here, 2 on a
  // loaded machine); the tree's field, on two, is the same.
  std::mt19937 random(31);
  const int dims[3] = { 20, 18, 24 };
  const Soup soup = CellBlob(random, dims);
  ASSERT_TRUE(fields::TrianglesBinInCells(soup.Mesh, soup.Box, 0.05, 2));
  DistanceFieldOptions options;
  options.Threads = 1;
  options.ExactBand = 1e300;
  std::vector<float> binned, tree;
  int reports = 0;
  ASSERT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, binned,
    [&reports](double f)
    {
      reports += f > 0.05 && f < 0.8 ? 1 : 0;
      return true;
    },
    options));
  EXPECT_GE(reports, 5);
  options.Threads = 2;
  options.BinTriangles = false;
  ASSERT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, tree, nullptr, options));
  EXPECT_EQ(DifferingValues(binned, tree), 0u);
  for (std::size_t n = 0; n < binned.size(); n += 37)
  {
    const Vec3 p = soup.Box.Point(static_cast<std::int64_t>(n));
    ASSERT_EQ(binned[n], static_cast<float>(BruteForceDistance(soup.Mesh, p))) << "point " << n;
  }
}

TEST(DistanceField, AWideBandStillHearsAbortAndReportsProgress)
{
  const Soup soup = BumpySphere(30, 32, 0.25, 4);
  ASSERT_EQ(soup.Mesh.Triangles.size(), 3480u);
  DistanceFieldOptions options;
  options.Threads = 1;
  options.ExactBand = 1e300;
  std::vector<float> field;
  std::vector<double> reported;
  ASSERT_TRUE(ComputeDistanceField(soup.Mesh, soup.Box, field,
    [&reported](double fraction)
    {
      reported.push_back(fraction);
      return true;
    },
    options));
  ASSERT_FALSE(reported.empty());
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_GE(reported.front(), 0.0);
  EXPECT_EQ(reported.back(), 1.0);
  const auto inTheBand = std::count_if(
    reported.begin(), reported.end(), [](double f) { return f > 0.05 && f < 0.8; });
  EXPECT_GE(inTheBand, 15);
  // The whole grid is in the band: every point exact (checked on a sample).
  const BruteForceNearBound exact(soup.Mesh);
  const Grid& g = soup.Box;
  for (int n = 0; n < 32 * 32 * 32; n += 97)
  {
    const int i = n % 32, j = (n / 32) % 32, k = n / 1024;
    const Vec3 p = g.Origin + Vec3{ g.Spacing.x * i, g.Spacing.y * j, g.Spacing.z * k };
    ASSERT_NEAR(field[static_cast<size_t>(n)], exact.Distance(p, field[static_cast<size_t>(n)]),
      1e-7 * std::max(1.0, static_cast<double>(field[static_cast<size_t>(n)])))
      << "point " << n;
  }

  // Aborted at the band's first look: nothing reports after it.
  int after = 0;
  bool asked = false;
  double at = 0.0;
  EXPECT_FALSE(ComputeDistanceField(soup.Mesh, soup.Box, field,
    [&](double fraction)
    {
      if (asked)
      {
        ++after;
        return false;
      }
      if (fraction > 0.05)
      {
        asked = true;
        at = fraction;
        return false;
      }
      return true;
    },
    options));
  EXPECT_TRUE(asked);
  EXPECT_EQ(after, 0);
  EXPECT_LT(at, 0.05 + 0.75 * 2.0 / 16.0) << "the band went on too far before its first look";
}

// The field does not depend on the number of threads: each pass splits its
// work between them (the blocks by triangles, the band by rows, the far
// tier by planes and columns), but every point's result depends on its own
// work alone (its row's search, its own lines' envelopes). A bumpy sphere
// (folds), signed and not, and a soup (open triangles), on 1 to 5 threads
// and on grids whose sizes are not multiples of the band's blocks: the same
// floats to the bit.
TEST(DistanceField, TheSameFieldOnAnyNumberOfThreads)
{
  Soup bumpy = BumpySphere(30, 27, 0.25, 4);
  bumpy.Box.Dimensions[0] = 45; // a segment of 32 points and one of 13
  bumpy.Box.Dimensions[2] = 21; // 2 tiles of 8 planes and a last one of 5
  Soup soup;
  std::mt19937 random(11);
  AddRandomTriangles(soup.Mesh, 40, 0.3, random);
  soup.Box.Dimensions[0] = 40; // a segment of 32 points and one of 8
  soup.Box.Dimensions[1] = 19;
  soup.Box.Dimensions[2] = 11;
  soup.Box.Origin = { -1.2, -1.1, -1.3 };
  soup.Box.Spacing = { 0.11, 0.125, 0.24 };
  struct Case
  {
    const Soup* Of;
    bool Signed;
    const char* What;
  };
  const Case cases[] = { { &bumpy, false, "bumpy sphere" }, { &bumpy, true, "bumpy sphere, signed" },
    { &soup, false, "soup" } };
  for (const Case& c : cases)
  {
    std::vector<float> one;
    DistanceFieldOptions options;
    options.Signed = c.Signed;
    options.Threads = 1;
    ASSERT_TRUE(ComputeDistanceField(c.Of->Mesh, c.Of->Box, one, nullptr, options)) << c.What;
    for (int threads = 2; threads <= 5; ++threads)
    {
      std::vector<float> more;
      options.Threads = threads;
      ASSERT_TRUE(ComputeDistanceField(c.Of->Mesh, c.Of->Box, more, nullptr, options)) << c.What;
      ASSERT_EQ(more.size(), one.size()) << c.What;
      EXPECT_EQ(DifferingValues(one, more), 0u) << c.What << " on " << threads << " threads";
    }
  }
}

// A process that cannot start a thread (its address space limited to 4 MiB
// beyond what it maps, less than a thread's 8 MiB stack): the field asked of
// 4 threads is computed on the calling one, the same to the bit as on one
// thread. std::system_error left ComputeDistanceField; had a first thread
// started and a second not, the joinable thread's destruction would have
// ended the program. It runs in a fresh process of this program (a forked
// one could reuse the thread stacks that glibc keeps from earlier tests).
TEST(DistanceField, NoThreadLeftIsTheSameFieldOnOne)
{
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer's shadow memory does not fit under an address-space limit";
#endif
  const Soup bumpy = BumpySphere(30, 24, 0.25, 4);
  if (std::getenv("PHYSCAM_NO_THREAD_CHILD"))
  {
    DistanceFieldOptions options;
    options.Threads = 1;
    std::vector<float> one;
    std::vector<float> four;
    four.reserve(24 * 24 * 24);
    if (!ComputeDistanceField(bumpy.Mesh, bumpy.Box, one, nullptr, options))
    {
      _exit(5);
    }
    rlimit limit{ static_cast<rlim_t>(MappedAddressSpaceBytes() + (4u << 20)), RLIM_INFINITY };
    setrlimit(RLIMIT_AS, &limit);
    try
    {
      std::thread probe([] {});
      probe.join();
      _exit(3); // the limit left room for a thread: nothing is tried
    }
    catch (const std::system_error&)
    {
    }
    int code = 0;
    try
    {
      options.Threads = 4;
      code = !ComputeDistanceField(bumpy.Mesh, bumpy.Box, four, nullptr, options) ? 4
        : four.size() != one.size() ||
          std::memcmp(four.data(), one.data(), one.size() * sizeof(float)) != 0
        ? 1
        : 0;
    }
    catch (const std::exception&)
    {
      code = 2;
    }
    _exit(code);
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    setenv("PHYSCAM_NO_THREAD_CHILD", "1", 1);
    execl("/proc/self/exe", "PhysCamCoreTests",
      "--gtest_filter=DistanceField.NoThreadLeftIsTheSameFieldOnOne", static_cast<char*>(nullptr));
    _exit(6);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: another field, 2: an exception left the call, 3: a "
                                       "thread could start, 4: refused, 5-6: no child run";
}

// A progress callback that throws, while other threads seed their slabs: the
// exception comes back to the caller once they are joined (it left thread 0
// with the others joinable, and that ended the program).
TEST(DistanceField, AProgressThatThrowsComesBackToTheCaller)
{
  const Soup bumpy = BumpySphere(30, 32, 0.25, 4);
  DistanceFieldOptions options;
  options.Threads = 2;
  options.ExactBand = 1e300; // reports in the seeding, while both threads work
  std::vector<float> field;
  EXPECT_THROW(ComputeDistanceField(bumpy.Mesh, bumpy.Box, field,
                 [](double) -> bool { throw std::runtime_error("the caller's own error"); }, options),
    std::runtime_error);
}

// The signed distance of a closed box, 8 corners and 12 triangles turned
// outward: inside, minus the distance to the nearest face; outside, the
// distance to the box (exact everywhere on this grid: every point's nearest
// face is found, the box being convex). The same box turned inward gives the
// same field (its volume is negative, so its normals are read reversed); its
// 24-corner form (each face its own corners, as vtkCubeSource makes it)
// merges into the closed one. A box without a face, or with one triangle
// turned the wrong way, is refused by CheckClosed with what is wrong.
TEST(DistanceField, SignedInsideAClosedBox)
{
  const double h[3] = { 0.6, 0.4, 0.5 };
  TriangleMesh box;
  for (int c = 0; c < 8; ++c)
  {
    box.Points.push_back({ (c & 1) ? h[0] : -h[0], (c & 2) ? h[1] : -h[1], (c & 4) ? h[2] : -h[2] });
  }
  // Faces as corner quads, counter-clockwise seen from outside.
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    box.Triangles.push_back({ q[0], q[1], q[2] });
    box.Triangles.push_back({ q[0], q[2], q[3] });
  }
  ASSERT_EQ(CheckClosed(box), "");
  Grid grid;
  grid.Dimensions[0] = 23;
  grid.Dimensions[1] = 19;
  grid.Dimensions[2] = 21;
  grid.Origin = { -1.1, -0.9, -1.0 };
  grid.Spacing = { 0.1, 0.1, 0.1 };
  const auto exact = [&](const Vec3& p)
  {
    double outside = 0.0, inside = 1e300;
    for (int a = 0; a < 3; ++a)
    {
      const double d = std::fabs(p[a]) - h[a];
      outside += d > 0.0 ? d * d : 0.0;
      inside = std::min(inside, -d);
    }
    return outside > 0.0 ? std::sqrt(outside) : -inside;
  };
  const auto check = [&](const TriangleMesh& mesh, const char* what)
  {
    std::vector<float> field;
    DistanceFieldOptions options;
    options.Signed = true;
    options.Threads = 2;
    ASSERT_TRUE(ComputeDistanceField(mesh, grid, field, nullptr, options));
    std::int64_t n = 0, inside = 0;
    for (int k = 0; k < grid.Dimensions[2]; ++k)
    {
      for (int j = 0; j < grid.Dimensions[1]; ++j)
      {
        for (int i = 0; i < grid.Dimensions[0]; ++i, ++n)
        {
          const Vec3 p = grid.Origin + Vec3{ 0.1 * i, 0.1 * j, 0.1 * k };
          const double e = exact(p);
          inside += e < 0.0 ? 1 : 0;
          ASSERT_NEAR(field[static_cast<size_t>(n)], e, 3e-7 + 1e-7 * std::fabs(e))
            << what << " at " << p.x << " " << p.y << " " << p.z;
        }
      }
    }
    EXPECT_GT(inside, 100) << what;
  };
  check(box, "outward");
  TriangleMesh inward = box;
  for (auto& t : inward.Triangles)
  {
    std::swap(t[1], t[2]);
  }
  check(inward, "inward");
  TriangleMesh separate;
  for (const auto& t : box.Triangles)
  {
    const std::int64_t b = static_cast<std::int64_t>(separate.Points.size());
    for (int v = 0; v < 3; ++v)
    {
      separate.Points.push_back(box.Points[static_cast<size_t>(t[v])]);
    }
    separate.Triangles.push_back({ b, b + 1, b + 2 });
  }
  EXPECT_NE(CheckClosed(separate).find("not closed"), std::string::npos);
  const TriangleMesh merged = MergeCoincidentPoints(separate);
  EXPECT_EQ(merged.Points.size(), 8u);
  ASSERT_EQ(CheckClosed(merged), "");
  check(merged, "merged");

  TriangleMesh open = box;
  open.Triangles.resize(10);
  EXPECT_EQ(CheckClosed(open), "the surface is not closed: 4 of its edges border only one triangle");
  TriangleMesh twisted = box;
  std::swap(twisted.Triangles[0][1], twisted.Triangles[0][2]);
  EXPECT_NE(CheckClosed(twisted).find("not consistently oriented"), std::string::npos)
    << CheckClosed(twisted);
}

// Hostile bodies and fields: a radius, gravity or eye height at the top of
// their ranges, a field of 1e300s or of denormals, a body far outside its
// field. Every step ends (bounded work), the pose stays finite, and a body
// that starts clear of the wall is never taken through it.
TEST(Collision, HostileBodiesAndFieldsStayFinite)
{
  const int dims[3] = { 21, 21, 21 };
  const ScalarField wall =
    MakeField(dims, { -1.0, -1.0, -1.0 }, 0.1, [](const Vec3& p) { return std::max(0.0, 0.5 - p.x); });
  const ScalarField huge = MakeField(dims, { -1.0, -1.0, -1.0 }, 0.1,
    [](const Vec3& p) { return 1e300 * (1.5 + p.x); });
  const ScalarField tiny = MakeField(dims, { -1.0, -1.0, -1.0 }, 0.1,
    [](const Vec3& p) { return 4.9e-324 * (1.0 + std::fabs(p.y)); });
  struct Case
  {
    const char* Name;
    double Radius, Gravity, Eye, Step;
    const ScalarField* Field;
    Vec3 Start;
  };
  const Case cases[] = {
    { "radius 1e15", 1e15, 0.0, 0.0, 0.0, &wall, { 0.0, 0.0, 0.0 } },
    { "gravity 1e15", 0.1, 1e15, 0.3, 0.1, &wall, { 0.0, 0.0, 0.0 } },
    { "eye 1e15", 0.1, 9.81, 1e15, 1e14, &wall, { 0.0, 0.0, 0.0 } },
    { "values 1e300", 0.2, 9.81, 0.5, 0.1, &huge, { 0.0, 0.0, 0.0 } },
    { "denormal values", 0.2, 9.81, 0.5, 0.1, &tiny, { 0.0, 0.0, 0.0 } },
    { "far outside", 0.2, 0.0, 0.0, 0.0, &wall, { -1e6, 3e5, 1e7 } },
  };
  for (const Case& c : cases)
  {
    ModelParameters p = Ballistic(1.0 / 240.0, c.Radius);
    p.Gravity = c.Gravity;
    p.EyeHeight = c.Eye;
    p.StepHeight = c.Step;
    Model m;
    ASSERT_EQ(m.SetParameters(p), "") << c.Name;
    ASSERT_EQ(m.SetCollisionField(c.Field), "") << c.Name;
    m.SetPose(c.Start, Quat{});
    m.SetLinearVelocity({ 50.0, -20.0, 3.0 });
    m.SetDrivingForce({ 1e6, 0.0, 0.0 });
    for (int step = 0; step < 480; ++step)
    {
      m.Step();
      ASSERT_TRUE(IsFinite(m.GetPosition())) << c.Name << " step " << step;
      ASSERT_TRUE(IsFinite(m.GetLinearVelocity())) << c.Name << " step " << step;
    }
    if (c.Field == &wall && c.Radius < 1.0 && c.Start.x == 0.0)
    {
      EXPECT_LT(m.GetPosition().x, 0.5) << c.Name << ": not through the wall";
    }
  }
}
