// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to PhysCam::Devices: a HID device that the application reads
 * itself and whose reports it hands over, each with the time it was made: a
 * 3D mouse that a web page opened with WebHID, its reports sent to the
 * server. Seen through the hidapi seam (HidApi), it is one device that the
 * HID backend opens, reads and decodes as any other: the reports go through
 * the same decoder, the same reader thread and the same input pipeline as a
 * device on the desktop's USB.
 *
 * Push() is called on the main thread; ReadTimeout() on the device's reader
 * thread. A report is handed over and Push() returns once the reader has
 * finished with it (decoded and kept, with its time), so that a step taken
 * after Push() samples it: the camera's motion is the same whatever the
 * threads' timing. Every wait has a deadline; the queue has a bound.
 * Plain C++.
 */
#ifndef PhysCamPushedHid_h
#define PhysCamPushedHid_h

#include "PhysCamDeviceBackend.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace physcam
{
namespace devices
{

class PushedHid : public HidApi
{
public:
  /// A report's bytes at most, with its report id (hidapi's buffer is 64 bytes).
  static constexpr std::size_t MaxReportBytes = 64;
  /// Reports waiting for the reader at most; Push waits for each, so more never wait.
  static constexpr std::size_t MaxQueued = 64;
  /// How long Push waits for the reader to take a report, s.
  static constexpr double HandOverSeconds = 0.5;

  /// The device as a page found it: its vendor and product ids and name.
  PushedHid(std::uint16_t vendorId, std::uint16_t productId, const std::string& product);

  /// The path the HID backend opens: "webhid:VVVV:PPPP".
  const std::string& Path() const { return this->Info.Path; }

  /**
   * A report: its bytes as hidapi gives them (the report id first when the
   * device numbers its reports) and the time it was made, on the steady
   * clock. "" once the reader has taken it; else why not (the device not
   * open, too many bytes, no reader within HandOverSeconds).
   */
  std::string Push(const std::vector<std::uint8_t>& bytes, double steadySeconds);

  /// The device is unplugged (the page lost it): the reader's next read fails, as hidraw's does.
  void Unplug();

  // HidApi.
  std::vector<HidDeviceInfo> Enumerate() override;
  void* OpenPath(const std::string& path, std::string& error) override;
  int ReadTimeout(void* handle, std::uint8_t* buffer, std::size_t size, int ms) override;
  int Write(void* handle, const std::uint8_t* data, std::size_t size) override;
  void Close(void* handle) override;
  double LastReportTime() override;

private:
  struct Pending
  {
    std::vector<std::uint8_t> Bytes;
    double Time = 0.0;
    std::uint64_t Ticket = 0;
  };
  HidDeviceInfo Info;
  std::mutex Lock;
  std::condition_variable Changed;
  std::deque<Pending> Queue;
  bool Plugged = true;
  bool Opened = false;
  std::uint64_t Issued = 0;   // reports pushed
  std::uint64_t Finished = 0; // reports the reader is done with
  std::uint64_t Taken = 0;    // the ticket of the report the reader read last
  double TakenTime = 0.0;     // and its time
};

} // namespace devices
} // namespace physcam

#endif
