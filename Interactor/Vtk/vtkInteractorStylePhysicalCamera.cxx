// SPDX-License-Identifier: BSD-3-Clause
#include "vtkInteractorStylePhysicalCamera.h"

#include "PhysCamKeyBindings.h"
#include "PhysCamXKeyTimes.h"
#include "vtkPhysicalCameraController.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkTDxMotionEventInfo.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkInteractorStylePhysicalCamera);

namespace
{
// The motion timer waits at most this long for queued input to be handled.
constexpr double MaxInputWaitSeconds = 1.0;
// Mouse drags: full deflection at a quarter of the smaller window side, with
// a dead zone of 2% around the press point.
constexpr double DragFullScale = 0.25;
constexpr double DragDeadZone = 0.02;
// Full deflection of VTK's 3Dconnexion events, in device units (Documentation/DEVICES.md: ±350 nominal).
constexpr double TDxFullScale = 350.0;
constexpr double NoTime = std::numeric_limits<double>::quiet_NaN();

static_assert(static_cast<int>(vtkInteractorStylePhysicalCamera::ContactEvent) ==
    static_cast<int>(vtkPhysicalCameraController::ContactEvent),
  "the style forwards the controller's events under the same ids");
static_assert(static_cast<int>(vtkInteractorStylePhysicalCamera::SourceButtonEvent) ==
    static_cast<int>(vtkPhysicalCameraController::SourceButtonEvent),
  "the style forwards the controller's events under the same ids");
static_assert(static_cast<int>(vtkInteractorStylePhysicalCamera::ACTION_FIT_SCENE) ==
    static_cast<int>(vtkPhysicalCameraController::ACTION_FIT_SCENE),
  "the style's button actions are the controller's");

double DeadZone(double v)
{
  if (std::fabs(v) <= DragDeadZone)
  {
    return 0.0;
  }
  return std::max(-1.0, std::min(1.0, (v - std::copysign(DragDeadZone, v)) / (1.0 - DragDeadZone)));
}
} // namespace

struct vtkInteractorStylePhysicalCamera::Internals
{
  vtkSmartPointer<vtkPhysicalCameraController> Controller;
  int TimerId = -1; // the armed one-shot motion timer, or -1
  // Since when the motion timer has waited for queued input (NaN: not waiting).
  double InputWaitSince = NoTime;
  // The drag in progress: the X button that began it, where it was pressed and where the pointer is.
  int Drag = 0;
  unsigned int DragButton = 0;
  int PressPosition[2] = { 0, 0 };
  int MousePosition[2] = { 0, 0 };

  vtkSmartPointer<vtkTextActor> Help;
  vtkWeakPointer<vtkRenderer> HelpRenderer;

  vtkSmartPointer<vtkCallbackCommand> TDxObserver;
  // The motion timer's ticks: TimerEvent carries the timer id as call data,
  // which OnTimer() does not receive.
  vtkSmartPointer<vtkCallbackCommand> TimerObserver;
  // Key events, observed apart from vtkInteractorStyle's other events so
  // that they can come first (ConsumeKeys).
  vtkSmartPointer<vtkCallbackCommand> KeyObserver;
  bool ConsumeKeys = true;
  bool TDxInput = true;
  // The controller's events: its input starts the ticking, its contact and
  // button events are the style's own.
  vtkSmartPointer<vtkCallbackCommand> ControllerObserver;
};

//------------------------------------------------------------------------------
vtkInteractorStylePhysicalCamera::vtkInteractorStylePhysicalCamera()
  : Impl(new Internals)
{
  Internals& impl = *this->Impl;
  impl.Controller = vtkSmartPointer<vtkPhysicalCameraController>::New();
  // This style turns 3Dconnexion motion into forces itself; the default TDx
  // style of vtkInteractorStyle would move the camera a second time.
  this->SetTDxStyle(nullptr);
  const auto observer = [this](void (*callback)(vtkObject*, unsigned long, void*, void*))
  {
    auto command = vtkSmartPointer<vtkCallbackCommand>::New();
    command->SetClientData(this);
    command->SetCallback(callback);
    return command;
  };
  impl.TDxObserver = observer(
    [](vtkObject*, unsigned long event, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkInteractorStylePhysicalCamera*>(clientData);
      if (event == vtkCommand::TDxMotionEvent && callData)
      {
        self->OnTDxMotion(static_cast<vtkTDxMotionEventInfo*>(callData));
      }
    });
  impl.KeyObserver = observer([](vtkObject*, unsigned long event, void* clientData, void*)
    { static_cast<vtkInteractorStylePhysicalCamera*>(clientData)->HandleKeyEvent(event); });
  impl.TimerObserver = observer(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkInteractorStylePhysicalCamera*>(clientData);
      if (callData && *static_cast<int*>(callData) == self->Impl->TimerId)
      {
        self->OnMotionTimer();
      }
    });
  impl.ControllerObserver = observer(
    [](vtkObject*, unsigned long event, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkInteractorStylePhysicalCamera*>(clientData);
      if (event == vtkCommand::ErrorEvent || event == vtkCommand::WarningEvent)
      {
        // The controller's messages are the style's: its observers get them,
        // else the output window does.
        if (self->HasObserver(event))
        {
          self->InvokeEvent(event, callData);
        }
        else if (event == vtkCommand::ErrorEvent)
        {
          vtkOutputWindowDisplayErrorText(static_cast<const char*>(callData));
        }
        else
        {
          vtkOutputWindowDisplayWarningText(static_cast<const char*>(callData));
        }
      }
      else if (event == vtkPhysicalCameraController::InputChangedEvent)
      {
        // An input changed while the camera may be at rest: step again.
        self->StartTicking();
        if (callData)
        {
          self->Impl->Controller->StartClockAt(*static_cast<double*>(callData));
        }
      }
      else
      {
        self->InvokeEvent(event, callData);
      }
    });
  for (unsigned long event : { static_cast<unsigned long>(vtkPhysicalCameraController::InputChangedEvent),
         static_cast<unsigned long>(vtkPhysicalCameraController::ContactEvent),
         static_cast<unsigned long>(vtkPhysicalCameraController::SourceButtonEvent),
         static_cast<unsigned long>(vtkPhysicalCameraController::TargetChangedEvent),
         static_cast<unsigned long>(vtkCommand::ProgressEvent),
         static_cast<unsigned long>(vtkCommand::ErrorEvent),
         static_cast<unsigned long>(vtkCommand::WarningEvent) })
  {
    impl.Controller->AddObserver(event, impl.ControllerObserver);
  }
}

vtkInteractorStylePhysicalCamera::~vtkInteractorStylePhysicalCamera()
{
  this->Impl->Controller->RemoveObserver(this->Impl->ControllerObserver);
  this->Impl->Controller->RemoveAllInputSources();
  this->SetHelpVisible(false);
  this->SetInteractor(nullptr);
}

vtkPhysicalCameraController* vtkInteractorStylePhysicalCamera::GetController()
{
  return this->Impl->Controller;
}

void vtkInteractorStylePhysicalCamera::SetDefaultRenderer(vtkRenderer* renderer)
{
  this->Superclass::SetDefaultRenderer(renderer);
  if (renderer)
  {
    this->Impl->Controller->SetDefaultRenderer(renderer);
  }
}

//------------------------------------------------------------------------------
vtkPhysicalCameraParameters* vtkInteractorStylePhysicalCamera::GetParameters()
{
  return this->Impl->Controller->GetParameters();
}

void vtkInteractorStylePhysicalCamera::SetParameters(vtkPhysicalCameraParameters* parameters)
{
  // The controller refuses a null object (its error is the style's).
  if (parameters != this->GetParameters())
  {
    this->Impl->Controller->SetParameters(parameters);
    if (this->GetParameters() == parameters)
    {
      this->Modified();
    }
  }
}

//------------------------------------------------------------------------------
namespace
{
vtkRenderer* FirstRenderer(vtkRenderWindowInteractor* interactor)
{
  if (!interactor || !interactor->GetRenderWindow())
  {
    return nullptr;
  }
  return interactor->GetRenderWindow()->GetRenderers()->GetFirstRenderer();
}

const unsigned long KeyEvents[] = { vtkCommand::KeyPressEvent, vtkCommand::KeyReleaseEvent,
  vtkCommand::CharEvent };
// Above every observer VTK or an application adds at the default priorities
// (styles 0, widgets 0.5).
constexpr float KeysFirstPriority = 10.0f;
} // namespace

void vtkInteractorStylePhysicalCamera::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  if (interactor == this->Interactor)
  {
    return;
  }
  Internals& impl = *this->Impl;
  if (this->Interactor)
  {
    if (impl.TimerId >= 0)
    {
      this->Interactor->DestroyTimer(impl.TimerId);
      impl.TimerId = -1;
    }
    impl.Controller->StopRealTime();
    this->Interactor->RemoveObserver(impl.TDxObserver);
    this->Interactor->RemoveObserver(impl.TimerObserver);
    this->Interactor->RemoveObserver(impl.KeyObserver);
  }
  this->Superclass::SetInteractor(interactor);
  if (interactor)
  {
    interactor->AddObserver(vtkCommand::TDxMotionEvent, impl.TDxObserver, this->Priority);
    interactor->AddObserver(vtkCommand::TimerEvent, impl.TimerObserver, this->Priority);
    this->ObserveKeys();
  }
  impl.Controller->SetInteractor(interactor);
}

void vtkInteractorStylePhysicalCamera::ObserveKeys()
{
  vtkRenderWindowInteractor* interactor = this->Interactor;
  if (!interactor)
  {
    return;
  }
  // vtkInteractorStyle observes the keys with its other events; they come
  // here instead, first when ConsumeKeys is on.
  interactor->RemoveObserver(this->Impl->KeyObserver);
  for (unsigned long event : KeyEvents)
  {
    interactor->RemoveObservers(event, this->EventCallbackCommand);
    const float priority =
      this->Impl->ConsumeKeys ? std::max(KeysFirstPriority, this->Priority + 1.0f) : this->Priority;
    interactor->AddObserver(event, this->Impl->KeyObserver, priority);
  }
}

void vtkInteractorStylePhysicalCamera::HandleKeyEvent(unsigned long event)
{
  if (!this->Interactor)
  {
    return;
  }
  // As vtkInteractorStyle dispatches them: to the style's own observers if
  // it has any (HandleObservers), else to its handlers.
  if (this->HandleObservers && this->HasObserver(event))
  {
    this->InvokeEvent(event, nullptr);
  }
  else if (event == vtkCommand::KeyPressEvent)
  {
    this->OnKeyDown();
    this->OnKeyPress();
  }
  else if (event == vtkCommand::KeyReleaseEvent)
  {
    this->OnKeyUp();
    this->OnKeyRelease();
  }
  else
  {
    this->OnChar();
  }
  // The interactor may be gone (Escape ends some applications at once).
  if (this->Impl->ConsumeKeys && this->Interactor && IsOwnKey(this->Interactor->GetKeySym()))
  {
    this->Impl->KeyObserver->AbortFlagOn(); // no other observer sees this key
  }
}

bool vtkInteractorStylePhysicalCamera::IsOwnKey(const char* keysym)
{
  return physcam::IsCameraKey(keysym);
}

void vtkInteractorStylePhysicalCamera::SetConsumeKeys(bool on)
{
  if (on != this->Impl->ConsumeKeys)
  {
    this->Impl->ConsumeKeys = on;
    this->ObserveKeys();
    this->Modified();
  }
}

bool vtkInteractorStylePhysicalCamera::GetConsumeKeys()
{
  return this->Impl->ConsumeKeys;
}

//------------------------------------------------------------------------------
vtkRenderer* vtkInteractorStylePhysicalCamera::ResolveRenderer()
{
  vtkRenderer* renderer = this->DefaultRenderer ? this->DefaultRenderer
                                                : this->CurrentRenderer;
  if (!renderer)
  {
    renderer = FirstRenderer(this->Interactor);
    if (renderer)
    {
      this->SetCurrentRenderer(renderer);
    }
  }
  // The controller drives the camera of the style's renderer; a host that
  // gave the controller a renderer itself keeps it while the style has none.
  vtkPhysicalCameraController* controller = this->Impl->Controller;
  if (renderer)
  {
    controller->SetDefaultRenderer(renderer);
  }
  controller->SetAutoCharacteristicLength(this->AutoCharacteristicLength);
  controller->SetAutoAdjustCameraClippingRange(this->AutoAdjustCameraClippingRange != 0);
  return controller->GetDefaultRenderer();
}

bool vtkInteractorStylePhysicalCamera::Advance(double seconds)
{
  this->ResolveRenderer();
  return this->Impl->Controller->Advance(seconds);
}

//------------------------------------------------------------------------------
// The X server's times of input events.
void* vtkInteractorStylePhysicalCamera::XDisplay()
{
  // Only an X render window's generic display id is an X Display.
  vtkRenderWindow* window = this->Interactor ? this->Interactor->GetRenderWindow() : nullptr;
  if (!window || std::string(window->GetClassName()).find("XOpenGL") == std::string::npos)
  {
    return nullptr;
  }
  return window->GetGenericDisplayId();
}

double vtkInteractorStylePhysicalCamera::KeyServerTime(bool press, const char* keysym)
{
  void* display = this->XDisplay();
  physcam::xkeys::Watch(display); // from now on; the first event may come without its time
  double steady = 0.0;
  return keysym && physcam::xkeys::Take(display, press, keysym, steady) ? steady : NoTime;
}

double vtkInteractorStylePhysicalCamera::ButtonServerTime(bool press, unsigned int button)
{
  void* display = this->XDisplay();
  physcam::xkeys::Watch(display);
  double steady = 0.0;
  return physcam::xkeys::TakeButton(display, press, button, steady) ? steady : NoTime;
}

//------------------------------------------------------------------------------
// The controller's inputs and state, as the style's own.
void vtkInteractorStylePhysicalCamera::SetDrivingForce(double fx, double fy, double fz)
{
  this->Impl->Controller->SetDrivingForce(fx, fy, fz);
}

void vtkInteractorStylePhysicalCamera::SetDrivingTorque(double tx, double ty, double tz)
{
  this->Impl->Controller->SetDrivingTorque(tx, ty, tz);
}

void vtkInteractorStylePhysicalCamera::GetDrivingForce(double force[3])
{
  this->Impl->Controller->GetDrivingForce(force);
}

void vtkInteractorStylePhysicalCamera::GetDrivingTorque(double torque[3])
{
  this->Impl->Controller->GetDrivingTorque(torque);
}

void vtkInteractorStylePhysicalCamera::SetDeviceInput(const double axes[6])
{
  this->Impl->Controller->SetDeviceInput(axes);
}

void vtkInteractorStylePhysicalCamera::GetDeviceInput(double axes[6])
{
  this->Impl->Controller->GetDeviceInput(axes);
}

void vtkInteractorStylePhysicalCamera::SetBrake(bool on)
{
  this->Impl->Controller->SetBrake(on);
}

bool vtkInteractorStylePhysicalCamera::GetBrake()
{
  return this->Impl->Controller->GetBrake();
}

void vtkInteractorStylePhysicalCamera::GetLinearVelocity(double v[3])
{
  this->Impl->Controller->GetLinearVelocity(v);
}

void vtkInteractorStylePhysicalCamera::GetAngularVelocity(double w[3])
{
  this->Impl->Controller->GetAngularVelocity(w);
}

double vtkInteractorStylePhysicalCamera::GetKineticEnergy()
{
  return this->Impl->Controller->GetKineticEnergy();
}

double vtkInteractorStylePhysicalCamera::GetPotentialEnergy()
{
  return this->Impl->Controller->GetPotentialEnergy();
}

bool vtkInteractorStylePhysicalCamera::GetTranslationStatic(int axis)
{
  return this->Impl->Controller->GetTranslationStatic(axis);
}

bool vtkInteractorStylePhysicalCamera::GetRotationStatic(int axis)
{
  return this->Impl->Controller->GetRotationStatic(axis);
}

namespace
{
vtkWeakPointer<vtkInteractorStylePhysicalCamera>& ApplicationStyle()
{
  static vtkWeakPointer<vtkInteractorStylePhysicalCamera> style;
  return style;
}
} // namespace

vtkInteractorStylePhysicalCamera* vtkInteractorStylePhysicalCamera::GetApplicationStyle()
{
  return ApplicationStyle();
}

void vtkInteractorStylePhysicalCamera::SetApplicationStyle(vtkInteractorStylePhysicalCamera* style)
{
  ApplicationStyle() = style;
}

long long vtkInteractorStylePhysicalCamera::GetStepCount()
{
  return this->Impl->Controller->GetStepCount();
}

double vtkInteractorStylePhysicalCamera::GetFocalDistance()
{
  return this->Impl->Controller->GetFocalDistance();
}

void vtkInteractorStylePhysicalCamera::ResetState()
{
  this->Impl->Controller->ResetState();
}

bool vtkInteractorStylePhysicalCamera::IsAtRest()
{
  return this->Impl->Controller->IsAtRest();
}

void vtkInteractorStylePhysicalCamera::SetRealTimeOrigin(long long step, double steadySeconds)
{
  this->Impl->Controller->SetRealTimeOrigin(step, steadySeconds);
}

//------------------------------------------------------------------------------
// Real time: the motion timer.
void vtkInteractorStylePhysicalCamera::StartTicking()
{
  vtkPhysicalCameraController* controller = this->Impl->Controller;
  if (!this->Interactor || controller->GetRealTime() || !this->Interactor->GetInitialized())
  {
    return;
  }
  if (!this->ArmTimer())
  {
    return; // a host without timers steps the controller itself (Advance)
  }
  controller->StartRealTime();
  // Moving: ask for the interactive frame rate, so level-of-detail mappers
  // and volume mappers keep up.
  this->Interactor->GetRenderWindow()->SetDesiredUpdateRate(
    this->Interactor->GetDesiredUpdateRate());
  this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
}

bool vtkInteractorStylePhysicalCamera::ArmTimer(int milliseconds)
{
  // A one-shot timer, armed again at every tick while anything moves: motion
  // ends by not arming it, never by destroying a timer from inside a timer
  // event (VTK 9.1's X11 interactor iterates its timers while it fires them).
  // An interactor that makes no timers (an off-screen plotter's) gives 0:
  // its host calls Advance itself, so that is no error.
  const int id =
    this->Interactor->CreateOneShotTimer(milliseconds > 0 ? milliseconds : this->TickInterval);
  this->Impl->TimerId = id == 0 ? -1 : id;
  if (id == 0)
  {
    vtkDebugMacro(<< "the interactor makes no timers: the host steps the camera with Advance");
  }
  return id != 0;
}

void vtkInteractorStylePhysicalCamera::StopTicking()
{
  vtkPhysicalCameraController* controller = this->Impl->Controller;
  if (!this->Interactor || !controller->GetRealTime())
  {
    return;
  }
  controller->StopRealTime();
  this->Interactor->GetRenderWindow()->SetDesiredUpdateRate(this->Interactor->GetStillUpdateRate());
  this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  this->Interactor->Render();
}

void vtkInteractorStylePhysicalCamera::OnTimer()
{
  // The motion timer is handled by its own observer, which knows the timer's
  // id; other timers of the interactor are the application's.
}

void vtkInteractorStylePhysicalCamera::OnMotionTimer()
{
  Internals& impl = *this->Impl;
  impl.TimerId = -1; // a one-shot timer: it is gone once it has fired
  vtkPhysicalCameraController* controller = impl.Controller;
  if (!this->Interactor || !controller->GetRealTime())
  {
    return;
  }
  // Input first. Keys and buttons that came while a frame rendered wait in
  // X's queue, and the interactor hands them out one at a time with a look
  // at its timers after each (VTK 9.1 does). A step taken between them would
  // run on what is known so far: past a release whose autorepeat press is
  // still queued (the key counted up for a frame), or over a stall with a
  // hold whose release is still queued (the key counted down for seconds).
  // So the step waits until the queue holds no input, for at most
  // MaxInputWaitSeconds: an application that never empties the queue still
  // moves.
  const double now = vtkPhysicalCameraController::GetSteadyTime();
  if (physcam::xkeys::InputWaiting(this->XDisplay()))
  {
    if (!std::isfinite(impl.InputWaitSince))
    {
      impl.InputWaitSince = now;
    }
    if (now - impl.InputWaitSince < MaxInputWaitSeconds)
    {
      if (!this->ArmTimer(1))
      {
        this->StopTicking();
      }
      return;
    }
  }
  else
  {
    impl.InputWaitSince = NoTime;
  }
  this->ResolveRenderer();
  if (!controller->AdvanceRealTimeTo(now))
  {
    this->StopTicking();
    return;
  }
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  this->Interactor->Render();
  if (controller->IsAtRest())
  {
    // At rest the body is still: what is left of its speeds (below the rest
    // thresholds) is dropped, so that the next push does not resume a drift
    // of the last motion.
    controller->StopAtRest();
    this->StopTicking();
  }
  else if (!this->ArmTimer())
  {
    this->StopTicking();
  }
}

//------------------------------------------------------------------------------
// Keyboard.
void vtkInteractorStylePhysicalCamera::OnKeyPress()
{
  if (!this->Interactor)
  {
    return;
  }
  vtkPhysicalCameraController* controller = this->Impl->Controller;
  const char* sym = this->Interactor->GetKeySym();
  const std::string key = physcam::KeyName(sym);
  const bool shift = this->Interactor->GetShiftKey() != 0;
  controller->SetShift(shift);
  const int k = physcam::BindingOf(key);
  if (k >= 0)
  {
    // Ticking first, so that the press is stamped on the running clock.
    // A press handled before the clock's first step (it set the camera
    // going, or came in the same batch of events as what did) starts the
    // clock at its own time (the X server's), however late it is handled:
    // the camera was at rest until then, so nothing else moves.
    const double seen = this->KeyServerTime(true, sym);
    this->StartTicking();
    controller->PressKey(k, shift, seen);
    return;
  }
  switch (physcam::CommandOf(key))
  {
    case physcam::KeyCommand::Brake:
      controller->SetBrakeKey(true);
      break;
    case physcam::KeyCommand::Preset:
      if (const char* name = vtkPhysicalCameraParameters::GetPresetName(physcam::PresetOfKey(key)))
      {
        controller->GetParameters()->ApplyPreset(name);
        this->StartTicking();
        this->Interactor->Render();
      }
      break;
    case physcam::KeyCommand::Help:
      this->SetHelpVisible(!this->GetHelpVisible());
      this->Interactor->Render();
      break;
    case physcam::KeyCommand::Target:
      this->ResolveRenderer();
      controller->NextTarget();
      this->StartTicking();
      this->Interactor->Render();
      break;
    case physcam::KeyCommand::Home:
      this->ResetView();
      break;
    case physcam::KeyCommand::Quit:
      this->Interactor->ExitCallback();
      break;
    case physcam::KeyCommand::None:
      if (key == "Shift_L" || key == "Shift_R")
      {
        controller->SetShift(true);
      }
      break;
  }
}

void vtkInteractorStylePhysicalCamera::OnKeyRelease()
{
  if (!this->Interactor)
  {
    return;
  }
  vtkPhysicalCameraController* controller = this->Impl->Controller;
  const char* sym = this->Interactor->GetKeySym();
  const std::string key = physcam::KeyName(sym);
  const int k = physcam::BindingOf(key);
  if (k >= 0)
  {
    controller->ReleaseKey(k, this->KeyServerTime(false, sym));
  }
  if (physcam::CommandOf(key) == physcam::KeyCommand::Brake)
  {
    controller->SetBrakeKey(false);
  }
  if (key == "Shift_L" || key == "Shift_R")
  {
    controller->SetShift(false);
  }
}

void vtkInteractorStylePhysicalCamera::OnChar()
{
  // Every key of this style is handled on press and release; the character
  // bindings of vtkInteractorStyle (wireframe, fly-to, pick, quit on q/e)
  // would clash with them, so none is forwarded.
}

//------------------------------------------------------------------------------
// Mouse.
void vtkInteractorStylePhysicalCamera::OnExpose()
{
  // The window is on screen: from here on key events carry the X server's
  // time (Xlib reads several events at once, so waiting for the first key
  // would miss it).
  physcam::xkeys::Watch(this->XDisplay());
  // The interactor is initialized by now: sources that need its event loop
  // (a device's polling) can start, also when added before Initialize().
  this->Impl->Controller->SetInteractor(this->Interactor);
  this->Superclass::OnExpose();
}

void vtkInteractorStylePhysicalCamera::OnMouseMove()
{
  if (!this->Interactor)
  {
    return;
  }
  // The pointer usually comes into the window before the first key: from
  // here on key events carry the server's time.
  physcam::xkeys::Watch(this->XDisplay());
  Internals& impl = *this->Impl;
  double seen = 0.0;
  const bool stamped = physcam::xkeys::TakeMotion(this->XDisplay(), seen);
  this->Interactor->GetEventPosition(impl.MousePosition);
  if (impl.Drag == 0)
  {
    return;
  }
  double d[2] = { 0.0, 0.0 };
  if (this->Interactor->GetRenderWindow())
  {
    const int* size = this->Interactor->GetRenderWindow()->GetSize();
    const double scale = DragFullScale * std::max(1, std::min(size[0], size[1]));
    d[0] = DeadZone((impl.MousePosition[0] - impl.PressPosition[0]) / scale);
    d[1] = DeadZone((impl.MousePosition[1] - impl.PressPosition[1]) / scale);
  }
  impl.Controller->DragTo(d[0], d[1], stamped ? seen : NoTime);
}

void vtkInteractorStylePhysicalCamera::BeginDrag(int kind, unsigned int button)
{
  if (!this->Interactor)
  {
    return;
  }
  Internals& impl = *this->Impl;
  const double seen = this->ButtonServerTime(true, button);
  this->StartTicking();
  impl.Controller->BeginDrag(kind, seen);
  impl.Drag = kind;
  impl.DragButton = button;
  this->Interactor->GetEventPosition(impl.PressPosition);
  impl.MousePosition[0] = impl.PressPosition[0];
  impl.MousePosition[1] = impl.PressPosition[1];
  this->FindPokedRenderer(impl.PressPosition[0], impl.PressPosition[1]);
}

void vtkInteractorStylePhysicalCamera::EndDrag(int kind, unsigned int button)
{
  Internals& impl = *this->Impl;
  const double seen = this->ButtonServerTime(false, button);
  if (impl.Drag != kind)
  {
    return; // not this drag, or over already
  }
  impl.Drag = 0;
  impl.Controller->EndDrag(kind, seen);
}

void vtkInteractorStylePhysicalCamera::OnLeftButtonDown()
{
  this->BeginDrag(vtkPhysicalCameraController::DRAG_TURN, 1);
}

void vtkInteractorStylePhysicalCamera::OnLeftButtonUp()
{
  this->EndDrag(vtkPhysicalCameraController::DRAG_TURN, 1);
}

void vtkInteractorStylePhysicalCamera::OnMiddleButtonDown()
{
  this->BeginDrag(vtkPhysicalCameraController::DRAG_PAN, 2);
}

void vtkInteractorStylePhysicalCamera::OnMiddleButtonUp()
{
  this->EndDrag(vtkPhysicalCameraController::DRAG_PAN, 2);
}

void vtkInteractorStylePhysicalCamera::OnRightButtonDown()
{
  this->BeginDrag(vtkPhysicalCameraController::DRAG_PUSH, 3);
}

void vtkInteractorStylePhysicalCamera::OnRightButtonUp()
{
  this->EndDrag(vtkPhysicalCameraController::DRAG_PUSH, 3);
}

void vtkInteractorStylePhysicalCamera::OnMouseWheelForward()
{
  const double seen = this->ButtonServerTime(true, 4);
  this->StartTicking();
  this->Impl->Controller->WheelClick(+1, seen);
}

void vtkInteractorStylePhysicalCamera::OnMouseWheelBackward()
{
  const double seen = this->ButtonServerTime(true, 5);
  this->StartTicking();
  this->Impl->Controller->WheelClick(-1, seen);
}

//------------------------------------------------------------------------------
void vtkInteractorStylePhysicalCamera::OnTDxMotion(vtkTDxMotionEventInfo* motion)
{
  // A device sampled as a source already gives its input at the steps;
  // its 3Dconnexion events are for the applications that do not sample it.
  if (!motion || !this->Impl->TDxInput || this->Impl->Controller->SamplesTDxSource())
  {
    return;
  }
  // VTK's 3Dconnexion events carry the translation in eye coordinates and the
  // rotation as an angle about a unit axis; the rotation vector is angle·axis.
  const double axes[6] = { motion->X / TDxFullScale, motion->Y / TDxFullScale,
    motion->Z / TDxFullScale, motion->Angle * motion->AxisX / TDxFullScale,
    motion->Angle * motion->AxisY / TDxFullScale, motion->Angle * motion->AxisZ / TDxFullScale };
  this->SetDeviceInput(axes);
}

//------------------------------------------------------------------------------
void vtkInteractorStylePhysicalCamera::ResetView()
{
  this->ResolveRenderer();
  this->Impl->Controller->ResetView();
  if (this->Interactor)
  {
    this->Interactor->Render();
  }
}

void vtkInteractorStylePhysicalCamera::FitScene()
{
  if (!this->ResolveRenderer())
  {
    return;
  }
  this->Impl->Controller->FitScene();
  if (this->Interactor)
  {
    this->Interactor->Render();
  }
}

//------------------------------------------------------------------------------
// Input sources: the controller's; the style hands them its interactor.
void vtkInteractorStylePhysicalCamera::AddInputSource(vtkPhysicalCameraInputSource* source)
{
  const int before = this->GetNumberOfInputSources();
  this->Impl->Controller->AddInputSource(source);
  if (this->GetNumberOfInputSources() != before)
  {
    this->Modified();
  }
}

void vtkInteractorStylePhysicalCamera::RemoveInputSource(vtkPhysicalCameraInputSource* source)
{
  const int before = this->GetNumberOfInputSources();
  this->Impl->Controller->RemoveInputSource(source);
  if (this->GetNumberOfInputSources() != before)
  {
    this->Modified();
  }
}

void vtkInteractorStylePhysicalCamera::RemoveAllInputSources()
{
  this->Impl->Controller->RemoveAllInputSources();
}

int vtkInteractorStylePhysicalCamera::GetNumberOfInputSources()
{
  return this->Impl->Controller->GetNumberOfInputSources();
}

vtkPhysicalCameraInputSource* vtkInteractorStylePhysicalCamera::GetInputSource(int index)
{
  return this->Impl->Controller->GetInputSource(index);
}

void vtkInteractorStylePhysicalCamera::SetButtonAction(int button, int action)
{
  // The controller checks the button and the action (its error is the style's).
  if (this->Impl->Controller->SetButtonAction(button, action))
  {
    this->Modified();
  }
}

int vtkInteractorStylePhysicalCamera::GetButtonAction(int button)
{
  return this->Impl->Controller->GetButtonAction(button);
}

void vtkInteractorStylePhysicalCamera::SetTDxInput(bool on)
{
  this->Impl->TDxInput = on;
}

bool vtkInteractorStylePhysicalCamera::GetTDxInput()
{
  return this->Impl->TDxInput;
}

//------------------------------------------------------------------------------
// Fields and the body: the controller's.
bool vtkInteractorStylePhysicalCamera::SetCollisionField(vtkImageData* image, const char* arrayName)
{
  const bool set = this->Impl->Controller->SetCollisionField(image, arrayName);
  if (set)
  {
    this->Modified();
  }
  return set;
}

vtkImageData* vtkInteractorStylePhysicalCamera::GetCollisionField()
{
  return this->Impl->Controller->GetCollisionField();
}

void vtkInteractorStylePhysicalCamera::SetCollideWithScene(bool on)
{
  if (on != this->GetCollideWithScene())
  {
    this->Impl->Controller->SetCollideWithScene(on);
    this->Modified();
  }
}

bool vtkInteractorStylePhysicalCamera::GetCollideWithScene()
{
  return this->Impl->Controller->GetCollideWithScene();
}

bool vtkInteractorStylePhysicalCamera::GetInContact()
{
  return this->Impl->Controller->GetInContact();
}

void vtkInteractorStylePhysicalCamera::GetContactNormal(double normal[3])
{
  this->Impl->Controller->GetContactNormal(normal);
}

bool vtkInteractorStylePhysicalCamera::GetOnFloor()
{
  return this->Impl->Controller->GetOnFloor();
}

double vtkInteractorStylePhysicalCamera::GetFloorDistance()
{
  return this->Impl->Controller->GetFloorDistance();
}

bool vtkInteractorStylePhysicalCamera::SetParameterField(
  int parameter, vtkImageData* image, const char* arrayName)
{
  return this->Impl->Controller->SetParameterField(parameter, image, arrayName);
}

bool vtkInteractorStylePhysicalCamera::SetViscosityField(vtkImageData* image, const char* arrayName)
{
  return this->Impl->Controller->SetViscosityField(image, arrayName);
}

vtkImageData* vtkInteractorStylePhysicalCamera::GetViscosityField()
{
  return this->Impl->Controller->GetViscosityField();
}

void vtkInteractorStylePhysicalCamera::SetViscosityFieldMode(int mode)
{
  this->Impl->Controller->SetViscosityFieldMode(mode);
}

int vtkInteractorStylePhysicalCamera::GetViscosityFieldMode()
{
  return this->Impl->Controller->GetViscosityFieldMode();
}

void vtkInteractorStylePhysicalCamera::SetViscosityFieldOutsidePolicy(int policy, double value)
{
  this->Impl->Controller->SetViscosityFieldOutsidePolicy(policy, value);
}

double vtkInteractorStylePhysicalCamera::GetViscosityFieldValue()
{
  return this->Impl->Controller->GetViscosityFieldValue();
}

//------------------------------------------------------------------------------
void vtkInteractorStylePhysicalCamera::SetHelpVisible(bool visible)
{
  Internals& impl = *this->Impl;
  if (!visible)
  {
    if (impl.HelpRenderer && impl.Help)
    {
      impl.HelpRenderer->RemoveViewProp(impl.Help);
    }
    impl.HelpRenderer = nullptr;
    return;
  }
  vtkRenderer* renderer = this->ResolveRenderer();
  if (!renderer || impl.HelpRenderer == renderer)
  {
    return;
  }
  if (!impl.Help)
  {
    impl.Help = vtkSmartPointer<vtkTextActor>::New();
    impl.Help->SetInput(physcam::HelpText());
    vtkTextProperty* text = impl.Help->GetTextProperty();
    text->SetFontSize(14);
    text->SetFontFamilyToCourier();
    text->SetColor(1.0, 1.0, 1.0);
    text->SetBackgroundColor(0.0, 0.0, 0.0);
    text->SetBackgroundOpacity(0.6);
    impl.Help->SetPosition(10, 10);
  }
  if (impl.HelpRenderer)
  {
    impl.HelpRenderer->RemoveViewProp(impl.Help);
  }
  renderer->AddViewProp(impl.Help);
  impl.HelpRenderer = renderer;
}

bool vtkInteractorStylePhysicalCamera::GetHelpVisible()
{
  return this->Impl->HelpRenderer != nullptr;
}

//------------------------------------------------------------------------------
void vtkInteractorStylePhysicalCamera::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutoCharacteristicLength: " << this->AutoCharacteristicLength << "\n";
  os << indent << "TickInterval: " << this->TickInterval << " ms\n";
  os << indent << "Controller:\n";
  this->Impl->Controller->PrintSelf(os, indent.GetNextIndent());
}
