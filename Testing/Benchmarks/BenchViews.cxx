// SPDX-License-Identifier: BSD-3-Clause
// A frame of the walkthrough inside Colin27's left lateral ventricle
// (ch2.nii.gz, the walls above 45, the camera at -5,4,18 as the ventricle
// session starts), at 960 x 600 off screen, in each view: the endoscopic
// surface (its walls and headlight), the volume rendering it stands beside,
// both, and the surface with the three slices that follow the camera. The
// camera looks round where it stands, 15 degrees a frame (24 frames: every
// way along and across the ventricle), and each frame waits for the drawing
// to finish. Needs an X display (xvfb-run -a): Debian's VTK renders through X.
//   xvfb-run -a PhysCamRenderBenchmarks
#include "PhysCamScene.h"
#include "vtkPhysCamEndoscopicView.h"
#include "vtkPhysCamSliceViews.h"
#include "vtkVolumeProximityField.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace
{
namespace wt = physcam::walkthrough;

struct Ventricle
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  wt::Scene Scene;
  vtkSmartPointer<vtkImageData> Field;
  vtkNew<vtkPhysCamEndoscopicView> Walls;
  vtkNew<vtkPhysCamSliceViews> Slices;
  std::string Error;

  Ventricle()
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(960, 600);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Error = wt::LoadFile(PHYSCAM_COLIN27, this->Renderer, this->Window, this->Scene);
    if (!this->Error.empty())
    {
      return;
    }
    wt::ShowValuesAbove(this->Scene, 45.0);
    vtkNew<vtkVolumeProximityField> field;
    field->SetInputData(this->Scene.Image);
    field->SetIsoValue(45.0);
    field->Update();
    this->Field = field->GetOutput();
    this->Walls->SetRenderer(this->Renderer);
    this->Walls->SetVolume(this->Scene.Volume);
    if (!this->Walls->SetField(this->Field))
    {
      this->Error = this->Walls->GetLastError();
      return;
    }
    this->Walls->SetNearDistance(0.88); // half the body's 1.76 mm
    this->Walls->SetLightReach(17.6);
    // Where the session starts, looking the way the framed head is seen.
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    double position[3], focal[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    const double at[3] = { -5.0, 4.0, 18.0 };
    camera->SetPosition(at);
    camera->SetFocalPoint(at[0] + focal[0] - position[0], at[1] + focal[1] - position[1],
      at[2] + focal[2] - position[2]);
    this->Renderer->ResetCameraClippingRange();
  }
};

Ventricle& Scene()
{
  static std::unique_ptr<Ventricle> scene(new Ventricle);
  return *scene;
}

// mode: vtkPhysCamEndoscopicView's; slices: the three beside it.
void VentricleFrame(benchmark::State& state)
{
  Ventricle& v = Scene();
  if (!v.Error.empty())
  {
    state.SkipWithError(v.Error.c_str());
    return;
  }
  v.Walls->SetMode(static_cast<int>(state.range(0)));
  const bool slices = state.range(1) != 0;
  if (slices)
  {
    v.Slices->SetImage(v.Scene.Image);
    v.Slices->SetField(v.Field);
    v.Slices->SetRenderWindow(v.Window);
    v.Slices->SetCamera(v.Renderer->GetActiveCamera());
    v.Renderer->SetViewport(0.0, 0.0, 0.7, 1.0);
  }
  v.Window->Render(); // shaders, textures and the like: not timed
  v.Window->WaitForCompletion();
  for (auto _ : state)
  {
    v.Renderer->GetActiveCamera()->Yaw(15.0);
    v.Renderer->ResetCameraClippingRange();
    v.Window->Render();
    v.Window->WaitForCompletion();
  }
  v.Slices->SetRenderWindow(nullptr);
  v.Renderer->SetViewport(0.0, 0.0, 1.0, 1.0);
}
} // namespace

BENCHMARK(VentricleFrame)
  ->ArgNames({ "mode", "slices" })
  ->Args({ vtkPhysCamEndoscopicView::SURFACE, 0 })
  ->Args({ vtkPhysCamEndoscopicView::SURFACE, 1 })
  ->Args({ vtkPhysCamEndoscopicView::VOLUME, 0 })
  ->Args({ vtkPhysCamEndoscopicView::BOTH, 0 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(24);

BENCHMARK_MAIN();
