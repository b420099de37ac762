// SPDX-License-Identifier: BSD-3-Clause
/**
 * Protocols of 6-DOF devices, as plain C++ (no VTK, no I/O): the table of
 * known USB devices, the decoders of their HID reports and of the serial
 * Spaceball and Magellan streams, and encoders for tests and device
 * emulators. The facts are those of Documentation/DEVICES.md; nothing here
 * was copied from another driver.
 *
 * Raw axes are device counts in the device's own frame, ordered
 * x, y, z, rx, ry, rz; the input pipeline (PhysCamInputPipeline.h) maps them
 * to the camera frame.
 */
#ifndef PhysCamDeviceProtocols_h
#define PhysCamDeviceProtocols_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace physcam
{
namespace devices
{

using RawAxes = std::array<int, 6>;

/// The frames the devices report in (Documentation/DEVICES.md, "The devices' frames").
enum class DeviceFrame
{
  Hid,       ///< +x right, +y toward the user, +z pressed down
  Spaceball, ///< +x right, +y up, +z away from the user (also spacenavd's frame)
  Magellan   ///< +x right, +y up, +z toward the user: the camera frame
};

/// How a USB model sends motion.
enum class ReportLayout
{
  Split,    ///< translation in report 1 and rotation in report 2, 7 bytes each
  Combined, ///< all six axes in report 1, 13 bytes
  Either    ///< sources disagree: decided by each report's length
};

/// A known USB device.
struct UsbDevice
{
  std::uint16_t VendorId;
  std::uint16_t ProductId;
  const char* Model;
  ReportLayout Layout;
  /// Name of button bit k (null: no button there); at most 32.
  std::vector<const char*> Buttons;
};

/// The 6-DOF devices, by vendor and product id; null when unknown.
const UsbDevice* FindUsbDevice(std::uint16_t vendorId, std::uint16_t productId);
/// All known 6-DOF devices.
const std::vector<UsbDevice>& UsbDevices();
/// True for 3Dconnexion products that are not 6-DOF devices (mice, keyboards, receivers of those).
bool IsBlacklisted(std::uint16_t vendorId, std::uint16_t productId);

/// Raw values beyond this are clamped (real units exceed the nominal ±350).
constexpr int HidAxisLimit = 512;
/// Nominal full deflection of the HID devices, in counts.
constexpr int HidFullScale = 350;

/// What one HID report carried.
enum class HidReport
{
  Translation, ///< report 1, split layout
  Rotation,    ///< report 2
  Motion,      ///< report 1, combined layout: all six axes
  Buttons,     ///< report 3
  Battery,     ///< report 0x17
  Ignored,     ///< a known report this decoder does not use (e.g. LED state)
  Refused      ///< truncated, empty or unknown: see Error
};

/**
 * Decodes HID input reports as hidraw and hidapi deliver them: byte 0 is the
 * report id. By id and length, not by product (Windows pads reports to the
 * longest input report: trailing bytes are ignored). Keeps the latest axes,
 * buttons and battery level.
 */
class HidDecoder
{
public:
  HidReport Decode(const std::uint8_t* data, std::size_t length);

  const RawAxes& GetAxes() const { return this->Axes; }
  std::uint32_t GetButtons() const { return this->Buttons; }
  int GetBatteryPercent() const { return this->Battery; }
  /// Why the last report was refused.
  const std::string& GetError() const { return this->Error; }

private:
  RawAxes Axes{};
  std::uint32_t Buttons = 0;
  int Battery = -1;
  std::string Error;
};

/// Builds the HID reports of a state: a 13-byte combined report, or the
/// two 7-byte split reports; and a button report of n bytes (n in 1..4).
std::vector<std::uint8_t> EncodeHidCombined(const RawAxes& axes);
std::vector<std::uint8_t> EncodeHidTranslation(const RawAxes& axes);
std::vector<std::uint8_t> EncodeHidRotation(const RawAxes& axes);
std::vector<std::uint8_t> EncodeHidButtons(std::uint32_t buttons, int bytes);

//------------------------------------------------------------------------------
/// What a serial decoder found in the bytes it was fed.
struct SerialEvent
{
  enum class Kind
  {
    None,    ///< nothing complete yet
    Motion,  ///< Axes (and, for the Spaceball, PeriodMs)
    Buttons, ///< Buttons
    Banner,  ///< Text: a reset banner or a version reply
    Error,   ///< Text: what was wrong (a device error, a malformed or oversized packet)
  };
  Kind Type = Kind::None;
  RawAxes Axes{};
  double PeriodMs = 0.0;
  std::uint32_t Buttons = 0;
  std::string Text;
};

/// The serial Spaceball models, told apart by their firmware version.
enum class SpaceballModel
{
  Unknown,
  Spaceball2003,
  Spaceball3003,
  Spaceball4000FLX
};
const char* SpaceballModelName(SpaceballModel model);
/// The model a banner's firmware version suggests (2.35/2.62/2.63: 3003,
/// 2.43/2.45: 4000FLX, another version: 2003), Unknown without a version.
SpaceballModel SpaceballModelFromBanner(const std::string& banner);

/// The serial Spaceball 2003/3003/4000FLX stream: packet = type letter, data,
/// CR; 0x0D, 0x11, 0x13 escaped as ^M, ^Q, ^S and ^ as ^^.
class SpaceballDecoder
{
public:
  /// Feeds one byte; returns the event it completes (Kind::None otherwise).
  SerialEvent Feed(std::uint8_t byte);
  /// The longest packet accepted (after unescaping); longer ones are dropped.
  static constexpr std::size_t MaxPacket = 96;
  /// Full deflection, in counts (the Linux driver's declared ranges).
  static constexpr int TranslationFullScale = 8000;
  static constexpr int RotationFullScale = 1600;

private:
  SerialEvent Packet();
  std::vector<std::uint8_t> Buffer;
  bool Escape = false;
  bool Overflow = false;
  bool SawDotButtons = false; // a 4000FLX: its '.' packets replace 'K'
};

/// The Spaceball's initialisation commands: reset, then binary mode,
/// automatic data, keys.
extern const char* const SpaceballResetCommand;
extern const char* const SpaceballSetupCommand;
/// Encodes a D packet (period in 1/16 ms) and a '.' button packet, escaped.
std::vector<std::uint8_t> EncodeSpaceballMotion(const RawAxes& axes, int period16);
std::vector<std::uint8_t> EncodeSpaceballButtons4000(std::uint32_t buttons);

/// The serial Magellan / SpaceMouse Classic stream: lowercase packet letter,
/// nibble characters of "0AB3D56GH9:K<MN?", CR.
class MagellanDecoder
{
public:
  SerialEvent Feed(std::uint8_t byte);
  static constexpr std::size_t MaxPacket = 64;
  /// Nominal full deflection, in counts.
  static constexpr int FullScale = 350;

private:
  SerialEvent Packet();
  std::string Buffer;
  bool Overflow = false;
};

extern const char* const MagellanVersionCommand; ///< "vQ\r": the reply starts with 'v'
extern const char* const MagellanSetupCommands;  ///< "m3\rc3B\r": data mode, settings
std::vector<std::uint8_t> EncodeMagellanMotion(const RawAxes& axes);
std::vector<std::uint8_t> EncodeMagellanButtons(std::uint32_t buttons);

} // namespace devices
} // namespace physcam

#endif
