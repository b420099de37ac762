// SPDX-License-Identifier: BSD-3-Clause
/**
 * physcam-devices: the 6-DOF devices this machine has, live axes and
 * buttons, and recording a session.
 *
 *   physcam-devices --list                  HID devices found, with permission problems
 *   physcam-devices [DEVICE] --show [SEC]   live axes (camera frame) and buttons
 *   physcam-devices [DEVICE] --record FILE [SEC]
 *                                           record a session (for --replay, tests, demos)
 * DEVICE: --serial PORT, --hid PATH or --replay FILE; none: the automatic search.
 */
#include "PhysCamDeviceBackend.h"
#include "vtkSpaceballDevice.h"

#include "vtkNew.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace
{
int Usage(const char* message)
{
  std::fprintf(stderr,
    "physcam-devices: %s\n"
    "usage: physcam-devices --list\n"
    "       physcam-devices [--serial PORT | --hid PATH | --replay FILE] --show [SECONDS]\n"
    "       physcam-devices [--serial PORT | --hid PATH] --record FILE [SECONDS]\n",
    message);
  return 2;
}

int List()
{
  using namespace physcam::devices;
  std::unique_ptr<HidApi> api = MakeHidApi();
  const std::vector<HidDeviceInfo> all = api->Enumerate();
  const std::vector<HidDeviceInfo> found = SixDofDevices(all);
  std::printf(
    "hidapi (%s): %zu HID devices, %zu 6-DOF\n", HidApiBackendName(), all.size(), found.size());
  for (const HidDeviceInfo& d : all)
  {
    const UsbDevice* known = FindUsbDevice(d.VendorId, d.ProductId);
    const bool sixDof = std::any_of(
      found.begin(), found.end(), [&d](const HidDeviceInfo& f) { return f.Path == d.Path; });
    if (!sixDof && !IsBlacklisted(d.VendorId, d.ProductId) && d.VendorId != 0x256f &&
      d.VendorId != 0x046d)
    {
      continue;
    }
    const std::string problem = AccessProblem(d.Path,
      "install Devices/udev/69-physcam.rules (see the README) and plug the device in again");
    std::printf("  %s  %04x:%04x  %-36s %s%s\n", d.Path.c_str(), d.VendorId, d.ProductId,
      known ? known->Model : d.Product.c_str(),
      IsBlacklisted(d.VendorId, d.ProductId) ? "not a 6-DOF device"
        : sixDof                             ? "6-DOF"
                                             : "",
      problem.empty() ? "" : ("  " + problem).c_str());
  }
  std::printf("spacenavd: %s\n",
    HaveSpnav() ? (MakeSpnavBackend()->Open().empty() ? "running" : "not reachable")
                : "not built in");
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkSpaceballDevice> device;
  std::string mode;
  std::string record;
  double seconds = 10.0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--list")
    {
      return List();
    }
    else if (a == "--serial" || a == "--hid" || a == "--replay")
    {
      const char* v = next();
      if (!v)
      {
        return Usage((a + " needs a value").c_str());
      }
      if (a == "--serial")
      {
        device->SetSerialPort(v);
      }
      else if (a == "--hid")
      {
        device->SetHidPath(v);
      }
      else
      {
        device->SetReplayFile(v);
      }
    }
    else if (a == "--show" || a == "--record")
    {
      mode = a;
      if (a == "--record")
      {
        const char* v = next();
        if (!v)
        {
          return Usage("--record needs a file");
        }
        record = v;
      }
      if (i + 1 < argc && argv[i + 1][0] != '-')
      {
        char* end = nullptr;
        seconds = std::strtod(argv[++i], &end);
        if (!end || *end || !(seconds > 0.0) || seconds > 86400.0)
        {
          return Usage("the duration is a number of seconds");
        }
      }
    }
    else if (a == "--help" || a == "-h")
    {
      Usage("6-DOF devices");
      return 0;
    }
    else
    {
      return Usage(("unknown argument " + a).c_str());
    }
  }
  if (mode.empty())
  {
    return Usage("say --list, --show or --record");
  }
  if (!record.empty())
  {
    device->SetRecordFile(record.c_str());
  }
  device->SetAutoConnect(false);
  if (!device->Open())
  {
    std::fprintf(stderr, "physcam-devices: %s\n", device->GetLastMessage());
    return 1;
  }
  std::printf("%s\n", device->GetDeviceName());
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end)
  {
    device->Poll();
    double a[6];
    device->GetAxes(a);
    std::printf("\rT %+6.3f %+6.3f %+6.3f  R %+6.3f %+6.3f %+6.3f  buttons %08x %s", a[0], a[1],
      a[2], a[3], a[4], a[5], device->GetButtons(), device->IsConnected() ? "" : "(disconnected)");
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  }
  std::printf("\n");
  device->Close();
  return 0;
}
