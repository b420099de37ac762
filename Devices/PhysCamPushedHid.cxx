// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamPushedHid.h"

#include <chrono>
#include <cstdio>
#include <cstring>

namespace physcam
{
namespace devices
{

namespace
{
// The handle of the one device (any non-null pointer that is not a real one).
int OpenedMark = 0;
} // namespace

PushedHid::PushedHid(std::uint16_t vendorId, std::uint16_t productId, const std::string& product)
{
  char path[32];
  std::snprintf(path, sizeof(path), "webhid:%04x:%04x", vendorId, productId);
  this->Info.Path = path;
  this->Info.VendorId = vendorId;
  this->Info.ProductId = productId;
  this->Info.Product = PrintableAscii(product, 128);
  this->Info.UsagePage = 0x01;
  this->Info.Usage = 0x08;
  this->Info.Interface = 0;
}

std::string PushedHid::Push(const std::vector<std::uint8_t>& bytes, double steadySeconds)
{
  if (bytes.empty() || bytes.size() > MaxReportBytes)
  {
    return "a HID report of " + std::to_string(bytes.size()) + " bytes (1 to " +
      std::to_string(MaxReportBytes) + " with its id)";
  }
  std::unique_lock<std::mutex> guard(this->Lock);
  if (!this->Plugged || !this->Opened)
  {
    return this->Plugged ? "the device is not open" : "the device was unplugged";
  }
  if (this->Queue.size() >= MaxQueued)
  {
    return "the device's reader is " + std::to_string(this->Queue.size()) + " reports behind";
  }
  Pending p;
  p.Bytes = bytes;
  p.Time = steadySeconds;
  p.Ticket = ++this->Issued;
  const std::uint64_t ticket = p.Ticket;
  this->Queue.push_back(std::move(p));
  this->Changed.notify_all();
  const bool done =
    this->Changed.wait_for(guard, std::chrono::duration<double>(HandOverSeconds), [&]() {
      return this->Finished >= ticket || !this->Opened;
    });
  if (!done)
  {
    return "the device's reader took no report for " + std::to_string(HandOverSeconds) + " s";
  }
  return this->Finished >= ticket ? "" : "the device was closed";
}

void PushedHid::Unplug()
{
  std::lock_guard<std::mutex> guard(this->Lock);
  this->Plugged = false;
  this->Queue.clear();
  this->Changed.notify_all();
}

std::vector<HidDeviceInfo> PushedHid::Enumerate()
{
  std::lock_guard<std::mutex> guard(this->Lock);
  if (!this->Plugged)
  {
    return {};
  }
  return { this->Info };
}

void* PushedHid::OpenPath(const std::string& path, std::string& error)
{
  std::lock_guard<std::mutex> guard(this->Lock);
  if (path != this->Info.Path || !this->Plugged)
  {
    error = this->Plugged ? "no such device" : "the page's device was unplugged";
    return nullptr;
  }
  this->Opened = true;
  return &OpenedMark;
}

int PushedHid::ReadTimeout(void* handle, std::uint8_t* buffer, std::size_t size, int ms)
{
  std::unique_lock<std::mutex> guard(this->Lock);
  // The reader comes back for more: it is done with the report it read last.
  if (this->Finished < this->Taken)
  {
    this->Finished = this->Taken;
    this->Changed.notify_all();
  }
  if (handle != &OpenedMark)
  {
    return -1;
  }
  this->Changed.wait_for(guard, std::chrono::milliseconds(ms > 0 ? ms : 0),
    [this]() { return !this->Queue.empty() || !this->Plugged; });
  if (!this->Plugged)
  {
    return -1;
  }
  if (this->Queue.empty())
  {
    return 0;
  }
  Pending p = std::move(this->Queue.front());
  this->Queue.pop_front();
  this->Taken = p.Ticket;
  this->TakenTime = p.Time;
  const std::size_t n = p.Bytes.size() < size ? p.Bytes.size() : size;
  std::memcpy(buffer, p.Bytes.data(), n);
  return static_cast<int>(n);
}

int PushedHid::Write(void* handle, const std::uint8_t*, std::size_t size)
{
  // Output reports (the LED) stay on the server: the page's device keeps its own.
  return handle == &OpenedMark ? static_cast<int>(size) : -1;
}

void PushedHid::Close(void* handle)
{
  if (handle != &OpenedMark)
  {
    return;
  }
  std::lock_guard<std::mutex> guard(this->Lock);
  this->Opened = false;
  this->Finished = this->Taken;
  this->Queue.clear();
  this->Changed.notify_all();
}

double PushedHid::LastReportTime()
{
  std::lock_guard<std::mutex> guard(this->Lock);
  return this->TakenTime;
}

} // namespace devices
} // namespace physcam
