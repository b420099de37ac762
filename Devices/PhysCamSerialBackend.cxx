// SPDX-License-Identifier: BSD-3-Clause
// Serial Spaceball 2003/3003/4000FLX (the paper's device) and Magellan /
// SpaceMouse Classic, through termios.
#include "PhysCamDeviceBackend.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace physcam
{
namespace devices
{

namespace
{
using Clock = std::chrono::steady_clock;

// Every wait of the handshake has a deadline, and every buffer a bound: a
// device that answers with banners without end, floods, or holds the line
// with XOFF makes Open() fail within these, never hang or grow.
constexpr int SpaceballHandshakeMs = 3000; // the whole Spaceball handshake
constexpr int MagellanHandshakeMs = 1500;  // the whole Magellan handshake
constexpr int SendTimeoutMs = 500;         // one command written
constexpr std::size_t MaxPendingEvents = 64;
constexpr std::size_t MaxBannerBytes = 1024;
constexpr int MaxBannerLines = 8;

class SerialBackend : public Backend
{
public:
  SerialBackend(std::string port, SerialProtocol protocol)
    : Port(std::move(port))
    , Protocol(protocol)
  {
  }
  ~SerialBackend() override { this->Close(); }

  const char* Kind() const override { return "serial"; }

  std::string Open() override
  {
    this->Close();
    const int fd = ::open(this->Port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0)
    {
      const int error = errno;
      if (error == EACCES)
      {
        return "cannot open " + this->Port +
          ": permission denied; add yourself to the dialout group (sudo adduser $USER dialout) "
          "and log in again";
      }
      return "cannot open " + this->Port + ": " + std::strerror(error);
    }
    this->Fd = fd;
    if (!isatty(fd))
    {
      this->Close();
      return this->Port + " is not a serial port";
    }
    // Once a protocol answered, it is the one tried when the device comes back.
    std::string why;
    if (this->Protocol != SerialProtocol::Magellan && this->StartSpaceball(why))
    {
      this->Protocol = SerialProtocol::Spaceball;
      return {};
    }
    if (this->Protocol != SerialProtocol::Spaceball && this->StartMagellan(why))
    {
      this->Protocol = SerialProtocol::Magellan;
      return {};
    }
    this->Close();
    return "no " +
      std::string(this->Protocol == SerialProtocol::Spaceball ? "Spaceball"
          : this->Protocol == SerialProtocol::Magellan        ? "Magellan"
                                                              : "Spaceball or Magellan") +
      " answers on " + this->Port + (why.empty() ? "" : " (" + why + ")");
  }

  void Close() override
  {
    if (this->Fd >= 0)
    {
      // Output still queued (a device that holds the line with XOFF) would
      // make close() wait for it to drain: drop it first.
      ::tcflush(this->Fd, TCIOFLUSH);
      ::close(this->Fd);
      this->Fd = -1;
    }
    this->Pending.clear();
  }

  bool IsOpen() const override { return this->Fd >= 0; }

  Reading Read(int timeoutMs) override
  {
    Reading r;
    if (this->Fd < 0)
    {
      r.State = Reading::Result::Gone;
      return r;
    }
    if (this->Pending.empty())
    {
      const int got = this->Fill(timeoutMs);
      if (got < 0)
      {
        this->Close();
        r.State = Reading::Result::Gone;
        r.Message = this->Name + " on " + this->Port + " was disconnected";
        return r;
      }
    }
    if (this->Pending.empty())
    {
      return r;
    }
    const SerialEvent e = this->Pending.front();
    this->Pending.pop_front();
    switch (e.Type)
    {
      case SerialEvent::Kind::Motion:
        r.State = Reading::Result::Data;
        r.HasAxes = true;
        r.Axes = e.Axes;
        break;
      case SerialEvent::Kind::Buttons:
        r.State = Reading::Result::Data;
        r.HasButtons = true;
        r.Buttons = e.Buttons;
        break;
      case SerialEvent::Kind::Error:
        r.State = Reading::Result::Skipped;
        r.Message = this->Port + ": " + e.Text;
        break;
      default:
        r.State = Reading::Result::Skipped;
        break;
    }
    return r;
  }

  std::string DeviceName() const override { return this->Name; }

  void ConfigurePipeline(PipelineSettings& s) const override
  {
    if (this->IsSpaceball)
    {
      s.Frame = DeviceFrame::Spaceball;
      s.TranslationFullScale = SpaceballDecoder::TranslationFullScale;
      s.RotationFullScale = SpaceballDecoder::RotationFullScale;
    }
    else
    {
      s.Frame = DeviceFrame::Magellan;
      s.TranslationFullScale = MagellanDecoder::FullScale;
      s.RotationFullScale = MagellanDecoder::FullScale;
    }
  }

private:
  // 9600 baud raw; the Spaceball 8N1 with XON/XOFF, the Magellan 8N2 with RTS/CTS.
  bool Configure(bool spaceball)
  {
    termios t;
    if (tcgetattr(this->Fd, &t) != 0)
    {
      return false;
    }
    cfmakeraw(&t);
    cfsetispeed(&t, B9600);
    cfsetospeed(&t, B9600);
    t.c_cflag |= CLOCAL | CREAD;
    if (spaceball)
    {
      t.c_cflag &= ~(CSTOPB | CRTSCTS);
      t.c_iflag |= IXON | IXOFF;
    }
    else
    {
      t.c_cflag |= CSTOPB | CRTSCTS;
      t.c_iflag &= ~(IXON | IXOFF);
    }
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    tcflush(this->Fd, TCIOFLUSH);
    return tcsetattr(this->Fd, TCSANOW, &t) == 0;
  }

  // Writes a command within SendTimeoutMs (a line held by XOFF or a full
  // output queue fails it, never blocks).
  bool Send(const char* text)
  {
    const Clock::time_point end = Clock::now() + std::chrono::milliseconds(SendTimeoutMs);
    size_t left = std::strlen(text);
    while (left > 0)
    {
      const ssize_t n = ::write(this->Fd, text, left);
      if (n < 0)
      {
        if ((errno == EAGAIN || errno == EINTR) && Clock::now() < end && !this->StopRequested())
        {
          pollfd p{ this->Fd, POLLOUT, 0 };
          ::poll(&p, 1, 10);
          continue;
        }
        return false;
      }
      text += n;
      left -= static_cast<size_t>(n);
    }
    return true;
  }

  void Queue(const SerialEvent& e)
  {
    this->Pending.push_back(e);
    while (this->Pending.size() > MaxPendingEvents)
    {
      this->Pending.pop_front(); // a flood keeps the newest events, in bounded memory
    }
  }

  // Reads what is there within timeoutMs into Pending; -1 when the port is gone.
  int Fill(int timeoutMs)
  {
    pollfd p{ this->Fd, POLLIN, 0 };
    const int ready = ::poll(&p, 1, timeoutMs);
    if (ready < 0)
    {
      return errno == EINTR ? 0 : -1;
    }
    if (ready == 0)
    {
      return 0;
    }
    std::uint8_t buffer[256];
    const ssize_t n = ::read(this->Fd, buffer, sizeof(buffer));
    if (n < 0)
    {
      return (errno == EAGAIN || errno == EINTR) ? 0 : -1; // EIO: the other end is gone
    }
    if (n == 0)
    {
      return -1; // end of file: the other end closed
    }
    for (ssize_t i = 0; i < n; ++i)
    {
      const SerialEvent e =
        this->IsSpaceball ? this->Spaceball.Feed(buffer[i]) : this->Magellan.Feed(buffer[i]);
      if (e.Type != SerialEvent::Kind::None)
      {
        this->Queue(e);
      }
    }
    return static_cast<int>(n);
  }

  // Waits up to ms, and never past deadline, for an event of the given kind;
  // others are queued (boundedly).
  bool WaitFor(SerialEvent::Kind kind, int ms, Clock::time_point deadline, SerialEvent& found)
  {
    const Clock::time_point end = std::min(deadline, Clock::now() + std::chrono::milliseconds(ms));
    while (Clock::now() < end && !this->StopRequested())
    {
      const int left = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count());
      if (this->Fill(std::max(1, std::min(left, 20))) < 0)
      {
        return false;
      }
      for (auto it = this->Pending.begin(); it != this->Pending.end(); ++it)
      {
        if (it->Type == kind)
        {
          found = *it;
          this->Pending.erase(this->Pending.begin(), it + 1);
          return true;
        }
      }
    }
    return false;
  }

  bool StartSpaceball(std::string& why)
  {
    this->IsSpaceball = true;
    this->Spaceball = SpaceballDecoder();
    if (!this->Configure(true))
    {
      why = "the port refused the Spaceball's settings";
      return false;
    }
    if (!this->Send(SpaceballResetCommand))
    {
      why = "the device does not take the reset command within " +
        std::to_string(SendTimeoutMs) + " ms (the line is held, XOFF?)";
      return false;
    }
    // The reset banner: "@1 ..." then, on most firmware, "@2 Firmware version ...".
    const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(SpaceballHandshakeMs);
    SerialEvent banner;
    if (!this->WaitFor(SerialEvent::Kind::Banner, 2000, deadline, banner))
    {
      why = this->StopRequested() ? "stopped" : "no reset banner within 2 s";
      return false;
    }
    std::string text = banner.Text.substr(0, MaxBannerBytes);
    SerialEvent more;
    int lines = 1;
    while (this->WaitFor(SerialEvent::Kind::Banner, 300, deadline, more))
    {
      if (++lines > MaxBannerLines)
      {
        why = "the device answers the reset with banners without end (more than " +
          std::to_string(MaxBannerLines) + " lines)";
        return false;
      }
      text += "\n" + more.Text.substr(0, MaxBannerBytes - std::min(MaxBannerBytes, text.size()));
    }
    if (this->StopRequested())
    {
      why = "stopped";
      return false;
    }
    this->Model = SpaceballModelFromBanner(text);
    this->Name = SpaceballModelName(this->Model);
    this->Pending.clear();
    if (!this->Send(SpaceballSetupCommand))
    {
      why = "the device does not take commands (the line is held, XOFF?)";
      return false;
    }
    return true;
  }

  bool StartMagellan(std::string& why)
  {
    this->IsSpaceball = false;
    this->Magellan = MagellanDecoder();
    if (!this->Configure(false) || !this->Send(MagellanVersionCommand))
    {
      why = why.empty() ? "the port refused the Magellan's settings or its version request"
                        : why + "; the Magellan's version request was not taken";
      return false;
    }
    const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(MagellanHandshakeMs);
    SerialEvent version;
    if (!this->WaitFor(SerialEvent::Kind::Banner, 1000, deadline, version))
    {
      why = why.empty() ? "no version reply within 1 s" : why + "; no Magellan version reply";
      return false;
    }
    // The reply names the device ("vMAGELLAN Version 5.79 ...", "vMagellan
    // Version 6.70 3Dconnexion ..."): a line that merely starts with 'v' (the
    // tail of another device's banner, cut by the flush) is no Magellan.
    std::string reply = version.Text.substr(0, 80);
    std::string lower = reply;
    std::transform(lower.begin(), lower.end(), lower.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower.find("magellan") == std::string::npos &&
      lower.find("space mouse") == std::string::npos &&
      lower.find("spacemouse") == std::string::npos)
    {
      why = (why.empty() ? "" : why + "; ") + "the reply to the Magellan's version request ('" +
        reply + "') names no Magellan";
      return false;
    }
    this->Name = "Magellan";
    this->Pending.clear();
    if (!this->Send(MagellanSetupCommands))
    {
      why = "the Magellan does not take its setup commands (the line is held)";
      return false;
    }
    return true;
  }

  std::string Port;
  SerialProtocol Protocol;
  int Fd = -1;
  bool IsSpaceball = true;
  SpaceballModel Model = SpaceballModel::Unknown;
  std::string Name = "serial device";
  SpaceballDecoder Spaceball;
  MagellanDecoder Magellan;
  std::deque<SerialEvent> Pending;
};
} // namespace

std::unique_ptr<Backend> MakeSerialBackend(const std::string& port, SerialProtocol protocol)
{
  return std::unique_ptr<Backend>(new SerialBackend(port, protocol));
}

} // namespace devices
} // namespace physcam
