// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamProxyTargets.h"

#include "vtkPhysicalCameraController.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <functional>

namespace
{
// The Light Inspector's Coords (vtkLight's light types).
constexpr int SceneCoordinates = 3;

// The camera's eye frame in world: right, up, back (toward the viewer).
struct EyeFrame
{
  double Right[3], Up[3], Back[3];
  explicit EyeFrame(vtkCamera* camera)
  {
    double d[3];
    camera->GetDirectionOfProjection(d);
    camera->GetViewUp(this->Up);
    this->Right[0] = d[1] * this->Up[2] - d[2] * this->Up[1];
    this->Right[1] = d[2] * this->Up[0] - d[0] * this->Up[2];
    this->Right[2] = d[0] * this->Up[1] - d[1] * this->Up[0];
    const double n = std::sqrt(this->Right[0] * this->Right[0] + this->Right[1] * this->Right[1] +
      this->Right[2] * this->Right[2]);
    for (int i = 0; i < 3; ++i)
    {
      this->Right[i] /= n;
      this->Back[i] = -d[i];
    }
    // The up across the view, as the controller takes it.
    this->Up[0] = this->Back[1] * this->Right[2] - this->Back[2] * this->Right[1];
    this->Up[1] = this->Back[2] * this->Right[0] - this->Back[0] * this->Right[2];
    this->Up[2] = this->Back[0] * this->Right[1] - this->Back[1] * this->Right[0];
  }
};

// vtkLight::SetDirectionAngle's direction (the light kit's): elevation and
// azimuth (degrees) about the camera, (cos e sin a, sin e, cos e cos a) along
// right, up and back, in world; and back.
void DirectionOf(const EyeFrame& f, double elevation, double azimuth, double d[3])
{
  const double r = 3.14159265358979323846 / 180.0;
  const double c[3] = { std::cos(elevation * r) * std::sin(azimuth * r), std::sin(elevation * r),
    std::cos(elevation * r) * std::cos(azimuth * r) };
  for (int i = 0; i < 3; ++i)
  {
    d[i] = c[0] * f.Right[i] + c[1] * f.Up[i] + c[2] * f.Back[i];
  }
}

void AnglesOf(const EyeFrame& f, const double d[3], double& elevation, double& azimuth)
{
  const double x = d[0] * f.Right[0] + d[1] * f.Right[1] + d[2] * f.Right[2];
  const double y = d[0] * f.Up[0] + d[1] * f.Up[1] + d[2] * f.Up[2];
  const double z = d[0] * f.Back[0] + d[1] * f.Back[1] + d[2] * f.Back[2];
  const double r = 180.0 / 3.14159265358979323846;
  elevation = std::atan2(y, std::sqrt(x * x + z * z)) * r;
  azimuth = std::atan2(x, z) * r;
}

// What the controller said when it refused, without where VTK said it.
std::string Refusal(vtkPhysicalCameraController* controller, const std::function<bool()>& attempt)
{
  std::string why;
  vtkNew<vtkCallbackCommand> catcher;
  catcher->SetClientData(&why);
  catcher->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* message)
    {
      std::string text = message ? static_cast<const char*>(message) : "";
      const std::size_t object = text.find("): ");
      *static_cast<std::string*>(client) = object == std::string::npos ? text : text.substr(object + 3);
    });
  const unsigned long tag = controller->AddObserver(vtkCommand::ErrorEvent, catcher);
  const bool taken = attempt();
  controller->RemoveObserver(tag);
  if (taken)
  {
    return "";
  }
  while (!why.empty() && (why.back() == '\n' || why.back() == ' '))
  {
    why.pop_back();
  }
  return why.empty() ? "refused" : why;
}
} // namespace

PhysCamProxyTargets::PhysCamProxyTargets() = default;

PhysCamProxyTargets::~PhysCamProxyTargets()
{
  this->LetGo();
}

void PhysCamProxyTargets::SetView(
  vtkPhysicalCameraController* controller, vtkRenderer* renderer, vtkSMProxy* view)
{
  if (renderer != this->Renderer || view != this->View)
  {
    this->SetTargetToCamera();
  }
  this->Controller = controller;
  this->Renderer = renderer;
  this->View = view;
}

void PhysCamProxyTargets::LetGo()
{
  if (this->Prop && this->Renderer)
  {
    this->Renderer->RemoveActor(this->Prop);
  }
  this->Prop = nullptr;
  this->Light = nullptr;
  this->Proxy = nullptr;
  this->KeyLight = false;
}

std::string PhysCamProxyTargets::SetTargetToCamera()
{
  this->LetGo();
  if (this->Controller)
  {
    this->Controller->SetTargetToCamera();
  }
  return "";
}

std::string PhysCamProxyTargets::SetTargetToLight()
{
  if (!this->Controller || !this->View || !this->Renderer)
  {
    return "no render view";
  }
  // The first light of the Light Inspector in scene coordinates.
  vtkSMProxy* chosen = nullptr;
  bool cameraLights = false;
  vtkSMPropertyHelper lights(this->View, "AdditionalLights", true);
  for (unsigned int i = 0; i < lights.GetNumberOfElements() && !chosen; ++i)
  {
    vtkSMProxy* light = lights.GetAsProxy(i);
    if (light && vtkSMPropertyHelper(light, "LightType").GetAsInt() == SceneCoordinates)
    {
      chosen = light;
    }
    cameraLights = cameraLights || light;
  }
  if (chosen)
  {
    double position[3], focal[3];
    vtkSMPropertyHelper(chosen, "LightPosition").Get(position, 3);
    vtkSMPropertyHelper(chosen, "FocalPoint").Get(focal, 3);
    return this->CarryLight(
      chosen, position, focal, vtkSMPropertyHelper(chosen, "Positional").GetAsInt() != 0, false);
  }
  if (vtkSMPropertyHelper(this->View, "UseLight", true).GetAsInt() != 0)
  {
    // The light kit's key light: a stand-in one unit from the focal point
    // along the key light's direction, whose turn is its new direction.
    const EyeFrame frame(this->Renderer->GetActiveCamera());
    double d[3], focal[3], position[3];
    DirectionOf(frame, vtkSMPropertyHelper(this->View, "KeyLightElevation").GetAsDouble(),
      vtkSMPropertyHelper(this->View, "KeyLightAzimuth").GetAsDouble(), d);
    this->Renderer->GetActiveCamera()->GetFocalPoint(focal);
    for (int i = 0; i < 3; ++i)
    {
      position[i] = focal[i] + d[i];
    }
    return this->CarryLight(this->View, position, focal, false, true);
  }
  this->SetTargetToCamera();
  return cameraLights ? "the view's lights are in camera coordinates: they move with the camera "
                        "(set a light's Coords to Scene in the Light Inspector to carry it), and "
                        "its light kit is off"
                      : "the view has no light to carry: its light kit is off and the Light "
                        "Inspector has none";
}

std::string PhysCamProxyTargets::CarryLight(vtkSMProxy* proxy, const double position[3],
  const double focal[3], bool positional, bool keyLight)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(positional);
  light->SetPosition(position[0], position[1], position[2]);
  light->SetFocalPoint(focal[0], focal[1], focal[2]);
  vtkPhysicalCameraController* controller = this->Controller;
  const std::string why =
    Refusal(controller, [controller, &light]() { return controller->SetTargetToLight(light); });
  if (!why.empty())
  {
    this->SetTargetToCamera();
    return why;
  }
  this->LetGo();
  this->Light = light;
  this->Proxy = proxy;
  this->KeyLight = keyLight;
  if (keyLight)
  {
    this->Written[0] = vtkSMPropertyHelper(proxy, "KeyLightElevation").GetAsDouble();
    this->Written[1] = vtkSMPropertyHelper(proxy, "KeyLightAzimuth").GetAsDouble();
  }
  else
  {
    std::copy(position, position + 3, this->Written);
    std::copy(focal, focal + 3, this->Written + 3);
  }
  return "";
}

std::string PhysCamProxyTargets::SetTargetToRepresentation(
  vtkSMProxy* representation, const double bounds[6])
{
  if (!this->Controller || !this->Renderer)
  {
    return "no render view";
  }
  if (!representation || !representation->GetProperty("Position") ||
    !representation->GetProperty("Orientation"))
  {
    this->SetTargetToCamera();
    return "no representation with a Position and an Orientation (select a source shown in the view)";
  }
  if (!bounds || !(bounds[0] <= bounds[1]) || !(bounds[2] <= bounds[3]) || !(bounds[4] <= bounds[5]))
  {
    this->SetTargetToCamera();
    return "the representation's data has no bounds: nothing to carry";
  }
  // The stand-in: the data's bounding box, posed as the representation is,
  // in the client's renderer and not shown.
  vtkNew<vtkCubeSource> box;
  box->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(box->GetOutputPort());
  vtkNew<vtkActor> prop;
  prop->SetMapper(mapper);
  double v[3];
  vtkSMPropertyHelper(representation, "Origin").Get(v, 3);
  prop->SetOrigin(v);
  vtkSMPropertyHelper(representation, "Scale").Get(v, 3);
  prop->SetScale(v);
  vtkSMPropertyHelper(representation, "Orientation").Get(v, 3);
  prop->SetOrientation(v);
  std::copy(v, v + 3, this->Written + 3);
  vtkSMPropertyHelper(representation, "Position").Get(v, 3);
  prop->SetPosition(v);
  std::copy(v, v + 3, this->Written);
  prop->VisibilityOff();
  this->Renderer->AddActor(prop);
  vtkPhysicalCameraController* controller = this->Controller;
  const std::string why =
    Refusal(controller, [controller, &prop]() { return controller->SetTargetToProp(prop); });
  if (!why.empty())
  {
    this->Renderer->RemoveActor(prop);
    this->SetTargetToCamera();
    return why;
  }
  const vtkSmartPointer<vtkActor> kept = prop.Get();
  this->LetGo();
  this->Prop = kept;
  this->Proxy = representation;
  return "";
}

std::string PhysCamProxyTargets::SetTargetToOrbit()
{
  if (!this->Controller || !this->View)
  {
    return "no render view";
  }
  double pivot[3];
  vtkSMPropertyHelper(this->View, "CenterOfRotation").Get(pivot, 3);
  this->LetGo();
  vtkPhysicalCameraController* controller = this->Controller;
  const std::string why = Refusal(
    controller, [controller, &pivot]() { return controller->SetOrbitPivot(pivot[0], pivot[1], pivot[2]); });
  if (!why.empty())
  {
    this->SetTargetToCamera();
    return why;
  }
  this->Controller->SetTargetToOrbit();
  return "";
}

const char* PhysCamProxyTargets::GetTargetName() const
{
  if (this->Light)
  {
    return "light";
  }
  if (this->Prop)
  {
    return "representation";
  }
  return this->Controller && this->Controller->GetTarget() == vtkPhysicalCameraController::TARGET_ORBIT
    ? "orbit"
    : "camera";
}

bool PhysCamProxyTargets::Write()
{
  if (!this->Proxy)
  {
    return false;
  }
  double now[6];
  if (this->KeyLight)
  {
    // Its direction about the camera (the stand-in's translation shows nothing).
    double p[3], f[3], d[3];
    this->Light->GetPosition(p);
    this->Light->GetFocalPoint(f);
    for (int i = 0; i < 3; ++i)
    {
      d[i] = p[i] - f[i];
    }
    AnglesOf(EyeFrame(this->Renderer->GetActiveCamera()), d, now[0], now[1]);
    if (now[0] == this->Written[0] && now[1] == this->Written[1])
    {
      return false;
    }
    this->Written[0] = now[0];
    this->Written[1] = now[1];
    vtkSMPropertyHelper(this->Proxy, "KeyLightElevation").Set(now[0]);
    vtkSMPropertyHelper(this->Proxy, "KeyLightAzimuth").Set(now[1]);
    this->Proxy->UpdateVTKObjects();
    return true;
  }
  const char* names[2] = { "LightPosition", "FocalPoint" };
  if (this->Light)
  {
    this->Light->GetPosition(now);
    this->Light->GetFocalPoint(now + 3);
  }
  else
  {
    this->Prop->GetPosition(now);
    this->Prop->GetOrientation(now + 3);
    names[0] = "Position";
    names[1] = "Orientation";
  }
  if (std::equal(now, now + 6, this->Written))
  {
    return false;
  }
  std::copy(now, now + 6, this->Written);
  vtkSMPropertyHelper(this->Proxy, names[0]).Set(now, 3);
  vtkSMPropertyHelper(this->Proxy, names[1]).Set(now + 3, 3);
  this->Proxy->UpdateVTKObjects();
  return true;
}

std::string PhysCamProxyTargets::Describe() const
{
  char text[320];
  const double* w = this->Written;
  if (this->KeyLight)
  {
    std::snprintf(text, sizeof(text),
      "target light (the light kit's key light) turned to elevation %.17g azimuth %.17g", w[0], w[1]);
    return text;
  }
  if (this->Light || this->Prop)
  {
    std::snprintf(text, sizeof(text), "target %s carried at %.17g %.17g %.17g %s %.17g %.17g %.17g",
      this->GetTargetName(), w[0], w[1], w[2], this->Light ? "aimed at" : "turned", w[3], w[4], w[5]);
    return text;
  }
  if (this->Controller && this->Controller->GetTarget() == vtkPhysicalCameraController::TARGET_ORBIT)
  {
    double pivot[3];
    this->Controller->GetOrbitPivot(pivot);
    std::snprintf(text, sizeof(text), "target orbit about %.17g %.17g %.17g", pivot[0], pivot[1], pivot[2]);
    return text;
  }
  return "target camera";
}
