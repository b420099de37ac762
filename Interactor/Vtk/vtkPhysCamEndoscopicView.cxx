// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhysCamEndoscopicView.h"

#include "PhysCamErrorText.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPhysCamBoundarySurface.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPhysCamEndoscopicView);

struct vtkPhysCamEndoscopicView::Internals
{
  vtkWeakPointer<vtkRenderer> Renderer;
  vtkWeakPointer<vtkProp> Volume;
  vtkNew<vtkPolyData> Surface;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkLight> Light;
  vtkNew<vtkCallbackCommand> Observer;
  unsigned long ObserverTag = 0;
  // The renderer's lights that the surface's mode switched off.
  std::vector<vtkSmartPointer<vtkLight>> Dimmed;
  int Mode = VOLUME;
  double NearDistance = 0.0;
  double LightReach = 1.0;
  double LensAngle = 90.0;
  double OwnAngle = 0.0; // the camera's view angle before the lens (0: not in use)
  bool HasSurface = false;
  std::string LastError;
};

vtkPhysCamEndoscopicView::vtkPhysCamEndoscopicView()
  : Impl(new Internals)
{
  Internals& impl = *this->Impl;
  impl.Mapper->SetInputData(impl.Surface);
  impl.Mapper->ScalarVisibilityOff();
  impl.Actor->SetMapper(impl.Mapper);
  vtkProperty* property = impl.Actor->GetProperty();
  // A tissue's pink, with a little shine: the wet wall an endoscope sees.
  property->SetColor(0.93, 0.62, 0.55);
  property->SetAmbient(0.08);
  property->SetDiffuse(0.85);
  property->SetSpecular(0.25);
  property->SetSpecularPower(20.0);
  property->BackfaceCullingOff();
  impl.Light->SetLightTypeToHeadlight();
  impl.Light->PositionalOn();
  impl.Light->SetConeAngle(90.0); // a point light, not a spot
  impl.Light->SetIntensity(1.0);
  this->SetLightReach(1.0);
  impl.Observer->SetClientData(this);
  impl.Observer->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { static_cast<vtkPhysCamEndoscopicView*>(client)->BeforeRender(); });
}

vtkPhysCamEndoscopicView::~vtkPhysCamEndoscopicView()
{
  this->SetRenderer(nullptr);
}

void vtkPhysCamEndoscopicView::SetRenderer(vtkRenderer* renderer)
{
  Internals& impl = *this->Impl;
  if (impl.Renderer == renderer)
  {
    return;
  }
  if (impl.Renderer)
  {
    const int mode = impl.Mode;
    this->SetMode(VOLUME); // its lights back on
    impl.Mode = mode;
    impl.Renderer->RemoveActor(impl.Actor);
    impl.Renderer->RemoveLight(impl.Light);
    impl.Renderer->RemoveObserver(impl.ObserverTag);
  }
  impl.Renderer = renderer;
  if (renderer)
  {
    renderer->AddActor(impl.Actor);
    renderer->AddLight(impl.Light);
    impl.ObserverTag = renderer->AddObserver(vtkCommand::StartEvent, impl.Observer);
    this->Show();
  }
  this->Modified();
}

vtkRenderer* vtkPhysCamEndoscopicView::GetRenderer()
{
  return this->Impl->Renderer;
}

void vtkPhysCamEndoscopicView::SetVolume(vtkProp* volume)
{
  this->Impl->Volume = volume;
  this->Show();
  this->Modified();
}

bool vtkPhysCamEndoscopicView::SetField(vtkImageData* field, const char* arrayName)
{
  Internals& impl = *this->Impl;
  impl.Surface->Initialize();
  impl.HasSurface = false;
  impl.LastError.clear();
  if (!field)
  {
    impl.LastError = "no field: the walls come from a volume's field";
  }
  else
  {
    vtkNew<vtkPhysCamBoundarySurface> walls;
    physcam::ErrorText heard;
    heard.Watch(walls);
    heard.Watch(walls->GetExecutive());
    walls->SetInputData(field);
    walls->SetArrayName(arrayName ? arrayName : "Distance");
    walls->Update();
    impl.LastError = heard.Get();
    if (impl.LastError.empty() && walls->GetOutput()->GetNumberOfCells() == 0)
    {
      impl.LastError = "the field has no walls: its distance is nowhere zero";
    }
    if (impl.LastError.empty())
    {
      impl.Surface->ShallowCopy(walls->GetOutput());
      impl.HasSurface = true;
    }
  }
  if (!impl.LastError.empty())
  {
    vtkErrorMacro(<< "SetField: " << impl.LastError);
  }
  this->Show();
  this->Modified();
  return impl.HasSurface;
}

vtkPolyData* vtkPhysCamEndoscopicView::GetSurface()
{
  return this->Impl->Surface;
}

vtkActor* vtkPhysCamEndoscopicView::GetActor()
{
  return this->Impl->Actor;
}

vtkLight* vtkPhysCamEndoscopicView::GetLight()
{
  return this->Impl->Light;
}

void vtkPhysCamEndoscopicView::SetMode(int mode)
{
  this->Impl->Mode = std::max<int>(SURFACE, std::min<int>(BOTH, mode));
  this->Show();
  this->Modified();
}

int vtkPhysCamEndoscopicView::GetMode() const
{
  return this->Impl->Mode;
}

const char* vtkPhysCamEndoscopicView::GetModeName(int mode)
{
  switch (mode)
  {
    case SURFACE:
      return "surface";
    case VOLUME:
      return "volume";
    case BOTH:
      return "both";
    default:
      return "";
  }
}

int vtkPhysCamEndoscopicView::GetModeFromName(const char* name)
{
  for (int mode = SURFACE; mode <= BOTH; ++mode)
  {
    if (name && std::string(name) == GetModeName(mode))
    {
      return mode;
    }
  }
  return -1;
}

void vtkPhysCamEndoscopicView::SetNearDistance(double distance)
{
  this->Impl->NearDistance = std::isfinite(distance) && distance > 0.0 ? distance : 0.0;
  this->Modified();
}

double vtkPhysCamEndoscopicView::GetNearDistance() const
{
  return this->Impl->NearDistance;
}

void vtkPhysCamEndoscopicView::SetLightReach(double distance)
{
  if (!(std::isfinite(distance) && distance > 0.0))
  {
    vtkErrorMacro(<< "SetLightReach: refused, " << distance << " is not a positive distance");
    return;
  }
  Internals& impl = *this->Impl;
  impl.LightReach = distance;
  // 1 / (1 + (d / reach)^2): half at the reach.
  impl.Light->SetAttenuationValues(1.0, 0.0, 1.0 / (distance * distance));
  this->Modified();
}

double vtkPhysCamEndoscopicView::GetLightReach() const
{
  return this->Impl->LightReach;
}

void vtkPhysCamEndoscopicView::SetLensAngle(double degrees)
{
  if (!(std::isfinite(degrees) && degrees >= 0.0 && degrees < 180.0))
  {
    vtkErrorMacro(<< "SetLensAngle: refused, " << degrees
                  << " is not a view angle (0 to 180 degrees)");
    return;
  }
  this->Impl->LensAngle = degrees;
  this->Show();
  this->Modified();
}

double vtkPhysCamEndoscopicView::GetLensAngle() const
{
  return this->Impl->LensAngle;
}

const char* vtkPhysCamEndoscopicView::GetLastError() const
{
  return this->Impl->LastError.c_str();
}

void vtkPhysCamEndoscopicView::Show()
{
  Internals& impl = *this->Impl;
  const bool surface = impl.HasSurface && impl.Mode != VOLUME;
  impl.Actor->SetVisibility(surface);
  impl.Light->SetSwitch(surface);
  if (impl.Volume)
  {
    impl.Volume->SetVisibility(!impl.HasSurface || impl.Mode != SURFACE);
  }
  if (!impl.Renderer)
  {
    return;
  }
  vtkCamera* camera = impl.Renderer->GetActiveCamera();
  if (impl.OwnAngle > 0.0 && (!surface || !(impl.LensAngle > 0.0)))
  {
    camera->SetViewAngle(impl.OwnAngle); // the camera's own angle again
    impl.OwnAngle = 0.0;
  }
  if (surface && impl.LensAngle > 0.0)
  {
    if (!(impl.OwnAngle > 0.0))
    {
      impl.OwnAngle = camera->GetViewAngle();
    }
    camera->SetViewAngle(impl.LensAngle);
  }
  if (surface && impl.Dimmed.empty())
  {
    vtkLightCollection* lights = impl.Renderer->GetLights();
    lights->InitTraversal();
    while (vtkLight* light = lights->GetNextItem())
    {
      if (light != impl.Light.Get() && light->GetSwitch())
      {
        light->SwitchOff();
        impl.Dimmed.emplace_back(light);
      }
    }
  }
  else if (!surface)
  {
    for (vtkLight* light : impl.Dimmed)
    {
      light->SwitchOn();
    }
    impl.Dimmed.clear();
  }
}

void vtkPhysCamEndoscopicView::BeforeRender()
{
  Internals& impl = *this->Impl;
  if (!impl.Renderer || !(impl.NearDistance > 0.0) || !impl.Actor->GetVisibility())
  {
    return;
  }
  vtkCamera* camera = impl.Renderer->GetActiveCamera();
  double range[2];
  camera->GetClippingRange(range);
  if (range[0] > impl.NearDistance)
  {
    // A 24-bit depth buffer resolves a far plane 10^5 times the near one.
    camera->SetClippingRange(impl.NearDistance, std::min(range[1], 1e5 * impl.NearDistance));
  }
}

void vtkPhysCamEndoscopicView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Internals& impl = *this->Impl;
  os << indent << "Mode: " << GetModeName(impl.Mode) << "\n";
  os << indent << "NearDistance: " << impl.NearDistance << "\n";
  os << indent << "LightReach: " << impl.LightReach << "\n";
  os << indent << "LensAngle: " << impl.LensAngle << "\n";
  os << indent << "Surface: " << impl.Surface->GetNumberOfCells() << " triangles\n";
  os << indent << "LastError: " << impl.LastError << "\n";
}
