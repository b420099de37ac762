// SPDX-License-Identifier: BSD-3-Clause
// The cost of one step of the model, of one controller step for each target
// (the camera, a light, a prop, the orbit), of one style tick without the
// render, and of vtkInteractorStyleFlight's timer tick without the render,
// in one run.
//
//   PhysCamBenchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "PhysCamCorridorScene.h"
#include "PhysCamModel.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraController.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkCamera.h"
#include "vtkInteractorStyleFlight.h"
#include "vtkLight.h"
#include "vtkActor.h"
#include "vtkCubeSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
physcam::Model MakeModel(const char* preset, bool asymmetric)
{
  physcam::Preset p;
  physcam::MakePreset(preset, 30.0, p);
  if (asymmetric)
  {
    // The gyroscopic term is solved (Newton on the implicit midpoint).
    p.Model.Inertia = physcam::Mat3::Diagonal({ 1.0, 1.5, 2.0 });
  }
  physcam::Model m;
  m.SetParameters(p.Model);
  m.SetDrivingForce({ 0.2 * p.MaxForce, 0.0, -p.MaxForce });
  // Turning (yaw, and roll where the metaphor allows it); a constant pitch
  // torque would soon hold the camera at the keep-horizon pitch limit.
  m.SetDrivingTorque({ 0.0, 0.3 * p.MaxTorque, 0.1 * p.MaxTorque });
  return m;
}

void ModelStep(benchmark::State& state, const char* preset, bool asymmetric)
{
  physcam::Model m = MakeModel(preset, asymmetric);
  for (auto _ : state)
  {
    m.Step();
    benchmark::DoNotOptimize(m.GetPosition());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(ModelStep, velocity, "velocity", false);
BENCHMARK_CAPTURE(ModelStep, walk_keep_horizon_height, "walk", false);
BENCHMARK_CAPTURE(ModelStep, inspect_static_springs, "inspect", false);
BENCHMARK_CAPTURE(ModelStep, explore_asymmetric_inertia, "explore", true);

// A step with the body against a wall: the walker in a corridor 2.6 m wide
// with a floor, pushed forward and into its right wall, so that every step
// meets the wall and slides along it, on legs, beside the same walker
// without a field (no contact) in one run. The field is the exact distance
// to the floor and the walls, every 0.1 m. body:2 turns the corridor's grid
// 30° about the vertical: the slide along the wall is then off the grid's
// axes (each cell's cubic), where body:1's runs along one of them (each
// cell's line).
physcam::ScalarField CorridorField(double turn = 0.0)
{
  physcam::ScalarField f;
  f.Dimensions[0] = 33;
  f.Dimensions[1] = 31;
  f.Dimensions[2] = 401;
  f.Origin = { -1.6, -0.5, -39.0 };
  f.Spacing = { 0.1, 0.1, 0.1 };
  std::vector<double> values;
  for (int k = 0; k < f.Dimensions[2]; ++k)
  {
    for (int j = 0; j < f.Dimensions[1]; ++j)
    {
      for (int i = 0; i < f.Dimensions[0]; ++i)
      {
        const double x = f.Origin.x + 0.1 * i;
        const double y = f.Origin.y + 0.1 * j;
        values.push_back(std::max(0.0, std::min({ 1.3 - x, x + 1.3, y })));
      }
    }
  }
  f.SetValues(std::move(values));
  f.AllowNegative = true;
  // Turned about the grid's first point's vertical through the world origin.
  const physcam::Vec3 origin = f.Origin;
  f.Direction = physcam::Mat3::FromColumns({ std::cos(turn), 0.0, -std::sin(turn) },
    { 0.0, 1.0, 0.0 }, { std::sin(turn), 0.0, std::cos(turn) });
  f.Origin = f.Direction * origin;
  f.Validate();
  return f;
}

void ModelStepAgainstAWall(benchmark::State& state)
{
  physcam::Preset p;
  physcam::MakePreset("walk", 25.0, p);
  physcam::Model m;
  m.SetParameters(p.Model);
  const physcam::ScalarField field = CorridorField(state.range(0) == 2 ? M_PI / 6.0 : 0.0);
  if (state.range(0) && !m.SetCollisionField(&field).empty())
  {
    state.SkipWithError("the field was refused");
    return;
  }
  m.SetPose({ 0.0, 1.7, 0.0 }, physcam::Quat{});
  m.SetDrivingForce({ 0.5 * p.MaxForce, 0.0, -p.MaxForce });
  long long contacts = 0;
  long long steps = 0;
  for (auto _ : state)
  {
    if (++steps % 4000 == 0)
    {
      // Back down the corridor: along it, for the turned one.
      m.SetPose(state.range(0) == 2 ? physcam::Vec3{ 0.0, m.GetPosition().y, 0.0 }
                                    : physcam::Vec3{ m.GetPosition().x, m.GetPosition().y, 0.0 },
        m.GetOrientation());
    }
    m.Step();
    contacts += m.GetInContact() ? 1 : 0;
    benchmark::DoNotOptimize(m.GetPosition());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["in_contact"] = static_cast<double>(contacts) / std::max<long long>(1, steps);
}
BENCHMARK(ModelStepAgainstAWall)->Arg(0)->Arg(1)->Arg(2)->ArgName("body");

// The corridor scene and a box 4 m down it (the object in hand of the
// controller's prop target) in a renderer whose window is never rendered.
struct View
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkActor> Box;
  View()
  {
    this->Renderer->AddActor(physcam::MakeCorridorActor());
    vtkNew<vtkCubeSource> box;
    box->SetCenter(0.0, 1.2, -4.0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(box->GetOutputPort());
    this->Box->SetMapper(mapper);
    this->Renderer->AddActor(this->Box);
    this->Window->AddRenderer(this->Renderer);
    this->Interactor->SetRenderWindow(this->Window);
    this->Interactor->EnableRenderOff();
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.0, 1.7, -0.5);
    camera->SetFocalPoint(0.0, 1.7, -5.5);
    camera->SetViewUp(0.0, 1.0, 0.0);
  }
};

// One tick of the physical style at 240 Hz: one step, the camera written, the
// clipping range reset; no render.
void PhysicalStyleTick(benchmark::State& state)
{
  View view;
  vtkNew<vtkInteractorStylePhysicalCamera> style;
  style->SetDefaultRenderer(view.Renderer);
  style->GetParameters()->ApplyPreset("walk");
  style->Advance(0.0);
  style->SetDrivingForce(0.0, 0.0, -0.01);
  style->SetDrivingTorque(0.0, 0.05, 0.0);
  const double h = style->GetParameters()->GetTimeStep();
  for (auto _ : state)
  {
    style->Advance(h);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(PhysicalStyleTick);

// One step of the controller at 240 Hz for each target: the input, the
// step, the target written (the camera with its clipping range; a light's
// position and focal point; a prop's position and orientation; the orbit's
// eye about its pivot). Arg: the controller's TARGET_ value.
void ControllerStep(benchmark::State& state)
{
  View view;
  vtkNew<vtkPhysicalCameraController> controller;
  controller->SetDefaultRenderer(view.Renderer);
  controller->GetParameters()->ApplyPreset("walk");
  controller->Advance(0.0);
  vtkNew<vtkLight> light;
  light->SetPositional(true);
  light->SetPosition(0.5, 2.0, -2.0);
  light->SetFocalPoint(0.0, 0.0, -6.0);
  view.Renderer->AddLight(light);
  vtkActor* prop = view.Box;
  switch (state.range(0))
  {
    case vtkPhysicalCameraController::TARGET_LIGHT:
      controller->SetTargetToLight(light);
      break;
    case vtkPhysicalCameraController::TARGET_PROP:
      controller->SetTargetToProp(prop);
      break;
    case vtkPhysicalCameraController::TARGET_ORBIT:
      controller->SetOrbitPivot(0.0, 1.0, -6.0);
      controller->SetTargetToOrbit();
      break;
    default:
      break;
  }
  controller->SetDrivingForce(0.0, 0.0, -0.01);
  controller->SetDrivingTorque(0.0, 0.05, 0.0);
  const double h = controller->GetParameters()->GetTimeStep();
  for (auto _ : state)
  {
    controller->Advance(h);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(ControllerStep)
  ->Arg(vtkPhysicalCameraController::TARGET_CAMERA)
  ->Arg(vtkPhysicalCameraController::TARGET_LIGHT)
  ->Arg(vtkPhysicalCameraController::TARGET_PROP)
  ->Arg(vtkPhysicalCameraController::TARGET_ORBIT)
  ->ArgName("target");

// vtkInteractorStyleFlight's timer tick while flying forward: steering, the
// motion, the camera finished (clipping range, view up); the render is off.
void FlightStyleTick(benchmark::State& state)
{
  View view;
  vtkNew<vtkInteractorStyleFlight> flight;
  view.Interactor->SetInteractorStyle(flight);
  flight->SetCurrentRenderer(view.Renderer);
  flight->SetDefaultRenderer(view.Renderer);
  view.Interactor->SetEventPosition(150, 150);
  view.Interactor->SetSize(300, 300);
  flight->UseTimersOff(); // the benchmark calls the tick itself
  flight->StartForwardFly();
  for (auto _ : state)
  {
    flight->OnTimer();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(FlightStyleTick);
} // namespace

BENCHMARK_MAIN();
