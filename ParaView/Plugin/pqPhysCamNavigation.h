// SPDX-License-Identifier: BSD-3-Clause
/**
 * The physical camera in ParaView's render views (client side).
 *
 * One navigation for the application, started with the plugin (an
 * auto-start): it follows the active view and drives that view's camera from
 * the physical model, the way ParaView's own camera tools do. ParaView's
 * interactor style and the user's mouse bindings are left alone:
 *
 * - The keys come through an event filter (the application's, for the keys
 *   that go to the view's widget, and for the release of a held key
 *   wherever it goes): W/S, A/D, R/F
 *   push along the camera's axes, the arrows and Q/E turn, Shift pushes three
 *   times as hard, Space brakes while held, 1 ... 9 and 0 choose the presets.
 *   They reach the controller's timed keys (vtkPhysicalCameraController::
 *   PressKey, the library's one key table; T walks the targets), each press
 *   and release at the time the window system stamped it
 *   (QKeyEvent::timestamp), so a push lasts as long as the key was held,
 *   whatever the frame times and however late an event was handled.
 *   A held key's auto-repeat is not a new press: Qt marks most repeats
 *   (QKeyEvent::isAutoRepeat); on X, a release Qt calls real is held back
 *   until the X server says the key is up or a press with its stamp takes it
 *   back (physcam::XKeyState), and the model steps no further than that
 *   release meanwhile.
 * - A timer steps the controller's clock (AdvanceRealTimeTo: its catch-up
 *   and its skip of a stall) while something moves, and only then.
 * - Every frame goes through the view's interactor (its interaction events,
 *   then a render), so ParaView's level of detail and remote rendering apply.
 * - The characteristic length comes from the bounds of the data shown in the
 *   view (the client's renderer is empty when the server renders).
 * - When ParaView moves the camera itself (reset camera, a camera link, an
 *   animation, undo), the model's motion stops and starts from there.
 *
 * - A 6-DOF device (vtkSpaceballDevice: a SpaceMouse through hidapi,
 *   spacenavd, or the serial port in ParaView's settings, PhysCam/SerialPort)
 *   is another input source of the same model, found when plugged in and let
 *   go when unplugged (the camera coasts). While the camera moves it is read
 *   at every frame; at rest its reader wakes the plugin as soon as it
 *   reports (vtkSpaceballDevice::WakeOnNextReport; a timer looks once a
 *   second besides), and its first report starts the motion. Its pipeline (dead zone,
 *   sensitivity, response, inverted axes, dominant axis), its serial port and
 *   its buttons' actions are set in the panel and kept in the settings.
 *
 * PHYSCAM_PARAVIEW_REPORT=FILE appends a line to FILE whenever the camera
 * starts to move and comes to rest, at each key press and release the model
 * takes, when the navigation starts, and where the view, the plugin's
 * controls and ParaView's own Play and Reset Camera buttons are: for
 * scripts and tests.
 */
#ifndef pqPhysCamNavigation_h
#define pqPhysCamNavigation_h

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <vtkSmartPointer.h>

#include "PhysCamKeyBindings.h"
#include "PhysCamProxyTargets.h"
#include "PhysCamServerClock.h"
#include "vtkPhysCamCameraPath.h"
#include "PhysCamXKeyState.h"

#include <array>
#include <memory>

class QKeyEvent;
class QRect;
class pqOutputPort;
class pqView;
class pqRenderView;
class vtkInteractorStylePhysicalCamera;
class vtkSpaceballDevice;

class pqPhysCamNavigation : public QObject
{
  Q_OBJECT

public:
  /// The keys bound to the camera's axes (W/S, A/D, R/F, the arrows, Q/E):
  /// the one table of the library (PhysCamKeyBindings.h).
  static constexpr int Bindings = physcam::NumberOfKeyBindings;
  pqPhysCamNavigation(QObject* parent = nullptr);
  ~pqPhysCamNavigation() override;

  /// The application's navigation (nullptr before the plugin started).
  static pqPhysCamNavigation* instance();

  /// The auto-start's calls.
  void startup();
  void shutdown();

  bool isEnabled() const { return this->Enabled; }
  /// The preset in use ("" before one was chosen).
  QString preset() const { return this->Preset; }
  /// Whether the camera moves now.
  bool isMoving() const;
  /// The 6-DOF device in use ("" when none), and its last message.
  QString deviceName() const;
  /// What the device says of itself, as the Device page shows it: its model,
  /// a USB or Bluetooth device's vendor:product ids and its serial number
  /// ("SpaceNavigator", "046d:c626", "serial A1"), those it has; none when
  /// none is connected.
  QStringList deviceIdentity() const;
  QString deviceMessage() const { return this->DeviceMessage; }
  /// The model (its parameters, its state), for the panels.
  vtkInteractorStylePhysicalCamera* model() const;
  /// A line for PHYSCAM_PARAVIEW_REPORT's file (nothing without it).
  void report(const QString& line);
  /// "NAME X Y WIDTH HEIGHT" of a widget on the screen ("NAME hidden"), for the report.
  static QString placeOf(const QString& name, QWidget* widget);
  /// The same for a box on the screen ("NAME hidden" when empty).
  static QString placeOfBox(const QString& name, const QRect& box);

  /**
   * The viscosity field: the point array `array` of output port `port` of a
   * pipeline source whose output there is a three-dimensional image (fetched
   * from the server in client-server mode: process 0's piece). A null source:
   * no field. False, with the model's reason reported, when it is refused.
   */
  bool setViscosityField(pqOutputPort* port, const QString& array);
  /// "SOURCE ARRAY" of the viscosity field in use, or "".
  QString viscosityField() const { return this->FieldName; }

  /**
   * The 6-DOF device's input pipeline (vtkSpaceballDevice's) and what its
   * first two buttons do (the model's button actions), as ParaView's
   * settings keep them (PhysCam/Device/...), each axis's own (0-5:
   * translation x, y, z, rotation x, y, z). Sensitivity: translation, then
   * rotation (each for its three axes). Inverted: x, y, z, rx, ry, rz. A
   * DeviceSettings as constructed holds placeholders: defaultDeviceSettings()
   * has the device's and the model's own defaults.
   */
  struct DeviceSettings
  {
    double DeadZone[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    double Sensitivity[6] = { 1.0, 1.0, 1.0, 1.0, 1.0, 1.0 };
    double ResponseExponent = 1.0;
    bool Inverted[6] = { false, false, false, false, false, false };
    bool Enabled[6] = { true, true, true, true, true, true };
    bool DominantAxis = false;
    int ButtonAction[2] = { 0, 0 };
  };
  /// What the device's and the model's defaults are.
  static DeviceSettings defaultDeviceSettings();
  /// The settings kept (a value missing, not a number or out of its range
  /// reads as its default).
  DeviceSettings deviceSettings() const;
  /// Kept in the settings, applied to the device and the model at once,
  /// reported ("settings device ...").
  void setDeviceSettings(const DeviceSettings& settings);
  /// The serial port of the device ("": the search, USB and Bluetooth, then spacenavd).
  QString serialPort() const;
  /// Kept in the settings; the device is let go and looked for again there.
  void setSerialPort(const QString& port);

  /// What the physical camera moves: "camera", "light" (the view's first
  /// Light Inspector light in scene coordinates, else the light kit's key
  /// light by its direction), "representation" (the
  /// active source's in the view: its Position and Orientation) or "orbit"
  /// (about the view's center of rotation); see PhysCamProxyTargets.h.
  QString target() const { return QString::fromUtf8(this->Targets.GetTargetName()); }
  /// The targets in the order the T key walks them.
  static QStringList targetNames();

  /**
   * Parameters restored per task: a set bound to a state file (BindToFile of
   * vtkPhysicalCameraParameters) is restored when that state is loaded, and
   * said ("restored the camera parameters bound to FILE"; a bad binding is
   * said and changes nothing). stateFile() is the state file loaded or saved
   * last in this session ("" before one); bindToStateFile binds the
   * parameters as they are now to it, and says so.
   */
  QString stateFile() const { return this->StateFile; }
  bool bindToStateFile();

public Q_SLOTS:
  void setEnabled(bool on);
  /// False, with why in the status bar and the report, when it is refused
  /// (the camera is the target then).
  bool setTarget(const QString& name);
  /// One of vtkPhysicalCameraParameters' presets, by name.
  bool setPreset(const QString& name);
  void setBrake(bool on);
  /**
   * Recording a flight: on, the view's camera pose after each step, at the
   * flight's own times from 0; off, the recording becomes the view's camera
   * track in ParaView's Animation View (PhysCamCameraTrack.h), said in the
   * status bar and the report.
   */
  void setRecording(bool on);
  /**
   * A camera path file (the walkthrough's camera-path.vtp or .txt) as the
   * view's camera track; refused by name (a pose not finite, times out of
   * order, not a path), the track then as it was. False when refused.
   */
  bool loadCameraPath(const QString& fileName);

Q_SIGNALS:
  /// A recording started or stopped (the toolbar's button follows it).
  void recordingChanged(bool on);
  void enabledChanged(bool on);
  void presetChanged(const QString& name);
  void targetChanged(const QString& name);
  void movingChanged(bool moving);
  /// The parameters were set anew (the data's length changed the preset's scale).
  void parametersChanged();
  /// The viscosity field changed ("" when none).
  void fieldChanged(const QString& name);
  /// The device was found, unplugged, or said something (its name: "" when none).
  void deviceChanged(const QString& name, const QString& message);
  /// Something to tell about the parameters (restored, bound, refused).
  void parametersTold(const QString& text, bool error);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  void onViewChanged(pqView* view);
  /// A state was loaded or saved: its file comes with the recent resources after it.
  void onStateFile();
  void fitToData();
  void tick();
  void pollDevice();

private:
  /// Whether watched is the view or inside it.
  bool inView(QObject* watched) const;
  /// Whether the view takes key for itself, before the application's shortcuts.
  bool claimsShortcut(QObject* watched, const QKeyEvent* key) const;
  void reportView();
  /// text in the report and the status bar.
  void tell(const QString& text, bool error);
  /// path as the view's camera track, told (what made it: "the flight",
  /// a file's name). False when refused.
  bool trackFrom(vtkPhysCamCameraPath* path, const QString& what);
  /// "key W press T" (or release): a key's press or release as the model took
  /// it, T on the model's clock (seconds).
  void reportKey(int key, bool press, double t);
  /// A field not taken: reported and shown in the status bar, with why.
  void refuseField(const QString& name, const QString& why);
  QString poseText() const;
  /// From the camera's pose now, the steps counted from since (now when < 0).
  void startMoving(double since = -1.0);
  void restartFrom(double now);
  /// Whether the device's axes are off zero now.
  bool deviceDeflected() const;
  void stopMoving();
  bool cameraMovedByOthers();
  void openDevice();
  /// The kept settings applied to the device (when there is one) and to the
  /// model's buttons, and reported.
  void applyDeviceSettings();
  /// At rest: the device's reader wakes the plugin at its next report.
  void armDeviceWake();
  void onDeviceEvent(unsigned long event, const char* message);
  void onDeviceInput(double steadySeconds);
  void resetCameraIfAsked();
  /// The settings written to their file now; told once if they cannot be.
  void keepSettings();
  bool SettingsRefused = false;
  double clockNow() const { return this->Clock.nsecsElapsed() * 1e-9; }
  /// The time of key on the clock: its window system stamp, or now without one.
  double keyTime(const QKeyEvent* key);
  /// A press or release of binding (Qt key qtKey, X keycode keycode) at t.
  void bindingKey(int binding, int qtKey, unsigned int keycode, bool press, double t);
  /// The press or release taken by the controller's timed keys; the time it
  /// counts from, on the navigation's clock.
  double modelKey(int binding, bool press, double t);
  bool anyKeyHeld() const;
  /// The held-back releases the server has answered for, or that waited
  /// MaxReleaseWait: taken as real. Returns the time the model may step to.
  double settleReleases(double now);
  /// Every held-back release taken as real now (the motion stops).
  void dropHeldBackReleases();
  bool anyHeldBack() const;

  /// A release Qt calls real that may be X's autorepeat (see XKeyState).
  struct HeldBackRelease
  {
    bool Active = false;
    int QtKey = 0;
    unsigned int Keycode = 0;
    double Time = 0.0;    ///< the release, on the clock (where the steps wait)
    double Arrived = 0.0; ///< when it came
    unsigned int Ticket = 0;
    bool Down = false; ///< the server had the key down: a press is on its way
  };
  /// s: a held-back release with no answer, or no press after the server's
  /// "down", is taken as real after this long.
  static constexpr double MaxReleaseWait = 0.5;
  HeldBackRelease HeldBack[Bindings];
  physcam::XKeyState XKeys;
  bool XKeysTried = false;
  physcam::ServerClock KeyStamps;

  bool Enabled = true;
  bool Moving = false;
  bool BrakeHeld = false;
  bool ShiftHeld = false; ///< as the last key event had it
  bool BrakeButton = false;
  QString Preset;
  QPointer<pqRenderView> View;
  vtkNew<vtkPhysCamCameraPath> Recorded; ///< the flight being recorded
  bool Recording = false;
  double RecordingStart = 0.0; ///< clockNow() when the recording began
  QPointer<QWidget> Widget;
  QTimer Timer;
  bool ButtonResets[2] = { false, false }; ///< device buttons that reset the camera
  int ResetAsked = 0; ///< the button (from 1) whose press asks for ParaView's reset, or 0
  QElapsedTimer Clock;
  double SteadyAtClockStart = 0.0; ///< the steady clock's time (s) when Clock started
  double MotionStart = 0.0;        ///< when the motion began, on the clock
  long long Frames = 0;            ///< frames drawn since
  std::array<double, 9> Written{}; ///< the pose the model wrote last
  vtkSmartPointer<vtkInteractorStylePhysicalCamera> Engine;
  PhysCamProxyTargets Targets;
  vtkSmartPointer<vtkSpaceballDevice> Device;
  QTimer DeviceTimer;
  QMetaObject::Connection StillFrame; ///< the still render after a rest, once
  QString DeviceMessage;
  QString StateFile;
  bool StateLoadPending = false; // a state was loaded: restore what is bound to it
  QString RestoredState;         // the state whose parameters were restored last, and when
  QElapsedTimer SinceRestore;
  bool KeepBoundParameters = false; // restored: new data does not scale the preset over them
  bool DeviceAsked = false;         ///< a serial port was set: its troubles are told
  QString ReportFile;
  QString FieldName;
  double FittedDiagonal = 0.0; ///< the data's diagonal the length was last set from
};

#endif
