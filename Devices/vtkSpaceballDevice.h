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
 * termios, spacenavd through libspnav, the replay of a recorded session, and
 * a HID device whose raw reports the application hands over (a web page's
 * WebHID 3D mouse: OpenHidReports), decoded by the same HID backend.
 * Open() with nothing set searches, in this order: the first 6-DOF HID device
 * (known models and multi-axis controllers, not the blacklisted mice and
 * keyboards), then spacenavd. SetSerialPort, SetHidPath or SetReplayFile
 * choose one backend and one device.
 *
 * A reader thread per device (PhysCamDeviceReader.h) takes the reports; the
 * newest sample is handed to the main thread (Poll, and Sample at every step
 * of a style) without data races, and no VTK call is made from the reader
 * thread. The input pipeline (PhysCamInputPipeline.h): the device's axes to
 * the camera frame, the rest offset, per-axis dead zone, on/off, inversion,
 * sensitivity and response curve, counts per newton, dominant-axis mode
 * (optional): forces in newtons and torques in newton-metres, which the
 * style takes as fractions of a full push and scales by its maximum force
 * and torque. Each device has a profile of those settings, loaded when it
 * connects. A device that stops reporting for StaleTimeout has its axes
 * returned to zero.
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

#include "vtkCommand.h"              // For vtkCommand::UserEvent
#include "vtkPhysCamDevicesModule.h" // For export macro
#include "vtkPhysicalCameraInputSource.h"

#include <functional> // For std::function
#include <memory>     // For std::unique_ptr
#include <string>     // For std::string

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
   * A HID device that the application reads itself and hands over: a 3D
   * mouse that a web page opened with WebHID (physcam.web), its raw input
   * reports sent to the server. OpenHidReports opens it (closing what was
   * open) as the HID backend's device, with its vendor and product ids and
   * its name; its reports then go through the same decoder, reader thread,
   * input pipeline and profile as a device on the desktop's USB.
   *
   * PushHidReport hands one input report over: the report id (0 for a
   * device that does not number its reports), its data as hexadecimal
   * (WebHID's DataView, without the id; at most 63 bytes) and the time it
   * was made on the steady clock (the browser's event time mapped to it;
   * NaN: now). It returns once the reader has taken it, so that a step
   * after it samples it, and gives the time it takes effect from: its own,
   * or later when the steps already sampled passed it or an earlier report
   * was later (reports count in order). Refused (NaN, with an error that
   * names what was wrong): a bad id or hex text, a time that is not finite,
   * no such device open. UnplugHidReports is the device going away (the
   * page closed it or left): the axes go to zero and
   * DeviceDisconnectedEvent follows, as for an unplugged USB device.
   * SetSerialPort, SetHidPath or SetReplayFile choose another device again.
   */
  bool OpenHidReports(int vendorId, int productId, const char* productName);
  double PushHidReport(int reportId, const char* hexData, double steadySeconds);
  void UnplugHidReports();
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
   * The pipeline, for every axis at once or for one (axis 0-5: translation
   * x y z, rotation x y z, in the camera frame: right, up, toward the
   * viewer). Dead zone: a fraction of the full deflection below which the
   * axis reads 0, in [0, 0.9], default 0.03. Sensitivity, in [0, 100],
   * default 1. Response exponent (1 linear, higher: finer near rest), in
   * [0.1, 10], default 1: the model supplies the feel. Inversion and on/off
   * per axis. Dominant axis: only the largest axis moves the camera.
   * Out-of-range values are refused with an error. A change takes effect at
   * the next step, also while flying. SetDeadZone and SetResponseExponent set
   * every axis; GetDeadZone and GetResponseExponent give axis 0's.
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
  void SetAxisDeadZone(int axis, double zone);
  double GetAxisDeadZone(int axis);
  void SetAxisResponseExponent(int axis, double exponent);
  double GetAxisResponseExponent(int axis);
  void SetAxisEnabled(int axis, bool on);
  bool GetAxisEnabled(int axis);
  ///@}

  ///@{
  /**
   * Forces in newtons. Counts per newton (translation axes) and per
   * newton-metre (rotation axes) of each axis, as a calibration measured
   * them; 0 (the default): the device model's own figure
   * (PhysCamDeviceProfile.h), which GetCountsPerUnit then gives (0 when the
   * model has none: a full deflection is then a full push). The rest offset
   * is what the axis reads at rest, in counts, taken off first. Within
   * [0, 1e9] and [-1e6, 1e6].
   */
  void SetCountsPerUnit(int axis, double counts);
  double GetCountsPerUnit(int axis);
  void SetRestOffset(int axis, double counts);
  double GetRestOffset(int axis);
  ///@}

  /**
   * The newest input as forces (N: translation x y z) and torques (N·m:
   * rotation x y z) in the camera frame, after the whole pipeline; zero when
   * the device is stale or gone. The style takes them as fractions of a full
   * push (7.4 N, 0.171 N·m: GetAxes), which its maximum force and torque
   * scale, so one parameter set feels the same on every calibrated device.
   */
  void GetForces(double forces[6]);
  /// The newest counts in the camera frame, before the rest offset and the
  /// dead zone: what a calibration reads.
  void GetCounts(double counts[6]);
  /// The connected device's full deflection of an axis, in counts (0 without a device).
  double GetFullScale(int axis);
  ///@{
  /// The connected device: vendor and product id (0 for a serial device and
  /// spacenavd) and serial number ("" when it has none).
  int GetVendorId();
  int GetProductId();
  const char* GetSerialNumber();
  ///@}

  ///@{
  /**
   * Profiles (PhysCamDeviceProfile.h): each device's counts per unit and
   * axis settings, saved in a file per device (vendor, product, serial
   * number) in the profile folder: $PHYSCAM_PROFILE_DIR, else
   * $XDG_CONFIG_HOME/physcam/devices, else ~/.config/physcam/devices. When
   * UseProfiles is on (the default) and a device connects, its profile is
   * loaded and DeviceMessageEvent says so; a profile that is corrupt,
   * belongs to another device or comes from a newer PhysCam is refused by
   * name and the settings stay as they were. The same device coming back
   * keeps the settings it had. SaveProfile writes the settings in use to the
   * connected device's file (all or nothing: a failure leaves the file as it
   * was); LoadProfile applies a profile file (refused when it belongs to
   * another device than the connected one). Both return false with the
   * reason in GetLastMessage.
   */
  void SetProfileFolder(const char* folder);
  const char* GetProfileFolder();
  /// The connected device's profile file ("" without a device or folder).
  const char* GetProfilePath();
  bool SaveProfile();
  bool LoadProfile(const char* path);
  vtkSetMacro(UseProfiles, bool);
  vtkGetMacro(UseProfiles, bool);
  /// Where the counts per unit in use come from (a data sheet, a calibration);
  /// SaveProfile keeps what is set here.
  const char* GetProfileSource();
  void SetProfileSource(const char* source);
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
  double HandOverHidReport(int reportId, const char* hexData, double steadySeconds);
  void Record(long long step, double stepLength);
  // Axes: the live device's input at that time on the steady clock.
  void SampleReportAt(double steadySeconds, double stepLength);
  bool SetPipeline(const char* setter, const physcam::devices::PipelineSettings& settings);
  bool SetAxisValue(const char* setter, int axis, double value, int which);
  void ApplyProfileOfConnectedDevice();
  bool ApplyProfileFile(const std::string& path, bool quietWhenMissing);
  void Say(const std::string& message, bool warning);
  void ApplyButtons(unsigned int buttons);
  void SendTDxMotion(bool changed);
  void StartPolling();
  void StopPolling();
  void ArmPollTimer();
  int CurrentPollInterval();

  bool UseProfiles = true;
  bool UseSpacenavd = true;
  bool AutoConnect = true;
  int PollInterval = 8;
  double StaleTimeout = 0.25;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
