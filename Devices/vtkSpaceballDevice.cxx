// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpaceballDevice.h"

#include "PhysCamDeviceBackend.h"
#include "PhysCamDeviceReader.h"
#include "PhysCamFiles.h"
#include "PhysCamProfileFiles.h"
#include "PhysCamXWake.h"
#include "vtkSpaceballDeviceInternals.h"

#include "vtkCallbackCommand.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"
#include "vtkTDxMotionEventInfo.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>
#include <sys/stat.h>
#include <thread>

vtkStandardNewMacro(vtkSpaceballDevice);

namespace
{
using namespace physcam::devices;
using Clock = std::chrono::steady_clock;

// The main thread polls this often without a device, and with one at rest
// (no report for a second, axes and buttons zero). VTK 9.1's X event loop
// wakes every millisecond while any timer shorter than a second exists
// (about 800 wake-ups a second, 3-4% of a core): at rest the poll timer
// stays at a second, so that nothing spins, and the reader thread wakes the
// loop (an Expose through XWaker) as soon as the device reports or is found
// or lost. Where it cannot (no X), a device at rest is polled every 50 ms.
constexpr int IdlePollIntervalMs = 1000;
constexpr int RestingPollIntervalMs = 50;

// The steady clock counts nanoseconds in 64 bits: times within 30 years.
constexpr double MaxSteadySeconds = 1e9;

double SteadySeconds(Clock::time_point t)
{
  return physcam::devices::ClockSeconds(t);
}
} // namespace

//------------------------------------------------------------------------------
vtkSpaceballDevice::vtkSpaceballDevice()
  : Impl(new Internals)
{
  this->Impl->ProfileFolder = DefaultProfileFolder();
  this->Impl->PollObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Impl->PollObserver->SetClientData(this);
  this->Impl->PollObserver->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* call)
    {
      auto* self = static_cast<vtkSpaceballDevice*>(client);
      if (call && *static_cast<int*>(call) == self->Impl->PollTimer)
      {
        self->Impl->PollTimer = -1; // one shot: gone once it has fired
        self->Poll();
        self->ArmPollTimer();
      }
    });
  // The Expose the reader thread sent to wake the event loop: poll now.
  this->Impl->WakeObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Impl->WakeObserver->SetClientData(this);
  this->Impl->WakeObserver->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*)
    {
      auto* self = static_cast<vtkSpaceballDevice*>(client);
      Internals& impl = *self->Impl;
      if (!impl.Woken.exchange(false) || !impl.Polling)
      {
        return;
      }
      if (impl.PollTimer >= 0)
      {
        impl.Polling->DestroyTimer(impl.PollTimer);
        impl.PollTimer = -1;
      }
      self->Poll();
      self->ArmPollTimer();
    });
}

vtkSpaceballDevice::~vtkSpaceballDevice()
{
  this->Close();
  this->SetInteractor(nullptr);
}

void vtkSpaceballDevice::SetHidApi(std::shared_ptr<physcam::devices::HidApi> api)
{
  this->Impl->Hid = std::move(api);
}

//------------------------------------------------------------------------------
bool vtkSpaceballDevice::Open()
{
  // No exception of a dependency (the standard library's allocator, a
  // thread that cannot start) leaves this call.
  try
  {
    this->Impl->LastError.clear();
    const bool opened = this->OpenDevice();
    if (!opened)
    {
      // Every way OpenDevice fails says why in LastMessage.
      this->Impl->LastError = this->Impl->LastMessage;
    }
    if (this->GetNumberOfSamplers() > 0)
    {
      this->InvokeEvent(InputEvent, nullptr); // a style samples it: from now on
    }
    return opened;
  }
  catch (const std::exception& e)
  {
    this->Close();
    this->Impl->LastError = e.what();
    vtkErrorMacro(<< "Open: " << e.what());
    return false;
  }
}

namespace
{
// "" when path may be recorded into: absent, or a regular file that is not the
// replay file (which a record would truncate before it is read).
std::string CheckRecordFile(const std::string& path, const std::string& replay)
{
  struct stat target;
  if (::stat(path.c_str(), &target) != 0)
  {
    return "";
  }
  if (!S_ISREG(target.st_mode))
  {
    return "the record file '" + path + "' is not a regular file (a folder, a FIFO or a device)";
  }
  struct stat played;
  if (!replay.empty() && ::stat(replay.c_str(), &played) == 0 && played.st_dev == target.st_dev &&
    played.st_ino == target.st_ino)
  {
    return "the record file '" + path + "' is the replay file; recording would erase it";
  }
  return "";
}

// Sessions are text of about 100 bytes a sample: 64 MiB is days of input.
constexpr std::uint64_t MaxSessionFileBytes = 64u << 20;
} // namespace

bool vtkSpaceballDevice::OpenDevice()
{
  this->Close();
  Internals& impl = *this->Impl;
  impl.OpenedAt = Clock::now();
  // The record file is checked now and opened only once the device is: a
  // failed Open() leaves the previous recording as it was.
  if (!impl.RecordFile.empty())
  {
    const std::string bad = CheckRecordFile(impl.RecordFile, impl.ReplayFile);
    if (!bad.empty())
    {
      impl.LastMessage = bad;
      vtkErrorMacro(<< "Open: " << bad);
      return false;
    }
  }

  if (!impl.ReplayFile.empty())
  {
    std::string text;
    std::string error =
      physcam::files::ReadRegularFile(impl.ReplayFile, MaxSessionFileBytes, "a session file", text);
    if (!error.empty())
    {
      error = "cannot read the replay file: " + error;
    }
    std::vector<SessionSample> samples;
    if (error.empty())
    {
      error = ParseSession(text, samples);
      if (!error.empty())
      {
        error = "the replay file '" + impl.ReplayFile + "', " + error;
      }
    }
    if (!error.empty())
    {
      impl.LastMessage = error;
      vtkErrorMacro(<< "Open: " << error);
      return false;
    }
    if (!this->StartRecording())
    {
      return false;
    }
    impl.Session = std::move(samples);
    impl.Cursor = 0;
    impl.Replaying = true;
    impl.DisplayName = "replay of " + impl.ReplayFile;
    std::lock_guard<std::mutex> guard(impl.Lock);
    impl.Connected = true;
    ++impl.Connections;
    impl.Name = impl.DisplayName;
    return true;
  }

  if (!impl.Hid)
  {
    impl.Hid = MakeHidApi();
  }
  // What to open: the chosen device, or the automatic search.
  const std::string serial = impl.SerialPort;
  const std::string hidPath = impl.HidPath;
  const bool spnav = this->UseSpacenavd && HaveSpnav();
  std::shared_ptr<HidApi> hid = impl.Hid;
  const std::atomic<bool>* stop = &impl.Stopping;
  auto search = [serial, hidPath, spnav, hid, stop](std::string& why) -> std::unique_ptr<Backend>
  {
    std::unique_ptr<Backend> b;
    if (!serial.empty())
    {
      b = MakeSerialBackend(serial, SerialProtocol::Automatic);
    }
    else if (!hidPath.empty())
    {
      b = MakeHidBackend(hid, hidPath);
    }
    if (b)
    {
      b->SetStopFlag(stop);
      why = b->Open();
      return why.empty() ? std::move(b) : nullptr;
    }
    b = MakeHidBackend(hid, "");
    b->SetStopFlag(stop);
    why = b->Open();
    if (why.empty())
    {
      return b;
    }
    if (spnav)
    {
      std::unique_ptr<Backend> daemon = MakeSpnavBackend();
      daemon->SetStopFlag(stop);
      const std::string daemonWhy = daemon->Open();
      if (daemonWhy.empty())
      {
        return daemon;
      }
      why += "; " + daemonWhy;
    }
    return nullptr;
  };

  std::string why;
  std::unique_ptr<Backend> device = search(why);
  const bool explicitChoice = !serial.empty() || !hidPath.empty();
  if (!device)
  {
    impl.LastMessage = why;
    if (explicitChoice)
    {
      vtkErrorMacro(<< "Open: " << why);
    }
    else if (!this->AutoConnect)
    {
      vtkWarningMacro(<< "Open: " << why);
    }
    // With AutoConnect, no device is the usual state, not a warning: the
    // reason stays in GetLastMessage() and the device is found when plugged in.
    if (!this->AutoConnect)
    {
      return false;
    }
  }
  if (!this->StartRecording())
  {
    return false;
  }
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    impl.Running = true;
    impl.Chosen = explicitChoice;
    impl.Connected = device != nullptr;
    impl.Connections += impl.Connected ? 1 : 0;
    impl.SetUserPipeline(impl.Pipeline);
    if (device)
    {
      impl.Configure(*device);
      impl.Keep();
    }
    impl.Device = std::move(device);
  }
  const bool connected = impl.Connected; // before the reader may change it
  impl.Reader = std::thread([&impl, search]() { impl.Run(search); });
  this->StartPolling();
  return connected;
}

bool vtkSpaceballDevice::StartRecording()
{
  Internals& impl = *this->Impl;
  if (impl.RecordFile.empty())
  {
    return true;
  }
  impl.Record.open(impl.RecordFile, std::ios::trunc);
  if (impl.Record)
  {
    impl.Record << FormatSessionHeader("recorded by vtkSpaceballDevice");
    impl.Record.flush();
  }
  if (!impl.Record)
  {
    impl.Record.close();
    impl.LastMessage = "cannot write the record file '" + impl.RecordFile + "'";
    vtkErrorMacro(<< "Open: " << impl.LastMessage);
    return false;
  }
  return true;
}

bool vtkSpaceballDevice::WakeOnNextReport(std::function<void()> wake)
{
  Internals& impl = *this->Impl;
  if (impl.Polling)
  {
    return false;
  }
  bool news = false;
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    // What the last Poll has not taken yet is news now; anything later wakes
    // (the reader checks the flag under the same lock).
    news = impl.HasNews() || !impl.Messages.empty();
    impl.WakeCall = wake;
    impl.WakeOnReport = wake && !news;
  }
  if (wake && news)
  {
    wake();
  }
  return true;
}

void vtkSpaceballDevice::Close()
{
  Internals& impl = *this->Impl;
  // The flag first, without the lock: a reader busy with a flood or a
  // handshake sees it at its next check and lets go of the lock.
  impl.Stopping = true;
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    impl.Running = false;
    impl.Wake.notify_all();
  }
  if (impl.Reader.joinable())
  {
    impl.Reader.join();
  }
  impl.Stopping = false;
  std::lock_guard<std::mutex> guard(impl.Lock);
  impl.WakeCall = nullptr;
  impl.WakeOnReport = false;
  impl.Device.reset();
  impl.Connected = false;
  impl.Raw = RawAxes{};
  impl.RawButtons = 0;
  impl.History.clear();
  impl.Replaying = false;
  impl.Session.clear();
  if (impl.Record.is_open())
  {
    impl.Record.close();
  }
  for (double& a : impl.Axes)
  {
    a = 0.0;
  }
  std::fill(impl.Forces, impl.Forces + 6, 0.0);
  std::fill(impl.Counts, impl.Counts + 6, 0.0);
  impl.HaveConnected = false;
  impl.Buttons = 0;
  impl.SampledButtons = 0;
  impl.WasConnected = false;
  impl.SeenConnections = impl.Connections;
  impl.SeenLosses = impl.Losses;
}

bool vtkSpaceballDevice::IsConnected()
{
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  return this->Impl->Connected;
}

const char* vtkSpaceballDevice::GetDeviceName()
{
  {
    std::lock_guard<std::mutex> guard(this->Impl->Lock);
    this->Impl->DisplayName = this->Impl->Connected ? this->Impl->Name : "";
  }
  return this->Impl->DisplayName.c_str();
}

//------------------------------------------------------------------------------
#define PHYSCAM_PATH_SETTING(Name, Member)                                                         \
  void vtkSpaceballDevice::Set##Name(const char* path)                                             \
  {                                                                                                \
    this->Impl->SerialPort.clear();                                                                \
    this->Impl->HidPath.clear();                                                                   \
    this->Impl->DropPushedHid();                                                                   \
    this->Impl->ReplayFile.clear();                                                                \
    this->Impl->Member = path ? path : "";                                                         \
    this->Modified();                                                                              \
  }                                                                                                \
  const char* vtkSpaceballDevice::Get##Name()                                                      \
  {                                                                                                \
    return this->Impl->Member.c_str();                                                             \
  }

PHYSCAM_PATH_SETTING(SerialPort, SerialPort)
PHYSCAM_PATH_SETTING(HidPath, HidPath)
PHYSCAM_PATH_SETTING(ReplayFile, ReplayFile)

double vtkSpaceballDevice::GetReplayDuration()
{
  const Internals& impl = *this->Impl;
  return impl.Replaying && !impl.Session.empty() ? impl.Session.back().Time : 0.0;
}

void vtkSpaceballDevice::SetRecordFile(const char* path)
{
  this->Impl->RecordFile = path ? path : "";
  this->Modified();
}

const char* vtkSpaceballDevice::GetRecordFile()
{
  return this->Impl->RecordFile.c_str();
}

//------------------------------------------------------------------------------
// Other styles and observers: VTK's 3Dconnexion event, in device units (full
// deflection 350), the rotation as an angle about a unit axis. Only for
// applications that do not sample the device: a controller that does takes
// its input at its steps, once.
void vtkSpaceballDevice::SendTDxMotion(bool changed)
{
  Internals& impl = *this->Impl;
  vtkRenderWindowInteractor* interactor = this->GetInteractor();
  if (interactor && this->GetNumberOfSamplers() == 0)
  {
    const double* a = impl.Axes;
    const double angle = std::sqrt(a[3] * a[3] + a[4] * a[4] + a[5] * a[5]);
    vtkTDxMotionEventInfo motion;
    motion.X = 350.0 * a[0];
    motion.Y = 350.0 * a[1];
    motion.Z = 350.0 * a[2];
    motion.Angle = 350.0 * angle;
    motion.AxisX = angle > 0.0 ? a[3] / angle : 0.0;
    motion.AxisY = angle > 0.0 ? a[4] / angle : 1.0;
    motion.AxisZ = angle > 0.0 ? a[5] / angle : 0.0;
    if (changed || angle > 0.0 || a[0] != 0.0 || a[1] != 0.0 || a[2] != 0.0)
    {
      interactor->InvokeEvent(vtkCommand::TDxMotionEvent, &motion);
    }
  }
}

void vtkSpaceballDevice::Poll()
{
  Internals& impl = *this->Impl;
  bool connected;
  std::uint64_t connections = 0;
  std::uint64_t losses = 0;
  bool changed = false;
  Axes processed{};
  Axes forces{};
  Axes counts{};
  DeviceIdentity identity;
  std::uint32_t buttons = 0;
  Clock::time_point rawTime;
  std::deque<std::string> messages;
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    connected = impl.Connected;
    connections = impl.Connections;
    losses = impl.Losses;
    if (impl.Sequence != impl.SeenSequence)
    {
      impl.SeenSequence = impl.Sequence;
      changed = true;
    }
    processed = impl.RawProcessed;
    forces = impl.RawForces;
    counts = CameraCounts(impl.Raw, impl.DevicePipeline.Frame);
    identity = impl.Identity;
    buttons = impl.RawButtons;
    rawTime = impl.RawTime;
    messages.swap(impl.Messages);
  }
  std::copy(counts.begin(), counts.end(), impl.Counts);
  if (changed)
  {
    impl.SeenTime = Clock::now();
  }
  for (const std::string& m : messages)
  {
    impl.LastMessage = m;
    vtkWarningMacro(<< m);
    this->InvokeEvent(DeviceMessageEvent, const_cast<char*>(m.c_str()));
  }
  // Every change since the last poll, in the order it happened (found, lost,
  // found again), also when it came and went between two polls.
  const bool found = connections != impl.SeenConnections;
  const bool lost = losses != impl.SeenLosses;
  impl.SeenConnections = connections;
  impl.SeenLosses = losses;
  if (found && !impl.Replaying)
  {
    // A device connected: its profile, before its connection is announced
    // and before any step takes its input (the reports kept are processed
    // again with it).
    impl.Present = identity;
    impl.HaveConnected = true;
    this->ApplyProfileOfConnectedDevice();
  }
  if (found && !impl.WasConnected && (connected || lost))
  {
    impl.WasConnected = true;
    this->InvokeEvent(DeviceConnectedEvent, nullptr);
  }
  if (impl.WasConnected && (lost || !connected))
  {
    impl.WasConnected = false;
    for (double& a : impl.Axes)
    {
      a = 0.0; // at once: the camera coasts as its friction says
    }
    std::fill(impl.Forces, impl.Forces + 6, 0.0);
    this->InvokeEvent(DeviceDisconnectedEvent, nullptr);
  }
  if (connected && !impl.WasConnected)
  {
    impl.WasConnected = true;
    this->InvokeEvent(DeviceConnectedEvent, nullptr);
  }

  if (impl.Replaying)
  {
    // Without a style sampling it the session plays in real time; with one,
    // at the style's steps (Sample).
    if (this->GetNumberOfSamplers() == 0)
    {
      buttons = impl.Buttons; // held until a sample changes them
      const double t = std::chrono::duration<double>(Clock::now() - impl.OpenedAt).count();
      while (impl.Cursor < impl.Session.size() && impl.Session[impl.Cursor].Time <= t)
      {
        const SessionSample& s = impl.Session[impl.Cursor++];
        std::copy(s.Values.begin(), s.Values.end(), impl.Axes);
        buttons = s.Buttons;
      }
      this->ApplyButtons(buttons);
    }
  }
  else if (connected)
  {
    const bool stale =
      std::chrono::duration<double>(Clock::now() - rawTime).count() > this->StaleTimeout;
    if (changed || stale)
    {
      const Axes a = stale ? Axes{} : processed;
      std::copy(a.begin(), a.end(), impl.Axes);
      const Axes f = stale ? Axes{} : forces;
      std::copy(f.begin(), f.end(), impl.Forces);
    }
    this->ApplyButtons(buttons);
  }

  this->SendTDxMotion(changed);
  if (this->GetNumberOfSamplers() == 0)
  {
    return;
  }
  // A style that samples this device may be at rest: news makes it step
  // again. News is what the last step had not: the device's state now, or a
  // change since that is over already (a button pressed and let go between
  // two polls), which the steps of its time still take. It comes with the
  // time of the first change: a style at rest starts its clock there,
  // however late the event loop got to this poll. (Not at a report that
  // repeats what the last step had: a device that reports its rest would
  // set the clock back over the whole rest.)
  double since = std::numeric_limits<double>::quiet_NaN();
  if (!impl.Replaying)
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    DeviceReader::Report before; // zero when no step has had a report
    for (const DeviceReader::Report& r : impl.History)
    {
      if (r.Time <= impl.SampledAt)
      {
        before = r;
      }
      else if (r.Raw != before.Raw || r.Buttons != before.Buttons)
      {
        since = SteadySeconds(r.Time);
        break;
      }
    }
  }
  const bool news = !impl.Replaying && (impl.ChangedSinceSampled() || std::isfinite(since));
  // A session being replayed keeps it stepping (a style at rest samples nothing).
  if (this->IsActive() || news)
  {
    this->InvokeEvent(InputEvent, std::isfinite(since) ? &since : nullptr);
  }
}

void vtkSpaceballDevice::ApplyButtons(unsigned int buttons)
{
  Internals& impl = *this->Impl;
  const std::uint32_t before = impl.Buttons;
  impl.Buttons = buttons;
  if (before == buttons)
  {
    return;
  }
  // As 3Dconnexion button events, for the applications that do not sample the device.
  vtkRenderWindowInteractor* interactor =
    this->GetNumberOfSamplers() == 0 ? this->GetInteractor() : nullptr;
  for (int k = 0; k < 32; ++k)
  {
    const std::uint32_t bit = 1u << k;
    if ((before & bit) == (buttons & bit))
    {
      continue;
    }
    const bool pressed = (buttons & bit) != 0;
    int number = k;
    if (interactor)
    {
      interactor->InvokeEvent(
        pressed ? vtkCommand::TDxButtonPressEvent : vtkCommand::TDxButtonReleaseEvent, &number);
    }
  }
}

// The sample a style takes at step, recorded when it changed.
void vtkSpaceballDevice::Record(long long step, double stepLength)
{
  Internals& impl = *this->Impl;
  // Only a sample that differs from the last one taken.
  if (impl.AppliedOnce && impl.AppliedButtons == impl.SampledButtons &&
    std::equal(impl.Axes, impl.Axes + 6, impl.Applied))
  {
    return;
  }
  impl.AppliedOnce = true;
  std::copy(impl.Axes, impl.Axes + 6, impl.Applied);
  impl.AppliedButtons = impl.SampledButtons;
  if (impl.Record.is_open())
  {
    SessionSample s;
    s.Time = step * stepLength;
    std::copy(impl.Axes, impl.Axes + 6, s.Values.begin());
    s.Buttons = impl.SampledButtons;
    impl.Record << FormatSessionSample(s);
    impl.Record.flush();
  }
}

// Before every step of a style: the newest sample takes effect there.
void vtkSpaceballDevice::Sample(
  long long step, double stepLength, double axes[6], unsigned int& buttons)
{
  Internals& impl = *this->Impl;
  if (impl.Replaying)
  {
    const double h = stepLength;
    bool any = false;
    std::uint32_t replayed = impl.Buttons;
    while (
      impl.Cursor < impl.Session.size() && std::llround(impl.Session[impl.Cursor].Time / h) <= step)
    {
      const SessionSample& s = impl.Session[impl.Cursor++];
      std::copy(s.Values.begin(), s.Values.end(), impl.Axes);
      replayed = s.Buttons;
      any = true;
    }
    if (any)
    {
      this->ApplyButtons(replayed);
    }
    impl.SampledButtons = impl.Buttons;
  }
  else
  {
    // Live: the report in effect at the step's time; a step that comes
    // without one (scripted steps) is taken now.
    // (A time beyond the clock's reach, set by hand, is taken as now too.)
    const double t = this->GetStepTime();
    const bool timed = std::isfinite(t) && std::fabs(t) < MaxSteadySeconds;
    this->SampleReportAt(timed ? t : SteadySeconds(Clock::now()), stepLength);
  }
  this->Record(step, stepLength);
  std::copy(impl.Axes, impl.Axes + 6, axes);
  buttons = impl.SampledButtons;
}

void vtkSpaceballDevice::SampleReportAt(double steadySeconds, double stepLength)
{
  // The report in effect at that time: the newest read at or before it (the
  // older ones are no longer needed: steps come in order).
  Internals& impl = *this->Impl;
  const Clock::time_point at = physcam::devices::ClockInstant(steadySeconds);
  // The reports since the last step (at most one step back): their buttons
  // count at this step even when they did not last until it. A button's tap
  // quicker than a step (its press and release read at once) presses for a
  // step, also when this step's time, through seconds in double and an
  // application's clock offset, came back a hair before the press.
  const Clock::time_point since = std::max(impl.SampledAt,
    at -
      std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(std::min(std::max(stepLength, 0.0), 1.0))));
  impl.SampledAt = at;
  bool known = false;
  DeviceReader::Report report;
  unsigned int between = 0;
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    for (const DeviceReader::Report& r : impl.History)
    {
      if (r.Time > since && r.Time <= at)
      {
        between |= r.Buttons;
      }
    }
    while (impl.History.size() > 1 && impl.History[1].Time <= at)
    {
      impl.History.pop_front();
    }
    if (!impl.History.empty() && impl.History.front().Time <= at)
    {
      report = impl.History.front();
      known = true;
    }
  }
  // No report yet at that time, or none for StaleTimeout before it (a
  // device that stopped reporting): zero, as Poll has it. (A loss is a
  // report of zero axes.)
  const bool stale =
    known && std::chrono::duration<double>(at - report.Time).count() > this->StaleTimeout;
  // The buttons as the report has them: a device reports them when they
  // change, so a button held without reports stays held.
  impl.SampledButtons = known ? (report.Buttons | between) : 0u;
  if (!known || stale)
  {
    std::fill(impl.Axes, impl.Axes + 6, 0.0);
    return;
  }
  std::copy(report.Processed.begin(), report.Processed.end(), impl.Axes);
}

bool vtkSpaceballDevice::IsActive()
{
  const Internals& impl = *this->Impl;
  return impl.Replaying && impl.Cursor < impl.Session.size();
}

bool vtkSpaceballDevice::GetEmitsTDxEvents()
{
  return true;
}

//------------------------------------------------------------------------------
void vtkSpaceballDevice::GetAxes(double axes[6])
{
  std::copy(this->Impl->Axes, this->Impl->Axes + 6, axes);
}

unsigned int vtkSpaceballDevice::GetButtons()
{
  return this->Impl->Buttons;
}

void vtkSpaceballDevice::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  Internals& impl = *this->Impl;
  if (impl.Interactor == interactor)
  {
    this->StartPolling(); // initialized since it was set: polling can start now
    return;
  }
  this->StopPolling();
  impl.Interactor = interactor;
  this->StartPolling();
  this->Modified();
}

vtkRenderWindowInteractor* vtkSpaceballDevice::GetInteractor()
{
  Internals& impl = *this->Impl;
  return impl.Interactor;
}

void vtkSpaceballDevice::StartPolling()
{
  Internals& impl = *this->Impl;
  vtkRenderWindowInteractor* interactor = this->GetInteractor();
  if (impl.Polling || !interactor || !interactor->GetInitialized())
  {
    return;
  }
  interactor->AddObserver(vtkCommand::TimerEvent, impl.PollObserver);
  impl.Polling = interactor;
  {
    // The interactor's loop is woken from here on, not the application's.
    std::lock_guard<std::mutex> guard(impl.Lock);
    impl.WakeCall = nullptr;
  }
  vtkRenderWindow* window = interactor->GetRenderWindow();
  std::string why;
  if (window &&
    impl.Waker.Open(window->GetGenericDisplayId(),
      reinterpret_cast<std::uintptr_t>(window->GetGenericWindowId()), why))
  {
    interactor->AddObserver(vtkCommand::ExposeEvent, impl.WakeObserver);
  }
  this->ArmPollTimer();
}

int vtkSpaceballDevice::CurrentPollInterval()
{
  Internals& impl = *this->Impl;
  impl.WakeOnReport = false;
  if (impl.Replaying)
  {
    return this->PollInterval;
  }
  bool moving = impl.Buttons != 0;
  for (double a : impl.Axes)
  {
    moving = moving || a != 0.0;
  }
  const bool recent = Clock::now() - impl.SeenTime < std::chrono::seconds(1);
  if (moving || recent)
  {
    return this->PollInterval;
  }
  // At rest or without a device: from here on the reader wakes the loop
  // when anything happens, so a report that comes after the check below is
  // not left waiting for the slow timer.
  const bool canWake = impl.Waker.IsOpen();
  if (vtkRenderWindowInteractor* interactor = impl.Polling)
  {
    if (vtkRenderWindow* window = interactor->GetRenderWindow())
    {
      const int* size = window->GetSize();
      impl.Waker.SetSize(size[0], size[1]);
    }
  }
  impl.WakeOnReport = canWake;
  bool connected;
  bool news;
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    connected = impl.Connected;
    news = impl.HasNews();
  }
  if (news)
  {
    impl.WakeOnReport = false;
    return this->PollInterval; // found, lost or moved since the last poll: at once
  }
  if (!connected)
  {
    return IdlePollIntervalMs; // nothing to read: the reader looks for the device
  }
  // A device at rest sends nothing until it is touched.
  return canWake ? IdlePollIntervalMs : RestingPollIntervalMs;
}

void vtkSpaceballDevice::ArmPollTimer()
{
  // One-shot timers, armed again at every poll with the interval the device
  // needs now: fast while it moves, slow at rest and without a device, so
  // that nothing spins while the user does nothing.
  Internals& impl = *this->Impl;
  if (!impl.Polling || impl.PollTimer >= 0)
  {
    return;
  }
  const int id = impl.Polling->CreateOneShotTimer(this->CurrentPollInterval());
  impl.PollTimer = id == 0 ? -1 : id;
}

void vtkSpaceballDevice::StopPolling()
{
  Internals& impl = *this->Impl;
  if (impl.Polling)
  {
    if (impl.PollTimer >= 0)
    {
      impl.Polling->DestroyTimer(impl.PollTimer);
    }
    impl.Polling->RemoveObserver(impl.PollObserver);
    impl.Polling->RemoveObserver(impl.WakeObserver);
  }
  impl.WakeOnReport = false;
  impl.Woken = false;
  impl.Waker.Close();
  impl.PollTimer = -1;
  impl.Polling = nullptr;
}

//------------------------------------------------------------------------------
bool vtkSpaceballDevice::SetPipeline(const char* setter, const PipelineSettings& settings)
{
  // The one check of the pipeline's ranges: PipelineSettings::Validate.
  const std::string problem = settings.Validate();
  if (!problem.empty())
  {
    vtkErrorMacro(<< setter << ": refused, " << problem << "; the setting is kept");
    return false;
  }
  this->Impl->Pipeline = settings;
  this->Impl->PipelineChanged();
  this->Modified();
  return true;
}

void vtkSpaceballDevice::SetDeadZone(double zone)
{
  PipelineSettings s = this->Impl->Pipeline;
  s.DeadZones.fill(zone);
  this->SetPipeline("SetDeadZone", s);
}

double vtkSpaceballDevice::GetDeadZone()
{
  return this->Impl->Pipeline.DeadZones[0]; // one zone for every axis
}

void vtkSpaceballDevice::SetSensitivity(int axis, double sensitivity)
{
  if (axis < 0 || axis > 5)
  {
    vtkErrorMacro(<< "SetSensitivity: refused, axis " << axis << " is not 0-5");
    return;
  }
  PipelineSettings s = this->Impl->Pipeline;
  s.Sensitivity[axis] = sensitivity;
  this->SetPipeline("SetSensitivity", s);
}

double vtkSpaceballDevice::GetSensitivity(int axis)
{
  return axis >= 0 && axis < 6 ? this->Impl->Pipeline.Sensitivity[axis] : 0.0;
}

void vtkSpaceballDevice::SetResponseExponent(double exponent)
{
  PipelineSettings s = this->Impl->Pipeline;
  s.Exponent.fill(exponent);
  this->SetPipeline("SetResponseExponent", s);
}

double vtkSpaceballDevice::GetResponseExponent()
{
  return this->Impl->Pipeline.Exponent[0]; // one exponent for every axis
}

void vtkSpaceballDevice::SetAxisInverted(int axis, bool inverted)
{
  if (axis < 0 || axis > 5)
  {
    vtkErrorMacro(<< "SetAxisInverted: refused, axis " << axis << " is not 0-5");
    return;
  }
  this->Impl->Pipeline.Inverted[axis] = inverted;
  this->Impl->PipelineChanged();
  this->Modified();
}

bool vtkSpaceballDevice::GetAxisInverted(int axis)
{
  return axis >= 0 && axis < 6 && this->Impl->Pipeline.Inverted[axis];
}

void vtkSpaceballDevice::SetDominantAxis(bool on)
{
  this->Impl->Pipeline.Dominant = on;
  this->Impl->PipelineChanged();
  this->Modified();
}

bool vtkSpaceballDevice::GetDominantAxis()
{
  return this->Impl->Pipeline.Dominant;
}

// One axis's setting: which is 0 dead zone, 1 response exponent, 2 counts per
// unit, 3 rest offset.
bool vtkSpaceballDevice::SetAxisValue(const char* setter, int axis, double value, int which)
{
  if (axis < 0 || axis > 5)
  {
    vtkErrorMacro(<< setter << ": refused, axis " << axis << " is not 0-5");
    return false;
  }
  PipelineSettings s = this->Impl->Pipeline;
  Axes* fields[4] = { &s.DeadZones, &s.Exponent, &s.CountsPerUnit, &s.RestOffset };
  (*fields[which])[axis] = value;
  return this->SetPipeline(setter, s);
}

void vtkSpaceballDevice::SetAxisDeadZone(int axis, double zone)
{
  this->SetAxisValue("SetAxisDeadZone", axis, zone, 0);
}

double vtkSpaceballDevice::GetAxisDeadZone(int axis)
{
  return axis >= 0 && axis < 6 ? this->Impl->Pipeline.DeadZones[axis] : 0.0;
}

void vtkSpaceballDevice::SetAxisResponseExponent(int axis, double exponent)
{
  this->SetAxisValue("SetAxisResponseExponent", axis, exponent, 1);
}

double vtkSpaceballDevice::GetAxisResponseExponent(int axis)
{
  return axis >= 0 && axis < 6 ? this->Impl->Pipeline.Exponent[axis] : 0.0;
}

void vtkSpaceballDevice::SetCountsPerUnit(int axis, double counts)
{
  this->SetAxisValue("SetCountsPerUnit", axis, counts, 2);
}

double vtkSpaceballDevice::GetCountsPerUnit(int axis)
{
  if (axis < 0 || axis > 5)
  {
    return 0.0;
  }
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  return this->Impl->Effective().CountsPerUnit[axis];
}

void vtkSpaceballDevice::SetRestOffset(int axis, double counts)
{
  this->SetAxisValue("SetRestOffset", axis, counts, 3);
}

double vtkSpaceballDevice::GetRestOffset(int axis)
{
  return axis >= 0 && axis < 6 ? this->Impl->Pipeline.RestOffset[axis] : 0.0;
}

void vtkSpaceballDevice::SetAxisEnabled(int axis, bool on)
{
  if (axis < 0 || axis > 5)
  {
    vtkErrorMacro(<< "SetAxisEnabled: refused, axis " << axis << " is not 0-5");
    return;
  }
  this->Impl->Pipeline.Enabled[axis] = on;
  this->Impl->PipelineChanged();
  this->Modified();
}

bool vtkSpaceballDevice::GetAxisEnabled(int axis)
{
  return axis >= 0 && axis < 6 && this->Impl->Pipeline.Enabled[axis];
}

void vtkSpaceballDevice::GetForces(double forces[6])
{
  std::copy(this->Impl->Forces, this->Impl->Forces + 6, forces);
}

void vtkSpaceballDevice::GetCounts(double counts[6])
{
  std::copy(this->Impl->Counts, this->Impl->Counts + 6, counts);
}

double vtkSpaceballDevice::GetFullScale(int axis)
{
  if (axis < 0 || axis > 5 || !this->Impl->HaveConnected)
  {
    return 0.0;
  }
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  return this->Impl->DevicePipeline.FullScale(axis);
}

int vtkSpaceballDevice::GetVendorId()
{
  return this->Impl->HaveConnected ? this->Impl->Present.VendorId : 0;
}

int vtkSpaceballDevice::GetProductId()
{
  return this->Impl->HaveConnected ? this->Impl->Present.ProductId : 0;
}

const char* vtkSpaceballDevice::GetSerialNumber()
{
  this->Impl->SerialNumber = this->Impl->HaveConnected ? this->Impl->Present.Serial : "";
  return this->Impl->SerialNumber.c_str();
}

const char* vtkSpaceballDevice::GetLastError()
{
  return this->Impl->LastError.c_str();
}

const char* vtkSpaceballDevice::GetLastMessage()
{
  return this->Impl->LastMessage.c_str();
}

void vtkSpaceballDevice::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Internals& impl = *this->Impl;
  os << indent << "SerialPort: " << impl.SerialPort << "\n";
  os << indent << "HidPath: " << impl.HidPath << "\n";
  os << indent << "ReplayFile: " << impl.ReplayFile << "\n";
  os << indent << "RecordFile: " << impl.RecordFile << "\n";
  os << indent << "UseSpacenavd: " << this->UseSpacenavd << "\n";
  os << indent << "AutoConnect: " << this->AutoConnect << "\n";
  os << indent << "PollInterval: " << this->PollInterval << " ms\n";
  os << indent << "StaleTimeout: " << this->StaleTimeout << " s\n";
  os << indent << "DeadZone: " << impl.Pipeline.DeadZones[0] << "\n";
  os << indent << "ResponseExponent: " << impl.Pipeline.Exponent[0] << "\n";
  os << indent << "DominantAxis: " << impl.Pipeline.Dominant << "\n";
  os << indent << "UseProfiles: " << this->UseProfiles << "\n";
  os << indent << "ProfileFolder: " << impl.ProfileFolder << "\n";
  os << indent << "ProfileSource: " << impl.ProfileSource << "\n";
  os << indent << "HidApi backend: " << HidApiBackendName() << "\n";
}
