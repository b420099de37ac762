// SPDX-License-Identifier: BSD-3-Clause
// physcam-hid-replay: HID reports replayed on the desktop's path, for the
// web view's WebHID check. It reads a trace of what a host did (the web
// view writes one with --trace, and the test turns it into these lines):
//   parameters FILE              the parameters the host's controller had
//   camera PX PY PZ FX FY FZ UX UY UZ ANGLE   its camera when it began
//   device VID PID NAME          the HID device's ids and name
//   profile FILE                 the device's profile (optional)
//   hid T ID HEX                 a report made at T (steady clock, s)
//   advance T STEPS PX PY PZ FX FY FZ UX UY UZ   the clock advanced to T:
//                                the step count and the camera it gave
//   clock                        the host started the controller's clock
//   rest                         the host found the camera at rest
// The reports go through the HID backend from hidapi's seam (each read
// gives the next report, with the time it was made), the device's reader
// thread and its input pipeline; a controller with the same parameters,
// camera and clock calls as the host's moves a camera, and after each
// advance its step count and camera are compared with the host's, bit for
// bit. Prints "same N advances" and exits 0, or names the first difference.
#include "PhysCamDeviceBackend.h"
#include "RecordedHid.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPhysicalCameraController.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkRenderer.h"
#include "vtkSpaceballDevice.h"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{

std::vector<std::uint8_t> Bytes(int id, const std::string& hex)
{
  std::vector<std::uint8_t> out;
  if (id != 0)
  {
    out.push_back(static_cast<std::uint8_t>(id));
  }
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2)
  {
    out.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

int Fail(int line, const std::string& what)
{
  std::cerr << "physcam-hid-replay: line " << line << ": " << what << "\n";
  return 1;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: physcam-hid-replay TRACE\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in)
  {
    std::cerr << "physcam-hid-replay: cannot read " << argv[1] << "\n";
    return 2;
  }
  auto hid = std::make_shared<RecordedHid>();
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPhysicalCameraController> controller;
  controller->SetAutoCharacteristicLength(false);
  controller->SetDefaultRenderer(renderer);
  vtkNew<vtkSpaceballDevice> device;
  device->SetUseSpacenavd(false);
  device->SetUseProfiles(false);
  device->SetAutoConnect(false);
  device->SetHidApi(hid);
  std::string profile;
  bool open = false;
  int advances = 0;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line)
  {
    std::istringstream words(text);
    std::string op;
    words >> op;
    if (op == "parameters")
    {
      std::string file;
      words >> file;
      if (!controller->GetParameters()->Load(file.c_str()))
      {
        return Fail(line, "cannot load the parameters " + file);
      }
    }
    else if (op == "camera")
    {
      double p[3], f[3], u[3], angle;
      words >> p[0] >> p[1] >> p[2] >> f[0] >> f[1] >> f[2] >> u[0] >> u[1] >> u[2] >> angle;
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetPosition(p);
      camera->SetFocalPoint(f);
      camera->SetViewUp(u);
      camera->SetViewAngle(angle);
    }
    else if (op == "device")
    {
      int vid = 0, pid = 0;
      words >> vid >> pid;
      std::getline(words >> std::ws, hid->Info.Product);
      hid->Info.VendorId = static_cast<std::uint16_t>(vid);
      hid->Info.ProductId = static_cast<std::uint16_t>(pid);
    }
    else if (op == "profile")
    {
      words >> profile;
    }
    else if (op == "hid")
    {
      if (!open)
      {
        if (!device->Open())
        {
          return Fail(line, std::string("the device does not open: ") + device->GetLastError());
        }
        if (!profile.empty() && !device->LoadProfile(profile.c_str()))
        {
          return Fail(line, "cannot load the profile " + profile);
        }
        controller->AddInputSource(device);
        open = true;
      }
      double t = 0.0;
      int id = 0;
      std::string hex;
      words >> t >> id >> hex;
      if (!hid->Play(Bytes(id, hex), t))
      {
        return Fail(line, "the reader took no report for 5 s");
      }
      device->Poll();
      controller->StartClockAt(t);
    }
    else if (op == "advance")
    {
      double t = 0.0;
      long long steps = 0;
      double want[9];
      words >> t >> steps;
      for (double& w : want)
      {
        words >> w;
      }
      device->Poll();
      controller->AdvanceRealTimeTo(t);
      ++advances;
      vtkCamera* camera = renderer->GetActiveCamera();
      double got[9];
      camera->GetPosition(got);
      camera->GetFocalPoint(got + 3);
      camera->GetViewUp(got + 6);
      if (controller->GetStepCount() != steps)
      {
        return Fail(line,
          "after " + std::to_string(controller->GetStepCount()) + " steps, the host's " +
            std::to_string(steps));
      }
      for (int i = 0; i < 9; ++i)
      {
        if (got[i] != want[i])
        {
          char what[200];
          std::snprintf(what, sizeof(what), "component %d of the camera is %.17g, the host's %.17g",
            i, got[i], want[i]);
          return Fail(line, what);
        }
      }
    }
    else if (op == "clock")
    {
      controller->StartRealTime();
    }
    else if (op == "rest")
    {
      controller->StopAtRest();
      controller->StopRealTime();
    }
    else if (!op.empty())
    {
      return Fail(line, "unknown '" + op + "'");
    }
  }
  device->Close();
  std::cout << "same " << advances << " advances\n";
  return advances > 0 ? 0 : 1;
}
