// SPDX-License-Identifier: BSD-3-Clause
// A serial 6-DOF device played through a pseudo-terminal pair: the backend
// opens a stable path (a symbolic link to the pty's slave side), the
// emulator answers the handshake and streams motion and buttons from the
// master side. Unplug closes the master (the slave then reads EIO); Plug
// makes a new pty and points the link at it.
#ifndef PhysCamSerialEmulator_h
#define PhysCamSerialEmulator_h

#include "PhysCamDeviceProtocols.h"

#include <atomic>
#include <chrono>
#include <fcntl.h>
#include <mutex>
#include <poll.h>
#include <pty.h>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

class SerialEmulator
{
public:
  enum class Model
  {
    Spaceball4000,
    Magellan
  };

  /// How the device behaves: as a device should, or as a broken one does.
  enum class Behaviour
  {
    Normal,
    EndlessBanners, ///< answers a reset with banner lines that never end
    HoldsTheLine,   ///< answers the reset, then sends XOFF and never XON: the host cannot write
    Floods          ///< streams motion packets as fast as the line takes them, from the start
  };
  void SetBehaviour(Behaviour b) { this->Mode = b; }

  SerialEmulator(Model model, std::string link)
    : Kind(model)
    , Link(std::move(link))
  {
  }
  ~SerialEmulator() { this->Unplug(); }

  /// A new pty, the link pointed at its slave, and the device thread.
  bool Plug()
  {
    this->Unplug();
    int master = -1;
    int slave = -1;
    char name[256];
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0)
    {
      return false;
    }
    // The slave stays open here too, so that the master never reads EIO while
    // the backend closes and reopens its side.
    this->Slave = slave;
    this->Master = master;
    ::unlink(this->Link.c_str());
    if (::symlink(name, this->Link.c_str()) != 0)
    {
      return false;
    }
    this->HandshakeCount = 0;
    this->Running = true;
    this->Thread = std::thread([this]() { this->Serve(); });
    return true;
  }

  /// The device goes away: the master is closed, the backend reads EIO.
  void Unplug()
  {
    this->Running = false;
    if (this->Thread.joinable())
    {
      this->Thread.join();
    }
    if (this->Master >= 0)
    {
      ::close(this->Master);
      this->Master = -1;
    }
    if (this->Slave >= 0)
    {
      ::close(this->Slave);
      this->Slave = -1;
    }
  }

  void SetState(const physcam::devices::RawAxes& axes, std::uint32_t buttons)
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    this->Axes = axes;
    this->Buttons = buttons;
    this->ButtonsDirty = true;
  }

  /// Bytes the device streams after the handshake, as they are (garbage tests).
  void Inject(const std::string& bytes)
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    this->Extra += bytes;
  }

  int Handshakes() const { return this->HandshakeCount; }

private:
  void Send(const std::string& s) const
  {
    size_t done = 0;
    while (done < s.size())
    {
      const ssize_t n = ::write(this->Master, s.data() + done, s.size() - done);
      if (n <= 0)
      {
        return;
      }
      done += static_cast<size_t>(n);
    }
  }

  // Writes what the line takes now, without waiting (a flood never blocks the emulator).
  void SendSome(const std::string& s) const
  {
    pollfd p{ this->Master, POLLOUT, 0 };
    if (::poll(&p, 1, 1) > 0)
    {
      const int flags = ::fcntl(this->Master, F_GETFL);
      ::fcntl(this->Master, F_SETFL, flags | O_NONBLOCK);
      const ssize_t n = ::write(this->Master, s.data(), s.size());
      (void)n;
      ::fcntl(this->Master, F_SETFL, flags);
    }
  }

  // Reads and forgets what the host sent (so that its writes never fill the line).
  void DrainHost() const
  {
    pollfd p{ this->Master, POLLIN, 0 };
    while (::poll(&p, 1, 0) > 0 && (p.revents & POLLIN))
    {
      char buffer[256];
      if (::read(this->Master, buffer, sizeof(buffer)) <= 0)
      {
        return;
      }
    }
  }

  void Serve()
  {
    std::string heard;
    bool streaming = false;
    auto next = std::chrono::steady_clock::now();
    while (this->Running)
    {
      if (this->Mode == Behaviour::Floods)
      {
        const std::vector<std::uint8_t> packet =
          physcam::devices::EncodeSpaceballMotion(this->Axes, 128);
        std::string out;
        for (int i = 0; i < 64; ++i)
        {
          out.append(packet.begin(), packet.end());
        }
        this->SendSome(out);
        this->DrainHost();
        continue;
      }
      // Commands from the host.
      pollfd p{ this->Master, POLLIN, 0 };
      if (::poll(&p, 1, 2) > 0 && (p.revents & POLLIN))
      {
        char buffer[256];
        const ssize_t n = ::read(this->Master, buffer, sizeof(buffer));
        if (n > 0)
        {
          heard.append(buffer, static_cast<size_t>(n));
        }
      }
      if (this->Kind == Model::Spaceball4000)
      {
        if (heard.find("@RESET\r") != std::string::npos)
        {
          heard.erase(0, heard.find("@RESET\r") + 7);
          streaming = false;
          this->Send("@1 Spaceball alive and well after a reset.\r"
                     "@2 Firmware version 2.43 created on 25-Feb-1999.\r");
          if (this->Mode == Behaviour::HoldsTheLine)
          {
            // XOFF once the host has set up its flow control: it must not
            // send again until XON, which never comes.
            this->Send("\x13");
          }
          while (this->Mode == Behaviour::EndlessBanners && this->Running)
          {
            this->SendSome("@2 Firmware version 2.43 created on 25-Feb-1999.\r");
            this->DrainHost();
          }
        }
        if (heard.find("MSSV\r") != std::string::npos)
        {
          heard.clear();
          streaming = true;
          ++this->HandshakeCount;
        }
      }
      else
      {
        if (heard.find("vQ\r") != std::string::npos)
        {
          heard.erase(0, heard.find("vQ\r") + 3);
          streaming = false;
          this->Send("vMagellan Version 6.70 3Dconnexion GmbH 05/11/00\r");
        }
        if (heard.find("m3\r") != std::string::npos)
        {
          heard.clear();
          streaming = true;
          ++this->HandshakeCount;
        }
      }
      if (!streaming || std::chrono::steady_clock::now() < next)
      {
        continue;
      }
      next += std::chrono::milliseconds(8);
      std::string out;
      {
        std::lock_guard<std::mutex> guard(this->Lock);
        std::vector<std::uint8_t> packet = this->Kind == Model::Spaceball4000
          ? physcam::devices::EncodeSpaceballMotion(this->Axes, 128)
          : physcam::devices::EncodeMagellanMotion(this->Axes);
        out.assign(packet.begin(), packet.end());
        if (this->ButtonsDirty)
        {
          this->ButtonsDirty = false;
          packet = this->Kind == Model::Spaceball4000
            ? physcam::devices::EncodeSpaceballButtons4000(this->Buttons)
            : physcam::devices::EncodeMagellanButtons(this->Buttons);
          out.append(packet.begin(), packet.end());
        }
        out += this->Extra;
        this->Extra.clear();
      }
      this->Send(out);
    }
  }

  Model Kind;
  std::atomic<Behaviour> Mode{ Behaviour::Normal };
  std::string Link;
  int Master = -1;
  int Slave = -1;
  std::atomic<bool> Running{ false };
  std::atomic<int> HandshakeCount{ 0 };
  std::thread Thread;
  std::mutex Lock;
  physcam::devices::RawAxes Axes{};
  std::uint32_t Buttons = 0;
  bool ButtonsDirty = false;
  std::string Extra;
};

#endif
