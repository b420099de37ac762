// SPDX-License-Identifier: BSD-3-Clause
// A HID device whose reports the application hands over (a web page's
// WebHID 3D mouse): vtkSpaceballDevice::OpenHidReports and PushHidReport.
#include "ErrorCapture.h"
#include "PhysCamDeviceBackend.h"
#include "RecordedHid.h"
#include "PhysCamDeviceProtocols.h"
#include "vtkCamera.h"
#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkPhysicalCameraController.h"
#include "vtkRenderer.h"
#include "vtkSpaceballDevice.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace
{
using physcam::devices::EncodeHidButtons;
using physcam::devices::EncodeHidRotation;
using physcam::devices::EncodeHidTranslation;

std::string Hex(const std::vector<std::uint8_t>& bytes, std::size_t from)
{
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::size_t i = from; i < bytes.size(); ++i)
  {
    out += digits[bytes[i] >> 4];
    out += digits[bytes[i] & 15];
  }
  return out;
}

// A controller moving a camera from the same pose, sampling device.
struct Flight
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPhysicalCameraController> Controller;
  explicit Flight(vtkSpaceballDevice* device)
  {
    this->Renderer->GetActiveCamera()->SetPosition(0.0, 0.0, 5.0);
    this->Renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
    this->Controller->SetAutoCharacteristicLength(false);
    this->Controller->SetDefaultRenderer(this->Renderer);
    this->Controller->AddInputSource(device);
  }
  std::vector<double> Pose()
  {
    vtkCamera* c = this->Renderer->GetActiveCamera();
    std::vector<double> p(9);
    c->GetPosition(p.data());
    c->GetFocalPoint(p.data() + 3);
    c->GetViewUp(p.data() + 6);
    return p;
  }
};

// The recorded push: a forward push and a twist over 0.6 s, every 8 ms, then rest.
std::vector<std::vector<std::uint8_t>> Reports()
{
  std::vector<std::vector<std::uint8_t>> out;
  for (int i = 0; i < 90; ++i)
  {
    const int push = i < 75 ? -4 * std::min(i, 60) : 0;
    const int twist = i < 75 ? static_cast<int>(60.0 * std::sin(i / 10.0)) : 0;
    out.push_back(EncodeHidTranslation({ 0, push, 0, 0, 0, 0 }));
    out.push_back(EncodeHidRotation({ 0, 0, 0, 0, twist, 0 }));
  }
  out.push_back(EncodeHidButtons(0x1, 1));
  out.push_back(EncodeHidButtons(0x0, 1));
  return out;
}
} // namespace

TEST(HidReports, HandedOverReportsFlyAsTheSameReportsThroughHidapisSeam)
{
  // The same reports at the same times, handed over on one side and read
  // through hidapi's seam on the other, with the same clock calls: the same
  // camera after every advance, bit for bit. The handed-over times are
  // those PushHidReport gives back (a report never counts before the one
  // before it or the steps already sampled), which the seam's side replays.
  vtkNew<vtkSpaceballDevice> pushed;
  pushed->SetUseProfiles(false);
  ASSERT_TRUE(pushed->OpenHidReports(0x046d, 0xc626, "SpaceNavigator"));
  EXPECT_STREQ(pushed->GetDeviceName(), "SpaceNavigator");
  Flight web(pushed);

  auto seam = std::make_shared<RecordedHid>();
  vtkNew<vtkSpaceballDevice> read;
  read->SetUseProfiles(false);
  read->SetUseSpacenavd(false);
  read->SetHidApi(seam);
  ASSERT_TRUE(read->Open());
  Flight desktop(read);

  // Each report is handed over just after its time, as a page's come: a
  // time after the push is taken as the push's own (a report never counts
  // before it was handed over), one before the device opened as its opening's.
  const double t0 = vtkPhysicalCameraController::GetSteadyTime() + 0.05;
  web.Controller->StartRealTime();
  desktop.Controller->StartRealTime();
  web.Controller->StartClockAt(t0);
  desktop.Controller->StartClockAt(t0);
  int i = 0;
  int advances = 0;
  for (const auto& report : Reports())
  {
    const double at = t0 + 0.004 * (i++);
    while (vtkPhysicalCameraController::GetSteadyTime() < at + 0.0005)
    {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    const double kept = pushed->PushHidReport(report[0], Hex(report, 1).c_str(), at);
    ASSERT_TRUE(std::isfinite(kept));
    EXPECT_GE(kept, at - 1e-9);
    ASSERT_TRUE(seam->Play(report, kept));
    read->Poll();
    if (i % 3 == 0)
    {
      web.Controller->AdvanceRealTimeTo(at);
      desktop.Controller->AdvanceRealTimeTo(at);
      ++advances;
      ASSERT_EQ(web.Controller->GetStepCount(), desktop.Controller->GetStepCount());
      ASSERT_EQ(web.Pose(), desktop.Pose()) << "after report " << i;
    }
  }
  for (int k = 1; k <= 20; ++k)
  {
    web.Controller->AdvanceRealTimeTo(t0 + 0.75 + 0.05 * k);
    desktop.Controller->AdvanceRealTimeTo(t0 + 0.75 + 0.05 * k);
    ASSERT_EQ(web.Pose(), desktop.Pose()) << "coasting, " << k;
  }
  // It flew: forward (-z) and turned.
  EXPECT_GT(advances, 50);
  EXPECT_LT(web.Pose()[2], 5.0 - 0.05);
  pushed->Close();
  read->Close();
}

TEST(HidReports, BadReportsAreRefusedByNameAndTheDeviceKeepsItsInput)
{
  vtkNew<vtkSpaceballDevice> device;
  device->SetUseProfiles(false);
  ErrorCapture errors(device);
  // No such device open yet.
  EXPECT_TRUE(std::isnan(device->PushHidReport(1, "000000000000", NAN)));
  EXPECT_TRUE(errors.LastContains({ "OpenHidReports" })) << errors.Last();
  EXPECT_FALSE(device->OpenHidReports(70000, 1, "x"));
  EXPECT_TRUE(errors.LastContains({ "70000", "0-65535" })) << errors.Last();
  // A model the table does not know goes by the page's name for it, made printable.
  ASSERT_TRUE(device->OpenHidReports(0x046d, 0xc6ff, "Some\x01 mouse\xff"));
  EXPECT_STREQ(device->GetDeviceName(), "Some? mouse?") << "printable, as a profile keeps it";
  ASSERT_TRUE(device->OpenHidReports(0x046d, 0xc626, "SpaceNavigator"));
  const auto push = EncodeHidTranslation({ 0, -350, 0, 0, 0, 0 });
  ASSERT_TRUE(std::isfinite(device->PushHidReport(1, Hex(push, 1).c_str(), NAN)));
  double axes[6];
  device->GetAxes(axes);
  ASSERT_LT(axes[2], -0.99) << "forward at full push";
  const std::string longHex(200, '0');
  const struct
  {
    int Id;
    const char* Data;
    double Time;
    const char* Said;
  } bad[] = {
    { 256, "00", NAN, "0-255" },
    { -1, "00", NAN, "0-255" },
    { 1, nullptr, NAN, "null" },
    { 1, "abc", NAN, "odd number" },
    { 1, "zz00", NAN, "not hexadecimal" },
    { 1, longHex.c_str(), NAN, "longer than 63" },
    { 0, "", NAN, "empty" },
    { 1, "000000000000", INFINITY, "not on the steady clock" },
    { 1, "000000000000", 1e300, "not on the steady clock" },
  };
  for (const auto& b : bad)
  {
    const std::size_t before = errors.Count();
    EXPECT_TRUE(std::isnan(device->PushHidReport(b.Id, b.Data, b.Time))) << b.Said;
    ASSERT_EQ(errors.Count(), before + 1) << b.Said;
    EXPECT_TRUE(errors.LastContains({ "refused", b.Said })) << errors.Last();
    device->GetAxes(axes);
    EXPECT_LT(axes[2], -0.99) << "the push is kept after " << b.Said;
  }
  device->Close();
}

TEST(HidReports, ReportsCountInOrderAndUnpluggingEndsThePush)
{
  vtkNew<vtkSpaceballDevice> device;
  device->SetUseProfiles(false);
  ErrorCapture errors(device);
  int disconnected = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&disconnected);
  counter->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  device->AddObserver(vtkSpaceballDevice::DeviceDisconnectedEvent, counter);
  ASSERT_TRUE(device->OpenHidReports(0x256f, 0xc635, "SpaceMouse Compact"));
  Flight flight(device);
  const auto push = Hex(EncodeHidTranslation({ 0, -350, 0, 0, 0, 0 }), 1);
  const double now = vtkPhysicalCameraController::GetSteadyTime();
  const double first = device->PushHidReport(1, push.c_str(), now);
  ASSERT_TRUE(std::isfinite(first));
  // A report stamped before the last one counts after it, not before.
  const double earlier = device->PushHidReport(1, push.c_str(), now - 1.0);
  EXPECT_GE(earlier, first);
  // A report stamped in the future counts now: never after it was handed over.
  const double future = device->PushHidReport(1, push.c_str(), now + 100.0);
  EXPECT_LE(future, vtkPhysicalCameraController::GetSteadyTime());
  // Steps past a report's time: a late one counts from after them.
  flight.Controller->StartRealTime();
  flight.Controller->StartClockAt(now);
  flight.Controller->AdvanceRealTimeTo(now + 0.2);
  const double late = device->PushHidReport(1, push.c_str(), now + 0.01);
  EXPECT_GT(late, now + 0.15) << "after the steps already sampled";
  // Unplugged in the middle of the push: axes at zero, the event, and
  // reports refused until it is opened again.
  device->UnplugHidReports();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (disconnected == 0 && std::chrono::steady_clock::now() < deadline)
  {
    device->Poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(disconnected, 1);
  EXPECT_FALSE(device->IsConnected());
  double axes[6];
  device->GetAxes(axes);
  for (double a : axes)
  {
    EXPECT_EQ(a, 0.0);
  }
  EXPECT_TRUE(std::isnan(device->PushHidReport(1, push.c_str(), NAN)));
  EXPECT_TRUE(errors.LastContains({ "unplugged" })) << errors.Last();
  ASSERT_TRUE(device->OpenHidReports(0x256f, 0xc635, "SpaceMouse Compact"));
  EXPECT_TRUE(std::isfinite(device->PushHidReport(1, push.c_str(), NAN)));
  device->Close();
}
