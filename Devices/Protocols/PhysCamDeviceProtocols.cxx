// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamDeviceProtocols.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace physcam
{
namespace devices
{

namespace
{
const std::vector<const char*> TwoButtons = { "Left", "Right" };
// SpaceMouse Pro: bits 0 Menu, 1 Fit, 2 Top, 4 Right, 5 Front, 8 Roll,
// 12-15 keys 1-4, 22 Esc, 23 Alt, 24 Shift, 25 Ctrl, 26 Lock.
const std::vector<const char*> ProButtons = { "Menu", "Fit", "Top", nullptr, "Right", "Front",
  nullptr, nullptr, "Roll", nullptr, nullptr, nullptr, "1", "2", "3", "4", nullptr, nullptr,
  nullptr, nullptr, nullptr, nullptr, "Esc", "Alt", "Shift", "Ctrl", "Lock" };
const std::vector<const char*> NoNames;
} // namespace

const std::vector<UsbDevice>& UsbDevices()
{
  static const std::vector<UsbDevice> devices = {
    { 0x046d, 0xc603, "SpaceMouse Plus XT", ReportLayout::Split, NoNames },
    { 0x046d, 0xc605, "CadMan", ReportLayout::Split, NoNames },
    { 0x046d, 0xc606, "SpaceMouse Classic", ReportLayout::Split, NoNames },
    { 0x046d, 0xc621, "Spaceball 5000 USB", ReportLayout::Split, NoNames },
    { 0x046d, 0xc623, "SpaceTraveller", ReportLayout::Split, NoNames },
    { 0x046d, 0xc625, "SpacePilot", ReportLayout::Split, NoNames },
    { 0x046d, 0xc626, "SpaceNavigator", ReportLayout::Split, TwoButtons },
    { 0x046d, 0xc627, "SpaceExplorer", ReportLayout::Split, NoNames },
    { 0x046d, 0xc628, "SpaceNavigator for Notebooks", ReportLayout::Split, TwoButtons },
    { 0x046d, 0xc629, "SpacePilot Pro", ReportLayout::Split, NoNames },
    { 0x046d, 0xc62b, "SpaceMouse Pro", ReportLayout::Split, ProButtons },
    { 0x256f, 0xc62e, "SpaceMouse Wireless (cable)", ReportLayout::Combined, TwoButtons },
    { 0x256f, 0xc62f, "SpaceMouse Wireless (receiver)", ReportLayout::Combined, TwoButtons },
    { 0x256f, 0xc631, "SpaceMouse Pro Wireless (cable)", ReportLayout::Combined, ProButtons },
    { 0x256f, 0xc632, "SpaceMouse Pro Wireless (receiver)", ReportLayout::Combined, ProButtons },
    { 0x256f, 0xc633, "SpaceMouse Enterprise", ReportLayout::Combined, NoNames },
    { 0x256f, 0xc635, "SpaceMouse Compact", ReportLayout::Either, TwoButtons },
    { 0x256f, 0xc638, "SpaceMouse Pro Wireless (Bluetooth)", ReportLayout::Combined, ProButtons },
    { 0x256f, 0xc63a, "SpaceMouse Wireless (Bluetooth)", ReportLayout::Combined, TwoButtons },
    { 0x256f, 0xc652, "Universal Receiver", ReportLayout::Combined, NoNames },
  };
  return devices;
}

const UsbDevice* FindUsbDevice(std::uint16_t vendorId, std::uint16_t productId)
{
  for (const UsbDevice& d : UsbDevices())
  {
    if (d.VendorId == vendorId && d.ProductId == productId)
    {
      return &d;
    }
  }
  return nullptr;
}

bool IsBlacklisted(std::uint16_t vendorId, std::uint16_t productId)
{
  if (vendorId != 0x256f)
  {
    return false;
  }
  static const std::uint16_t notSixDof[] = { 0xc650, 0xc651, 0xc654, 0xc655, 0xc656, 0xc657, 0xc658,
    0xc664, 0xc665, 0xc668, 0xc62c, 0xc641 };
  return std::find(std::begin(notSixDof), std::end(notSixDof), productId) != std::end(notSixDof);
}

//------------------------------------------------------------------------------
namespace
{
int Int16LE(const std::uint8_t* p)
{
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(p[0] | (p[1] << 8)));
}

int ClampHid(int v)
{
  return std::max(-HidAxisLimit, std::min(HidAxisLimit, v));
}

void PutInt16LE(std::vector<std::uint8_t>& out, int v)
{
  const auto u =
    static_cast<std::uint16_t>(static_cast<std::int16_t>(std::max(-32768, std::min(32767, v))));
  out.push_back(static_cast<std::uint8_t>(u & 0xff));
  out.push_back(static_cast<std::uint8_t>(u >> 8));
}
} // namespace

HidReport HidDecoder::Decode(const std::uint8_t* data, std::size_t length)
{
  this->Error.clear();
  if (!data || length == 0)
  {
    this->Error = "an empty report";
    return HidReport::Refused;
  }
  const int id = data[0];
  switch (id)
  {
    case 0x01:
      if (length >= 13)
      {
        for (int i = 0; i < 6; ++i)
        {
          this->Axes[i] = ClampHid(Int16LE(data + 1 + 2 * i));
        }
        return HidReport::Motion;
      }
      if (length >= 7)
      {
        for (int i = 0; i < 3; ++i)
        {
          this->Axes[i] = ClampHid(Int16LE(data + 1 + 2 * i));
        }
        return HidReport::Translation;
      }
      this->Error =
        "a truncated motion report (" + std::to_string(length) + " bytes, 7 or 13 expected)";
      return HidReport::Refused;
    case 0x02:
      if (length >= 7)
      {
        for (int i = 0; i < 3; ++i)
        {
          this->Axes[3 + i] = ClampHid(Int16LE(data + 1 + 2 * i));
        }
        return HidReport::Rotation;
      }
      this->Error =
        "a truncated rotation report (" + std::to_string(length) + " bytes, 7 expected)";
      return HidReport::Refused;
    case 0x03:
    {
      if (length < 2)
      {
        this->Error = "a button report without buttons";
        return HidReport::Refused;
      }
      std::uint32_t buttons = 0;
      for (std::size_t i = 1; i < length && i <= 4; ++i)
      {
        buttons |= static_cast<std::uint32_t>(data[i]) << (8 * (i - 1));
      }
      this->Buttons = buttons;
      return HidReport::Buttons;
    }
    case 0x17:
      if (length < 2)
      {
        this->Error = "a truncated battery report";
        return HidReport::Refused;
      }
      this->Battery = std::min<int>(100, data[1]);
      return HidReport::Battery;
    case 0x04:
      return HidReport::Ignored; // the LED's state echoed back
    default:
      this->Error = "an unknown report id " + std::to_string(id);
      return HidReport::Refused;
  }
}

std::vector<std::uint8_t> EncodeHidCombined(const RawAxes& axes)
{
  std::vector<std::uint8_t> out = { 0x01 };
  for (int v : axes)
  {
    PutInt16LE(out, v);
  }
  return out;
}

std::vector<std::uint8_t> EncodeHidTranslation(const RawAxes& axes)
{
  std::vector<std::uint8_t> out = { 0x01 };
  for (int i = 0; i < 3; ++i)
  {
    PutInt16LE(out, axes[i]);
  }
  return out;
}

std::vector<std::uint8_t> EncodeHidRotation(const RawAxes& axes)
{
  std::vector<std::uint8_t> out = { 0x02 };
  for (int i = 3; i < 6; ++i)
  {
    PutInt16LE(out, axes[i]);
  }
  return out;
}

std::vector<std::uint8_t> EncodeHidButtons(std::uint32_t buttons, int bytes)
{
  std::vector<std::uint8_t> out = { 0x03 };
  for (int i = 0; i < std::max(1, std::min(4, bytes)); ++i)
  {
    out.push_back(static_cast<std::uint8_t>((buttons >> (8 * i)) & 0xff));
  }
  return out;
}

//------------------------------------------------------------------------------
const char* const SpaceballResetCommand = "\r@RESET\r";
const char* const SpaceballSetupCommand = "\rCB\rMSSV\rk\r";

const char* SpaceballModelName(SpaceballModel model)
{
  switch (model)
  {
    case SpaceballModel::Spaceball2003:
      return "Spaceball 2003";
    case SpaceballModel::Spaceball3003:
      return "Spaceball 3003";
    case SpaceballModel::Spaceball4000FLX:
      return "Spaceball 4000FLX";
    case SpaceballModel::Unknown:
      break;
  }
  return "Spaceball";
}

SpaceballModel SpaceballModelFromBanner(const std::string& banner)
{
  const std::string key = "Firmware version ";
  const size_t at = banner.find(key);
  if (at == std::string::npos)
  {
    return SpaceballModel::Unknown;
  }
  std::string version;
  for (size_t i = at + key.size(); i < banner.size() &&
       (std::isdigit(static_cast<unsigned char>(banner[i])) || banner[i] == '.');
       ++i)
  {
    version += banner[i];
  }
  if (version == "2.35" || version == "2.62" || version == "2.63")
  {
    return SpaceballModel::Spaceball3003;
  }
  if (version == "2.43" || version == "2.45")
  {
    return SpaceballModel::Spaceball4000FLX;
  }
  return version.empty() ? SpaceballModel::Unknown : SpaceballModel::Spaceball2003;
}

SerialEvent SpaceballDecoder::Feed(std::uint8_t byte)
{
  if (this->Escape)
  {
    this->Escape = false;
    // ^^ is ^; ^M, ^Q, ^S (and any other) are the control character byte & 0x1F.
    byte = byte == '^' ? static_cast<std::uint8_t>('^') : static_cast<std::uint8_t>(byte & 0x1F);
  }
  else if (byte == '^')
  {
    this->Escape = true;
    return {};
  }
  else if (byte == '\r')
  {
    if (this->Overflow)
    {
      this->Overflow = false;
      this->Buffer.clear();
      SerialEvent e;
      e.Type = SerialEvent::Kind::Error;
      e.Text = "a Spaceball packet longer than " + std::to_string(MaxPacket) + " bytes was dropped";
      return e;
    }
    SerialEvent e = this->Packet();
    this->Buffer.clear();
    return e;
  }
  else if (byte == 0x11 || byte == 0x13)
  {
    return {}; // XON / XOFF flow control
  }
  if (this->Buffer.size() >= MaxPacket)
  {
    this->Overflow = true;
    return {};
  }
  this->Buffer.push_back(byte);
  return {};
}

SerialEvent SpaceballDecoder::Packet()
{
  SerialEvent e;
  const std::vector<std::uint8_t>& b = this->Buffer;
  if (b.empty())
  {
    return e;
  }
  auto be16 = [&b](size_t i)
  { return static_cast<std::int16_t>(static_cast<std::uint16_t>((b[i] << 8) | b[i + 1])); };
  switch (b[0])
  {
    case 'D':
      if (b.size() < 15)
      {
        e.Type = SerialEvent::Kind::Error;
        e.Text = "a truncated Spaceball motion packet (" + std::to_string(b.size()) +
          " bytes, 15 expected)";
        return e;
      }
      e.Type = SerialEvent::Kind::Motion;
      e.PeriodMs = static_cast<std::uint16_t>((b[1] << 8) | b[2]) / 16.0;
      for (int i = 0; i < 6; ++i)
      {
        e.Axes[i] = be16(3 + 2 * i);
      }
      return e;
    case 'K':
      if (this->SawDotButtons)
      {
        return e; // a 4000FLX sends both; its '.' packets are the ones to use
      }
      if (b.size() < 3)
      {
        break;
      }
      e.Type = SerialEvent::Kind::Buttons;
      // b1 bits 0-3: buttons 0-3; b1 bits 4-5 (3003 left/right): buttons 0-1;
      // b0 bits 0-2: buttons 4-6; b0 bit 4 (2003 pick): button 7.
      e.Buttons =
        (b[2] & 0x0F) | ((b[2] >> 4) & 0x03) | ((b[1] & 0x07) << 4) | (((b[1] >> 4) & 0x01) << 7);
      return e;
    case '.':
      if (b.size() < 3)
      {
        break;
      }
      this->SawDotButtons = true;
      e.Type = SerialEvent::Kind::Buttons;
      // b1 bits 0-5: buttons 0-5; b1 bit 7: button 6; b0 bits 0-4: buttons 7-11.
      e.Buttons = (b[2] & 0x3F) | (((b[2] >> 7) & 0x01) << 6) |
        (static_cast<std::uint32_t>(b[1] & 0x1F) << 7);
      return e;
    case '@':
      e.Type = SerialEvent::Kind::Banner;
      e.Text.assign(b.begin(), b.end());
      return e;
    case 'E':
      e.Type = SerialEvent::Kind::Error;
      e.Text = "the Spaceball reports an error";
      return e;
    case '?':
      e.Type = SerialEvent::Kind::Error;
      e.Text = "the Spaceball did not understand a command";
      return e;
    default:
      break;
  }
  e.Type = SerialEvent::Kind::Error;
  e.Text = std::string("a malformed Spaceball packet (type ") +
    (std::isprint(b[0]) ? std::string(1, static_cast<char>(b[0])) : "0x" + std::to_string(b[0])) +
    ", " + std::to_string(b.size()) + " bytes)";
  return e;
}

namespace
{
void PutEscaped(std::vector<std::uint8_t>& out, std::uint8_t byte)
{
  if (byte == 0x0D || byte == 0x11 || byte == 0x13)
  {
    out.push_back('^');
    out.push_back(static_cast<std::uint8_t>(byte | 0x40)); // ^M, ^Q, ^S
  }
  else if (byte == '^')
  {
    out.push_back('^');
    out.push_back('^');
  }
  else
  {
    out.push_back(byte);
  }
}
} // namespace

std::vector<std::uint8_t> EncodeSpaceballMotion(const RawAxes& axes, int period16)
{
  std::vector<std::uint8_t> out = { 'D' };
  const auto period = static_cast<std::uint16_t>(std::max(0, std::min(65535, period16)));
  PutEscaped(out, static_cast<std::uint8_t>(period >> 8));
  PutEscaped(out, static_cast<std::uint8_t>(period & 0xff));
  for (int v : axes)
  {
    const auto u =
      static_cast<std::uint16_t>(static_cast<std::int16_t>(std::max(-32768, std::min(32767, v))));
    PutEscaped(out, static_cast<std::uint8_t>(u >> 8));
    PutEscaped(out, static_cast<std::uint8_t>(u & 0xff));
  }
  out.push_back('\r');
  return out;
}

std::vector<std::uint8_t> EncodeSpaceballButtons4000(std::uint32_t buttons)
{
  const auto b1 = static_cast<std::uint8_t>((buttons & 0x3F) | (((buttons >> 6) & 0x01) << 7));
  const auto b0 = static_cast<std::uint8_t>((buttons >> 7) & 0x1F);
  std::vector<std::uint8_t> out = { '.' };
  PutEscaped(out, b0);
  PutEscaped(out, b1);
  out.push_back('\r');
  return out;
}

//------------------------------------------------------------------------------
namespace
{
const char* const Nibbles = "0AB3D56GH9:K<MN?";

// The nibble a character carries, or -1 when it is not one of the alphabet.
int NibbleOf(char c)
{
  const char* at = std::strchr(Nibbles, c);
  return c != '\0' && at ? static_cast<int>(at - Nibbles) : -1;
}
} // namespace

const char* const MagellanVersionCommand = "vQ\r";
const char* const MagellanSetupCommands = "m3\rc3B\r";

SerialEvent MagellanDecoder::Feed(std::uint8_t byte)
{
  if (byte == '\r')
  {
    SerialEvent e;
    if (this->Overflow)
    {
      e.Type = SerialEvent::Kind::Error;
      e.Text = "a Magellan packet longer than " + std::to_string(MaxPacket) + " bytes was dropped";
    }
    else
    {
      e = this->Packet();
    }
    this->Overflow = false;
    this->Buffer.clear();
    return e;
  }
  if (byte == 0x11 || byte == 0x13)
  {
    return {};
  }
  if (this->Buffer.size() >= MaxPacket)
  {
    this->Overflow = true;
    return {};
  }
  this->Buffer.push_back(static_cast<char>(byte));
  return {};
}

SerialEvent MagellanDecoder::Packet()
{
  SerialEvent e;
  const std::string& b = this->Buffer;
  if (b.empty())
  {
    return e;
  }
  auto nibbles = [&b](size_t from, size_t count, std::uint32_t& value)
  {
    value = 0;
    for (size_t i = 0; i < count; ++i)
    {
      const int n = NibbleOf(b[from + i]);
      if (n < 0)
      {
        return false;
      }
      value = (value << 4) | static_cast<std::uint32_t>(n);
    }
    return true;
  };
  switch (b[0])
  {
    case 'd':
    {
      if (b.size() != 25)
      {
        e.Type = SerialEvent::Kind::Error;
        e.Text =
          "a Magellan motion packet of " + std::to_string(b.size()) + " characters (25 expected)";
        return e;
      }
      for (int i = 0; i < 6; ++i)
      {
        std::uint32_t v;
        if (!nibbles(1 + 4 * i, 4, v))
        {
          e.Type = SerialEvent::Kind::Error;
          e.Text = "a Magellan motion packet with a character that is not a nibble";
          return e;
        }
        e.Axes[i] = static_cast<int>(v) - 32768;
      }
      e.Type = SerialEvent::Kind::Motion;
      return e;
    }
    case 'k':
    {
      std::uint32_t n0;
      std::uint32_t n1;
      std::uint32_t n2;
      if (b.size() != 4 || !nibbles(1, 1, n0) || !nibbles(2, 1, n1) || !nibbles(3, 1, n2))
      {
        e.Type = SerialEvent::Kind::Error;
        e.Text = "a malformed Magellan button packet";
        return e;
      }
      e.Type = SerialEvent::Kind::Buttons;
      e.Buttons = n0 | (n1 << 4) | (n2 << 8);
      return e;
    }
    case 'v':
      e.Type = SerialEvent::Kind::Banner;
      e.Text = b;
      return e;
    case 'e':
      e.Type = SerialEvent::Kind::Error;
      e.Text = "the Magellan reports an error";
      return e;
    case 'm':
    case 'c':
    case 'n':
    case 'q':
    case 'z':
      return e; // echoes of the setup commands
    default:
      break;
  }
  e.Type = SerialEvent::Kind::Error;
  e.Text = "a malformed Magellan packet (" + std::to_string(b.size()) + " characters)";
  return e;
}

std::vector<std::uint8_t> EncodeMagellanMotion(const RawAxes& axes)
{
  std::vector<std::uint8_t> out = { 'd' };
  for (int v : axes)
  {
    const auto u = static_cast<std::uint32_t>(std::max(0, std::min(65535, v + 32768)));
    for (int shift = 12; shift >= 0; shift -= 4)
    {
      out.push_back(static_cast<std::uint8_t>(Nibbles[(u >> shift) & 0xF]));
    }
  }
  out.push_back('\r');
  return out;
}

std::vector<std::uint8_t> EncodeMagellanButtons(std::uint32_t buttons)
{
  return { 'k', static_cast<std::uint8_t>(Nibbles[buttons & 0xF]),
    static_cast<std::uint8_t>(Nibbles[(buttons >> 4) & 0xF]),
    static_cast<std::uint8_t>(Nibbles[(buttons >> 8) & 0xF]), '\r' };
}

} // namespace devices
} // namespace physcam
