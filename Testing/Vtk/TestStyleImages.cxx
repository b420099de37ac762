// SPDX-License-Identifier: BSD-3-Clause
// Image regression tests of the physical camera, each driven by Advance and
// driving forces (so the image is deterministic) and each asserting the
// camera's pose against the solution of the model's equations. Also the real
// time path: the timer, the desired update rate, start and end of interaction.
//
// Needs an X display (xvfb-run -a). Baselines: Testing/Baselines/*.png;
// PHYSCAM_UPDATE_BASELINES=1 rewrites them from this build.
#include "PhysCamCorridorScene.h"
#include "SerialEmulator.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkSpaceballDevice.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkImageProperty.h"
#include "vtkImageSlice.h"
#include "vtkImageSliceMapper.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkProximityField.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
struct CorridorView
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkInteractorStylePhysicalCamera> Style;

  CorridorView()
  {
    this->Renderer->AddActor(physcam::MakeCorridorActor());
    this->Renderer->SetBackground(0.1, 0.1, 0.15);
    this->Window->SetSize(400, 300);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetViewAngle(60.0);
    // At the corridor's entrance, eye height 1.7 m, looking down the corridor.
    camera->SetPosition(0.0, 1.7, -0.5);
    camera->SetFocalPoint(0.0, 1.7, -5.5);
    camera->SetViewUp(0.0, 1.0, 0.0);
    this->Style->SetDefaultRenderer(this->Renderer);
  }
  vtkCamera* Camera() { return this->Renderer->GetActiveCamera(); }
};

// Compares the window with a baseline (VTK's image difference, threshold 10
// as VTK's own regression tests use), or rewrites the baseline when asked.
bool MatchesBaseline(vtkRenderWindow* window, const std::string& name)
{
  window->Render();
  const std::string baseline = std::string(PHYSCAM_BASELINE_DIR) + "/" + name + ".png";
  const char* update = std::getenv("PHYSCAM_UPDATE_BASELINES");
  if (update && std::string(update) == "1")
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(baseline.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    return true;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(PHYSCAM_TEST_OUTPUT_DIR);
  testing->SetRenderWindow(window);
  return testing->RegressionTest(10.0) == vtkTesting::PASSED;
}

double ViscousDistance(double force, double mass, double friction, double t)
{
  const double tau = mass / friction;
  return force / friction * (t - tau * (1.0 - std::exp(-t / tau)));
}
} // namespace

// A walk along the corridor. Walk preset: m = 1 kg, k_vd = 6 N·s/m, full push
// F = 0.36·L N (L the scene diagonal), level. From rest the distance after t
// is (F/k)(t - τ(1 - e^{-t/τ})), τ = 1/6 s; x and the eye height do not move
// (the push on z exceeds the 5% static threshold, the other axes feel none).
TEST(StyleImages, CorridorWalk)
{
  CorridorView view;
  vtkPhysicalCameraParameters* p = view.Style->GetParameters();
  ASSERT_TRUE(p->ApplyPreset("walk"));
  ASSERT_TRUE(view.Style->Advance(0.0));
  const double L = p->GetCharacteristicLength();
  const double force = p->GetMaximumForce();
  EXPECT_NEAR(force, 0.36 * L, 1e-12 * L);
  // The entrance view differs from the walked one: the comparison can fail.
  EXPECT_FALSE(MatchesBaseline(view.Window, "corridor-walk") &&
    std::getenv("PHYSCAM_UPDATE_BASELINES") == nullptr);

  view.Style->SetDrivingForce(0.0, 0.0, -force);
  ASSERT_TRUE(view.Style->Advance(2.0));
  view.Style->SetDrivingForce(0.0, 0.0, 0.0);
  double x[3];
  view.Camera()->GetPosition(x);
  EXPECT_NEAR(x[2], -0.5 - ViscousDistance(force, 1.0, 6.0, 2.0), 1e-9);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_EQ(x[1], 1.7);
  double up[3];
  view.Camera()->GetViewUp(up);
  EXPECT_NEAR(up[1], 1.0, 1e-15);
  EXPECT_TRUE(MatchesBaseline(view.Window, "corridor-walk"));
}

// A turn with keep-horizon. The camera starts pitched down 15° and rolled 10°;
// the tripod preset (translation locked, keep-horizon, k_rot = 8 N·m·s/rad,
// I = 1 kg·m², full torque 6.4 N·m) removes the roll at the first step and,
// under a quarter of the full torque T, yaws about world up by
// θ = (T/k)(t - τ(1 - e^{-t/τ})), τ = 1/8 s (about 17° in 1.5 s), keeping the
// pitch.
TEST(StyleImages, KeepHorizonTurn)
{
  CorridorView view;
  const double pitch = -15.0 * M_PI / 180.0;
  const double roll = 10.0 * M_PI / 180.0;
  const double forward0[3] = { 0.0, std::sin(pitch), -std::cos(pitch) };
  view.Camera()->SetFocalPoint(
    forward0[0] * 5.0, 1.7 + forward0[1] * 5.0, -0.5 + forward0[2] * 5.0);
  view.Camera()->OrthogonalizeViewUp();
  view.Camera()->Roll(roll * 180.0 / M_PI);
  vtkPhysicalCameraParameters* p = view.Style->GetParameters();
  ASSERT_TRUE(p->ApplyPreset("tripod"));
  const double torque = p->GetMaximumTorque();
  EXPECT_NEAR(torque, 6.4, 1e-12);
  view.Style->SetDrivingTorque(0.0, -0.25 * torque, 0.0); // turn right
  ASSERT_TRUE(view.Style->Advance(1.5));
  const double theta = -ViscousDistance(0.25 * torque, 1.0, 8.0, 1.5);
  // forward0 turned about +y by theta.
  const double expected[3] = { forward0[0] * std::cos(theta) + forward0[2] * std::sin(theta),
    forward0[1], -forward0[0] * std::sin(theta) + forward0[2] * std::cos(theta) };
  double d[3];
  view.Camera()->GetDirectionOfProjection(d);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(d[i], expected[i], 1e-9) << i;
  }
  double position[3];
  view.Camera()->GetPosition(position);
  EXPECT_EQ(position[0], 0.0);
  EXPECT_EQ(position[1], 1.7);
  EXPECT_EQ(position[2], -0.5);
  // right = d × up is horizontal: no roll.
  double up[3];
  view.Camera()->GetViewUp(up);
  const double right[3] = { d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2],
    d[0] * up[1] - d[1] * up[0] };
  EXPECT_NEAR(right[1], 0.0, 1e-14);
  EXPECT_TRUE(MatchesBaseline(view.Window, "keep-horizon-turn"));
}

// A push below the static threshold springs back. Position preset: the
// threshold is never reached; the mount spring k_ss = F_max/(0.1·L) (critically
// damped) deflects by F/k_ss = 0.01·L under a tenth of the full push, to the
// right; released, the camera returns to where it started.
TEST(StyleImages, PushBelowThresholdSpringsBack)
{
  CorridorView view;
  vtkPhysicalCameraParameters* p = view.Style->GetParameters();
  ASSERT_TRUE(p->ApplyPreset("position"));
  ASSERT_TRUE(view.Style->Advance(0.0));
  const double L = p->GetCharacteristicLength();
  double start[3];
  view.Camera()->GetPosition(start);
  view.Style->SetDrivingForce(0.1 * p->GetMaximumForce(), 0.0, 0.0);
  ASSERT_TRUE(view.Style->Advance(12.0)); // 38 decay times of sqrt(k/m)
  EXPECT_TRUE(view.Style->GetTranslationStatic(0));
  double x[3];
  view.Camera()->GetPosition(x);
  EXPECT_NEAR(x[0], start[0] + 0.01 * L, 1e-9 * L);
  EXPECT_EQ(x[1], start[1]);
  EXPECT_EQ(x[2], start[2]);
  EXPECT_NEAR(view.Style->GetPotentialEnergy(),
    0.5 * (p->GetMaximumForce() / (0.1 * L)) * (0.01 * L) * (0.01 * L), 1e-9 * L);
  EXPECT_TRUE(MatchesBaseline(view.Window, "spring-deflected"));

  view.Style->SetDrivingForce(0.0, 0.0, 0.0);
  ASSERT_TRUE(view.Style->Advance(12.0));
  view.Camera()->GetPosition(x);
  EXPECT_NEAR(x[0], start[0], 1e-9 * L);
  EXPECT_TRUE(view.Style->IsAtRest());
  EXPECT_TRUE(MatchesBaseline(view.Window, "spring-released"));
}

// The viscosity field of the corridor, seen from above at eye height, with the
// path of a walk through it. Walk preset (k_vd = 6 N·s/m, m = 1 kg) with the
// proximity field as a multiplier (10 on the surfaces, falling to 1 over 5% of
// the scene's diagonal): near the walls and pillars the friction grows, so the
// same 8 s push covers less ground than the closed form without the field,
// (F/k)(t - τ(1 - e^{-t/τ})), gives.
TEST(StyleImages, ViscosityFieldAndPath)
{
  CorridorView view;
  vtkPhysicalCameraParameters* p = view.Style->GetParameters();
  ASSERT_TRUE(p->ApplyPreset("walk"));
  vtkNew<vtkProximityField> field;
  field->SetRenderer(view.Renderer);
  field->SetVoxelSize(0.2);
  field->SetPadding(0.02);
  field->Update();
  vtkImageData* image = field->GetOutput();
  ASSERT_GT(image->GetNumberOfPoints(), 1000);
  ASSERT_TRUE(view.Style->SetViscosityField(image, "Viscosity"));
  ASSERT_TRUE(view.Style->Advance(0.0));
  const double force = p->GetMaximumForce();
  // Walk down the corridor, a little left of its middle.
  view.Camera()->SetPosition(-0.3, 1.7, -0.5);
  view.Camera()->SetFocalPoint(-0.3, 1.7, -5.5);
  view.Style->SetDrivingForce(0.0, 0.0, -force);
  vtkNew<vtkPoints> path;
  double lowest = 1e300;
  double highest = 0.0;
  for (int n = 0; n < 80; ++n)
  {
    ASSERT_TRUE(view.Style->Advance(0.1));
    path->InsertNextPoint(view.Camera()->GetPosition());
    lowest = std::min(lowest, view.Style->GetViscosityFieldValue());
    highest = std::max(highest, view.Style->GetViscosityFieldValue());
  }
  double x[3];
  view.Camera()->GetPosition(x);
  const double free = ViscousDistance(force, 1.0, 6.0, 8.0);
  EXPECT_LT(-0.5 - x[2], 0.8 * free);
  EXPECT_GT(-0.5 - x[2], 0.05 * free);
  EXPECT_GE(lowest, 1.0);
  EXPECT_GT(highest, 2.0);
  EXPECT_LE(highest, 10.0);

  // The picture: the field's slice at eye height, the path over it, from above.
  vtkNew<vtkRenderer> top;
  top->SetBackground(0.1, 0.1, 0.15);
  int extent[6];
  image->GetExtent(extent);
  const int slice =
    static_cast<int>(std::lround((1.7 - image->GetOrigin()[1]) / image->GetSpacing()[1]));
  vtkNew<vtkImageSliceMapper> sliceMapper;
  sliceMapper->SetInputData(image);
  sliceMapper->SetOrientationToY();
  sliceMapper->SetSliceNumber(slice);
  vtkNew<vtkLookupTable> colors;
  colors->SetRange(1.0, 10.0);
  colors->SetHueRange(0.66, 0.0);
  colors->Build();
  vtkNew<vtkImageSlice> sliceActor;
  sliceActor->SetMapper(sliceMapper);
  sliceActor->GetProperty()->SetLookupTable(colors);
  sliceActor->GetProperty()->UseLookupTableScalarRangeOn();
  sliceActor->GetProperty()->SetInterpolationTypeToNearest();
  top->AddViewProp(sliceActor);
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(path->GetNumberOfPoints());
  for (vtkIdType n = 0; n < path->GetNumberOfPoints(); ++n)
  {
    line->InsertCellPoint(n);
  }
  vtkNew<vtkPolyData> pathData;
  pathData->SetPoints(path);
  pathData->SetLines(line);
  vtkNew<vtkPolyDataMapper> pathMapper;
  pathMapper->SetInputData(pathData);
  vtkNew<vtkActor> pathActor;
  pathActor->SetMapper(pathMapper);
  pathActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  pathActor->GetProperty()->SetLineWidth(3.0);
  pathActor->SetPosition(0.0, 0.5, 0.0); // above the slice
  top->AddActor(pathActor);
  vtkCamera* camera = top->GetActiveCamera();
  camera->ParallelProjectionOn();
  // The corridor's first 12 m, entrance on the left, seen from above.
  camera->SetPosition(0.0, 50.0, -6.0);
  camera->SetFocalPoint(0.0, 0.0, -6.0);
  camera->SetViewUp(-1.0, 0.0, 0.0);
  camera->SetParallelScale(2.4);
  top->ResetCameraClippingRange();
  view.Window->RemoveRenderer(view.Renderer);
  view.Window->AddRenderer(top);
  view.Window->SetSize(600, 240);
  EXPECT_TRUE(MatchesBaseline(view.Window, "viscosity-field-path"));
}

// The real-time path: a push starts the timer and the interactive frame rate;
// the timer consumes real time in whole steps; at rest the timer stops and the
// still rate returns (StartInteraction / EndInteraction around it).
TEST(StyleRealTime, TimerAndUpdateRates)
{
  CorridorView view;
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(view.Window);
  interactor->SetInteractorStyle(view.Style);
  interactor->SetDesiredUpdateRate(25.0);
  interactor->SetStillUpdateRate(0.5);
  interactor->Initialize();
  int starts = 0;
  int ends = 0;
  int ticks = 0;
  vtkNew<vtkCallbackCommand> counter;
  struct Counts
  {
    int* Starts;
    int* Ends;
    int* Ticks;
  } counts{ &starts, &ends, &ticks };
  counter->SetClientData(&counts);
  counter->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void*)
    {
      auto* c = static_cast<Counts*>(client);
      if (event == vtkCommand::StartInteractionEvent)
      {
        ++*c->Starts;
      }
      else if (event == vtkCommand::EndInteractionEvent)
      {
        ++*c->Ends;
      }
      else
      {
        ++*c->Ticks;
      }
    });
  view.Style->AddObserver(vtkCommand::StartInteractionEvent, counter);
  view.Style->AddObserver(vtkCommand::EndInteractionEvent, counter);
  view.Style->AddObserver(vtkCommand::InteractionEvent, counter);

  ASSERT_TRUE(view.Style->Advance(0.0));
  view.Style->SetDrivingForce(0.0, 0.0, -view.Style->GetParameters()->GetMaximumForce());
  EXPECT_EQ(starts, 1);
  EXPECT_EQ(view.Window->GetDesiredUpdateRate(), 25.0);

  // Let the event loop run: 0.4 s pushing, then released until it rests.
  struct Script
  {
    vtkRenderWindowInteractor* Interactor;
    vtkInteractorStylePhysicalCamera* Style;
    int Release;
    int Quit;
  } script{ interactor, view.Style, interactor->CreateOneShotTimer(400),
    interactor->CreateOneShotTimer(3000) };
  vtkNew<vtkCallbackCommand> driver;
  driver->SetClientData(&script);
  driver->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* call)
    {
      auto* s = static_cast<Script*>(client);
      const int id = call ? *static_cast<int*>(call) : -1;
      if (id == s->Release)
      {
        s->Style->SetDrivingForce(0.0, 0.0, 0.0);
      }
      else if (id == s->Quit)
      {
        s->Interactor->TerminateApp();
      }
    });
  interactor->AddObserver(vtkCommand::TimerEvent, driver);
  const auto begin = std::chrono::steady_clock::now();
  interactor->Start();
  const double elapsed =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

  EXPECT_GT(ticks, 5);
  EXPECT_EQ(ends, 1);
  EXPECT_EQ(view.Window->GetDesiredUpdateRate(), 0.5);
  EXPECT_TRUE(view.Style->IsAtRest());
  // Real time consumed in whole steps of 1/240 s, never more than elapsed.
  EXPECT_GT(view.Style->GetStepCount(), 0);
  EXPECT_LE(view.Style->GetStepCount(), static_cast<long long>(elapsed * 240.0) + 1);
  double x[3];
  view.Camera()->GetPosition(x);
  EXPECT_LT(x[2], -0.6);
}

// A long real-time run: the interactor's event loop with the style's timer,
// a Spaceball on a pseudo-terminal driving it (the device polls itself on
// its own timer), unplugged and plugged back in the middle. Nothing crashes,
// the camera stays finite, the device comes back; under the sanitizers
// (scripts/sanitize) this run is also checked for leaks and races.
TEST(StyleRealTime, DeviceUnpluggedAndBackWhileFlying)
{
  CorridorView view;
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(view.Window);
  interactor->SetInteractorStyle(view.Style);
  interactor->Initialize();
  ASSERT_TRUE(view.Style->Advance(0.0));
  const std::string link = std::string(PHYSCAM_TEST_OUTPUT_DIR) + "/soak-spaceball";
  SerialEmulator emulator(SerialEmulator::Model::Spaceball4000, link);
  ASSERT_TRUE(emulator.Plug());
  emulator.SetState({ 0, 0, 3000, 0, 300, 0 }, 0);
  vtkNew<vtkSpaceballDevice> device;
  device->SetSerialPort(link.c_str());
  ASSERT_TRUE(device->Open());
  view.Style->AddInputSource(device);
  device->SetInteractor(interactor);
  int connected = 0;
  int disconnected = 0;
  struct Counts
  {
    int* Connected;
    int* Disconnected;
  } counts{ &connected, &disconnected };
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&counts);
  counter->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void*)
    {
      auto* c = static_cast<Counts*>(client);
      ++*(event == vtkSpaceballDevice::DeviceConnectedEvent ? c->Connected : c->Disconnected);
    });
  device->AddObserver(vtkSpaceballDevice::DeviceConnectedEvent, counter);
  device->AddObserver(vtkSpaceballDevice::DeviceDisconnectedEvent, counter);
  vtkNew<vtkCallbackCommand> quiet; // the disconnection's warning is expected
  device->AddObserver(vtkCommand::WarningEvent, quiet);

  struct Script
  {
    vtkRenderWindowInteractor* Interactor;
    SerialEmulator* Emulator;
    int Unplug;
    int Replug;
    int Quit;
  } script{ interactor, &emulator, interactor->CreateOneShotTimer(1500),
    interactor->CreateOneShotTimer(2500), interactor->CreateOneShotTimer(4500) };
  vtkNew<vtkCallbackCommand> driver;
  driver->SetClientData(&script);
  driver->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* call)
    {
      auto* s = static_cast<Script*>(client);
      const int id = call ? *static_cast<int*>(call) : -1;
      if (id == s->Unplug)
      {
        s->Emulator->Unplug();
      }
      else if (id == s->Replug)
      {
        s->Emulator->Plug();
        s->Emulator->SetState({ 2000, 0, 0, 0, -300, 0 }, 1);
      }
      else if (id == s->Quit)
      {
        s->Interactor->TerminateApp();
      }
    });
  interactor->AddObserver(vtkCommand::TimerEvent, driver);
  interactor->Start();

  EXPECT_EQ(disconnected, 1);
  EXPECT_EQ(connected, 2) << "at the first poll, and when it came back";
  EXPECT_TRUE(device->IsConnected());
  double x[3];
  view.Camera()->GetPosition(x);
  EXPECT_TRUE(std::isfinite(x[0] + x[1] + x[2]));
  EXPECT_GT(view.Style->GetStepCount(), 240);
  view.Style->RemoveInputSource(device);
  device->Close();
}

// The mouse as a virtual joystick: a left drag to the right turns the view to
// the right (a negative torque about +y); the wheel gives a short forward push.
TEST(StyleMouse, DragTurnsAndWheelPushes)
{
  CorridorView view;
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(view.Window);
  interactor->SetInteractorStyle(view.Style);
  ASSERT_TRUE(view.Style->Advance(0.0));
  interactor->SetEventPosition(200, 150);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent, nullptr);
  interactor->SetEventPosition(275, 150); // a full deflection: a quarter of 300 pixels
  interactor->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
  ASSERT_TRUE(view.Style->Advance(0.5));
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, nullptr);
  double w[3];
  view.Style->GetAngularVelocity(w);
  EXPECT_LT(w[1], -0.1);
  double d[3];
  view.Camera()->GetDirectionOfProjection(d);
  EXPECT_GT(d[0], 0.05) << "turned to the right";

  view.Style->ResetState();
  double before[3];
  view.Camera()->GetPosition(before);
  interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, nullptr);
  ASSERT_TRUE(view.Style->Advance(1.0));
  double after[3];
  view.Camera()->GetPosition(after);
  const double moved =
    (after[0] - before[0]) * d[0] + (after[1] - before[1]) * d[1] + (after[2] - before[2]) * d[2];
  // Velocity preset (m = 1, k = 8): a push F for T = 0.2 s travels F·T/k in
  // all; after 1 s all but 1e-3 of it (the rest decays as e^{-8t}).
  const double force = view.Style->GetParameters()->GetMaximumForce();
  EXPECT_NEAR(moved, force * 0.2 / 8.0, 2e-3 * force * 0.2 / 8.0) << "the wheel pushed forward";
}
