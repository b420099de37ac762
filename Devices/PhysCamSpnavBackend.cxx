// SPDX-License-Identifier: BSD-3-Clause
// spacenavd through libspnav: the daemon's socket, a dropped connection
// detected and reported as gone (the device retries).
#include "PhysCamDeviceBackend.h"

#ifdef PHYSCAM_HAVE_SPNAV
#include <spnav.h>

#include <cstdlib>
#include <poll.h>
#include <sys/socket.h>
#endif

namespace physcam
{
namespace devices
{

#ifdef PHYSCAM_HAVE_SPNAV
namespace
{
// libspnav keeps one connection per process.
class SpnavBackend : public Backend
{
public:
  ~SpnavBackend() override { this->Close(); }

  const char* Kind() const override { return "spacenavd"; }

  std::string Open() override
  {
    this->Close();
    if (spnav_open() == -1)
    {
      const char* socket = std::getenv("SPNAV_SOCKET");
      return std::string("cannot reach spacenavd at ") + (socket ? socket : "/var/run/spnav.sock") +
        ": is the daemon running? (sudo systemctl start spacenavd)";
    }
    this->Connected = true;
    return {};
  }

  void Close() override
  {
    if (this->Connected)
    {
      spnav_close();
      this->Connected = false;
    }
  }

  bool IsOpen() const override { return this->Connected; }

  Reading Read(int timeoutMs) override
  {
    Reading r;
    if (!this->Connected)
    {
      r.State = Reading::Result::Gone;
      return r;
    }
    const int fd = spnav_fd();
    pollfd p{ fd, POLLIN, 0 };
    const int ready = ::poll(&p, 1, timeoutMs);
    if (ready <= 0)
    {
      return r;
    }
    // A readable socket with nothing to read is a daemon that went away.
    char probe;
    if ((p.revents & (POLLHUP | POLLERR)) != 0 ||
      ::recv(fd, &probe, 1, MSG_PEEK | MSG_DONTWAIT) == 0)
    {
      this->Close();
      r.State = Reading::Result::Gone;
      r.Message = "the connection to spacenavd was lost";
      return r;
    }
    spnav_event e;
    const int type = spnav_poll_event(&e);
    if (type == SPNAV_EVENT_MOTION)
    {
      r.State = Reading::Result::Data;
      r.HasAxes = true;
      r.Axes = { e.motion.x, e.motion.y, e.motion.z, e.motion.rx, e.motion.ry, e.motion.rz };
    }
    else if (type == SPNAV_EVENT_BUTTON)
    {
      if (e.button.bnum >= 0 && e.button.bnum < 32)
      {
        const std::uint32_t bit = 1u << e.button.bnum;
        this->Buttons = e.button.press ? (this->Buttons | bit) : (this->Buttons & ~bit);
      }
      r.State = Reading::Result::Data;
      r.HasButtons = true;
      r.Buttons = this->Buttons;
    }
    else
    {
      r.State = Reading::Result::Skipped;
    }
    return r;
  }

  std::string DeviceName() const override { return "spacenavd"; }

  void ConfigurePipeline(PipelineSettings& s) const override
  {
    // spacenavd's frame is the serial Spaceball's: x right, y up, z away; USB
    // devices arrive scaled to about ±500.
    s.Frame = DeviceFrame::Spaceball;
    s.TranslationFullScale = 500;
    s.RotationFullScale = 500;
  }

private:
  bool Connected = false;
  std::uint32_t Buttons = 0;
};
} // namespace

std::unique_ptr<Backend> MakeSpnavBackend()
{
  return std::unique_ptr<Backend>(new SpnavBackend);
}

bool HaveSpnav()
{
  return true;
}
#else
std::unique_ptr<Backend> MakeSpnavBackend()
{
  return nullptr;
}

bool HaveSpnav()
{
  return false;
}
#endif

} // namespace devices
} // namespace physcam
