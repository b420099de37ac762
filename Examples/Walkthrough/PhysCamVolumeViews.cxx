// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamVolumeViews.h"

#include "PhysCamScene.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <cmath>
#include <cstdio>

namespace physcam
{
namespace walkthrough
{
namespace
{
// The part of the window the slices take, on the right.
constexpr double SlicesFrom = 0.7;

std::string Describe(int mode)
{
  switch (mode)
  {
    case vtkPhysCamEndoscopicView::SURFACE:
      return "view: surface (the walls, lit from the eye)";
    case vtkPhysCamEndoscopicView::BOTH:
      return "view: both (the walls in the volume)";
    default:
      return "view: volume";
  }
}

} // namespace

std::string VolumeViews::Attach(const Scene& scene, vtkRenderer* renderer, vtkRenderWindow* window,
  vtkInteractorStylePhysicalCamera* style, const std::string& mode, bool slices, bool inside,
  void (*tell)(void*, const std::string&), void* client)
{
  int chosen = mode.empty()
    ? (inside ? vtkPhysCamEndoscopicView::SURFACE : vtkPhysCamEndoscopicView::VOLUME)
    : vtkPhysCamEndoscopicView::GetModeFromName(mode.c_str());
  if (chosen < 0)
  {
    return "--view " + mode + ": the views are surface, volume and both";
  }
  if (scene.Kind != Scene::VOLUME)
  {
    return mode.empty() ? "" : "--view is for a volume; the scene is not one";
  }
  this->Renderer = renderer;
  this->Window = window;
  this->Style = style;
  this->Shown = &scene;
  this->Endoscopy->SetRenderer(renderer);
  this->Endoscopy->SetVolume(scene.Volume);
  this->HasSurface = scene.Collision && this->Endoscopy->SetField(scene.Collision);
  if (!this->HasSurface)
  {
    tell(client,
      std::string("no endoscopic view: ") +
        (scene.Collision ? this->Endoscopy->GetLastError() : "the volume has no field"));
    chosen = vtkPhysCamEndoscopicView::VOLUME;
  }
  this->Endoscopy->SetMode(chosen);
  this->FitToBody();
  // The slices are made for every volume, shown when asked (L shows and
  // hides them).
  this->HasSlices = this->Slices->SetImage(scene.Image);
  if (!this->HasSlices)
  {
    if (slices)
    {
      tell(client, this->Slices->GetLastError());
    }
  }
  else
  {
    if (scene.Collision)
    {
      this->Slices->SetField(scene.Collision);
    }
    this->Slices->SetRenderWindow(window);
    this->Slices->SetCamera(renderer->GetActiveCamera());
    this->Slices->SetVisibility(slices);
  }
  this->Layout();
  return "";
}

void VolumeViews::FitToBody()
{
  if (!this->Style)
  {
    return;
  }
  // The wall comes no nearer than the body's radius: the near plane within
  // half of it, the light's half intensity ten radii ahead (a 45 mm
  // ventricle with a 1.8 mm body: its far end in the dark).
  const double radius = this->Style->GetParameters()->GetCollisionRadius();
  const double length = this->Style->GetParameters()->GetCharacteristicLength();
  const double body = radius > 0.0 ? radius : 0.01 * length;
  if (body > 0.0)
  {
    this->Endoscopy->SetNearDistance(0.5 * body);
    this->Endoscopy->SetLightReach(10.0 * body);
  }
}

std::string VolumeViews::NextMode()
{
  if (!this->Attached())
  {
    return "";
  }
  if (!this->HasSurface)
  {
    return "view: volume (no walls to show: the volume has no field)";
  }
  this->Endoscopy->SetMode((this->Endoscopy->GetMode() + 1) % 3);
  return Describe(this->Endoscopy->GetMode());
}

std::string VolumeViews::ToggleSlices()
{
  if (!this->Attached())
  {
    return "";
  }
  if (!this->HasSlices)
  {
    return "no slices: " + std::string(this->Slices->GetLastError());
  }
  this->Slices->SetVisibility(!this->Slices->GetVisibility());
  this->Layout();
  return this->Slices->GetVisibility() ? "slices shown (a click on one sets the camera there)"
                                       : "slices hidden";
}

std::string VolumeViews::Click(int x, int y)
{
  if (!this->Attached() || !this->HasSlices)
  {
    return "";
  }
  double world[3];
  const int slice = this->Slices->Pick(x, y, world);
  if (slice < 0)
  {
    return "";
  }
  char where[128];
  std::snprintf(where, sizeof(where), "%.1f %.1f %.1f", world[0], world[1], world[2]);
  const char* name = vtkPhysCamSliceViews::GetSliceName(slice);
  if (!this->Shown->Collision)
  {
    return std::string("the camera stays: the volume has no field to say where the free space is");
  }
  const double clearance = DistanceAt(this->Shown->Collision, world);
  const double radius = this->Style->GetParameters()->GetCollisionRadius();
  if (!(clearance > radius))
  {
    return std::string("the camera stays: ") + where + " on the " + name + " slice is " +
      (clearance > 0.0 ? "too near the walls for the body" : "in the walls, not free space");
  }
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->SetPosition(world);
  camera->SetFocalPoint(world[0] + focal[0] - position[0], world[1] + focal[1] - position[1],
    world[2] + focal[2] - position[2]);
  this->Renderer->ResetCameraClippingRange();
  this->Style->ResetState(); // there at rest: the model takes the new pose
  this->Style->Advance(0.0);
  return std::string("camera set to ") + where + " (" + name + " slice)";
}

std::string VolumeViews::DescribeSlices()
{
  if (!this->HasSlices || !this->Slices->GetVisibility())
  {
    return "";
  }
  this->Slices->Update();
  std::string text = "slices";
  const int* size = this->Window->GetSize();
  for (int s = 0; s < 3; ++s)
  {
    vtkRenderer* renderer = this->Slices->GetRenderer(s);
    double marker[3];
    this->Slices->GetMarker(s)->GetPoint(0, marker);
    renderer->SetWorldPoint(marker[0], marker[1], marker[2], 1.0);
    renderer->WorldToDisplay();
    const double* at = renderer->GetDisplayPoint();
    const double* v = renderer->GetViewport();
    const double scale =
      (v[3] - v[1]) * size[1] / (2.0 * renderer->GetActiveCamera()->GetParallelScale());
    char part[128];
    std::snprintf(part, sizeof(part), " %s %.1f %.1f %.6g", vtkPhysCamSliceViews::GetSliceName(s),
      at[0], size[1] - 1 - at[1], scale);
    text += part;
  }
  return text;
}

int VolumeViews::Resize(int width, int height)
{
  (void)height;
  this->Layout();
  return this->Slices->GetVisibility() ? static_cast<int>(SlicesFrom * width) : width;
}

void VolumeViews::Layout()
{
  const bool shown = this->HasSlices && this->Slices->GetVisibility();
  this->Slices->SetViewport(SlicesFrom, 0.0, 1.0, 1.0);
  if (this->Renderer)
  {
    this->Renderer->SetViewport(0.0, 0.0, shown ? SlicesFrom : 1.0, 1.0);
  }
}

} // namespace walkthrough
} // namespace physcam
