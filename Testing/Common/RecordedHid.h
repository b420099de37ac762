// SPDX-License-Identifier: BSD-3-Clause
/**
 * hidapi's seam for tests: one 6-DOF device whose reads give recorded
 * reports, each with the time it was made (LastReportTime), as a device on
 * the desktop's USB would have them read. Play queues a report and waits
 * (5 s at most) until the device's reader is done with it, so that a step
 * taken afterwards samples it.
 */
#ifndef PhysCamRecordedHid_h
#define PhysCamRecordedHid_h

#include "PhysCamDeviceBackend.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

class RecordedHid : public physcam::devices::HidApi
{
public:
  /// The device as enumeration shows it (a SpaceNavigator unless changed before Open).
  physcam::devices::HidDeviceInfo Info{ "/dev/hidraw5", 0x046d, 0xc626, "SpaceNavigator", 1, 8, 0,
    "" };

  std::vector<physcam::devices::HidDeviceInfo> Enumerate() override { return { this->Info }; }
  void* OpenPath(const std::string&, std::string&) override { return this; }
  int ReadTimeout(void*, std::uint8_t* buffer, std::size_t size, int ms) override
  {
    std::unique_lock<std::mutex> guard(this->Lock);
    this->Done = this->Read; // the reader came back: done with the last one
    this->Changed.notify_all();
    this->Changed.wait_for(
      guard, std::chrono::milliseconds(ms), [this]() { return !this->Queue.empty(); });
    if (this->Queue.empty())
    {
      return 0;
    }
    const std::pair<std::vector<std::uint8_t>, double> r = this->Queue.front();
    this->Queue.pop_front();
    ++this->Read;
    this->Time = r.second;
    const std::size_t n = std::min(size, r.first.size());
    std::memcpy(buffer, r.first.data(), n);
    return static_cast<int>(n);
  }
  int Write(void*, const std::uint8_t*, std::size_t size) override
  {
    return static_cast<int>(size);
  }
  void Close(void*) override {}
  double LastReportTime() override
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    return this->Time;
  }
  bool Play(const std::vector<std::uint8_t>& bytes, double time)
  {
    std::unique_lock<std::mutex> guard(this->Lock);
    this->Queue.emplace_back(bytes, time);
    const std::uint64_t wanted = this->Read + this->Queue.size();
    this->Changed.notify_all();
    return this->Changed.wait_for(
      guard, std::chrono::seconds(5), [&]() { return this->Done >= wanted; });
  }

private:
  std::mutex Lock;
  std::condition_variable Changed;
  std::deque<std::pair<std::vector<std::uint8_t>, double>> Queue;
  std::uint64_t Read = 0;
  std::uint64_t Done = 0;
  double Time = 0.0;
};

#endif
