// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpaceballDevice
 * @brief   a 6-DOF device (SpaceMouse, SpaceNavigator, serial Spaceball...) as VTK input
 *
 * Finds and reads the user's 6-DOF device. It is an input source of the
 * physical camera (style->AddInputSource(device): the style samples it
 * before each fixed step, and maps its buttons to the style's button
 * actions). While nothing samples it, it reports itself as VTK's
 * 3Dconnexion events (TDxMotionEvent, TDxButtonPressEvent,
 * TDxButtonReleaseEvent with vtkTDxMotionEventInfo) on its interactor, for
 * other styles and observers; a controller that samples it takes its input
 * at its steps, once, and no such event is sent. It knows no style.
 *
 * Backends: USB and Bluetooth HID through hidapi (its hidraw backend unless
 * built with libusb), serial Spaceball 2003/3003/4000FLX and Magellan through
 * termios, spacenavd through libspnav, and the replay of a recorded session.
 * Open() with nothing set searches, in this order: the first 6-DOF HID device
 * (known models and multi-axis controllers, not the blacklisted mice and
 * keyboards), then spacenavd. SetSerialPort, SetHidPath or SetReplayFile
 * choose one backend and one device.
 *
 * A reader thread per device (PhysCamDeviceReader.h) takes the reports; the
 * newest sample is handed to the main thread (Poll, and Sample at every step
 * of a style) without data races, and no VTK call is made from the reader
 * thread. The input pipeline:
 * clamp, dead zone, the device's axes to the camera frame and the user's
 * inversions, per-axis sensitivity and response curve, dominant-axis mode
 * (optional); the style scales the result by its maximum force and torque. A
 * device that stops reporting for StaleTimeout has its axes returned to zero.
 *
 * Hot-plug: unplugged, the axes go to zero at once and DeviceDisconnectedEvent
 * is invoked (at the next Poll); the camera coasts as its friction says. The
 * device is looked for again every 0.3 s: plugged back, or plugged in after
 * an Open() that found nothing, it is used again and DeviceConnectedEvent is
 * invoked.
 *
 * Recording (SetRecordFile): every sample a style takes, with its time
 * (the step it took effect at, times the time step), in the text format of
 * PhysCamInputPipeline.h. Replaying that file drives the camera to the same
 * trajectory, bit for bit.
 */
#ifndef vtkSpaceballDevice_h
#define vtkSpaceballDevice_h

#include "vtkCommand.h"                  // For vtkCommand::UserEvent
#include "vtkPhysCamDevicesModule.h"     // For export macro
#include "vtkPhysicalCameraInputSource.h"

#include <functional> // For std::function
#include <memory>     // For std::unique_ptr

class vtkRenderWindowInteractor;

#ifndef __VTK_WRAP__
namespace physcam
{
namespace devices
{
class HidApi;
struct PipelineSettings;
}
}
#endif

class VTKPHYSCAMDEVICES_EXPORT vtkSpaceballDevice : public vtkPhysicalCameraInputSource
{
public:
  static vtkSpaceballDevice* New();
  vtkTypeMacro(vtkSpaceballDevice, vtkPhysicalCameraInputSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Events of this object.
  enum
  {
    DeviceConnectedEvent = vtkCommand::UserEvent + 7301,
    DeviceDisconnectedEvent,
    DeviceMessageEvent ///< call data: the message (const char*)
  };

  /**
   * Opens the device: the one chosen by SetSerialPort, SetHidPath or
   * SetReplayFile, else the first found (HID, then spacenavd). Returns true
   * when a device is open. When none is found the search goes on in the
   * background (AutoConnect); a device that exists but cannot be opened gets
   * a message naming the node and the fix.
   */
  bool Open();
  void Close();
  bool IsConnected();
  /// The model ("SpaceNavigator", "Spaceball 4000FLX", "replay of FILE"), or "".
  const char* GetDeviceName();

  ///@{
  /**
   * Choose a backend and a device (setting one clears the others); none set:
   * the automatic search.
   */
  void SetSerialPort(const char* path);
  const char* GetSerialPort();
  void SetHidPath(const char* path);
  const char* GetHidPath();
  void SetReplayFile(const char* path);
  const char* GetReplayFile();
  /// The time of the last sample of the replayed session, s (0 when none is open).
  double GetReplayDuration();
  ///@}

  ///@{
  /**
   * Record the session to this file while open (null: no recording).
   */
  void SetRecordFile(const char* path);
  const char* GetRecordFile();
  ///@}

  ///@{
  /**
   * Whether the automatic search asks spacenavd (default on), and keeps
   * looking for a device when none is found (default on).
   */
  vtkSetMacro(UseSpacenavd, bool);
  vtkGetMacro(UseSpacenavd, bool);
  vtkSetMacro(AutoConnect, bool);
  vtkGetMacro(AutoConnect, bool);
  ///@}

  /**
   * On the main thread: takes the newest sample, runs the pipeline, invokes
   * the events (connection, messages, 3Dconnexion motion and buttons), and
   * InputEvent when the input changed since a style last sampled it.
   */
  void Poll();

#ifndef __VTK_WRAP__
  /**
   * For an application that polls the device itself (no interactor set): wake
   * is called once, from the reader thread, as soon as the device reports, is
   * found or goes away (at once, from this call, if it did since the last
   * Poll), so that the application can poll seldom at rest and still answer
   * a touch at once. wake must only hand the news to the main thread (post
   * an event there, which then calls Poll); it must not call the device.
   * Called again after each Poll to be woken again; nullptr, Close or an
   * interactor set cancels it. False (and nothing armed) while an
   * interactor polls the device: it wakes its own event loop.
   */
  bool WakeOnNextReport(std::function<void()> wake);
#endif

  /**
   * The input source: the newest sample at this step (a replayed session:
   * the samples due by this step), recorded when it changed. Without a style
   * sampling it, a replay plays in real time through Poll.
   */
  void Sample(long long step, double stepLength, double axes[6], unsigned int& buttons) override;
  /// A session being replayed that has samples to come.
  bool IsActive() override;
  /// True: the device also reports itself as 3Dconnexion events.
  bool GetEmitsTDxEvents() override;

  /**
   * The axes after the pipeline, each within [-1, 1]: translation x, y, z,
   * then rotation x, y, z, in the camera frame.
   */
  void GetAxes(double axes[6]);
  /// The buttons: bit k is button k.
  unsigned int GetButtons();

  ///@{
  /**
   * The interactor that gets the 3Dconnexion events (a style that samples
   * the device hands it its own). When it is initialized, the device polls
   * itself on its timer: every PollInterval ms while the device moves or
   * replays; at rest and without a device once a second, its reader waking
   * the window's X event loop as soon as the device reports (where there is
   * no X, every 50 ms at rest); otherwise call Poll() yourself.
   */
  void SetInteractor(vtkRenderWindowInteractor* interactor) override;
  vtkRenderWindowInteractor* GetInteractor();
  vtkSetClampMacro(PollInterval, int, 1, 100);
  vtkGetMacro(PollInterval, int);
  ///@}

  ///@{
  /**
   * The pipeline. Dead zone: |axis| below it reads 0, in [0, 0.9], default
   * 0.03. Sensitivity per axis (0-5: translation x y z, rotation x y z), in
   * [0, 100], default 1. Response exponent (1 linear, higher: finer near rest),
   * in [0.1, 10], default 1.5. Inversion per axis. Dominant axis: only the
   * largest axis moves the camera. Out-of-range values are refused with an
   * error.
   */
  void SetDeadZone(double zone);
  double GetDeadZone();
  void SetSensitivity(int axis, double sensitivity);
  double GetSensitivity(int axis);
  void SetResponseExponent(double exponent);
  double GetResponseExponent();
  void SetAxisInverted(int axis, bool inverted);
  bool GetAxisInverted(int axis);
  void SetDominantAxis(bool on);
  bool GetDominantAxis();
  ///@}

  ///@{
  /**
   * Seconds without a report after which the axes return to zero, in
   * [0.01, 10]. Default 0.25.
   */
  vtkSetClampMacro(StaleTimeout, double, 0.01, 10.0);
  vtkGetMacro(StaleTimeout, double);
  ///@}

  /// The last message of the device (connection, refused bytes), or "".
  const char* GetLastMessage();
  /// Why the last Open() returned false ("" after one that found a device), for programs.
  const char* GetLastError();

#ifndef __VTK_WRAP__
  /// The hidapi seam, for tests (C++ only); by default hidapi itself.
  void SetHidApi(std::shared_ptr<physcam::devices::HidApi> api);
#endif

protected:
  vtkSpaceballDevice();
  ~vtkSpaceballDevice() override;

private:
  vtkSpaceballDevice(const vtkSpaceballDevice&) = delete;
  void operator=(const vtkSpaceballDevice&) = delete;

  bool OpenDevice();
  bool StartRecording();
  void Record(long long step, double stepLength);
  // Axes: the live device's input at that time on the steady clock.
  void SampleReportAt(double steadySeconds, double stepLength);
  bool SetPipeline(const char* setter, const physcam::devices::PipelineSettings& settings);
  void ApplyButtons(unsigned int buttons);
  void StartPolling();
  void StopPolling();
  void ArmPollTimer();
  int CurrentPollInterval();

  bool UseSpacenavd = true;
  bool AutoConnect = true;
  int PollInterval = 8;
  double StaleTimeout = 0.25;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
