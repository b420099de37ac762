// SPDX-License-Identifier: BSD-3-Clause
// USB and Bluetooth HID devices through hidapi (the hidraw backend by default,
// so that spacenavd keeps the device too; libusb as a build option).
#include "PhysCamDeviceBackend.h"

#include <hidapi.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cwchar>
#include <mutex>
#include <unistd.h>

namespace physcam
{
namespace devices
{

namespace
{
std::string Narrow(const wchar_t* text)
{
  std::string out;
  if (!text)
  {
    return out;
  }
  for (; *text; ++text)
  {
    out += *text < 128 ? static_cast<char>(*text) : '?';
  }
  return out;
}

// hidapi itself: hid_init once per process, every return code checked.
class RealHidApi : public HidApi
{
public:
  RealHidApi()
  {
    static std::once_flag once;
    std::call_once(once, []() { hid_init(); });
  }

  std::vector<HidDeviceInfo> Enumerate() override
  {
    std::vector<HidDeviceInfo> found;
    hid_device_info* list = hid_enumerate(0, 0); // null when there is none
    for (hid_device_info* d = list; d; d = d->next)
    {
      HidDeviceInfo info;
      info.Path = d->path ? d->path : "";
      info.VendorId = d->vendor_id;
      info.ProductId = d->product_id;
      info.Product = Narrow(d->product_string);
      info.UsagePage = d->usage_page;
      info.Usage = d->usage;
      info.Interface = d->interface_number;
      info.Serial = Narrow(d->serial_number);
      found.push_back(info);
    }
    hid_free_enumeration(list);
    return found;
  }

  void* OpenPath(const std::string& path, std::string& error) override
  {
    hid_device* handle = hid_open_path(path.c_str());
    if (!handle)
    {
      const wchar_t* why = hid_error(nullptr);
      error = why ? Narrow(why) : std::string(std::strerror(errno));
    }
    return handle;
  }

  int ReadTimeout(void* handle, std::uint8_t* buffer, std::size_t size, int ms) override
  {
    return hid_read_timeout(static_cast<hid_device*>(handle), buffer, size, ms);
  }

  int Write(void* handle, const std::uint8_t* data, std::size_t size) override
  {
    return hid_write(static_cast<hid_device*>(handle), data, size);
  }

  void Close(void* handle) override { hid_close(static_cast<hid_device*>(handle)); }
};

class HidBackend : public Backend
{
public:
  HidBackend(std::shared_ptr<HidApi> api, std::string path)
    : Api(std::move(api))
    , RequestedPath(std::move(path))
  {
  }
  ~HidBackend() override { this->Close(); }

  const char* Kind() const override { return "hid"; }

  std::string Open() override
  {
    this->Close();
    const std::vector<HidDeviceInfo> all = this->Api->Enumerate();
    HidDeviceInfo chosen;
    if (!this->RequestedPath.empty())
    {
      chosen.Path = this->RequestedPath;
      for (const HidDeviceInfo& d : all)
      {
        if (d.Path == this->RequestedPath)
        {
          chosen = d;
        }
      }
    }
    else
    {
      const std::vector<HidDeviceInfo> candidates = SixDofDevices(all);
      if (candidates.empty())
      {
        return "no 6-DOF USB or Bluetooth device found (" + std::to_string(all.size()) +
          " HID devices seen)";
      }
      chosen = candidates.front();
    }
    std::string error;
    void* handle = this->Api->OpenPath(chosen.Path, error);
    if (!handle)
    {
      const std::string fix = "install the udev rule (Devices/udev/69-physcam.rules, see "
                              "Documentation/DEVICES.md) and plug the device in again";
      const std::string problem = AccessProblem(chosen.Path, fix);
      std::string message = "cannot open " + chosen.Path +
        (chosen.Product.empty() ? "" : " (" + chosen.Product + ")") + ": ";
      if (!problem.empty())
      {
        message += problem;
      }
      else
      {
        message += error.empty() ? "hidapi gives no reason" : error;
        if (error.find("ermission") != std::string::npos)
        {
          message += "; " + fix;
        }
      }
      return message;
    }
    this->Handle = handle;
    this->Info = chosen;
    const UsbDevice* known = FindUsbDevice(chosen.VendorId, chosen.ProductId);
    this->Name =
      known ? known->Model : (chosen.Product.empty() ? "HID 6-DOF device" : chosen.Product);
    // The LED on (report 4); a device without one refuses it, which is fine.
    const std::uint8_t led[2] = { 0x04, 0x01 };
    this->Api->Write(this->Handle, led, sizeof(led));
    this->Decoder = HidDecoder();
    return {};
  }

  void Close() override
  {
    if (this->Handle)
    {
      this->Api->Close(this->Handle);
      this->Handle = nullptr;
    }
  }

  bool IsOpen() const override { return this->Handle != nullptr; }

  Reading Read(int timeoutMs) override
  {
    Reading r;
    if (!this->Handle)
    {
      r.State = Reading::Result::Gone;
      return r;
    }
    std::uint8_t buffer[64];
    const int n = this->Api->ReadTimeout(this->Handle, buffer, sizeof(buffer), timeoutMs);
    if (n < 0)
    {
      // After an unplug hidraw returns -1: close, and let the caller look for
      // the device again.
      this->Close();
      r.State = Reading::Result::Gone;
      r.Message = this->Name + " was disconnected";
      return r;
    }
    if (n == 0)
    {
      return r;
    }
    r.Time = this->Api->LastReportTime();
    switch (this->Decoder.Decode(buffer, static_cast<std::size_t>(n)))
    {
      case HidReport::Translation:
      case HidReport::Rotation:
      case HidReport::Motion:
        r.State = Reading::Result::Data;
        r.HasAxes = true;
        r.Axes = this->Decoder.GetAxes();
        break;
      case HidReport::Buttons:
        r.State = Reading::Result::Data;
        r.HasButtons = true;
        r.Buttons = this->Decoder.GetButtons();
        break;
      case HidReport::Battery:
      case HidReport::Ignored:
        r.State = Reading::Result::Skipped;
        break;
      case HidReport::Refused:
        r.State = Reading::Result::Skipped;
        r.Message = this->Name + " sent " + this->Decoder.GetError();
        break;
    }
    return r;
  }

  std::string DeviceName() const override { return this->Name; }

  void ConfigurePipeline(PipelineSettings& s) const override
  {
    s.Frame = DeviceFrame::Hid;
    s.TranslationFullScale = HidFullScale;
    s.RotationFullScale = HidFullScale;
  }

  DeviceIdentity Identity() const override
  {
    DeviceIdentity id;
    id.VendorId = this->Info.VendorId;
    id.ProductId = this->Info.ProductId;
    id.Serial = PrintableAscii(this->Info.Serial, 128);
    id.Model = this->Name;
    return id;
  }

private:
  std::shared_ptr<HidApi> Api;
  std::string RequestedPath;
  void* Handle = nullptr;
  HidDeviceInfo Info;
  std::string Name;
  HidDecoder Decoder;
};
} // namespace

std::unique_ptr<HidApi> MakeHidApi()
{
  return std::unique_ptr<HidApi>(new RealHidApi);
}

const char* HidApiBackendName()
{
  return PHYSCAM_HIDAPI_BACKEND;
}

std::vector<HidDeviceInfo> SixDofDevices(const std::vector<HidDeviceInfo>& all)
{
  std::vector<HidDeviceInfo> result;
  for (const HidDeviceInfo& d : all)
  {
    if (IsBlacklisted(d.VendorId, d.ProductId))
    {
      continue;
    }
    const bool multiAxis = d.UsagePage == 0x01 && d.Usage == 0x08;
    const bool known = FindUsbDevice(d.VendorId, d.ProductId) != nullptr;
    if (!multiAxis && !known)
    {
      continue;
    }
    // One entry per device interface: a receiver lists a collection per
    // function; the multi-axis one is the one to open.
    auto same = [&d](const HidDeviceInfo& r) {
      return r.VendorId == d.VendorId && r.ProductId == d.ProductId && r.Interface == d.Interface;
    };
    auto it = std::find_if(result.begin(), result.end(), same);
    if (it == result.end())
    {
      result.push_back(d);
    }
    else if (multiAxis && !(it->UsagePage == 0x01 && it->Usage == 0x08))
    {
      *it = d;
    }
  }
  return result;
}

std::unique_ptr<Backend> MakeHidBackend(std::shared_ptr<HidApi> api, const std::string& path)
{
  return std::unique_ptr<Backend>(new HidBackend(std::move(api), path));
}

std::string PrintableAscii(const std::string& text, std::size_t limit)
{
  std::string out;
  for (char c : text.substr(0, limit))
  {
    out += c >= 0x20 && c < 0x7f ? c : '?';
  }
  return out;
}

std::string AccessProblem(const std::string& node, const std::string& fix)
{
  if (access(node.c_str(), F_OK) != 0)
  {
    return {}; // gone, or not a file: the caller's own error says more
  }
  if (access(node.c_str(), R_OK | W_OK) != 0)
  {
    return std::string("permission denied (") + std::strerror(errno) + "); " + fix;
  }
  return {};
}

} // namespace devices
} // namespace physcam
