// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkInteractorStylePhysicalCamera
 * @brief   a physically-based camera: a rigid body driven by forces and torques
 *
 * The window's face of vtkPhysicalCameraController. The controller holds the
 * motion (the parameters and the body, the inputs, the clock and the target
 * it writes: the camera, a light, a prop, or an orbit about a pivot); the
 * style turns the interactor's key, mouse, wheel, 3Dconnexion and timer
 * events into the controller's inputs, each at the time the X server
 * stamped it, and renders. GetController() returns the controller; every
 * other public method here is the controller's, kept on the style for the
 * applications that call it.
 *
 * The active camera of the style's renderer (the default renderer when set,
 * else the poked one) becomes a rigid body with mass, inertia, viscous and
 * static friction, a damped mount spring and locks (see
 * vtkPhysicalCameraParameters). Forces and torques come from the keyboard,
 * the mouse, a 6-DOF device (3Dconnexion events or SetDeviceInput) and
 * SetDrivingForce/SetDrivingTorque. The model runs on a fixed internal time
 * step, so the camera's motion is the same at any frame rate.
 *
 * Real time: while anything moves or pushes, a repeating timer runs; each tick
 * consumes the real elapsed time in whole steps (at most 5 s a tick, so a
 * stalled application does not leap) and renders. While moving, the render
 * window asks for the interactor's desired update rate (StartInteractionEvent,
 * InteractionEvent per tick, EndInteractionEvent at rest, when the still rate
 * comes back and a full-quality frame is rendered). An interactor that makes
 * no timers (an off-screen plotter's) is no error: its host calls Advance.
 *
 * Keys (held keys push, released keys let go), the one table of
 * PhysCamKeyBindings.h:
 * - W / S: forward / backward;  A / D: left / right;  R / F: up / down
 * - Left / Right arrows: yaw;  Up / Down arrows: pitch;  Q / E: roll
 * - Shift (held): three times the push
 * - Space (held): brake (viscous friction times the brake multiplier)
 * - 1 ... 9, 0: presets velocity, acceleration, position, walk,
 *   flying-vehicle, tripod, dolly, rail, explore, inspect
 * - T: the next target of the controller's cycle (the camera, the lights
 *   and props added to it, the orbit)
 * - H or F1: help overlay;  Home: back to the view at attach time, at rest
 * - Escape: exit the interactor's event loop
 * Mouse: left drag turns (yaw and pitch, in proportion to the drag from the
 * press point), right drag pushes forward and back, middle drag pans (left,
 * right, up, down), the wheel gives a short forward or backward push.
 *
 * The camera: position X, view up q·(0,1,0), focal point X + D·q·(0,0,-1) with
 * D the focal distance at attach time; the clipping range is reset after each
 * step when AutoAdjustCameraClippingRange is on. If the application moves the
 * camera itself, the model takes the new pose at the next step.
 *
 * The default 3Dconnexion handler of vtkInteractorStyle is replaced: 3Dconnexion
 * motion events become driving forces and torques of this style, so nothing
 * moves the camera twice; and while the controller samples a device that
 * also reports itself as such events, the events are ignored.
 */
#ifndef vtkInteractorStylePhysicalCamera_h
#define vtkInteractorStylePhysicalCamera_h

#include "vtkCommand.h"                 // For UserEvent
#include "vtkInteractorStyle.h"
#include "vtkPhysCamInteractorModule.h" // For export macro

#include <functional> // For std::function
#include <memory>     // For std::unique_ptr

class vtkImageData;
class vtkRenderer;
class vtkPhysicalCameraController;
class vtkPhysicalCameraInputSource;
class vtkPhysicalCameraParameters;
class vtkTDxMotionEventInfo;

class VTKPHYSCAMINTERACTOR_EXPORT vtkInteractorStylePhysicalCamera : public vtkInteractorStyle
{
public:
  static vtkInteractorStylePhysicalCamera* New();
  vtkTypeMacro(vtkInteractorStylePhysicalCamera, vtkInteractorStyle);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The controller the style drives: the motion apart from the window. Never
   * null. A host may drive it directly as well (its targets, its cycle).
   */
  vtkPhysicalCameraController* GetController();

  /**
   * The renderer whose camera is driven, handed to the controller at once
   * (vtkInteractorObserver's, otherwise).
   */
  void SetDefaultRenderer(vtkRenderer* renderer) override;

  /**
   * The live parameters: changes apply at the next step. Never null.
   */
  vtkPhysicalCameraParameters* GetParameters();

  /**
   * Replaces the parameter object (shared, not copied); null is refused.
   */
  void SetParameters(vtkPhysicalCameraParameters* parameters);

  /**
   * Simulates `seconds` of time (finite, in [0, 3600]) in whole fixed steps,
   * keeping the remainder for the next call, and writes the camera. Works with
   * only SetDefaultRenderer() (no window, no interactor); does not render.
   * k calls with t give the same state as one call with k·t, bit for bit.
   * Returns false (and changes nothing) for an invalid duration or when no
   * renderer is set.
   */
  bool Advance(double seconds);

  ///@{
  /**
   * Driving force (N) and torque (N·m) in the camera frame, held until changed.
   * They add to the keyboard, mouse and device input. Non-finite values are
   * refused with an error.
   */
  void SetDrivingForce(double fx, double fy, double fz);
  void SetDrivingTorque(double tx, double ty, double tz);
  void GetDrivingForce(double force[3]);
  void GetDrivingTorque(double torque[3]);
  ///@}

  /**
   * Normalized 6-DOF device input: translation x, y, z then rotation x, y, z
   * in the camera frame, each in [-1, 1] (clamped), scaled by the maximum
   * force and torque of the parameters. Held until changed. A non-finite value
   * is refused with an error.
   */
  void SetDeviceInput(const double axes[6]);
  void GetDeviceInput(double axes[6]);

  ///@{
  /**
   * The brake, as the held Space key: while on, viscous friction is multiplied
   * by the parameters' brake multiplier. GetBrake is also on while the Space
   * key or an input source's brake button (SetButtonAction) is held.
   */
  void SetBrake(bool on);
  bool GetBrake();
  ///@}

  ///@{
  /**
   * State of the body. Linear velocity in the world frame (scene units/s),
   * angular velocity in the camera frame (rad/s), kinetic energy and the
   * potential energy of the static springs (J).
   */
  void GetLinearVelocity(double v[3]);
  void GetAngularVelocity(double w[3]);
  double GetKineticEnergy();
  double GetPotentialEnergy();
  ///@}

  ///@{
  /**
   * Whether a camera axis (0 = x, 1 = y, 2 = z) is in the static regime.
   */
  bool GetTranslationStatic(int axis);
  bool GetRotationStatic(int axis);
  ///@}

  /**
   * Stops all motion (velocities, springs, pending time) and re-reads the pose
   * of the camera. Inputs stay as set.
   */
  void ResetState();

  /**
   * Back to the view the camera had when first attached, at rest (the Home
   * key); and the whole scene in view (ResetCamera), at rest.
   */
  void ResetView();
  void FitScene();

  ///@{
  /**
   * Input sources (vtkPhysicalCameraInputSource: a vtkSpaceballDevice, a
   * program's own controller), sampled before every fixed step and added to
   * the keys, the mouse and SetDeviceInput: input reaches the camera at the
   * next step after it arrives, and a recorded session replays to the same
   * trajectory, bit for bit. One call sets a device up:
   * style->AddInputSource(device). The style hands its interactor to its
   * sources (a device polls with its timers). A source added twice counts once.
   */
  void AddInputSource(vtkPhysicalCameraInputSource* source);
  void RemoveInputSource(vtkPhysicalCameraInputSource* source);
  void RemoveAllInputSources();
  int GetNumberOfInputSources();
  vtkPhysicalCameraInputSource* GetInputSource(int index);
  ///@}

  /// What a source's button does (SetButtonAction).
  enum
  {
    ACTION_NONE = 0,
    ACTION_NEXT_PRESET,     ///< the next preset of vtkPhysicalCameraParameters, on press
    ACTION_PREVIOUS_PRESET, ///< the previous one, on press
    ACTION_BRAKE,           ///< the brake, while held
    ACTION_RESET_VIEW,      ///< back to the first view, on press
    ACTION_FIT_SCENE,       ///< the whole scene in view, on press
    ACTION_NEXT_TARGET      ///< the controller's next target (the T key), on press
  };

  ///@{
  /**
   * The action of button (0-31) of any input source, next to the style's
   * key bindings. Defaults: button 0 brakes, button 1 selects the next
   * preset, the others do nothing. A button or action out of range is
   * refused with an error.
   */
  void SetButtonAction(int button, int action);
  int GetButtonAction(int button);
  ///@}

  ///@{
  /**
   * Whether 3Dconnexion motion events (TDxMotionEvent) of the interactor
   * drive the camera (on by default). While an input source that also
   * reports itself as such events (a vtkSpaceballDevice) is sampled, they
   * are ignored, so that its input does not count twice.
   */
  void SetTDxInput(bool on);
  bool GetTDxInput();
  ///@}

  ///@{
  /**
   * Whether the style takes its own keys first (on by default). Applications
   * and viewers often bind keys of their own on the interactor (vedo: w
   * wireframe, space quits, a changes the style); with this on, the key
   * events of this style's keys (the table above, Shift excepted) reach the
   * style before any other observer of the interactor's key events and go
   * no further, and every other key passes on as before. Off: the style
   * observes keys at its Priority, as any vtkInteractorStyle, and observers
   * added later also see its keys.
   */
  void SetConsumeKeys(bool on);
  bool GetConsumeKeys();
  ///@}

  /**
   * Whether the camera is at rest: no input and speeds below 1e-4 of the
   * characteristic length per second and 1e-4 rad/s, springs relaxed.
   */
  bool IsAtRest();

  ///@{
  /**
   * The viscosity field (Documentation/PHYSICS.md, "Parameter fields"): the named point-data
   * array of a three-dimensional vtkImageData, sampled trilinearly at the
   * camera's position every step, as a multiplier of the viscous friction by
   * default (SetViscosityFieldMode with vtkPhysicalCameraParameters::
   * FIELD_MULTIPLIER or FIELD_ABSOLUTE). Outside the image: the value at its
   * border, or with SetViscosityFieldOutsidePolicy(FIELD_OUTSIDE_DEFAULT, v)
   * the value v. nullptr removes the field; a field can be swapped while
   * flying. An invalid image is refused with an error naming what is wrong,
   * and the previous field is kept. The field belongs to the parameters
   * (saved and loaded with them).
   */
  bool SetViscosityField(vtkImageData* image, const char* arrayName);
  vtkImageData* GetViscosityField();
  void SetViscosityFieldMode(int mode);
  int GetViscosityFieldMode();
  void SetViscosityFieldOutsidePolicy(int policy, double outsideValue);
  /// The field's value at the camera at the last step (1 without a field).
  double GetViscosityFieldValue();
  ///@}

  /**
   * A field for any parameter vtkPhysicalCameraParameters::FieldParameter
   * names (viscous friction, its rotational twin, mass, thresholds), with
   * the same rules as SetViscosityField.
   */
  bool SetParameterField(int parameter, vtkImageData* image, const char* arrayName);

  ///@{
  /**
   * The scene the camera's body collides with (Documentation/PHYSICS.md,
   * "The body"; its radius, gravity, eye and step heights are parameters:
   * vtkPhysicalCameraParameters::SetCollisionRadius and the rest). The named
   * point-data array of a three-dimensional vtkImageData that holds the
   * distance to the nearest surface in scene units, signed (negative inside)
   * or not: vtkProximityField's "Distance" array is one. It is sampled
   * trilinearly, read in place and read again when it changes. nullptr
   * removes it. An invalid image is refused with an error naming what is
   * wrong, and the previous field is kept.
   */
  bool SetCollisionField(vtkImageData* image, const char* arrayName);
  vtkImageData* GetCollisionField();
  ///@}

  ///@{
  /**
   * Collide with the renderer's visible actors (off by default): while the
   * body has a radius and no collision field is given, their distance field
   * is computed with vtkProximityField (voxels of half the radius, or of the
   * visible bounds' diagonal / 256 when that is larger) before the camera
   * moves, and again when an actor is shown, hidden, moved or its data
   * changes. The computation's progress is this style's ProgressEvent (call
   * data: the fraction, a double).
   */
  void SetCollideWithScene(bool on);
  bool GetCollideWithScene();
  ///@}

  /**
   * Invoked when the body comes into contact with a surface during an
   * Advance (once per Advance); the call data is the surface normal, a
   * double[3] in world coordinates.
   */
  enum
  {
    ContactEvent = vtkCommand::UserEvent + 5171,
    /**
     * Invoked when a button of an input source goes down or up, at the step
     * of its own time, before the button's action; the call data is an
     * int[2]: the button (0-31) and 1 for pressed, 0 for released. For an
     * application's own button actions: the camera is the model's until the
     * Advance returns, so set it after that.
     */
    SourceButtonEvent
  };

  ///@{
  /**
   * The body at the last step: whether it touches a surface, that surface's
   * normal (unit, world), whether its legs stand on a floor (with gravity),
   * and the eye's height above that floor (scene units; infinite when no
   * floor is within reach, or without gravity).
   */
  bool GetInContact();
  void GetContactNormal(double normal[3]);
  bool GetOnFloor();
  double GetFloorDistance();
  ///@}

  ///@{
  /**
   * When on (default), the characteristic length of the parameters is set to
   * the diagonal of the renderer's visible prop bounds when the camera is
   * attached, so that presets fit the scene.
   */
  vtkSetMacro(AutoCharacteristicLength, bool);
  vtkGetMacro(AutoCharacteristicLength, bool);
  vtkBooleanMacro(AutoCharacteristicLength, bool);
  ///@}

  ///@{
  /**
   * Interval of the real-time timer, ms, in [1, 100]. Default 10. The motion
   * itself does not depend on it.
   */
  vtkSetClampMacro(TickInterval, int, 1, 100);
  vtkGetMacro(TickInterval, int);
  ///@}

  ///@{
  /**
   * The help overlay (keys and mouse), toggled by H or F1.
   */
  void SetHelpVisible(bool visible);
  bool GetHelpVisible();
  ///@}

  /**
   * Number of fixed steps simulated since creation.
   */
  long long GetStepCount();

  /**
   * For an application that steps the style itself with Advance on a
   * real-time timer of its own (the ParaView plugin does; with an
   * interactor the style keeps its own clock): step number step (as
   * GetStepCount counts) begins at steadySeconds on the steady clock
   * (std::chrono::steady_clock, seconds since its epoch), and each later one
   * a time step after it. The style then gives its input sources each
   * step's own time (vtkPhysicalCameraInputSource::GetStepTime), so that a
   * device's push counts for as long as it lasted however late the steps
   * are taken. NaN (the default) gives them none. A value that is not a
   * number of seconds on that clock is the application's mistake: refused
   * when infinite.
   */
  void SetRealTimeOrigin(long long step, double steadySeconds);

  ///@{
  /**
   * The application's own physical camera, for its scripts to find (the
   * ParaView plugin sets the model that drives the render views here, so that
   * its Python shell can script it): nullptr when none. Not owned: the
   * application clears it before the style goes.
   */
  static vtkInteractorStylePhysicalCamera* GetApplicationStyle();
  static void SetApplicationStyle(vtkInteractorStylePhysicalCamera* style);
  ///@}

  /**
   * Focal distance D kept since the camera was attached.
   */
  double GetFocalDistance();

  ///@{
  /**
   * Event handlers of vtkInteractorStyle.
   */
  void OnTimer() override;
  void OnKeyPress() override;
  void OnKeyRelease() override;
  void OnChar() override;
  void OnExpose() override;
  void OnMouseMove() override;
  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMiddleButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void SetInteractor(vtkRenderWindowInteractor* interactor) override;
  ///@}

  /**
   * A 3Dconnexion motion event (translation X, Y, Z and a rotation angle about
   * an axis, as VTK's TDx events carry them) as device input.
   */
  void OnTDxMotion(vtkTDxMotionEventInfo* motion);

protected:
  vtkInteractorStylePhysicalCamera();
  ~vtkInteractorStylePhysicalCamera() override;

private:
  vtkInteractorStylePhysicalCamera(const vtkInteractorStylePhysicalCamera&) = delete;
  void operator=(const vtkInteractorStylePhysicalCamera&) = delete;

  void OnMotionTimer();
  // The renderer the style drives (the default, the poked or the first one),
  // handed to the controller with the style's settings; the controller's.
  vtkRenderer* ResolveRenderer();
  // The steady-clock time at which the X server saw a key or button event,
  // or NaN when it is not known.
  double KeyServerTime(bool press, const char* keysym);
  double ButtonServerTime(bool press, unsigned int button);
  // Mouse drags: kind (the controller's DRAG_ values) from a press of X
  // button button, until its release.
  void BeginDrag(int kind, unsigned int button);
  void EndDrag(int kind, unsigned int button);
  void* XDisplay();
  bool ArmTimer(int milliseconds = 0); // 0: the tick interval
  void StartTicking();
  void StopTicking();
  void ObserveKeys();
  void HandleKeyEvent(unsigned long event);
  static bool IsOwnKey(const char* keysym);

  bool AutoCharacteristicLength = true;
  int TickInterval = 10;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
