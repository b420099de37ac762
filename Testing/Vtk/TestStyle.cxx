// SPDX-License-Identifier: BSD-3-Clause
// vtkInteractorStylePhysicalCamera without a window: Advance with only a
// default renderer, the camera it writes, the state it reports, its inputs
// (driving force, keys, 3Dconnexion events) and what it refuses.
#include "ErrorCapture.h"
#include "PhysCamBoxScene.h"
#include "PhysCamModel.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraInputSource.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTDxMotionEventInfo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
// The box and the camera looking at it (PhysCamBoxScene.h).
using Scene = BoxScene;

struct Pose
{
  double Values[9];
  bool operator==(const Pose& o) const
  {
    return std::memcmp(this->Values, o.Values, sizeof(this->Values)) == 0;
  }
};

Pose TakePose(vtkCamera* c)
{
  Pose p;
  c->GetPosition(p.Values);
  c->GetFocalPoint(p.Values + 3);
  c->GetViewUp(p.Values + 6);
  return p;
}

// Velocity control from rest, m·dv/dt = F - k·v: the distance after t is
// (F/k)·(t - τ(1 - e^{-t/τ})) with τ = m/k.
double ViscousDistance(double force, double mass, double friction, double t)
{
  const double tau = mass / friction;
  return force / friction * (t - tau * (1.0 - std::exp(-t / tau)));
}
} // namespace

TEST(Style, AdvanceDrivesTheCameraWithOnlyADefaultRenderer)
{
  Scene s;
  ErrorCapture errors(s.Style);
  vtkPhysicalCameraParameters* p = s.Style->GetParameters();
  ASSERT_TRUE(s.Style->Advance(0.0)); // attaches: L = diagonal of the box
  EXPECT_NEAR(p->GetCharacteristicLength(), std::sqrt(100.0 + 16.0 + 16.0), 1e-12);
  EXPECT_STREQ(p->GetMetaphorName(), "velocity");
  EXPECT_EQ(s.Style->GetFocalDistance(), 20.0);

  s.Style->SetDrivingForce(0.0, 0.0, -4.0); // forward, 4 N
  ASSERT_TRUE(s.Style->Advance(1.0));
  // Velocity preset: m = 1 kg, k = 8 N·s/m.
  const double travelled = ViscousDistance(4.0, 1.0, 8.0, 1.0);
  double x[3];
  s.Camera()->GetPosition(x);
  EXPECT_NEAR(x[2], 20.0 - travelled, 1e-12);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_EQ(x[1], 0.0);
  double f[3];
  s.Camera()->GetFocalPoint(f);
  EXPECT_NEAR(f[2], -travelled, 1e-12); // the focal distance is kept
  EXPECT_EQ(s.Style->GetStepCount(), 240);

  double v[3];
  s.Style->GetLinearVelocity(v);
  EXPECT_NEAR(v[2], -(4.0 / 8.0) * (1.0 - std::exp(-8.0)), 1e-12);
  EXPECT_NEAR(s.Style->GetKineticEnergy(), 0.5 * v[2] * v[2], 1e-15);
  EXPECT_EQ(s.Style->GetPotentialEnergy(), 0.0);
  EXPECT_FALSE(s.Style->GetTranslationStatic(2));

  // The clipping range stays valid and holds the box.
  double range[2];
  s.Camera()->GetClippingRange(range);
  EXPECT_GT(range[0], 0.0);
  EXPECT_LT(range[0], 20.0 - travelled - 2.0);
  EXPECT_GT(range[1], 20.0 - travelled + 2.0);
  EXPECT_EQ(errors.Count(), 0u) << errors.Last();
}

// Velocities are reported in their frames: linear in world, angular in the
// camera frame. The camera here looks along world -x.
TEST(Style, VelocityFrames)
{
  Scene s;
  s.Camera()->SetPosition(20.0, 0.0, 0.0);
  s.Camera()->SetFocalPoint(0.0, 0.0, 0.0);
  s.Camera()->SetViewUp(0.0, 0.0, 1.0);
  s.Style->SetDrivingForce(0.0, 0.0, -1.0);
  s.Style->SetDrivingTorque(0.0, 0.0, 0.5); // roll
  ASSERT_TRUE(s.Style->Advance(0.5));
  double v[3];
  double w[3];
  s.Style->GetLinearVelocity(v);
  s.Style->GetAngularVelocity(w);
  EXPECT_LT(v[0], -0.05);
  EXPECT_NEAR(v[1], 0.0, 1e-3 * std::fabs(v[0]));
  EXPECT_GT(w[2], 0.05);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[1], 0.0);
}

// k calls of t give the camera of one call of k·t, bit for bit, whatever the
// schedule.
TEST(Style, FrameRateIndependentToTheBit)
{
  auto run = [](const std::vector<double>& frames)
  {
    Scene s;
    s.Style->GetParameters()->ApplyPreset("explore");
    s.Style->SetDrivingForce(0.3, 0.0, -1.0);
    s.Style->SetDrivingTorque(0.0, 0.2, 0.05);
    for (double dt : frames)
    {
      s.Style->Advance(dt);
    }
    s.Style->SetDrivingForce(0.0, 0.0, 0.0);
    s.Style->SetDrivingTorque(0.0, 0.0, 0.0);
    for (double dt : frames)
    {
      s.Style->Advance(dt);
    }
    return TakePose(s.Camera());
  };
  auto uniform = [](int rate) { return std::vector<double>(rate * 2, 1.0 / rate); };
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(0.001, 0.04);
  std::vector<double> jittered;
  double sum = 0.0;
  while (sum + 0.04 < 2.0)
  {
    jittered.push_back(u(random));
    sum += jittered.back();
  }
  jittered.push_back(2.0 - sum);
  const Pose reference = run({ 2.0 });
  EXPECT_TRUE(run(uniform(30)) == reference);
  EXPECT_TRUE(run(uniform(60)) == reference);
  EXPECT_TRUE(run(uniform(144)) == reference);
  EXPECT_TRUE(run(jittered) == reference);
}

TEST(Style, RefusedInputsChangeNothing)
{
  Scene s;
  ErrorCapture errors(s.Style);
  s.Style->SetDrivingForce(0.0, 0.0, -1.0);
  ASSERT_TRUE(s.Style->Advance(0.5));
  const Pose before = TakePose(s.Camera());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(s.Style->Advance(nan));
  EXPECT_TRUE(errors.LastContains({ "Advance", "nan" })) << errors.Last();
  EXPECT_FALSE(s.Style->Advance(-1.0));
  EXPECT_TRUE(errors.LastContains({ "Advance", "-1" })) << errors.Last();
  EXPECT_FALSE(s.Style->Advance(1e9));
  s.Style->SetDrivingForce(nan, 0.0, 0.0);
  EXPECT_TRUE(errors.LastContains({ "SetDrivingForce", "nan" })) << errors.Last();
  s.Style->SetDrivingTorque(0.0, std::numeric_limits<double>::infinity(), 0.0);
  EXPECT_TRUE(errors.LastContains({ "SetDrivingTorque", "inf" })) << errors.Last();
  const double badAxes[6] = { 0, 0, nan, 0, 0, 0 };
  s.Style->SetDeviceInput(badAxes);
  EXPECT_TRUE(errors.LastContains({ "SetDeviceInput", "axis 2" })) << errors.Last();
  s.Style->SetParameters(nullptr);
  EXPECT_TRUE(errors.LastContains({ "SetParameters", "null" })) << errors.Last();
  EXPECT_EQ(errors.Count(), 7u);
  EXPECT_TRUE(TakePose(s.Camera()) == before);
  double force[3];
  s.Style->GetDrivingForce(force);
  EXPECT_EQ(force[2], -1.0);

  vtkNew<vtkInteractorStylePhysicalCamera> lonely;
  ErrorCapture lonelyErrors(lonely);
  EXPECT_FALSE(lonely->Advance(0.1));
  EXPECT_TRUE(lonelyErrors.LastContains({ "no renderer" })) << lonelyErrors.Last();

  // A degenerate camera (focal point on the position) is refused.
  Scene d;
  ErrorCapture degenerate(d.Style);
  d.Camera()->SetPosition(1.0, 1.0, 1.0);
  d.Camera()->SetFocalPoint(1.0, 1.0, 1.0);
  EXPECT_FALSE(d.Style->Advance(0.1));
  EXPECT_TRUE(degenerate.LastContains({ "degenerate" })) << degenerate.Last();
}

// When the application moves the camera itself the model takes the new pose;
// ResetState stops the motion.
TEST(Style, FollowsTheApplicationsCameraAndResets)
{
  Scene s;
  s.Style->SetDrivingForce(0.0, 0.0, -1.0);
  ASSERT_TRUE(s.Style->Advance(1.0));
  s.Style->SetDrivingForce(0.0, 0.0, 0.0);
  s.Camera()->SetPosition(0.0, 30.0, 0.0);
  s.Camera()->SetFocalPoint(0.0, 0.0, 0.0);
  s.Camera()->SetViewUp(0.0, 0.0, -1.0);
  s.Style->ResetState();
  EXPECT_EQ(s.Style->GetKineticEnergy(), 0.0);
  ASSERT_TRUE(s.Style->Advance(0.5));
  double x[3];
  s.Camera()->GetPosition(x);
  EXPECT_NEAR(x[1], 30.0, 1e-12);
  EXPECT_NEAR(x[0], 0.0, 1e-12);
  EXPECT_NEAR(x[2], 0.0, 1e-12);
  EXPECT_NEAR(s.Style->GetFocalDistance(), 30.0, 1e-12);
  EXPECT_TRUE(s.Style->IsAtRest());
}

// Keys push while held; digits select presets; Space brakes.
TEST(Style, KeyboardDrivesForces)
{
  Scene s;
  vtkNew<vtkRenderWindowInteractor> interactor;
  s.Style->SetInteractor(interactor);
  ASSERT_TRUE(s.Style->Advance(0.0));
  auto key = [&](const char* sym, unsigned long event)
  {
    interactor->SetKeySym(sym);
    interactor->InvokeEvent(event, nullptr);
  };
  key("w", vtkCommand::KeyPressEvent);
  ASSERT_TRUE(s.Style->Advance(1.0));
  key("w", vtkCommand::KeyReleaseEvent);
  double x[3];
  s.Camera()->GetPosition(x);
  const double fmax = s.Style->GetParameters()->GetMaximumForce();
  EXPECT_NEAR(x[2], 20.0 - ViscousDistance(fmax, 1.0, 8.0, 1.0), 1e-12);
  // No key: no force, it coasts to rest.
  ASSERT_TRUE(s.Style->Advance(5.0));
  EXPECT_TRUE(s.Style->IsAtRest());

  key("4", vtkCommand::KeyPressEvent);
  EXPECT_STREQ(s.Style->GetParameters()->GetMetaphorName(), "walk");
  key("0", vtkCommand::KeyPressEvent);
  EXPECT_STREQ(s.Style->GetParameters()->GetMetaphorName(), "inspect");
  key("1", vtkCommand::KeyPressEvent);
  EXPECT_STREQ(s.Style->GetParameters()->GetMetaphorName(), "velocity");

  key("space", vtkCommand::KeyPressEvent);
  EXPECT_TRUE(s.Style->GetBrake());
  key("space", vtkCommand::KeyReleaseEvent);
  EXPECT_FALSE(s.Style->GetBrake());

  // The characters of vtkInteractorStyle (w: wireframe, q: quit...) are not used.
  interactor->SetKeyCode('w');
  interactor->InvokeEvent(vtkCommand::CharEvent, nullptr);
  key("h", vtkCommand::KeyPressEvent);
  EXPECT_TRUE(s.Style->GetHelpVisible());
  key("h", vtkCommand::KeyPressEvent);
  EXPECT_FALSE(s.Style->GetHelpVisible());
}

// Keys count by their times, not by whether they are down when a frame is
// taken. The expectations come from the model itself, stepped by hand with
// the same parameters: the style may differ from it only by the rounding of
// held time / step (1e-9 of the distance).
namespace
{
// The distance the camera's model travels along -z under full forward push
// for pushSteps steps of the total.
double PushedDistance(
  vtkInteractorStylePhysicalCamera* style, int pushSteps, int totalSteps, double gain = 1.0)
{
  physcam::Model m;
  EXPECT_EQ(m.SetParameters(style->GetParameters()->GetPreset().Model), "");
  const double fmax = gain * style->GetParameters()->GetMaximumForce();
  for (int i = 0; i < totalSteps; ++i)
  {
    m.SetDrivingForce({ 0.0, 0.0, i < pushSteps ? -fmax : 0.0 });
    m.Step();
  }
  return -m.GetPosition().z;
}
} // namespace

namespace
{
// Distance forward after act, from a fresh scene with an interactor.
double ForwardAfter(
  const std::function<void(vtkRenderWindowInteractor*, vtkInteractorStylePhysicalCamera*)>& act)
{
  Scene s;
  vtkNew<vtkRenderWindowInteractor> interactor;
  s.Style->SetInteractor(interactor);
  EXPECT_TRUE(s.Style->Advance(0.0));
  act(interactor, s.Style);
  double x[3];
  s.Camera()->GetPosition(x);
  return 20.0 - x[2];
}

void Send(vtkRenderWindowInteractor* i, const char* sym, unsigned long event, bool shift = false)
{
  i->SetKeySym(sym);
  i->SetShiftKey(shift ? 1 : 0);
  i->InvokeEvent(event, nullptr);
}

// Advance seconds in frames of the given lengths, repeated.
void AdvanceInFrames(vtkInteractorStylePhysicalCamera* style, double seconds, double frame)
{
  double done = 0.0;
  while (done < seconds - 1e-12)
  {
    const double dt = std::min(frame, seconds - done);
    EXPECT_TRUE(style->Advance(dt));
    done += dt;
  }
}
} // namespace

TEST(Style, TapsAndAutorepeatCountByTheirTimes)
{
  const double h = 1.0 / 240.0;
  Scene reference;
  ASSERT_TRUE(reference.Style->Advance(0.0)); // attached: the scene's characteristic length
  ASSERT_EQ(reference.Style->GetParameters()->GetTimeStep(), h);

  // A tap whose press and release fall between two frames: the minimal push,
  // MinimumPress = 0.05 s = 12 steps, then 708 steps of coasting.
  const double tap = ForwardAfter(
    [&](vtkRenderWindowInteractor* i, vtkInteractorStylePhysicalCamera* style)
    {
      Send(i, "w", vtkCommand::KeyPressEvent);
      Send(i, "w", vtkCommand::KeyReleaseEvent);
      EXPECT_TRUE(style->Advance(3.0));
    });
  const double expected = PushedDistance(reference.Style, 12, 720);
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(tap, expected, 1e-9 * expected);

  // A hold of 1.5 s with X's autorepeat pairs (a release and a press at one
  // instant) between the frames moves as one hold of 1.5 s.
  const double repeated = ForwardAfter(
    [&](vtkRenderWindowInteractor* i, vtkInteractorStylePhysicalCamera* style)
    {
      Send(i, "w", vtkCommand::KeyPressEvent);
      for (int frame = 0; frame < 3; ++frame)
      {
        EXPECT_TRUE(style->Advance(0.5));
        Send(i, "w", vtkCommand::KeyReleaseEvent);
        if (frame < 2)
        {
          Send(i, "w", vtkCommand::KeyPressEvent);
        }
      }
      EXPECT_TRUE(style->Advance(1.5));
    });
  const double held = PushedDistance(reference.Style, 360, 720);
  EXPECT_NEAR(repeated, held, 1e-9 * held);
}

// 3Dconnexion events become driving input of the physics; the default TDx
// style of vtkInteractorStyle, which would move the camera directly, is gone.
TEST(Style, TDxEventsDriveThePhysicsOnly)
{
  Scene s;
  EXPECT_EQ(s.Style->GetTDxStyle(), nullptr);
  vtkNew<vtkRenderWindowInteractor> interactor;
  s.Style->SetInteractor(interactor);
  ASSERT_TRUE(s.Style->Advance(0.0));
  const Pose before = TakePose(s.Camera());
  vtkTDxMotionEventInfo motion;
  motion.X = 0.0;
  motion.Y = 0.0;
  motion.Z = -350.0; // full deflection forward
  motion.Angle = 0.0;
  motion.AxisX = 0.0;
  motion.AxisY = 1.0;
  motion.AxisZ = 0.0;
  interactor->InvokeEvent(vtkCommand::TDxMotionEvent, &motion);
  EXPECT_TRUE(TakePose(s.Camera()) == before) << "the event itself must not move the camera";
  double axes[6];
  s.Style->GetDeviceInput(axes);
  EXPECT_EQ(axes[2], -1.0);
  ASSERT_TRUE(s.Style->Advance(1.0));
  double x[3];
  s.Camera()->GetPosition(x);
  const double fmax = s.Style->GetParameters()->GetMaximumForce();
  EXPECT_NEAR(x[2], 20.0 - ViscousDistance(fmax, 1.0, 8.0, 1.0), 1e-12);
}

// Parameter changes apply at the next step.
TEST(Style, LiveParameters)
{
  Scene s;
  s.Style->GetParameters()->SetMass(1.0);
  s.Style->GetParameters()->SetViscousFriction(2.0, 2.0, 2.0);
  s.Style->SetDrivingForce(0.0, 0.0, -2.0);
  ASSERT_TRUE(s.Style->Advance(1.0));
  s.Style->GetParameters()->SetTranslationLock(2, true);
  double before[3];
  s.Camera()->GetPosition(before);
  ASSERT_TRUE(s.Style->Advance(1.0));
  double after[3];
  s.Camera()->GetPosition(after);
  EXPECT_EQ(after[2], before[2]);
  EXPECT_NEAR(before[2], 20.0 - ViscousDistance(2.0, 1.0, 2.0, 1.0), 1e-12);
  vtkNew<vtkPhysicalCameraParameters> other;
  other->ApplyPreset("rail");
  s.Style->SetParameters(other);
  EXPECT_EQ(s.Style->GetParameters(), other.GetPointer());
}


// A wheel click is a push of 0.2 s (48 steps) on the style's clock, as a key
// held that long: the same distance whatever the frames; quick clicks add
// up, queued one after the other, to at most 1 s of push to come.
TEST(Style, WheelClicksArePushesOnTheClockAndAddUp)
{
  Scene reference;
  ASSERT_TRUE(reference.Style->Advance(0.0));
  const double one = PushedDistance(reference.Style, 48, 720);
  for (double frame : { 3.0, 1.0 / 60.0, 0.37, 0.001 })
  {
    const double moved = ForwardAfter(
      [&](vtkRenderWindowInteractor* i, vtkInteractorStylePhysicalCamera* style)
      {
        i->InvokeEvent(vtkCommand::MouseWheelForwardEvent, nullptr);
        AdvanceInFrames(style, 3.0, frame);
      });
    EXPECT_NEAR(moved, one, 1e-9 * one) << "frames of " << frame << " s";
  }
  // Clicks at once, then 3 s: the distance forward.
  auto clicked = [](int clicks, unsigned long event)
  {
    return ForwardAfter(
      [clicks, event](vtkRenderWindowInteractor* i, vtkInteractorStylePhysicalCamera* style)
      {
        for (int k = 0; k < clicks; ++k)
        {
          i->InvokeEvent(event, nullptr);
        }
        EXPECT_TRUE(style->Advance(3.0));
      });
  };
  const double two = clicked(2, vtkCommand::MouseWheelForwardEvent);
  const double expectedTwo = PushedDistance(reference.Style, 96, 720);
  EXPECT_NEAR(two, expectedTwo, 1e-9 * expectedTwo);
  // Twenty clicks at once: pushes start at 0, 0.2, ..., 1.0 s, the rest are
  // dropped: 1.2 s of push.
  const double spun = clicked(20, vtkCommand::MouseWheelForwardEvent);
  const double expectedSpun = PushedDistance(reference.Style, 288, 720);
  EXPECT_NEAR(spun, expectedSpun, 1e-9 * expectedSpun);
  // Backward is the same push the other way.
  const double back = clicked(1, vtkCommand::MouseWheelBackwardEvent);
  EXPECT_NEAR(back, -one, 1e-9 * one);
}

// Shift+W released before its push is over still pushes three times as hard.
TEST(Style, ShiftCountsForTheKeysPressedWithIt)
{
  Scene reference;
  ASSERT_TRUE(reference.Style->Advance(0.0));
  const double moved = ForwardAfter(
    [](vtkRenderWindowInteractor* i, vtkInteractorStylePhysicalCamera* style)
    {
      Send(i, "Shift_L", vtkCommand::KeyPressEvent, true);
      Send(i, "W", vtkCommand::KeyPressEvent, true);
      Send(i, "W", vtkCommand::KeyReleaseEvent, true);
      Send(i, "Shift_L", vtkCommand::KeyReleaseEvent, false);
      EXPECT_TRUE(style->Advance(3.0));
    });
  const double expected = PushedDistance(reference.Style, 12, 720, 3.0);
  EXPECT_NEAR(moved, expected, 1e-9 * expected);
}

// The style takes its own keys first: an application's key observer (at the
// default priority, added after the style, as vedo's) sees every other key,
// and the style's keys only with ConsumeKeys off; an observer placed above
// the style still sees all.
TEST(Style, TakesItsOwnKeysFirst)
{
  Scene s;
  vtkNew<vtkRenderWindowInteractor> interactor;
  s.Style->SetInteractor(interactor);
  ASSERT_TRUE(s.Style->Advance(0.0));
  EXPECT_TRUE(s.Style->GetConsumeKeys());
  std::vector<std::string> seen;
  std::vector<std::string> seenFirst;
  auto record = [](vtkObject* caller, unsigned long event, void* client, void*)
  {
    auto* i = static_cast<vtkRenderWindowInteractor*>(caller);
    static_cast<std::vector<std::string>*>(client)->push_back(
      std::string(event == vtkCommand::CharEvent ? "char " : "key ") + i->GetKeySym());
  };
  vtkNew<vtkCallbackCommand> app;
  app->SetClientData(&seen);
  app->SetCallback(record);
  interactor->AddObserver(vtkCommand::KeyPressEvent, app);
  interactor->AddObserver(vtkCommand::CharEvent, app);
  vtkNew<vtkCallbackCommand> first;
  first->SetClientData(&seenFirst);
  first->SetCallback(record);
  interactor->AddObserver(vtkCommand::KeyPressEvent, first, 100.0f);

  for (const char* key : { "w", "W", "space", "Left", "1", "h", "F1", "Home", "x", "v", "Shift_L" })
  {
    Send(interactor, key, vtkCommand::KeyPressEvent);
    Send(interactor, key, vtkCommand::CharEvent);
    Send(interactor, key, vtkCommand::KeyReleaseEvent);
  }
  const std::vector<std::string> others = { "key x", "char x", "key v", "char v", "key Shift_L",
    "char Shift_L" };
  EXPECT_EQ(seen, others);
  EXPECT_EQ(seenFirst.size(), 11u);
  // The style did act on its keys: W pushed, 1 chose the velocity preset.
  EXPECT_TRUE(s.Style->Advance(1.0));
  double x[3];
  s.Camera()->GetPosition(x);
  EXPECT_LT(x[2], 20.0);

  seen.clear();
  s.Style->SetConsumeKeys(false);
  Send(interactor, "w", vtkCommand::KeyPressEvent);
  Send(interactor, "w", vtkCommand::KeyReleaseEvent);
  EXPECT_EQ(seen, std::vector<std::string>{ "key w" });
  s.Style->SetConsumeKeys(true);
  seen.clear();
  Send(interactor, "w", vtkCommand::KeyPressEvent);
  EXPECT_TRUE(seen.empty());
  // Detached: the interactor's key events reach the application alone.
  s.Style->SetInteractor(nullptr);
  Send(interactor, "w", vtkCommand::KeyPressEvent);
  EXPECT_EQ(seen, std::vector<std::string>{ "key w" });
}

// A drag is a deflection over the style's time: the same press, motion and
// release give the same turn whatever the frames between them, and the
// deflection counts from the motion, not from the press.
TEST(Style, DragsCountByTheirTimes)
{
  auto turn = [](double frame, double moveAt)
  {
    Scene s;
    vtkNew<vtkRenderWindow> window; // for its size: never rendered
    window->SetSize(400, 300);
    window->AddRenderer(s.Renderer);
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(window);
    s.Style->SetInteractor(interactor);
    EXPECT_TRUE(s.Style->Advance(0.0));
    interactor->SetEventPosition(200, 150);
    interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent, nullptr);
    AdvanceInFrames(s.Style, moveAt, frame);
    interactor->SetEventPosition(240, 150); // to the right: yaw right
    interactor->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
    AdvanceInFrames(s.Style, 0.5, frame);
    interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, nullptr);
    AdvanceInFrames(s.Style, 3.0, frame);
    double d[3];
    s.Camera()->GetDirectionOfProjection(d);
    return std::atan2(d[0], -d[2]);
  };
  const double once = turn(0.5, 0.5);
  EXPECT_GT(once, 0.01) << "the drag to the right turned right";
  for (double frame : { 0.1, 1.0 / 60.0, 0.025 })
  {
    EXPECT_NEAR(turn(frame, 0.5), once, 1e-9) << "frames of " << frame << " s";
  }
  // Moved at once or after half a second of holding still: the same 0.5 s
  // of deflection.
  EXPECT_NEAR(turn(0.1, 0.0), once, 1e-9);
}

namespace
{
// A source of its own, as an application writes one: a push forward for the
// first Steps steps it is sampled, button 0 held from step BrakeFrom on.
class TestSource : public vtkPhysicalCameraInputSource
{
public:
  static TestSource* New();
  vtkTypeMacro(TestSource, vtkPhysicalCameraInputSource);
  void Sample(long long step, double stepLength, double axes[6], unsigned int& buttons) override
  {
    if (this->First < 0)
    {
      this->First = step;
    }
    this->Length = stepLength;
    ++this->Samples;
    axes[2] = step - this->First < this->Steps ? -1.0 : 0.0;
    buttons = step - this->First >= this->BrakeFrom ? 1u : 0u;
  }
  long long First = -1;
  long long Steps = 48;
  long long BrakeFrom = 1000000;
  int Samples = 0;
  double Length = 0.0;
};
vtkStandardNewMacro(TestSource);
} // namespace

namespace
{
// Keeps the time the style gave each step it sampled.
class TimedSource : public vtkPhysicalCameraInputSource
{
public:
  static TimedSource* New();
  vtkTypeMacro(TimedSource, vtkPhysicalCameraInputSource);
  void Sample(long long step, double, double axes[6], unsigned int& buttons) override
  {
    this->Steps.push_back(step);
    this->Times.push_back(this->GetStepTime());
    std::fill(axes, axes + 6, 0.0);
    buttons = 0;
  }
  std::vector<long long> Steps;
  std::vector<double> Times;
};
vtkStandardNewMacro(TimedSource);
} // namespace

// An application that steps the style on its own real-time timer gives it
// the steady clock's time of one step: every step sampled after it gets its
// own time, a time step apart (the origin's step begins at the origin). Without
// an origin, and after NaN, no time (scripted steps); an infinite origin is
// refused and the one set stays.
TEST(Style, AnApplicationsRealTimeOriginTimesEachStep)
{
  Scene s;
  ASSERT_TRUE(s.Style->Advance(0.0));
  vtkNew<TimedSource> source;
  s.Style->AddInputSource(source);
  const double h = s.Style->GetParameters()->GetTimeStep();
  ASSERT_TRUE(s.Style->Advance(3 * h));
  ASSERT_EQ(source->Times.size(), 3u);
  for (double t : source->Times)
  {
    EXPECT_TRUE(std::isnan(t)) << "no origin: no time";
  }
  const long long origin = s.Style->GetStepCount();
  s.Style->SetRealTimeOrigin(origin, 1000.0);
  {
    ErrorCapture errors(s.Style);
    s.Style->SetRealTimeOrigin(origin, std::numeric_limits<double>::infinity());
    EXPECT_EQ(errors.Count(), 1u);
    EXPECT_TRUE(errors.LastContains({ "SetRealTimeOrigin: refused", "inf" })) << errors.Last();
  }
  ASSERT_TRUE(s.Style->Advance(10 * h));
  ASSERT_EQ(source->Times.size(), 13u);
  for (std::size_t i = 3; i < 13; ++i)
  {
    EXPECT_EQ(source->Steps[i], origin + static_cast<long long>(i - 3));
    // Step origin + n begins n time steps after the origin.
    EXPECT_NEAR(source->Times[i], 1000.0 + static_cast<double>(i - 3) * h, 1e-9);
  }
  s.Style->SetRealTimeOrigin(0, std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(s.Style->Advance(h));
  EXPECT_TRUE(std::isnan(source->Times.back())) << "cleared";
}

class HostileSource : public vtkPhysicalCameraInputSource
{
public:
  static HostileSource* New();
  vtkTypeMacro(HostileSource, vtkPhysicalCameraInputSource);
  void Sample(long long, double, double axes[6], unsigned int& buttons) override
  {
    const double values[6] = { std::numeric_limits<double>::quiet_NaN(), 4.9e-324, -1e308, -7.0,
      std::numeric_limits<double>::infinity(), 1e-310 };
    std::copy(values, values + 6, axes);
    buttons = 0xFFFFFFFEu; // every button but the brake's, all unmapped
  }
};
vtkStandardNewMacro(HostileSource);

// Sources are sampled before every step and drive the camera as a held key
// would; their buttons map to the style's actions (button 0: the brake).
TEST(Style, InputSourcesAreSampledBeforeEachStep)
{
  Scene reference;
  ASSERT_TRUE(reference.Style->Advance(0.0));
  const double pushed = PushedDistance(reference.Style, 48, 720);

  Scene s;
  ASSERT_TRUE(s.Style->Advance(0.0));
  vtkNew<TestSource> source;
  s.Style->AddInputSource(source);
  s.Style->AddInputSource(source); // counts once
  EXPECT_EQ(s.Style->GetNumberOfInputSources(), 1);
  EXPECT_EQ(source->GetNumberOfSamplers(), 1);
  AdvanceInFrames(s.Style, 3.0, 0.37);
  EXPECT_EQ(source->Samples, 720) << "one sample a step";
  EXPECT_EQ(source->Length, s.Style->GetParameters()->GetTimeStep());
  double x[3];
  s.Camera()->GetPosition(x);
  EXPECT_NEAR(20.0 - x[2], pushed, 1e-9 * pushed);

  // The brake button: the same push coasts a shorter way.
  Scene b;
  ASSERT_TRUE(b.Style->Advance(0.0));
  vtkNew<TestSource> braking;
  braking->BrakeFrom = 48;
  b.Style->AddInputSource(braking);
  EXPECT_EQ(b.Style->GetButtonAction(0), vtkInteractorStylePhysicalCamera::ACTION_BRAKE);
  // The application hears the press, at the step that takes it.
  struct Heard
  {
    vtkInteractorStylePhysicalCamera* Style;
    std::vector<std::array<long long, 3>> Changes; // button, pressed, step
  } heard{ b.Style, {} };
  vtkNew<vtkCallbackCommand> listener;
  listener->SetClientData(&heard);
  listener->SetCallback([](vtkObject*, unsigned long, void* client, void* data)
    {
      auto* h = static_cast<Heard*>(client);
      const int* change = static_cast<const int*>(data);
      h->Changes.push_back({ change[0], change[1], h->Style->GetStepCount() });
    });
  b.Style->AddObserver(vtkInteractorStylePhysicalCamera::SourceButtonEvent, listener);
  const long long firstStep = b.Style->GetStepCount();
  ASSERT_TRUE(b.Style->Advance(3.0));
  EXPECT_TRUE(b.Style->GetBrake()) << "held through the source's button";
  ASSERT_EQ(heard.Changes.size(), 1u) << "pressed once, never let go";
  EXPECT_EQ(heard.Changes[0][0], 0) << "button 0";
  EXPECT_EQ(heard.Changes[0][1], 1) << "pressed";
  // Heard before the step that takes it (the source's 49th sample) is counted.
  EXPECT_EQ(heard.Changes[0][2], firstStep + 48);
  b.Camera()->GetPosition(x);
  // Pushed for T = 0.2 s from rest (m dv/dt = F - k v, tau = m/k): it travels
  // (F/k)(T - tau(1 - e^{-T/tau})) meanwhile and reaches v = (F/k)(1 - e^{-T/tau});
  // braked, the friction is the multiplier times max(k, m), so it coasts
  // v·m/(multiplier·max(k, m)) more (3 s is tens of braked time constants).
  vtkPhysicalCameraParameters* p = b.Style->GetParameters();
  const double m = p->GetMass();
  const double k = p->GetViscousFriction()[2];
  const double f = p->GetMaximumForce();
  const double tau = m / k;
  const double during = f / k * (0.2 - tau * (1.0 - std::exp(-0.2 / tau)));
  const double v = f / k * (1.0 - std::exp(-0.2 / tau));
  const double braked = during + v * m / (p->GetBrakeMultiplier() * std::max(k, m));
  EXPECT_NEAR(20.0 - x[2], braked, 1e-6 * braked);
  b.Style->RemoveInputSource(braking);
  EXPECT_FALSE(b.Style->GetBrake()) << "a removed source lets go of its buttons";
  EXPECT_EQ(braking->GetNumberOfSamplers(), 0);

  // A hostile source (NaN, 1e308, denormals, beyond [-1, 1]): each axis is
  // clamped to [-1, 1], NaN counts as 0, and the camera stays finite.
  Scene h;
  ASSERT_TRUE(h.Style->Advance(0.0));
  vtkNew<HostileSource> hostile;
  h.Style->AddInputSource(hostile);
  ASSERT_TRUE(h.Style->Advance(1.0));
  double w[3];
  h.Style->GetAngularVelocity(w);
  h.Camera()->GetPosition(x);
  EXPECT_TRUE(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]));
  const double travelled = std::sqrt(x[0] * x[0] + x[1] * x[1] + (x[2] - 20.0) * (x[2] - 20.0));
  EXPECT_GT(travelled, 0.0) << "1e308 forward pushes as full deflection";
  // Full deflection is the maximum force F: whatever the friction and the
  // turning, |a| <= F/m, so in 1 s from rest the camera travels at most F/(2m).
  vtkPhysicalCameraParameters* hp = h.Style->GetParameters();
  EXPECT_LE(travelled, hp->GetMaximumForce() / (2.0 * hp->GetMass()))
    << "and no more than full deflection gives";
  EXPECT_TRUE(std::isfinite(w[0]) && std::isfinite(w[1]) && std::isfinite(w[2]));

  // A null source and a bad button action are refused.
  ErrorCapture errors(b.Style);
  b.Style->AddInputSource(nullptr);
  EXPECT_TRUE(errors.LastContains({ "AddInputSource", "null" }));
  b.Style->SetButtonAction(32, vtkInteractorStylePhysicalCamera::ACTION_BRAKE);
  EXPECT_TRUE(errors.LastContains({ "SetButtonAction", "32" }));
  EXPECT_EQ(b.Style->GetNumberOfInputSources(), 0);
}
