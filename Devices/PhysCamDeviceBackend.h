// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to PhysCam::Devices: one interface for every kind of device (USB HID
 * through hidapi, serial Spaceball and Magellan through termios, spacenavd
 * through libspnav), one file per backend. Plain C++: no VTK call, so the
 * backends run on the device's reader thread.
 */
#ifndef PhysCamDeviceBackend_h
#define PhysCamDeviceBackend_h

#include "PhysCamDeviceProfile.h"
#include "PhysCamDeviceProtocols.h"
#include "PhysCamInputPipeline.h"

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace physcam
{
namespace devices
{

/// What one read gave.
struct Reading
{
  enum class Result
  {
    Data,    ///< HasAxes and/or HasButtons
    Timeout, ///< nothing within the timeout
    Skipped, ///< bytes that carried nothing usable (Message says why)
    Gone     ///< the device went away (unplugged, daemon stopped): closed
  };
  Result State = Result::Timeout;
  bool HasAxes = false;
  RawAxes Axes{};
  bool HasButtons = false;
  std::uint32_t Buttons = 0;
  std::string Message;
  /// When the report was made, on the steady clock, when the backend knows
  /// it (a report handed over with its time); NaN: when it was read.
  double Time = std::numeric_limits<double>::quiet_NaN();
};

class Backend
{
public:
  virtual ~Backend() = default;
  /// "hid", "serial" or "spacenavd".
  virtual const char* Kind() const = 0;
  /// Opens the device: "" or why not, naming the node and the fix.
  virtual std::string Open() = 0;
  virtual void Close() = 0;
  virtual bool IsOpen() const = 0;
  /// Waits up to timeoutMs for input.
  virtual Reading Read(int timeoutMs) = 0;
  /// The model, once open (e.g. "SpaceNavigator", "Spaceball 4000FLX").
  virtual std::string DeviceName() const = 0;
  /// The frame and full scales of this device, for the pipeline.
  virtual void ConfigurePipeline(PipelineSettings& settings) const = 0;
  /// Which device this is, once open, for its profile: by default its model
  /// alone (vendor and product 0, no serial number).
  virtual DeviceIdentity Identity() const
  {
    DeviceIdentity id;
    id.Model = this->DeviceName();
    return id;
  }

  /// A flag that, once true, makes Open() and Read() return at their next
  /// check (every few milliseconds): Close() of the device never waits on a
  /// handshake or a flood. Null (the default) never stops them.
  void SetStopFlag(const std::atomic<bool>* stop) { this->Stop = stop; }

protected:
  bool StopRequested() const { return this->Stop && this->Stop->load(); }

private:
  const std::atomic<bool>* Stop = nullptr;
};

//------------------------------------------------------------------------------
/// A HID device as enumeration reports it.
struct HidDeviceInfo
{
  std::string Path;
  std::uint16_t VendorId = 0;
  std::uint16_t ProductId = 0;
  std::string Product;
  int UsagePage = 0;
  int Usage = 0;
  int Interface = -1;
  std::string Serial; ///< the serial number, "" when it has none
};

/**
 * The seam below the HID backend: the calls it makes to hidapi. The real one
 * (MakeHidApi) calls hidapi; tests give one that returns short reads, -1 for
 * an unplugged device, or no device at all.
 */
class HidApi
{
public:
  virtual ~HidApi() = default;
  virtual std::vector<HidDeviceInfo> Enumerate() = 0;
  /// A handle, or null with error set (hid_error's text).
  virtual void* OpenPath(const std::string& path, std::string& error) = 0;
  /// hid_read_timeout: the byte count, 0 on timeout, -1 on error.
  virtual int ReadTimeout(void* handle, std::uint8_t* buffer, std::size_t size, int ms) = 0;
  /// hid_write: the byte count, -1 on error.
  virtual int Write(void* handle, const std::uint8_t* data, std::size_t size) = 0;
  virtual void Close(void* handle) = 0;
  /// When the report that ReadTimeout gave last was made, on the steady
  /// clock, for a seam that knows it (reports handed over with their times,
  /// PhysCamPushedHid.h); NaN (the default): when it was read.
  virtual double LastReportTime() { return std::numeric_limits<double>::quiet_NaN(); }
};
std::unique_ptr<HidApi> MakeHidApi();
/// The hidapi backend the library was built with ("hidraw" or "libusb").
const char* HidApiBackendName();

/// The candidates among enumerated devices: known 6-DOF devices and other
/// multi-axis controllers (usage page 1, usage 8), not blacklisted, one entry
/// per device: on receivers, the multi-axis collection.
std::vector<HidDeviceInfo> SixDofDevices(const std::vector<HidDeviceInfo>& all);

/// The HID backend: a given path, or the first 6-DOF device found.
std::unique_ptr<Backend> MakeHidBackend(std::shared_ptr<HidApi> api, const std::string& path);

/// The serial protocols.
enum class SerialProtocol
{
  Automatic, ///< a Spaceball's reset handshake, then a Magellan's version request
  Spaceball,
  Magellan
};
std::unique_ptr<Backend> MakeSerialBackend(const std::string& port, SerialProtocol protocol);

/// spacenavd through libspnav (null when the library was built without it).
std::unique_ptr<Backend> MakeSpnavBackend();
bool HaveSpnav();

/// text made printable and bounded, as a message and a profile keep it:
/// at most limit characters, those outside printable ASCII as '?'.
std::string PrintableAscii(const std::string& text, std::size_t limit);

/// What access a device node has, for messages: "" when it can be read and
/// written (or does not exist), else the reason and the fix.
std::string AccessProblem(const std::string& node, const std::string& fix);

} // namespace devices
} // namespace physcam

#endif
