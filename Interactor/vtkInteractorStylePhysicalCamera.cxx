// SPDX-License-Identifier: BSD-3-Clause
#include "vtkInteractorStylePhysicalCamera.h"

#include "PhysCamKeyTimeline.h"
#include "PhysCamXKeyTimes.h"

#include "PhysCamModel.h"
#include "vtkPhysicalCameraInputSource.h"
#include "vtkPhysCamCollisionScene.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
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
#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkInteractorStylePhysicalCamera);

namespace
{
using physcam::Vec3;
using Clock = std::chrono::steady_clock;

// Now on the steady clock, in seconds since its epoch.
double SteadyNow()
{
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

// A real-time tick catches up at most this much: a slow frame (a volume at
// half a frame a second, the first frames of a large volume) loses nothing,
// and after a stall (a debugger, a modal dialog) the camera continues
// instead of leaping.
constexpr double MaxTickSeconds = 5.0;
// The motion timer waits at most this long for queued input to be handled.
constexpr double MaxInputWaitSeconds = 1.0;
// The deflections of a drag kept at most (motion faster than the steps).
constexpr std::size_t MaxDragSamples = 256;
// The wheel gives a push of full deflection for this long.
constexpr double WheelPulseSeconds = 0.2;
// Mouse drags: full deflection at a quarter of the smaller window side, with
// a dead zone of 2% around the press point.
constexpr double DragFullScale = 0.25;
constexpr double DragDeadZone = 0.02;
// Full deflection of VTK's 3Dconnexion events, in device units (DEVICES.md: ±350 nominal).
constexpr double TDxFullScale = 350.0;

// The held keys that push, each with the axis (0-2 force, 3-5 torque) and sign.
struct KeyBinding
{
  const char* KeySym;
  int Axis;
  double Sign;
};
const KeyBinding KeyBindings[] = {
  { "w", 2, -1.0 },
  { "s", 2, +1.0 },
  { "a", 0, -1.0 },
  { "d", 0, +1.0 },
  { "r", 1, +1.0 },
  { "f", 1, -1.0 },
  { "Up", 3, +1.0 },
  { "Down", 3, -1.0 },
  { "Left", 4, +1.0 },
  { "Right", 4, -1.0 },
  { "q", 5, +1.0 },
  { "e", 5, -1.0 },
};
constexpr int NumberOfKeyBindings = sizeof(KeyBindings) / sizeof(KeyBindings[0]);
// A key as the bindings spell it: a single character lowered ("W" is "w"),
// other keysyms as they are ("Left", "space").
std::string KeyName(const char* keysym)
{
  std::string key = keysym ? keysym : "";
  if (key.size() == 1)
  {
    key[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(key[0])));
  }
  return key;
}

// The binding a key pushes with, or -1.
int BindingOf(const std::string& key)
{
  for (int k = 0; k < NumberOfKeyBindings; ++k)
  {
    if (key == KeyBindings[k].KeySym)
    {
      return k;
    }
  }
  return -1;
}

// The style's other keys (the help text's), each with what it does: the one
// list of them, for handling them and for taking them first (ConsumeKeys).
enum class KeyCommand
{
  None,
  Brake,  // space, held
  Preset, // 1 ... 9, 0
  Help,   // h, F1
  Home,
  Quit    // Escape
};

KeyCommand CommandOf(const std::string& key)
{
  if (key.size() == 1 && key[0] >= '0' && key[0] <= '9')
  {
    return KeyCommand::Preset;
  }
  if (key == "space")
  {
    return KeyCommand::Brake;
  }
  if (key == "h" || key == "F1")
  {
    return KeyCommand::Help;
  }
  if (key == "Home")
  {
    return KeyCommand::Home;
  }
  return key == "Escape" ? KeyCommand::Quit : KeyCommand::None;
}

// The wheel's clicks: pushes on the key timeline after the keys' own.
constexpr int WheelForwardKey = NumberOfKeyBindings;
constexpr int WheelBackwardKey = NumberOfKeyBindings + 1;
static_assert(WheelBackwardKey < physcam::KeyTimeline::MaxKeys, "the key timeline holds the wheel");
// Clicks in quick succession add up to at most this much push to come.
constexpr double WheelQueueSeconds = 1.0;

const char* const HelpText = "Physical camera\n"
                             "W/S  forward/back     A/D  left/right     R/F  up/down\n"
                             "Arrows  yaw and pitch     Q/E  roll\n"
                             "Shift  push harder     Space (held)  brake\n"
                             "1 velocity  2 acceleration  3 position  4 walk  5 flying-vehicle\n"
                             "6 tripod  7 dolly  8 rail  9 explore  0 inspect\n"
                             "Mouse: left drag turn, right drag forward/back, middle drag pan,\n"
                             "wheel push     Home  reset view     H/F1  this help     Esc  quit";

double Clamp1(double v)
{
  return std::max(-1.0, std::min(1.0, v));
}

double DeadZone(double v)
{
  if (std::fabs(v) <= DragDeadZone)
  {
    return 0.0;
  }
  return Clamp1((v - std::copysign(DragDeadZone, v)) / (1.0 - DragDeadZone));
}

enum class MouseDrag
{
  None,
  Turn,
  Push,
  Pan
};
} // namespace

struct vtkInteractorStylePhysicalCamera::Internals
{
  physcam::Model Model;
  // What the body collides with, and the last error it gave (said once).
  physcam::CollisionScene Collision;
  std::string CollisionError;
  bool ContactBegan = false;
  bool WasInContact = false;
  vtkSmartPointer<vtkPhysicalCameraParameters> Parameters;
  vtkMTimeType AppliedParameters = 0;
  vtkPhysicalCameraParameters* AppliedParametersObject = nullptr;

  // The camera the model drives, and its modification time after the model
  // last wrote it: a newer time means the application moved it.
  vtkWeakPointer<vtkCamera> Camera;
  vtkMTimeType CameraWritten = 0;
  // The camera last refused as degenerate, as it was then: it is reported
  // once, not on every tick until the application mends it.
  vtkWeakPointer<vtkCamera> RefusedCamera;
  vtkMTimeType RefusedTime = 0;
  double FocalDistance = 1.0;
  bool HasHome = false;
  double HomePosition[3] = { 0, 0, 0 };
  double HomeFocalPoint[3] = { 0, 0, -1 };
  double HomeViewUp[3] = { 0, 1, 0 };

  Vec3 ExplicitForce;
  Vec3 ExplicitTorque;
  double Device[6] = { 0, 0, 0, 0, 0, 0 };
  // The keys' presses and releases on the style's clock, and the push they
  // give the step being taken (set before each step from the timeline).
  physcam::KeyTimeline Keys;
  double KeyInput[6] = { 0, 0, 0, 0, 0, 0 }; // Shift's gain included
  // Whether each key was last pressed with Shift: a Shift+W tap is released
  // before its push is over, and pushes three times as hard all the same.
  bool KeyShifted[NumberOfKeyBindings] = {};
  // The style's clock, s: the time the simulation has reached (Advance adds
  // to it), and where the next fixed step starts (the model keeps the rest,
  // less than a step, pending). While ticking in real time, an instant r of
  // the steady clock (seconds since its epoch, as the X key times are) is the
  // style's time RealBaseTime + (r - RealBase): StyleTimeAt(r).
  double StyleTime = 0.0;
  double StepStart = 0.0;
  double RealBase = 0.0;
  double RealBaseTime = 0.0;
  double StyleTimeAt(double steady) const { return this->RealBaseTime + (steady - this->RealBase); }
  double SteadyTimeAt(double style) const { return this->RealBase + (style - this->RealBaseTime); }
  // Ticking, and no step taken on the clock yet: its start may still move
  // back to an earlier event (the camera was at rest until then).
  bool ClockFresh = false;
  // The application's real-time origin (SetRealTimeOrigin): NaN for none.
  long long OriginStep = 0;
  double OriginSeconds = std::numeric_limits<double>::quiet_NaN();
  // Since when the motion timer has waited for queued input (NaN: not waiting).
  double InputWaitSince = std::numeric_limits<double>::quiet_NaN();
  bool Shift = false;
  bool BrakeKey = false;
  bool BrakeOn = false;
  // A drag: its kind, from its press to its release on the style's clock
  // (the X times of the button events), and its deflection (the pointer's
  // offset from the press point, dead zone applied) over time: each sample
  // holds from its time (the X time of the motion) to the next one's. The
  // current step gets the deflection averaged over its interval.
  struct DragSample
  {
    double Time;
    double Dx;
    double Dy;
  };
  MouseDrag Drag = MouseDrag::None;
  unsigned int DragButton = 0;
  double DragStart = 0.0;
  double DragEnd = std::numeric_limits<double>::infinity();
  std::deque<DragSample> DragSamples;
  double StepDrag[2] = { 0.0, 0.0 };
  int PressPosition[2] = { 0, 0 };
  int MousePosition[2] = { 0, 0 };

  int TimerId = -1; // the armed one-shot motion timer, or -1
  bool Ticking = false;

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

  // The input sources, each with the buttons it held at its last sample.
  struct Source
  {
    vtkSmartPointer<vtkPhysicalCameraInputSource> Object;
    unsigned int Buttons = 0;
    unsigned long Observer = 0;
  };
  std::vector<Source> Sources;
  double SourceInput[6] = { 0, 0, 0, 0, 0, 0 }; // their sum for the current step
  int ButtonActions[32] = { vtkInteractorStylePhysicalCamera::ACTION_BRAKE,
    vtkInteractorStylePhysicalCamera::ACTION_NEXT_PRESET };
  bool ButtonBrake = false; // a source's brake button held
  vtkSmartPointer<vtkCallbackCommand> SourceObserver;
  bool TDxInput = true;
};

//------------------------------------------------------------------------------
vtkInteractorStylePhysicalCamera::vtkInteractorStylePhysicalCamera()
  : Impl(new Internals)
{
  this->Impl->Parameters = vtkSmartPointer<vtkPhysicalCameraParameters>::New();
  // This style turns 3Dconnexion motion into forces itself; the default TDx
  // style of vtkInteractorStyle would move the camera a second time.
  this->SetTDxStyle(nullptr);
  this->Impl->TDxObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Impl->TDxObserver->SetClientData(this);
  this->Impl->TDxObserver->SetCallback(
    [](vtkObject*, unsigned long event, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkInteractorStylePhysicalCamera*>(clientData);
      if (event == vtkCommand::TDxMotionEvent && callData)
      {
        self->OnTDxMotion(static_cast<vtkTDxMotionEventInfo*>(callData));
      }
    });
  // A source's input changed while the camera may be at rest: step again.
  this->Impl->SourceObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Impl->SourceObserver->SetClientData(this);
  this->Impl->SourceObserver->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkInteractorStylePhysicalCamera*>(clientData);
      self->StartTicking();
      if (callData)
      {
        self->StartClockAt(*static_cast<double*>(callData));
      }
    });
  this->Impl->KeyObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Impl->KeyObserver->SetClientData(this);
  this->Impl->KeyObserver->SetCallback(
    [](vtkObject*, unsigned long event, void* clientData, void*)
    { static_cast<vtkInteractorStylePhysicalCamera*>(clientData)->HandleKeyEvent(event); });
  this->Impl->TimerObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Impl->TimerObserver->SetClientData(this);
  this->Impl->TimerObserver->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkInteractorStylePhysicalCamera*>(clientData);
      if (callData && *static_cast<int*>(callData) == self->Impl->TimerId)
      {
        self->OnMotionTimer();
      }
    });
}

vtkInteractorStylePhysicalCamera::~vtkInteractorStylePhysicalCamera()
{
  for (Internals::Source& source : this->Impl->Sources)
  {
    source.Object->RemoveObserver(source.Observer);
    source.Object->RemoveSampler();
    if (this->Interactor)
    {
      source.Object->SetInteractor(nullptr);
    }
  }
  this->Impl->Sources.clear();
  this->SetHelpVisible(false);
  this->SetInteractor(nullptr);
}

//------------------------------------------------------------------------------
vtkPhysicalCameraParameters* vtkInteractorStylePhysicalCamera::GetParameters()
{
  return this->Impl->Parameters;
}

void vtkInteractorStylePhysicalCamera::SetParameters(vtkPhysicalCameraParameters* parameters)
{
  if (!parameters)
  {
    vtkErrorMacro(<< "SetParameters: refused, the parameter object is null");
    return;
  }
  if (parameters != this->Impl->Parameters)
  {
    this->Impl->Parameters = parameters;
    this->Modified();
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
} // namespace

void vtkInteractorStylePhysicalCamera::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  if (interactor == this->Interactor)
  {
    return;
  }
  if (this->Interactor)
  {
    if (this->Impl->TimerId >= 0)
    {
      this->Interactor->DestroyTimer(this->Impl->TimerId);
      this->Impl->TimerId = -1;
    }
    this->Impl->Ticking = false;
    this->Interactor->RemoveObserver(this->Impl->TDxObserver);
    this->Interactor->RemoveObserver(this->Impl->TimerObserver);
    this->Interactor->RemoveObserver(this->Impl->KeyObserver);
  }
  this->Superclass::SetInteractor(interactor);
  if (interactor)
  {
    interactor->AddObserver(vtkCommand::TDxMotionEvent, this->Impl->TDxObserver, this->Priority);
    interactor->AddObserver(vtkCommand::TimerEvent, this->Impl->TimerObserver, this->Priority);
    this->ObserveKeys();
  }
  for (Internals::Source& source : this->Impl->Sources)
  {
    source.Object->SetInteractor(interactor);
  }
}

namespace
{
const unsigned long KeyEvents[] = { vtkCommand::KeyPressEvent, vtkCommand::KeyReleaseEvent,
  vtkCommand::CharEvent };
// Above every observer VTK or an application adds at the default priorities
// (styles 0, widgets 0.5).
constexpr float KeysFirstPriority = 10.0f;
} // namespace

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
  const std::string key = KeyName(keysym);
  return BindingOf(key) >= 0 || CommandOf(key) != KeyCommand::None;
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
// Attaching: the pose of the camera becomes the state of the body. The body
// frame is the eye frame, so its columns in world are right = d × up, up, -d.
namespace
{
bool ReadCameraPose(vtkCamera* camera, Vec3& position, physcam::Quat& orientation)
{
  double p[3];
  double f[3];
  double u[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  camera->GetViewUp(u);
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(p[i]) || !std::isfinite(f[i]) || !std::isfinite(u[i]))
    {
      return false;
    }
  }
  const Vec3 d = physcam::Normalized(Vec3{ f[0] - p[0], f[1] - p[1], f[2] - p[2] });
  const Vec3 given = physcam::Normalized(Vec3{ u[0], u[1], u[2] });
  // The part of the view up across the view direction: a view up along it (at
  // any angle, not only along an axis) leaves only rounding, whose direction is
  // arbitrary. Below sin 1e-6 rad the frame is refused as degenerate.
  const Vec3 across = given - physcam::Dot(given, d) * d;
  if (physcam::Norm(d) == 0.0 || physcam::Norm(given) == 0.0 || !(physcam::Norm(across) > 1e-6))
  {
    return false;
  }
  const Vec3 up = physcam::Normalized(across);
  const Vec3 right = physcam::Cross(d, up);
  position = { p[0], p[1], p[2] };
  orientation = physcam::FromMatrix(physcam::Mat3::FromColumns(right, up, -d));
  return true;
}
} // namespace

vtkRenderer* vtkInteractorStylePhysicalCamera::ResolveRenderer()
{
  if (this->DefaultRenderer)
  {
    return this->DefaultRenderer;
  }
  if (this->CurrentRenderer)
  {
    return this->CurrentRenderer;
  }
  vtkRenderer* first = FirstRenderer(this->Interactor);
  if (first)
  {
    this->SetCurrentRenderer(first);
  }
  return first;
}

bool vtkInteractorStylePhysicalCamera::SyncCamera(vtkRenderer* renderer)
{
  Internals& impl = *this->Impl;
  vtkCamera* camera = renderer->GetActiveCamera();
  if (camera == impl.Camera && camera->GetMTime() == impl.CameraWritten)
  {
    return true;
  }
  Vec3 position;
  physcam::Quat orientation;
  if (!ReadCameraPose(camera, position, orientation))
  {
    if (camera != impl.RefusedCamera || camera->GetMTime() != impl.RefusedTime)
    {
      impl.RefusedCamera = camera;
      impl.RefusedTime = camera->GetMTime();
      vtkErrorMacro(<< "the active camera has a degenerate pose (a coordinate that is not "
                       "finite, the focal point on the position, or a view up that is zero or "
                       "along the view direction); the camera is not driven");
    }
    return false;
  }
  impl.RefusedCamera = nullptr;
  const bool first = !impl.HasHome;
  impl.Camera = camera;
  impl.FocalDistance = camera->GetDistance();
  impl.Model.SetPose(position, orientation);
  impl.CameraWritten = camera->GetMTime();
  if (first)
  {
    impl.HasHome = true;
    camera->GetPosition(impl.HomePosition);
    camera->GetFocalPoint(impl.HomeFocalPoint);
    camera->GetViewUp(impl.HomeViewUp);
    if (this->AutoCharacteristicLength)
    {
      double bounds[6];
      renderer->ComputeVisiblePropBounds(bounds);
      if (vtkMath::AreBoundsInitialized(bounds))
      {
        const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
          (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
          (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
        if (diagonal > 0.0 && std::isfinite(diagonal))
        {
          impl.Parameters->SetCharacteristicLength(diagonal);
        }
      }
    }
  }
  return true;
}

void vtkInteractorStylePhysicalCamera::WriteCamera(vtkRenderer* renderer)
{
  Internals& impl = *this->Impl;
  const Vec3& x = impl.Model.GetPosition();
  const physcam::Quat& q = impl.Model.GetOrientation();
  const Vec3 up = physcam::Rotate(q, { 0, 1, 0 });
  const Vec3 forward = physcam::Rotate(q, { 0, 0, -1 });
  const double d = impl.FocalDistance;
  impl.Camera->SetPosition(x.x, x.y, x.z);
  impl.Camera->SetFocalPoint(x.x + d * forward.x, x.y + d * forward.y, x.z + d * forward.z);
  impl.Camera->SetViewUp(up.x, up.y, up.z);
  if (this->AutoAdjustCameraClippingRange)
  {
    renderer->ResetCameraClippingRange();
  }
  impl.CameraWritten = impl.Camera->GetMTime();
}

//------------------------------------------------------------------------------
void vtkInteractorStylePhysicalCamera::ApplyParameters()
{
  Internals& impl = *this->Impl;
  vtkPhysicalCameraParameters* params = impl.Parameters;
  params->UpdateFields();
  if (params != impl.AppliedParametersObject || params->GetMTime() != impl.AppliedParameters)
  {
    // The parameter object only ever holds valid values and validated fields,
    // so none of this can fail.
    impl.Model.SetParameters(params->GetPreset().Model);
    for (int i = 0; i < vtkPhysicalCameraParameters::NUMBER_OF_FIELD_PARAMETERS; ++i)
    {
      impl.Model.SetValidatedParameterField(vtkPhysicalCameraParameters::GetFieldTarget(i),
        params->GetScalarField(i),
        params->GetParameterFieldMode(i) == vtkPhysicalCameraParameters::FIELD_ABSOLUTE
          ? physcam::Model::FieldMode::Absolute
          : physcam::Model::FieldMode::Multiplier);
    }
    impl.AppliedParametersObject = params;
    impl.AppliedParameters = params->GetMTime();
  }
}

void vtkInteractorStylePhysicalCamera::ApplyCollision(vtkRenderer* renderer)
{
  Internals& impl = *this->Impl;
  const double radius = impl.Model.GetParameters().CollisionRadius;
  std::shared_ptr<const physcam::ScalarField> field;
  std::string error;
  if (radius > 0.0)
  {
    const Vec3& x = impl.Model.GetPosition();
    const double eye[3] = { x.x, x.y, x.z };
    field = impl.Collision.Update(renderer, eye, 0.5 * radius, this, error);
  }
  if (!error.empty() && error != impl.CollisionError)
  {
    vtkErrorMacro(<< error);
  }
  impl.CollisionError = error;
  if (field.get() != impl.Model.GetCollisionField())
  {
    impl.Model.SetValidatedCollisionField(std::move(field));
  }
}

void vtkInteractorStylePhysicalCamera::ApplyInputs()
{
  Internals& impl = *this->Impl;
  vtkPhysicalCameraParameters* params = impl.Parameters;
  const bool braking = impl.BrakeOn || impl.BrakeKey || impl.ButtonBrake;
  impl.Model.SetBrakeFactor(braking ? params->GetBrakeMultiplier() : 1.0);

  double input[6] = { 0, 0, 0, 0, 0, 0 };
  for (int i = 0; i < 6; ++i)
  {
    input[i] = impl.KeyInput[i];
  }
  this->AddMouseInput(input);
  for (int i = 0; i < 6; ++i)
  {
    input[i] += impl.Device[i];
    input[i] += impl.SourceInput[i];
  }
  const double fmax = params->GetMaximumForce();
  const double tmax = params->GetMaximumTorque();
  // Each part is within MaxInput; their sum is bounded to it as well.
  auto bounded = [](double v)
  {
    const double limit = physcam::ParameterLimits::MaxInput;
    return std::max(-limit, std::min(limit, v));
  };
  impl.Model.SetDrivingForce({ bounded(impl.ExplicitForce.x + fmax * input[0]),
    bounded(impl.ExplicitForce.y + fmax * input[1]),
    bounded(impl.ExplicitForce.z + fmax * input[2]) });
  impl.Model.SetDrivingTorque({ bounded(impl.ExplicitTorque.x + tmax * input[3]),
    bounded(impl.ExplicitTorque.y + tmax * input[4]),
    bounded(impl.ExplicitTorque.z + tmax * input[5]) });
}

void vtkInteractorStylePhysicalCamera::AddMouseInput(double input[6])
{
  // The mouse acts as a virtual joystick: the offset of the pointer from the
  // press point, over a quarter of the smaller window side, is the deflection.
  const Internals& impl = *this->Impl;
  const double dx = impl.StepDrag[0];
  const double dy = impl.StepDrag[1];
  switch (impl.Drag)
  {
    case MouseDrag::Turn:
      // Drag right turns right (negative yaw about +y), drag up pitches up.
      input[4] -= dx;
      input[3] += dy;
      break;
    case MouseDrag::Push:
      input[2] -= dy; // drag up pushes forward, along -z
      break;
    case MouseDrag::Pan:
      input[0] += dx;
      input[1] += dy;
      break;
    case MouseDrag::None:
      break;
  }
}

bool vtkInteractorStylePhysicalCamera::HasInput()
{
  const Internals& impl = *this->Impl;
  if (impl.Keys.PushesAfter(impl.StepStart))
  {
    return true;
  }
  for (double v : impl.Device)
  {
    if (v != 0.0)
    {
      return true;
    }
  }
  for (double v : impl.SourceInput)
  {
    if (v != 0.0)
    {
      return true;
    }
  }
  for (const Internals::Source& source : impl.Sources)
  {
    if (source.Object->IsActive())
    {
      return true;
    }
  }
  return (impl.Drag != MouseDrag::None && impl.DragEnd > impl.StepStart) ||
    physcam::Norm(impl.ExplicitForce) > 0.0 || physcam::Norm(impl.ExplicitTorque) > 0.0;
}

//------------------------------------------------------------------------------
bool vtkInteractorStylePhysicalCamera::Advance(double seconds)
{
  if (!std::isfinite(seconds) || seconds < 0.0 ||
    seconds > physcam::ParameterLimits::MaxAdvanceSeconds)
  {
    vtkErrorMacro(<< "Advance: refused, seconds = " << seconds
                  << " is not a finite duration in [0, 3600]");
    return false;
  }
  vtkRenderer* renderer = this->ResolveRenderer();
  if (!renderer)
  {
    vtkErrorMacro(<< "Advance: no renderer; call SetDefaultRenderer() or set an interactor "
                     "whose render window has a renderer");
    return false;
  }
  if (!this->SyncCamera(renderer))
  {
    return false;
  }
  Internals& impl = *this->Impl;
  this->ApplyParameters();
  this->ApplyCollision(renderer);
  this->ApplyInputs();
  impl.ContactBegan = false;
  impl.WasInContact = impl.Model.GetInContact();
  // Before each step: the keys' push over the step's own interval of the
  // style's clock, and the device's sample for it.
  const double h = impl.Model.GetParameters().TimeStep;
  std::function<void(long long)> beforeStep = [this, h](long long step)
  {
    Internals& in = *this->Impl;
    const double t0 = in.StepStart;
    in.StepStart = t0 + h;
    for (double& v : in.KeyInput)
    {
      v = 0.0;
    }
    for (int k = 0; k < NumberOfKeyBindings; ++k)
    {
      const double held = in.Keys.HeldWithin(k, t0, t0 + h);
      if (held > 0.0)
      {
        const double gain = in.Shift || in.KeyShifted[k] ? 3.0 : 1.0;
        in.KeyInput[KeyBindings[k].Axis] += gain * KeyBindings[k].Sign * held / h;
      }
    }
    // The drag's deflection averaged over this step; a drag released
    // before it is over.
    in.StepDrag[0] = in.StepDrag[1] = 0.0;
    if (in.Drag != MouseDrag::None)
    {
      const double begin = std::max(t0, in.DragStart);
      const double end = std::min(t0 + h, in.DragEnd);
      for (std::size_t i = 0; i < in.DragSamples.size(); ++i)
      {
        const double from = std::max(begin, in.DragSamples[i].Time);
        const double to = i + 1 < in.DragSamples.size()
          ? std::min(end, in.DragSamples[i + 1].Time)
          : end;
        if (to > from)
        {
          in.StepDrag[0] += (to - from) / h * in.DragSamples[i].Dx;
          in.StepDrag[1] += (to - from) / h * in.DragSamples[i].Dy;
        }
      }
      // Samples superseded before the next step are no longer needed.
      while (in.DragSamples.size() > 1 && in.DragSamples[1].Time <= t0 + h)
      {
        in.DragSamples.pop_front();
      }
      if (in.DragEnd <= t0)
      {
        in.Drag = MouseDrag::None;
        in.DragSamples.clear();
      }
    }
    // The wheel: forward along the camera's -z, backward along +z.
    in.KeyInput[2] += (in.Keys.HeldWithin(WheelBackwardKey, t0, t0 + h) -
                        in.Keys.HeldWithin(WheelForwardKey, t0, t0 + h)) / h;
    this->SampleSources(step, h, t0);
    this->ApplyInputs();
    // Contact as the last step left it.
    const bool contact = in.Model.GetInContact();
    in.ContactBegan = in.ContactBegan || (contact && !in.WasInContact);
    in.WasInContact = contact;
  };
  impl.Model.Advance(seconds, beforeStep);
  if (impl.Model.GetInContact() && !impl.WasInContact)
  {
    impl.ContactBegan = true;
  }
  impl.WasInContact = impl.Model.GetInContact();
  if (impl.ContactBegan)
  {
    const Vec3& n = impl.Model.GetContactNormal();
    double normal[3] = { n.x, n.y, n.z };
    this->InvokeEvent(ContactEvent, normal);
  }
  impl.StyleTime = impl.StepStart + impl.Model.GetPendingTime();
  impl.Keys.Forget(impl.StepStart);
  this->WriteCamera(renderer);
  return true;
}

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

bool vtkInteractorStylePhysicalCamera::KeyServerTime(bool press, const char* keysym, double& steady)
{
  void* display = this->XDisplay();
  physcam::xkeys::Watch(display); // from now on; the first event may come without its time
  return keysym && physcam::xkeys::Take(display, press, keysym, steady);
}

bool vtkInteractorStylePhysicalCamera::ButtonServerTime(
  bool press, unsigned int button, double& steady)
{
  void* display = this->XDisplay();
  physcam::xkeys::Watch(display);
  return physcam::xkeys::TakeButton(display, press, button, steady);
}

double vtkInteractorStylePhysicalCamera::InputTime(bool stamped, double steady, bool press)
{
  if (stamped && press)
  {
    this->StartClockAt(steady);
  }
  return stamped ? this->StyleTimeOf(steady) : this->EventTime();
}

void vtkInteractorStylePhysicalCamera::StartClockAt(double steady)
{
  // Only before the clock's first step: the camera was at rest until then,
  // so nothing else moves. (From a start further back than a catch-up, the
  // first step takes the catch-up and the rest of the wait is dropped after
  // it; the inputs already handled keep their times.)
  Internals& impl = *this->Impl;
  if (impl.Ticking && impl.ClockFresh && std::isfinite(steady) && steady < impl.RealBase)
  {
    impl.RealBase = steady;
  }
}

double vtkInteractorStylePhysicalCamera::StyleTimeOf(double steady)
{
  // On the style's clock, never after the event was handled (a release
  // handled after a slow frame keeps its own, earlier time).
  Internals& impl = *this->Impl;
  const double handled = this->EventTime();
  if (!impl.Ticking)
  {
    return handled;
  }
  return std::min(handled, impl.StyleTimeAt(steady));
}

void vtkInteractorStylePhysicalCamera::SkipClock(double from, double length)
{
  // The clock skips [from, from + length): the steady clock's instants from
  // then on are length earlier on the style's, and what the keys, the wheel
  // and a drag did within the span is dropped as the sources' reports of it
  // are (the steps after it take the reports of the instants they map to).
  Internals& impl = *this->Impl;
  impl.RealBaseTime -= length;
  impl.Keys.Drop(from, length);
  const auto skip = [from, length](double t)
  { return physcam::KeyTimeline::Skipped(t, from, length); };
  impl.DragStart = skip(impl.DragStart);
  impl.DragEnd = skip(impl.DragEnd);
  for (auto& sample : impl.DragSamples)
  {
    sample.Time = skip(sample.Time);
  }
}

double vtkInteractorStylePhysicalCamera::EventTime()
{
  // Ticking in real time: the steady clock mapped to the style's; otherwise
  // (scripted Advance) events happen at the time the simulation has reached.
  Internals& impl = *this->Impl;
  if (!impl.Ticking)
  {
    return impl.StyleTime;
  }
  return impl.StyleTimeAt(SteadyNow());
}

//------------------------------------------------------------------------------
void vtkInteractorStylePhysicalCamera::SetDrivingForce(double fx, double fy, double fz)
{
  const double limit = physcam::ParameterLimits::MaxInput;
  if (!(std::fabs(fx) <= limit && std::fabs(fy) <= limit && std::fabs(fz) <= limit))
  {
    vtkErrorMacro(<< "SetDrivingForce: refused, (" << fx << ", " << fy << ", " << fz
                  << ") is not finite or has a component beyond " << limit
                  << "; the previous force is kept");
    return;
  }
  this->Impl->ExplicitForce = { fx, fy, fz };
  this->StartTicking();
}

void vtkInteractorStylePhysicalCamera::SetDrivingTorque(double tx, double ty, double tz)
{
  const double limit = physcam::ParameterLimits::MaxInput;
  if (!(std::fabs(tx) <= limit && std::fabs(ty) <= limit && std::fabs(tz) <= limit))
  {
    vtkErrorMacro(<< "SetDrivingTorque: refused, (" << tx << ", " << ty << ", " << tz
                  << ") is not finite or has a component beyond " << limit
                  << "; the previous torque is kept");
    return;
  }
  this->Impl->ExplicitTorque = { tx, ty, tz };
  this->StartTicking();
}

void vtkInteractorStylePhysicalCamera::GetDrivingForce(double force[3])
{
  force[0] = this->Impl->ExplicitForce.x;
  force[1] = this->Impl->ExplicitForce.y;
  force[2] = this->Impl->ExplicitForce.z;
}

void vtkInteractorStylePhysicalCamera::GetDrivingTorque(double torque[3])
{
  torque[0] = this->Impl->ExplicitTorque.x;
  torque[1] = this->Impl->ExplicitTorque.y;
  torque[2] = this->Impl->ExplicitTorque.z;
}

void vtkInteractorStylePhysicalCamera::SetDeviceInput(const double axes[6])
{
  for (int i = 0; i < 6; ++i)
  {
    if (!std::isfinite(axes[i]))
    {
      vtkErrorMacro(<< "SetDeviceInput: refused, axis " << i << " = " << axes[i]
                    << " is not finite; the previous input is kept");
      return;
    }
  }
  for (int i = 0; i < 6; ++i)
  {
    this->Impl->Device[i] = Clamp1(axes[i]);
  }
  this->StartTicking();
}

void vtkInteractorStylePhysicalCamera::GetDeviceInput(double axes[6])
{
  std::copy(this->Impl->Device, this->Impl->Device + 6, axes);
}

void vtkInteractorStylePhysicalCamera::SetBrake(bool on)
{
  this->Impl->BrakeOn = on;
  this->StartTicking();
}

bool vtkInteractorStylePhysicalCamera::GetBrake()
{
  return this->Impl->BrakeOn || this->Impl->BrakeKey || this->Impl->ButtonBrake;
}

//------------------------------------------------------------------------------
void vtkInteractorStylePhysicalCamera::GetLinearVelocity(double v[3])
{
  const Vec3 x = this->Impl->Model.GetLinearVelocity();
  v[0] = x.x;
  v[1] = x.y;
  v[2] = x.z;
}

void vtkInteractorStylePhysicalCamera::GetAngularVelocity(double w[3])
{
  const Vec3 x = this->Impl->Model.GetAngularVelocity();
  w[0] = x.x;
  w[1] = x.y;
  w[2] = x.z;
}

double vtkInteractorStylePhysicalCamera::GetKineticEnergy()
{
  return this->Impl->Model.GetKineticEnergy();
}

double vtkInteractorStylePhysicalCamera::GetPotentialEnergy()
{
  return this->Impl->Model.GetPotentialEnergy();
}

bool vtkInteractorStylePhysicalCamera::GetTranslationStatic(int axis)
{
  return this->Impl->Model.IsTranslationStatic(axis);
}

bool vtkInteractorStylePhysicalCamera::GetRotationStatic(int axis)
{
  return this->Impl->Model.IsRotationStatic(axis);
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
  return this->Impl->Model.GetStepCount();
}

double vtkInteractorStylePhysicalCamera::GetFocalDistance()
{
  return this->Impl->FocalDistance;
}

void vtkInteractorStylePhysicalCamera::ResetState()
{
  this->Impl->Model.ResetMotion();
  // Forget the written time, so that the next step re-reads the camera's pose.
  this->Impl->CameraWritten = 0;
}

bool vtkInteractorStylePhysicalCamera::IsAtRest()
{
  if (this->HasInput())
  {
    return false;
  }
  const physcam::Model& m = this->Impl->Model;
  const double length = this->Impl->Parameters->GetCharacteristicLength();
  if (physcam::Norm(m.GetLinearVelocity()) >= 1e-4 * length ||
    physcam::Norm(m.GetAngularVelocity()) >= 1e-4 || m.IsSettling())
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (std::fabs(m.GetSpringStretch(i)) >= 1e-6 * length || std::fabs(m.GetSpringAngle(i)) >= 1e-6)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Real time.
void vtkInteractorStylePhysicalCamera::StartTicking()
{
  Internals& impl = *this->Impl;
  if (!this->Interactor || impl.Ticking || !this->Interactor->GetInitialized())
  {
    return;
  }
  if (!this->ArmTimer())
  {
    return;
  }
  impl.Ticking = true;
  impl.ClockFresh = true;
  impl.RealBase = SteadyNow();
  impl.RealBaseTime = impl.StyleTime;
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
  const int id =
    this->Interactor->CreateOneShotTimer(milliseconds > 0 ? milliseconds : this->TickInterval);
  if (id == 0)
  {
    vtkErrorMacro(<< "the interactor could not create the motion timer");
    this->Impl->TimerId = -1;
    return false;
  }
  this->Impl->TimerId = id;
  return true;
}

void vtkInteractorStylePhysicalCamera::StopTicking()
{
  Internals& impl = *this->Impl;
  if (!this->Interactor || !impl.Ticking)
  {
    return;
  }
  impl.Ticking = false;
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
  if (!this->Interactor || !impl.Ticking)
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
  const double now = SteadyNow();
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
    impl.InputWaitSince = std::numeric_limits<double>::quiet_NaN();
  }
  // Up to now less the autorepeat gap: a release younger than that may yet
  // be taken back by a press of the same key queued behind it.
  const double target = physcam::KeyTimeline::SettledUntil(impl.StyleTimeAt(now));
  double elapsed = std::max(0.0, target - impl.StyleTime);
  // A stall: the steps catch up its first MaxTickSeconds, with the input of
  // those seconds (the keys', the mouse's and the sources', each at its own
  // time), and the rest of it is then dropped from the clock, its input with it.
  const double skipped = elapsed > MaxTickSeconds ? elapsed - MaxTickSeconds : 0.0;
  elapsed -= skipped;
  impl.ClockFresh = false;
  const bool advanced = this->Advance(elapsed);
  if (skipped > 0.0)
  {
    this->SkipClock(impl.StyleTime, skipped);
  }
  if (!advanced)
  {
    this->StopTicking();
    return;
  }
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  this->Interactor->Render();
  if (this->IsAtRest())
  {
    // At rest the body is still: what is left of its speeds (below the rest
    // thresholds) is dropped, so that the next push does not resume a drift
    // of the last motion.
    impl.Model.ResetMotion();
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
  Internals& impl = *this->Impl;
  const char* sym = this->Interactor->GetKeySym();
  const std::string key = KeyName(sym);
  impl.Shift = this->Interactor->GetShiftKey() != 0;
  const int k = BindingOf(key);
  if (k >= 0)
  {
    // Ticking first, so that the press is stamped on the running clock.
    // A press handled before the clock's first step (it set the camera
    // going, or came in the same batch of events as what did) starts the
    // clock at its own time (the X server's), however late it is handled:
    // the camera was at rest until then, so nothing else moves.
    double seen = 0.0;
    const bool stamped = this->KeyServerTime(true, sym, seen);
    this->StartTicking();
    impl.KeyShifted[k] = impl.Shift;
    impl.Keys.Press(k, this->InputTime(stamped, seen, true));
    return;
  }
  switch (CommandOf(key))
  {
    case KeyCommand::Brake:
      impl.BrakeKey = true;
      this->StartTicking();
      break;
    case KeyCommand::Preset:
    {
      // Keys 1..9 select presets 0..8, key 0 the tenth.
      const int index = key[0] == '0' ? 9 : key[0] - '1';
      if (const char* name = vtkPhysicalCameraParameters::GetPresetName(index))
      {
        impl.Parameters->ApplyPreset(name);
        this->StartTicking();
        this->Interactor->Render();
      }
      break;
    }
    case KeyCommand::Help:
      this->SetHelpVisible(!this->GetHelpVisible());
      this->Interactor->Render();
      break;
    case KeyCommand::Home:
      this->ResetView();
      break;
    case KeyCommand::Quit:
      this->Interactor->ExitCallback();
      break;
    case KeyCommand::None:
      if (key == "Shift_L" || key == "Shift_R")
      {
        impl.Shift = true;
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
  Internals& impl = *this->Impl;
  const char* sym = this->Interactor->GetKeySym();
  const std::string key = KeyName(sym);
  const int k = BindingOf(key);
  if (k >= 0)
  {
    double seen = 0.0;
    const bool stamped = this->KeyServerTime(false, sym, seen);
    impl.Keys.Release(k, this->InputTime(stamped, seen, false));
  }
  if (CommandOf(key) == KeyCommand::Brake)
  {
    impl.BrakeKey = false;
  }
  if (key == "Shift_L" || key == "Shift_R")
  {
    impl.Shift = false;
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
  for (Internals::Source& source : this->Impl->Sources)
  {
    source.Object->SetInteractor(this->Interactor);
  }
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
  if (impl.Drag == MouseDrag::None || !std::isinf(impl.DragEnd))
  {
    return;
  }
  // The new deflection, from the motion's own time (never before what the
  // simulation has passed, nor before the last sample).
  double t = this->InputTime(stamped, seen, false);
  t = std::max(t, impl.StepStart);
  if (!impl.DragSamples.empty())
  {
    t = std::max(t, impl.DragSamples.back().Time);
  }
  double d[2] = { 0.0, 0.0 };
  if (this->Interactor->GetRenderWindow())
  {
    const int* size = this->Interactor->GetRenderWindow()->GetSize();
    const double scale = DragFullScale * std::max(1, std::min(size[0], size[1]));
    d[0] = DeadZone((impl.MousePosition[0] - impl.PressPosition[0]) / scale);
    d[1] = DeadZone((impl.MousePosition[1] - impl.PressPosition[1]) / scale);
  }
  if (!impl.DragSamples.empty() && impl.DragSamples.back().Time == t)
  {
    impl.DragSamples.back().Dx = d[0];
    impl.DragSamples.back().Dy = d[1];
    return;
  }
  impl.DragSamples.push_back({ t, d[0], d[1] });
  while (impl.DragSamples.size() > MaxDragSamples)
  {
    impl.DragSamples.pop_front(); // bounded: a flood of motion keeps the newest
  }
}

void vtkInteractorStylePhysicalCamera::BeginDrag(int kind, unsigned int button)
{
  if (!this->Interactor)
  {
    return;
  }
  Internals& impl = *this->Impl;
  double seen = 0.0;
  const bool stamped = this->ButtonServerTime(true, button, seen);
  this->StartTicking();
  impl.DragStart = this->InputTime(stamped, seen, true);
  impl.DragEnd = std::numeric_limits<double>::infinity();
  impl.DragButton = button;
  impl.DragSamples.clear();
  impl.DragSamples.push_back({ impl.DragStart, 0.0, 0.0 });
  this->Interactor->GetEventPosition(impl.PressPosition);
  impl.MousePosition[0] = impl.PressPosition[0];
  impl.MousePosition[1] = impl.PressPosition[1];
  this->FindPokedRenderer(impl.PressPosition[0], impl.PressPosition[1]);
  impl.Drag = static_cast<MouseDrag>(kind);
}

void vtkInteractorStylePhysicalCamera::EndDrag(int kind, unsigned int button)
{
  Internals& impl = *this->Impl;
  double seen = 0.0;
  const bool stamped = this->ButtonServerTime(false, button, seen);
  if (impl.Drag != static_cast<MouseDrag>(kind) || !std::isinf(impl.DragEnd))
  {
    return; // not this drag, or over already
  }
  // Released at its own time: a release queued behind a slow frame ends the
  // push when the user let go, not when the frame was done.
  impl.DragEnd = std::max(impl.DragStart, this->InputTime(stamped, seen, false));
}

void vtkInteractorStylePhysicalCamera::OnLeftButtonDown()
{
  this->BeginDrag(static_cast<int>(MouseDrag::Turn), 1);
}

void vtkInteractorStylePhysicalCamera::OnLeftButtonUp()
{
  this->EndDrag(static_cast<int>(MouseDrag::Turn), 1);
}

void vtkInteractorStylePhysicalCamera::OnMiddleButtonDown()
{
  this->BeginDrag(static_cast<int>(MouseDrag::Pan), 2);
}

void vtkInteractorStylePhysicalCamera::OnMiddleButtonUp()
{
  this->EndDrag(static_cast<int>(MouseDrag::Pan), 2);
}

void vtkInteractorStylePhysicalCamera::OnRightButtonDown()
{
  this->BeginDrag(static_cast<int>(MouseDrag::Push), 3);
}

void vtkInteractorStylePhysicalCamera::OnRightButtonUp()
{
  this->EndDrag(static_cast<int>(MouseDrag::Push), 3);
}

void vtkInteractorStylePhysicalCamera::OnMouseWheelForward()
{
  // On the running clock, as a key press: the push lasts WheelPulseSeconds
  // of the style's time from the click, whatever the frame rate.
  double seen = 0.0;
  const bool stamped = this->ButtonServerTime(true, 4, seen);
  this->StartTicking();
  this->Impl->Keys.Pulse(
    WheelForwardKey, this->InputTime(stamped, seen, true), WheelPulseSeconds, WheelQueueSeconds);
}

void vtkInteractorStylePhysicalCamera::OnMouseWheelBackward()
{
  double seen = 0.0;
  const bool stamped = this->ButtonServerTime(true, 5, seen);
  this->StartTicking();
  this->Impl->Keys.Pulse(
    WheelBackwardKey, this->InputTime(stamped, seen, true), WheelPulseSeconds, WheelQueueSeconds);
}

//------------------------------------------------------------------------------
void vtkInteractorStylePhysicalCamera::OnTDxMotion(vtkTDxMotionEventInfo* motion)
{
  if (!motion || !this->Impl->TDxInput)
  {
    return;
  }
  for (const Internals::Source& source : this->Impl->Sources)
  {
    if (source.Object->GetEmitsTDxEvents())
    {
      return; // that source's own input, sampled at the steps already
    }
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
  Internals& impl = *this->Impl;
  if (!impl.HasHome || !impl.Camera)
  {
    return;
  }
  impl.Camera->SetPosition(impl.HomePosition);
  impl.Camera->SetFocalPoint(impl.HomeFocalPoint);
  impl.Camera->SetViewUp(impl.HomeViewUp);
  this->ResetState();
  vtkRenderer* renderer = this->ResolveRenderer();
  if (renderer && this->AutoAdjustCameraClippingRange)
  {
    renderer->ResetCameraClippingRange();
  }
  if (this->Interactor)
  {
    this->Interactor->Render();
  }
}

void vtkInteractorStylePhysicalCamera::FitScene()
{
  vtkRenderer* renderer = this->ResolveRenderer();
  if (!renderer)
  {
    return;
  }
  renderer->ResetCamera();
  this->ResetState();
  if (this->Interactor)
  {
    this->Interactor->Render();
  }
}

//------------------------------------------------------------------------------
// Input sources.
void vtkInteractorStylePhysicalCamera::AddInputSource(vtkPhysicalCameraInputSource* source)
{
  Internals& impl = *this->Impl;
  if (!source)
  {
    vtkErrorMacro(<< "AddInputSource: refused, the source is null");
    return;
  }
  for (const Internals::Source& s : impl.Sources)
  {
    if (s.Object == source)
    {
      return;
    }
  }
  Internals::Source added;
  added.Object = source;
  added.Observer =
    source->AddObserver(vtkPhysicalCameraInputSource::InputEvent, impl.SourceObserver);
  impl.Sources.push_back(added);
  source->AddSampler();
  if (this->Interactor)
  {
    source->SetInteractor(this->Interactor); // else the one the application gave it stays
  }
  this->StartTicking();
  this->Modified();
}

void vtkInteractorStylePhysicalCamera::RemoveInputSource(vtkPhysicalCameraInputSource* source)
{
  Internals& impl = *this->Impl;
  for (auto it = impl.Sources.begin(); it != impl.Sources.end(); ++it)
  {
    if (it->Object == source)
    {
      // Keep it alive until it has been told; its buttons let go.
      vtkSmartPointer<vtkPhysicalCameraInputSource> gone = it->Object;
      const unsigned int buttons = it->Buttons;
      gone->RemoveObserver(it->Observer);
      impl.Sources.erase(it);
      for (int k = 0; k < 32; ++k)
      {
        if (buttons & (1u << k))
        {
          this->ApplyButtonAction(impl.ButtonActions[k], false);
        }
      }
      gone->RemoveSampler();
      if (this->Interactor)
      {
        gone->SetInteractor(nullptr);
      }
      std::fill(impl.SourceInput, impl.SourceInput + 6, 0.0);
      this->StartTicking(); // the camera coasts as its friction says
      this->Modified();
      return;
    }
  }
}

void vtkInteractorStylePhysicalCamera::RemoveAllInputSources()
{
  while (!this->Impl->Sources.empty())
  {
    this->RemoveInputSource(this->Impl->Sources.back().Object);
  }
}

int vtkInteractorStylePhysicalCamera::GetNumberOfInputSources()
{
  return static_cast<int>(this->Impl->Sources.size());
}

vtkPhysicalCameraInputSource* vtkInteractorStylePhysicalCamera::GetInputSource(int index)
{
  const auto& sources = this->Impl->Sources;
  return index >= 0 && index < static_cast<int>(sources.size()) ? sources[index].Object.Get()
                                                                : nullptr;
}

void vtkInteractorStylePhysicalCamera::SetRealTimeOrigin(long long step, double steadySeconds)
{
  if (std::isinf(steadySeconds))
  {
    vtkErrorMacro(<< "SetRealTimeOrigin: refused, " << steadySeconds
                  << " is not a time on the steady clock; the origin is kept");
    return;
  }
  this->Impl->OriginStep = step;
  this->Impl->OriginSeconds = steadySeconds;
}

void vtkInteractorStylePhysicalCamera::SampleSources(
  long long step, double stepLength, double stepStart)
{
  Internals& impl = *this->Impl;
  std::fill(impl.SourceInput, impl.SourceInput + 6, 0.0);
  // The step's start on the steady clock, when the style steps real time
  // (its own clock, or the application's origin).
  double stepTime = std::numeric_limits<double>::quiet_NaN();
  if (impl.Ticking)
  {
    stepTime = impl.SteadyTimeAt(stepStart);
  }
  else if (std::isfinite(impl.OriginSeconds))
  {
    stepTime = impl.OriginSeconds + static_cast<double>(step - impl.OriginStep) * stepLength;
  }
  // By index: a button action may add or remove sources.
  for (std::size_t n = 0; n < impl.Sources.size(); ++n)
  {
    double axes[6] = { 0, 0, 0, 0, 0, 0 };
    unsigned int buttons = 0;
    vtkSmartPointer<vtkPhysicalCameraInputSource> source = impl.Sources[n].Object;
    source->SetStepTime(stepTime);
    source->Sample(step, stepLength, axes, buttons);
    for (int i = 0; i < 6; ++i)
    {
      // A source's values are its own business: anything but [-1, 1] is clamped, NaN is 0.
      impl.SourceInput[i] += std::isfinite(axes[i]) ? Clamp1(axes[i]) : 0.0;
    }
    const unsigned int before = impl.Sources[n].Buttons;
    impl.Sources[n].Buttons = buttons;
    for (int k = 0; k < 32 && before != buttons; ++k)
    {
      const unsigned int bit = 1u << k;
      if ((before & bit) != (buttons & bit))
      {
        int change[2] = { k, (buttons & bit) != 0 ? 1 : 0 };
        this->InvokeEvent(SourceButtonEvent, change);
        this->ApplyButtonAction(impl.ButtonActions[k], change[1] != 0);
      }
    }
    if (n >= impl.Sources.size() || impl.Sources[n].Object != source)
    {
      break; // the sources changed under the action: sampled again at the next step
    }
  }
}

void vtkInteractorStylePhysicalCamera::ApplyButtonAction(int action, bool pressed)
{
  Internals& impl = *this->Impl;
  vtkPhysicalCameraParameters* p = impl.Parameters;
  const int presets = vtkPhysicalCameraParameters::GetNumberOfPresets();
  int current = 0;
  for (int i = 0; i < presets; ++i)
  {
    if (std::string(p->GetMetaphorName()) == vtkPhysicalCameraParameters::GetPresetName(i))
    {
      current = i;
    }
  }
  switch (action)
  {
    case ACTION_BRAKE:
      impl.ButtonBrake = pressed;
      break;
    case ACTION_NEXT_PRESET:
      if (pressed)
      {
        p->ApplyPreset(vtkPhysicalCameraParameters::GetPresetName((current + 1) % presets));
      }
      break;
    case ACTION_PREVIOUS_PRESET:
      if (pressed)
      {
        p->ApplyPreset(
          vtkPhysicalCameraParameters::GetPresetName((current + presets - 1) % presets));
      }
      break;
    case ACTION_RESET_VIEW:
      if (pressed)
      {
        this->ResetView();
      }
      break;
    case ACTION_FIT_SCENE:
      if (pressed)
      {
        this->FitScene();
      }
      break;
    default:
      break;
  }
}

void vtkInteractorStylePhysicalCamera::SetButtonAction(int button, int action)
{
  if (button < 0 || button > 31 || action < ACTION_NONE || action > ACTION_FIT_SCENE)
  {
    vtkErrorMacro(<< "SetButtonAction: refused, button " << button << " action " << action
                  << " (buttons 0-31, actions " << ACTION_NONE << "-" << ACTION_FIT_SCENE << ")");
    return;
  }
  this->Impl->ButtonActions[button] = action;
  this->Modified();
}

int vtkInteractorStylePhysicalCamera::GetButtonAction(int button)
{
  return button >= 0 && button < 32 ? this->Impl->ButtonActions[button] : ACTION_NONE;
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
// Parameter fields: held by the parameters, refused here with the style's error.
bool vtkInteractorStylePhysicalCamera::SetCollisionField(vtkImageData* image, const char* arrayName)
{
  const std::string error = this->Impl->Collision.SetField(image, arrayName);
  if (!error.empty())
  {
    vtkErrorMacro(<< "SetCollisionField: refused, " << error << "; the previous field is kept");
    return false;
  }
  this->Modified();
  return true;
}

vtkImageData* vtkInteractorStylePhysicalCamera::GetCollisionField()
{
  return this->Impl->Collision.GetImage();
}

void vtkInteractorStylePhysicalCamera::SetCollideWithScene(bool on)
{
  if (on != this->Impl->Collision.GetFromScene())
  {
    this->Impl->Collision.SetFromScene(on);
    this->Modified();
  }
}

bool vtkInteractorStylePhysicalCamera::GetCollideWithScene()
{
  return this->Impl->Collision.GetFromScene();
}

bool vtkInteractorStylePhysicalCamera::GetInContact()
{
  return this->Impl->Model.GetInContact();
}

void vtkInteractorStylePhysicalCamera::GetContactNormal(double normal[3])
{
  const Vec3& n = this->Impl->Model.GetContactNormal();
  normal[0] = n.x;
  normal[1] = n.y;
  normal[2] = n.z;
}

bool vtkInteractorStylePhysicalCamera::GetOnFloor()
{
  return this->Impl->Model.GetOnFloor();
}

double vtkInteractorStylePhysicalCamera::GetFloorDistance()
{
  return this->Impl->Model.GetFloorDistance();
}

bool vtkInteractorStylePhysicalCamera::SetParameterField(
  int parameter, vtkImageData* image, const char* arrayName)
{
  const std::string error =
    this->Impl->Parameters->TrySetParameterField(parameter, image, arrayName);
  if (!error.empty())
  {
    vtkErrorMacro(<< "SetParameterField: " << error);
    return false;
  }
  return true;
}

bool vtkInteractorStylePhysicalCamera::SetViscosityField(vtkImageData* image, const char* arrayName)
{
  const std::string error = this->Impl->Parameters->TrySetParameterField(
    vtkPhysicalCameraParameters::VISCOUS_FRICTION, image, arrayName);
  if (!error.empty())
  {
    vtkErrorMacro(<< "SetViscosityField: " << error);
    return false;
  }
  return true;
}

vtkImageData* vtkInteractorStylePhysicalCamera::GetViscosityField()
{
  return this->Impl->Parameters->GetParameterField(vtkPhysicalCameraParameters::VISCOUS_FRICTION);
}

void vtkInteractorStylePhysicalCamera::SetViscosityFieldMode(int mode)
{
  this->Impl->Parameters->SetParameterFieldMode(
    vtkPhysicalCameraParameters::VISCOUS_FRICTION, mode);
}

int vtkInteractorStylePhysicalCamera::GetViscosityFieldMode()
{
  return this->Impl->Parameters->GetParameterFieldMode(
    vtkPhysicalCameraParameters::VISCOUS_FRICTION);
}

void vtkInteractorStylePhysicalCamera::SetViscosityFieldOutsidePolicy(int policy, double value)
{
  this->Impl->Parameters->SetParameterFieldOutsidePolicy(
    vtkPhysicalCameraParameters::VISCOUS_FRICTION, policy, value);
}

double vtkInteractorStylePhysicalCamera::GetViscosityFieldValue()
{
  return this->Impl->Model.GetViscosityFieldValue();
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
    impl.Help->SetInput(HelpText);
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
  const Internals& impl = *this->Impl;
  os << indent << "AutoCharacteristicLength: " << this->AutoCharacteristicLength << "\n";
  os << indent << "TickInterval: " << this->TickInterval << " ms\n";
  os << indent << "FocalDistance: " << impl.FocalDistance << "\n";
  os << indent << "DrivingForce: (" << impl.ExplicitForce.x << ", " << impl.ExplicitForce.y << ", "
     << impl.ExplicitForce.z << ")\n";
  os << indent << "DrivingTorque: (" << impl.ExplicitTorque.x << ", " << impl.ExplicitTorque.y
     << ", " << impl.ExplicitTorque.z << ")\n";
  os << indent << "Brake: " << (impl.BrakeOn || impl.BrakeKey) << "\n";
  os << indent << "StepCount: " << impl.Model.GetStepCount() << "\n";
  os << indent << "Parameters:\n";
  impl.Parameters->PrintSelf(os, indent.GetNextIndent());
}

