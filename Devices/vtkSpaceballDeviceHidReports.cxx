// SPDX-License-Identifier: BSD-3-Clause
// vtkSpaceballDevice: a HID device whose reports the application hands over
// (a web page's WebHID device), through the same HID backend, reader thread
// and input pipeline as a device on the desktop's USB.
#include "vtkSpaceballDevice.h"

#include "PhysCamPushedHid.h"
#include "vtkSpaceballDeviceInternals.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace
{
using physcam::devices::ClockInstant;
using physcam::devices::ClockSeconds;
using physcam::devices::PushedHid;
using Clock = physcam::devices::DeviceReader::Clock;

constexpr double NoTime = std::numeric_limits<double>::quiet_NaN();

int HexDigit(char c)
{
  if (c >= '0' && c <= '9')
  {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f')
  {
    return c - 'a' + 10;
  }
  if (c >= 'A' && c <= 'F')
  {
    return c - 'A' + 10;
  }
  return -1;
}

// The report's bytes as hidapi gives them (the id first when there is one),
// or why the text is not a report.
std::string ReportBytes(int reportId, const char* hex, std::vector<std::uint8_t>& bytes)
{
  if (reportId < 0 || reportId > 255)
  {
    return "the report id " + std::to_string(reportId) + " is not in 0-255";
  }
  if (!hex)
  {
    return "the report's data is null";
  }
  const std::size_t maxData = PushedHid::MaxReportBytes - 1;
  const std::size_t length = ::strnlen(hex, 2 * maxData + 1);
  if (length > 2 * maxData)
  {
    return "the report's data is longer than " + std::to_string(maxData) + " bytes";
  }
  if (length % 2 != 0)
  {
    return "the report's data has an odd number of hexadecimal digits (" +
      std::to_string(length) + ")";
  }
  bytes.clear();
  if (reportId != 0)
  {
    bytes.push_back(static_cast<std::uint8_t>(reportId));
  }
  for (std::size_t i = 0; i < length; i += 2)
  {
    const int high = HexDigit(hex[i]);
    const int low = HexDigit(hex[i + 1]);
    if (high < 0 || low < 0)
    {
      return "the report's data has a character that is not hexadecimal at " + std::to_string(i);
    }
    bytes.push_back(static_cast<std::uint8_t>(high * 16 + low));
  }
  if (bytes.empty())
  {
    return "the report is empty";
  }
  return {};
}
} // namespace

bool vtkSpaceballDevice::OpenHidReports(int vendorId, int productId, const char* productName)
{
  try
  {
    if (vendorId < 0 || vendorId > 0xffff || productId < 0 || productId > 0xffff)
    {
      const std::string why = "OpenHidReports: refused, the vendor and product ids " +
        std::to_string(vendorId) + " and " + std::to_string(productId) + " are not in 0-65535";
      this->Impl->LastError = why;
      vtkErrorMacro(<< why);
      return false;
    }
    this->Close();
    Internals& impl = *this->Impl;
    impl.SerialPort.clear();
    impl.ReplayFile.clear();
    impl.DropPushedHid();
    impl.Pushed = std::make_shared<PushedHid>(static_cast<std::uint16_t>(vendorId),
      static_cast<std::uint16_t>(productId), productName ? productName : "");
    impl.Hid = impl.Pushed;
    impl.HidPath = impl.Pushed->Path();
    this->Modified();
    return this->Open();
  }
  catch (const std::exception& e)
  {
    this->Impl->LastError = e.what();
    vtkErrorMacro(<< "OpenHidReports: " << e.what());
    return false;
  }
}

double vtkSpaceballDevice::PushHidReport(int reportId, const char* hexData, double steadySeconds)
{
  try
  {
    return this->HandOverHidReport(reportId, hexData, steadySeconds);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "PushHidReport: " << e.what());
    return NoTime;
  }
}

double vtkSpaceballDevice::HandOverHidReport(int reportId, const char* hexData, double steadySeconds)
{
  Internals& impl = *this->Impl;
  std::vector<std::uint8_t> bytes;
  std::string why = ReportBytes(reportId, hexData, bytes);
  const double now = ClockSeconds(Clock::now());
  if (why.empty() && std::isnan(steadySeconds))
  {
    steadySeconds = now;
  }
  if (why.empty() && !(std::fabs(steadySeconds) < 1e9))
  {
    why = "the report's time " + std::to_string(steadySeconds) + " is not on the steady clock";
  }
  if (why.empty() && (!impl.Pushed || impl.Hid != impl.Pushed))
  {
    why = "no device of handed-over reports is open (OpenHidReports)";
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< "PushHidReport: refused, " << why);
    return NoTime;
  }
  // Reports count in order, and from the next step on when the steps
  // already sampled passed their time: a step never sees the past change.
  double at = std::min(steadySeconds, now);
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    at = std::max(at, ClockSeconds(impl.RawTime));
  }
  if (impl.SampledAt.time_since_epoch().count() != 0)
  {
    at = std::max(at, ClockSeconds(impl.SampledAt + std::chrono::nanoseconds(1)));
  }
  // As the reader keeps it (on the clock's nanoseconds), and back.
  at = ClockSeconds(ClockInstant(at));
  why = impl.Pushed->Push(bytes, at);
  if (!why.empty())
  {
    vtkErrorMacro(<< "PushHidReport: refused, " << why);
    return NoTime;
  }
  this->Poll();
  return at;
}

void vtkSpaceballDevice::UnplugHidReports()
{
  if (this->Impl->Pushed)
  {
    this->Impl->Pushed->Unplug();
  }
}
