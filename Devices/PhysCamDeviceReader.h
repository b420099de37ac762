// SPDX-License-Identifier: BSD-3-Clause
/**
 * The reader thread of a 6-DOF device and what it shares with the main
 * thread. The thread reads the backend's reports (with a timeout, so that it
 * notices a stop), opens the device again when it went away (a chosen one as
 * it was, else by the automatic search), and hands the newest sample, the
 * connection changes and the messages over under Lock; it never calls VTK.
 * When the main thread polls slowly (the device at rest), the reader wakes
 * the window's event loop as soon as anything happens (XWaker), or calls the
 * application's own wake (WakeCall). Plain C++.
 */
#ifndef PhysCamDeviceReader_h
#define PhysCamDeviceReader_h

#include "PhysCamDeviceBackend.h"
#include "PhysCamDeviceProfile.h"
#include "PhysCamInputPipeline.h"
#include "PhysCamXWake.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace physcam
{
namespace devices
{

struct DeviceReader
{
  using Clock = std::chrono::steady_clock;

  /// Reports are read with this timeout, so that the reader notices a stop.
  static constexpr int ReadTimeoutMs = 50;
  /// A lost or missing device is looked for again this often.
  static constexpr int RetryMs = 300;
  /// Messages kept for the main thread at most (a flooding device does not grow the queue).
  static constexpr std::size_t MaxMessages = 32;
  /// Reports kept with their times at most: 8 s at a HID device's 500 reports a second,
  /// more than the longest catch-up of a style after a slow frame (5 s).
  static constexpr std::size_t MaxHistory = 4096;

  /// A report as read, with the time it was read (a loss or a new connection is a report of
  /// zero axes and no buttons).
  struct Report
  {
    Clock::time_point Time;
    RawAxes Raw{};
    std::uint32_t Buttons = 0;
    Axes Processed{}; ///< Raw through the input pipeline, once, when it was kept
  };

  // Shared by the reader thread and the main thread, under Lock.
  std::mutex Lock;
  std::condition_variable Wake;
  bool Running = false;
  std::atomic<bool> Stopping{ false }; // read without the lock by the reader and the backends
  bool Chosen = false;                 // a serial port or HID path was given
  std::unique_ptr<Backend> Device;
  bool Connected = false;
  std::uint64_t Connections = 0; // how often the device was found, and went away:
  std::uint64_t Losses = 0;      // a poll sees both even between two of its calls
  std::string Name;
  DeviceIdentity Identity; // the device's, for its profile
  // The device's frame, full scales and its model's counts per unit.
  PipelineSettings DevicePipeline;
  // The user's settings of the input pipeline (dead zones, sensitivity,
  // response, inversion, dominant axis), set by the main thread; the frame
  // and full scales come from DevicePipeline, the device's.
  PipelineSettings UserPipeline;
  RawAxes Raw{};
  Axes RawProcessed{}; // Raw through the pipeline, as Keep processed it
  Axes RawForces{};    // and as forces and torques (N, N·m), before their share of a push
  std::uint32_t RawButtons = 0;
  Clock::time_point RawTime;
  std::uint64_t Sequence = 0;
  // The reports in the order they were read, oldest first (the main thread
  // drops those a step no longer needs; at most MaxHistory).
  std::deque<Report> History;
  std::deque<std::string> Messages;
  std::thread Reader;

  // Waking the main thread's X event loop while it polls slowly (at rest).
  XWaker Waker;
  std::atomic<bool> WakeOnReport{ false }; // set by the main thread when it polls slowly
  std::atomic<bool> Woken{ false };        // set by the reader when it woke the loop
  // Or, for an application that polls the device itself, this is called
  // instead (under Lock; vtkSpaceballDevice::WakeOnNextReport).
  std::function<void()> WakeCall;

  /// A message for the main thread (under Lock).
  void Push(const std::string& message);

  /// Raw and RawButtons as they are now are a new report: made at
  /// steadySeconds (a report handed over with its time) or read now (NaN),
  /// its time in RawTime, counted (Sequence), processed by the pipeline
  /// (once: the steps and the polls read what it gave) and kept in History
  /// (under Lock).
  void Keep(double steadySeconds = std::numeric_limits<double>::quiet_NaN());

  /// The device is open: its name, identity and pipeline (frame, full
  /// scales, its model's counts per unit) are taken (under Lock).
  void Configure(const Backend& device);

  /// The user's settings with the device's frame and scales, and the
  /// model's counts per unit on the axes the user gives none (under Lock).
  PipelineSettings Effective() const;

  /// raw through the pipeline, as fractions of a full push (under Lock).
  Axes Process(const RawAxes& raw) const;
  /// Raw through the pipeline once: RawForces and RawProcessed (under Lock).
  void ProcessRaw();

  /// New user settings of the pipeline (under Lock): every report kept is
  /// processed again, so that the steps still to come take them.
  void SetUserPipeline(const PipelineSettings& settings);

  /// The reader has news for a main thread that polls slowly: wakes its
  /// event loop (without the lock: the main thread may poll meanwhile).
  void WakeMain(std::unique_lock<std::mutex>& guard);

  /// The thread's body: reads, reconnects (search finds a device, or says
  /// why not), until Running is false or Stopping is set. An exception of the
  /// backend or the search is a message, and the device is dropped and looked
  /// for again RetryMs later, as one that went away; none leaves the thread.
  void Run(std::function<std::unique_ptr<Backend>(std::string&)> search);

  /// Run's loop, which may throw.
  void ReadUntilStopped(const std::function<std::unique_ptr<Backend>(std::string&)>& search);
};

/**
 * A time of the reports' clock in seconds (as the styles' steps carry it),
 * and back to the clock's nearest instant. Rounded, not truncated: a
 * report's instant that went to seconds and back, also through an
 * application's own clock offset (t - offset + offset), is that instant
 * again, where truncation put it a nanosecond before it about one time in
 * ten, and a step at the report's time then missed the report (a button's
 * tap at rest: its press and release read at once).
 */
inline double ClockSeconds(DeviceReader::Clock::time_point t)
{
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}
inline DeviceReader::Clock::time_point ClockInstant(double seconds)
{
  return DeviceReader::Clock::time_point(
    std::chrono::round<DeviceReader::Clock::duration>(std::chrono::duration<double>(seconds)));
}

} // namespace devices
} // namespace physcam

#endif
