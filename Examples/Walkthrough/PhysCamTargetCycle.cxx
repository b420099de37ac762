// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamTargetCycle.h"
#include "PhysCamHud.h"

#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraController.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellPicker.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProp3D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace physcam
{
namespace walkthrough
{
namespace
{
// The device's third button walks the cycle.
constexpr int TargetButton = 2;
} // namespace

TargetCycle::TargetCycle() = default;

TargetCycle::~TargetCycle()
{
  if (this->Style && this->Observer)
  {
    this->Style->GetController()->RemoveObserver(this->Observer);
  }
}

void TargetCycle::Attach(vtkRenderer* renderer, vtkInteractorStylePhysicalCamera* style,
  bool flashlight, vtkProp3D* sculpture, Hud* hud, std::function<void(const std::string&)> tell)
{
  this->Renderer = renderer;
  this->Style = style;
  this->Display = hud;
  this->Tell = std::move(tell);
  vtkPhysicalCameraController* controller = style->GetController();
  if (flashlight)
  {
    // A warm torch with a soft edge; off until it is taken, so that it
    // lights nothing before.
    this->Flashlight = vtkSmartPointer<vtkLight>::New();
    this->Flashlight->SetLightTypeToSceneLight();
    this->Flashlight->SetPositional(true);
    this->Flashlight->SetConeAngle(16.0);
    this->Flashlight->SetExponent(10.0);
    this->Flashlight->SetColor(1.0, 0.9, 0.7);
    this->Flashlight->SetIntensity(1.0);
    this->Flashlight->SwitchOff();
    renderer->AddLight(this->Flashlight);
    controller->AddTargetToCycle(this->Flashlight);
  }
  if (sculpture)
  {
    this->Sculpture = sculpture;
    controller->AddTargetToCycle(sculpture);
  }
  style->SetButtonAction(TargetButton, vtkInteractorStylePhysicalCamera::ACTION_NEXT_TARGET);
  this->Observer = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Observer->SetClientData(this);
  this->Observer->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { static_cast<TargetCycle*>(client)->OnTargetChanged(); });
  controller->AddObserver(vtkPhysicalCameraController::TargetChangedEvent, this->Observer);
}

void TargetCycle::OnTargetChanged()
{
  vtkPhysicalCameraController* controller = this->Style->GetController();
  vtkPhysicalCameraParameters* parameters = this->Style->GetParameters();
  const bool orbit = controller->GetTarget() == vtkPhysicalCameraController::TARGET_ORBIT;
  if (orbit && !this->BeforeOrbit)
  {
    this->BeforeOrbit = vtkSmartPointer<vtkPhysicalCameraParameters>::New();
    this->BeforeOrbit->DeepCopy(parameters);
    parameters->ApplyPreset("orbit");
  }
  else if (!orbit && this->BeforeOrbit)
  {
    if (std::string(parameters->GetMetaphorName()) == "orbit")
    {
      parameters->DeepCopy(this->BeforeOrbit);
    }
    this->BeforeOrbit = nullptr;
  }
  switch (controller->GetTarget())
  {
    case vtkPhysicalCameraController::TARGET_LIGHT:
      this->TakeFlashlight();
      this->Name = "flashlight";
      break;
    case vtkPhysicalCameraController::TARGET_PROP:
      this->Name = "sculpture";
      break;
    case vtkPhysicalCameraController::TARGET_ORBIT:
      this->PivotUnderCursor();
      this->Name = "orbit";
      break;
    default:
      this->Name = "camera";
      break;
  }
  if (this->Display)
  {
    this->Display->SetTargetName(this->Name == "camera" ? "" : this->Name);
  }
  if (this->Tell)
  {
    const std::string where = this->Name == "orbit" ? " (" + this->Describe() + ")" : "";
    this->Tell("target " + this->Name + where);
  }
}

std::string TargetCycle::Describe() const
{
  char text[512];
  const auto three = [&text](const char* what, const char* name, const double* a,
                       const char* name2, const double* b)
  {
    if (b)
    {
      std::snprintf(text, sizeof(text), "%s: %s %.17g %.17g %.17g %s %.17g %.17g %.17g", what,
        name, a[0], a[1], a[2], name2, b[0], b[1], b[2]);
    }
    else
    {
      std::snprintf(text, sizeof(text), "%s: %s %.17g %.17g %.17g", what, name, a[0], a[1], a[2]);
    }
    return std::string(text);
  };
  if (this->Name == "flashlight")
  {
    return three("flashlight", "position", this->Flashlight->GetPosition(), "focal",
      this->Flashlight->GetFocalPoint());
  }
  if (this->Name == "sculpture" && this->Sculpture)
  {
    return three("sculpture", "position", this->Sculpture->GetPosition(), "orientation",
      this->Sculpture->GetOrientation());
  }
  if (this->Name == "orbit")
  {
    // The pivot, and the camera it is seen from.
    double pivot[3], p[3], f[3], u[3];
    this->Style->GetController()->GetOrbitPivot(pivot);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->GetPosition(p);
    camera->GetFocalPoint(f);
    camera->GetViewUp(u);
    std::snprintf(text, sizeof(text),
      "orbit: pivot %.17g %.17g %.17g position %.17g %.17g %.17g focal %.17g %.17g %.17g up "
      "%.17g %.17g %.17g",
      pivot[0], pivot[1], pivot[2], p[0], p[1], p[2], f[0], f[1], f[2], u[0], u[1], u[2]);
    return text;
  }
  return "";
}

void TargetCycle::TakeFlashlight()
{
  if (this->FlashlightTaken || !this->Flashlight)
  {
    return;
  }
  // In the hand: a little right of and below the eye, lighting ahead. The
  // sizes are the scene's: 1.2% and 1.4% of its length (30 and 35 cm in
  // the building), the spot aimed 20% of it ahead.
  this->FlashlightTaken = true;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double eye[3], focal[3], up[3], right[3], forward[3];
  camera->GetPosition(eye);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  double d = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    forward[i] = focal[i] - eye[i];
    d += forward[i] * forward[i];
  }
  d = std::sqrt(d);
  for (double& f : forward)
  {
    f /= d;
  }
  right[0] = forward[1] * up[2] - forward[2] * up[1];
  right[1] = forward[2] * up[0] - forward[0] * up[2];
  right[2] = forward[0] * up[1] - forward[1] * up[0];
  const double length = this->Style->GetParameters()->GetCharacteristicLength();
  double position[3], aim[3];
  for (int i = 0; i < 3; ++i)
  {
    position[i] = eye[i] + 0.012 * length * right[i] - 0.014 * length * up[i];
    aim[i] = eye[i] + 0.2 * length * forward[i];
  }
  this->Flashlight->SetPosition(position);
  this->Flashlight->SetFocalPoint(aim);
  this->Flashlight->SwitchOn();
}

void TargetCycle::PivotUnderCursor()
{
  // The pointer's place in the window; the centre of the view without one.
  vtkRenderWindowInteractor* interactor = this->Style->GetInteractor();
  const int* size = this->Renderer->GetRenderWindow()
    ? this->Renderer->GetRenderWindow()->GetSize()
    : nullptr;
  int x = size ? size[0] / 2 : 0;
  int y = size ? size[1] / 2 : 0;
  if (interactor && interactor->GetInitialized())
  {
    interactor->GetEventPosition(x, y);
  }
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  vtkPhysicalCameraController* controller = this->Style->GetController();
  if (picker->Pick(x, y, 0.0, this->Renderer) && controller->SetOrbitPivot(
                                                     picker->GetPickPosition()[0],
                                                     picker->GetPickPosition()[1],
                                                     picker->GetPickPosition()[2]))
  {
    return;
  }
  controller->ClearOrbitPivot(); // nothing there: the focal point
}
} // namespace walkthrough
} // namespace physcam
