// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpaceballDevice.h"

#include "PhysCamDeviceBackend.h"
#include "PhysCamFiles.h"
#include "PhysCamXWake.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkCallbackCommand.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"
#include "vtkTDxMotionEventInfo.h"
#include "vtkWeakPointer.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <sys/stat.h>
#include <thread>

vtkStandardNewMacro(vtkSpaceballDevice);

namespace
{
using namespace physcam::devices;
using Clock = std::chrono::steady_clock;

// Reports are read with this timeout, so that the reader notices Close().
constexpr int ReadTimeoutMs = 50;
// A lost or missing device is looked for again this often.
constexpr int RetryMs = 300;
// The main thread polls this often without a device, and with one at rest
// (no report for a second, axes and buttons zero). VTK 9.1's X event loop
// wakes every millisecond while any timer shorter than a second exists
// (about 800 wake-ups a second, 3-4% of a core): at rest the poll timer
// stays at a second, so that nothing spins, and the reader thread wakes the
// loop (an Expose through XWaker) as soon as the device reports or is found
// or lost. Where it cannot (no X), a device at rest is polled every 50 ms.
constexpr int IdlePollIntervalMs = 1000;
constexpr int RestingPollIntervalMs = 50;
} // namespace

struct vtkSpaceballDevice::Internals
{
  std::string SerialPort;
  std::string HidPath;
  std::string ReplayFile;
  std::string RecordFile;
  std::shared_ptr<HidApi> Hid;

  // The pipeline, set on the main thread; the frame and scales come from the
  // backend when it opens.
  PipelineSettings Pipeline;

  // Shared with the reader thread, under Lock.
  std::mutex Lock;
  std::condition_variable Wake;
  bool Running = false;
  std::atomic<bool> Stopping{ false }; // read without the lock by the reader and the backends
  bool Chosen = false; // a serial port or HID path was given
  std::unique_ptr<Backend> Device;
  bool Connected = false;
  std::uint64_t Connections = 0; // how often the device was found, and went away:
  std::uint64_t Losses = 0;      // a poll sees both even between two of its calls
  std::string Name;
  PipelineSettings DevicePipeline;
  RawAxes Raw{};
  std::uint32_t RawButtons = 0;
  Clock::time_point RawTime;
  std::uint64_t Sequence = 0;
  std::deque<std::string> Messages;
  std::thread Reader;

  // Waking the main thread's X event loop while it polls slowly (at rest).
  XWaker Waker;
  std::atomic<bool> WakeOnReport{ false }; // set by the main thread when it polls slowly
  std::atomic<bool> Woken{ false };        // set by the reader when it woke the loop

  // Main thread only.
  bool WasConnected = false;
  std::uint64_t SeenConnections = 0;
  std::uint64_t SeenLosses = 0;
  std::uint64_t SeenSequence = 0;
  Clock::time_point SeenTime;
  double Axes[6] = { 0, 0, 0, 0, 0, 0 };
  std::uint32_t Buttons = 0;
  double Applied[6] = { 0, 0, 0, 0, 0, 0 };
  std::uint32_t AppliedButtons = 0;
  bool AppliedOnce = false;
  std::string LastMessage;
  std::string DisplayName;
  int Actions[32] = {};
  vtkWeakPointer<vtkInteractorStylePhysicalCamera> Style;
  vtkWeakPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkCallbackCommand> PollObserver;
  vtkSmartPointer<vtkCallbackCommand> WakeObserver;
  int PollTimer = -1;
  vtkWeakPointer<vtkRenderWindowInteractor> Polling; // whose timers poll
  std::ofstream Record;
  Clock::time_point OpenedAt;

  // Replay.
  bool Replaying = false;
  std::vector<SessionSample> Session;
  size_t Cursor = 0;

  // The pipeline with the user's settings and the device's frame and scales.
  physcam::devices::Axes Processed(const RawAxes& raw, const PipelineSettings& device) const
  {
    PipelineSettings s = this->Pipeline;
    s.Frame = device.Frame;
    s.TranslationFullScale = device.TranslationFullScale;
    s.RotationFullScale = device.RotationFullScale;
    return Process(raw, s);
  }

  void Push(const std::string& message)
  {
    this->Messages.push_back(message);
    while (this->Messages.size() > 32)
    {
      this->Messages.pop_front(); // a flooding device does not grow the queue
    }
  }

  // The reader has news for a main thread that polls slowly: wake its event
  // loop (without the lock: the main thread may poll meanwhile).
  void WakeMain(std::unique_lock<std::mutex>& guard)
  {
    if (this->WakeOnReport.exchange(false))
    {
      this->Woken = true;
      guard.unlock();
      this->Waker.Wake();
      guard.lock();
    }
  }

  // The reader thread: reads, reconnects, never calls VTK.
  void Run(std::function<std::unique_ptr<Backend>(std::string&)> search)
  {
    std::unique_lock<std::mutex> guard(this->Lock);
    Clock::time_point lastSkipMessage;
    while (this->Running && !this->Stopping)
    {
      if (!this->Device || !this->Device->IsOpen())
      {
        // A device that went away is opened again as it was (a serial one
        // keeps the protocol it answered); one never found is searched for.
        std::unique_ptr<Backend> found = std::move(this->Device);
        guard.unlock();
        std::string why;
        if (found && !found->Open().empty())
        {
          // A chosen device is only ever that one; the automatic search may
          // find another kind.
          if (!this->Chosen)
          {
            found.reset();
          }
          else
          {
            guard.lock();
            this->Device = std::move(found);
            this->Wake.wait_for(guard, std::chrono::milliseconds(RetryMs));
            continue;
          }
        }
        if (!found)
        {
          found = search(why);
        }
        guard.lock();
        if (!this->Running)
        {
          break;
        }
        if (found)
        {
          this->Device = std::move(found);
          this->Connected = true;
          ++this->Connections;
          this->Name = this->Device->DeviceName();
          this->DevicePipeline = PipelineSettings();
          this->Device->ConfigurePipeline(this->DevicePipeline);
          this->Raw = RawAxes{};
          this->RawTime = Clock::now();
          ++this->Sequence;
          this->WakeMain(guard);
        }
        else
        {
          this->Wake.wait_for(guard, std::chrono::milliseconds(RetryMs));
        }
        continue;
      }
      Backend* device = this->Device.get();
      guard.unlock();
      const Reading r = device->Read(ReadTimeoutMs);
      guard.lock();
      switch (r.State)
      {
        case Reading::Result::Data:
          if (r.HasAxes)
          {
            this->Raw = r.Axes;
          }
          if (r.HasButtons)
          {
            this->RawButtons = r.Buttons;
          }
          this->RawTime = Clock::now();
          ++this->Sequence;
          break;
        case Reading::Result::Gone:
          this->Connected = false;
          ++this->Losses;
          this->Raw = RawAxes{};
          this->RawButtons = 0;
          ++this->Sequence;
          this->Push(r.Message.empty() ? this->Name + " was disconnected" : r.Message);
          break;
        case Reading::Result::Skipped:
          // Refused bytes: said at most once a second.
          if (!r.Message.empty() && Clock::now() - lastSkipMessage > std::chrono::seconds(1))
          {
            lastSkipMessage = Clock::now();
            this->Push(r.Message + " (skipped)");
          }
          break;
        case Reading::Result::Timeout:
          break;
      }
      if (r.State == Reading::Result::Data || r.State == Reading::Result::Gone)
      {
        this->WakeMain(guard);
      }
    }
    if (this->Device)
    {
      this->Device->Close();
    }
  }
};

//------------------------------------------------------------------------------
vtkSpaceballDevice::vtkSpaceballDevice()
  : Impl(new Internals)
{
  this->Impl->Actions[0] = ACTION_BRAKE;
  this->Impl->Actions[1] = ACTION_NEXT_PRESET;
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
  this->SetInteractorStyle(nullptr);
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
    return this->OpenDevice();
  }
  catch (const std::exception& e)
  {
    this->Close();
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
  if (!replay.empty() && ::stat(replay.c_str(), &played) == 0 &&
    played.st_dev == target.st_dev && played.st_ino == target.st_ino)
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
    std::string error = physcam::files::ReadRegularFile(
      impl.ReplayFile, MaxSessionFileBytes, "a session file", text);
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
    if (device)
    {
      impl.Name = device->DeviceName();
      impl.DevicePipeline = PipelineSettings();
      device->ConfigurePipeline(impl.DevicePipeline);
      impl.RawTime = Clock::now();
      ++impl.Sequence;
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
  impl.Device.reset();
  impl.Connected = false;
  impl.Raw = RawAxes{};
  impl.RawButtons = 0;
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
  impl.Buttons = 0;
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
void vtkSpaceballDevice::Poll()
{
  Internals& impl = *this->Impl;
  bool connected;
  std::uint64_t connections = 0;
  std::uint64_t losses = 0;
  bool changed = false;
  RawAxes raw{};
  std::uint32_t buttons = 0;
  Clock::time_point rawTime;
  std::deque<std::string> messages;
  PipelineSettings devicePipeline;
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
    raw = impl.Raw;
    buttons = impl.RawButtons;
    rawTime = impl.RawTime;
    devicePipeline = impl.DevicePipeline;
    messages.swap(impl.Messages);
  }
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
    this->InvokeEvent(DeviceDisconnectedEvent, nullptr);
  }
  if (connected && !impl.WasConnected)
  {
    impl.WasConnected = true;
    this->InvokeEvent(DeviceConnectedEvent, nullptr);
  }

  if (impl.Replaying)
  {
    // Without a style the session plays in real time; with one, at its steps.
    if (!impl.Style)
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
      const Axes a = stale ? Axes{} : impl.Processed(raw, devicePipeline);
      std::copy(a.begin(), a.end(), impl.Axes);
    }
    this->ApplyButtons(buttons);
  }

  // Other styles and observers: VTK's 3Dconnexion event, in device units
  // (full deflection 350), the rotation as an angle about a unit axis.
  if (vtkRenderWindowInteractor* interactor = this->GetInteractor())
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
  if (impl.Style)
  {
    this->ApplyToStyle(impl.Style->GetStepCount());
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
  vtkRenderWindowInteractor* interactor = this->GetInteractor();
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
    vtkInteractorStylePhysicalCamera* style = impl.Style;
    if (!style)
    {
      continue;
    }
    vtkPhysicalCameraParameters* p = style->GetParameters();
    const int presets = vtkPhysicalCameraParameters::GetNumberOfPresets();
    int current = 0;
    for (int i = 0; i < presets; ++i)
    {
      if (std::string(p->GetMetaphorName()) == vtkPhysicalCameraParameters::GetPresetName(i))
      {
        current = i;
      }
    }
    switch (impl.Actions[k])
    {
      case ACTION_BRAKE:
        style->SetBrake(pressed);
        break;
      case ACTION_NEXT_PRESET:
        if (pressed)
        {
          p->ApplyPreset(vtkPhysicalCameraParameters::GetPresetName((current + 1) % presets));
        }
        break;
      case ACTION_PREVIOUS_PRESET:
        if (pressed)
        {
          p->ApplyPreset(
            vtkPhysicalCameraParameters::GetPresetName((current + presets - 1) % presets));
        }
        break;
      case ACTION_RESET_VIEW:
        if (pressed)
        {
          style->ResetView();
        }
        break;
      case ACTION_FIT_SCENE:
        if (pressed)
        {
          style->FitScene();
        }
        break;
      default:
        break;
    }
  }
}

// Hands the axes to the style from this step on, and records them.
void vtkSpaceballDevice::ApplyToStyle(long long step)
{
  Internals& impl = *this->Impl;
  vtkInteractorStylePhysicalCamera* style = impl.Style;
  if (!style)
  {
    return;
  }
  const bool same = impl.AppliedOnce && impl.AppliedButtons == impl.Buttons &&
    std::equal(impl.Axes, impl.Axes + 6, impl.Applied);
  if (same)
  {
    return;
  }
  impl.AppliedOnce = true;
  std::copy(impl.Axes, impl.Axes + 6, impl.Applied);
  impl.AppliedButtons = impl.Buttons;
  style->SetDeviceInput(impl.Axes);
  if (impl.Record.is_open())
  {
    SessionSample s;
    s.Time = step * style->GetParameters()->GetTimeStep();
    std::copy(impl.Axes, impl.Axes + 6, s.Values.begin());
    s.Buttons = impl.Buttons;
    impl.Record << FormatSessionSample(s);
    impl.Record.flush();
  }
}

// Before every step of the style: the newest sample takes effect there.
void vtkSpaceballDevice::StepCallback(long long step)
{
  Internals& impl = *this->Impl;
  vtkInteractorStylePhysicalCamera* style = impl.Style;
  if (!style)
  {
    return;
  }
  if (impl.Replaying)
  {
    const double h = style->GetParameters()->GetTimeStep();
    bool any = false;
    std::uint32_t buttons = impl.Buttons;
    while (
      impl.Cursor < impl.Session.size() && std::llround(impl.Session[impl.Cursor].Time / h) <= step)
    {
      const SessionSample& s = impl.Session[impl.Cursor++];
      std::copy(s.Values.begin(), s.Values.end(), impl.Axes);
      buttons = s.Buttons;
      any = true;
    }
    if (any)
    {
      this->ApplyButtons(buttons);
      this->ApplyToStyle(step);
    }
    return;
  }
  // Live: take the newest sample if one arrived since (cheap: a lock and a compare).
  bool changed = false;
  RawAxes raw{};
  PipelineSettings devicePipeline;
  bool connected;
  {
    std::lock_guard<std::mutex> guard(impl.Lock);
    connected = impl.Connected;
    if (impl.Sequence != impl.SeenSequence)
    {
      impl.SeenSequence = impl.Sequence;
      changed = true;
      raw = impl.Raw;
      devicePipeline = impl.DevicePipeline;
    }
  }
  if (changed)
  {
    if (connected)
    {
      const Axes a = impl.Processed(raw, devicePipeline);
      std::copy(a.begin(), a.end(), impl.Axes);
    }
    else
    {
      std::fill(impl.Axes, impl.Axes + 6, 0.0);
    }
  }
  this->ApplyToStyle(step);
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

void vtkSpaceballDevice::SetInteractorStyle(vtkInteractorStylePhysicalCamera* style)
{
  Internals& impl = *this->Impl;
  if (impl.Style == style)
  {
    return;
  }
  if (impl.Style)
  {
    impl.Style->SetStepCallback(nullptr);
    impl.Style->SetTDxInput(true);
    const double zero[6] = { 0, 0, 0, 0, 0, 0 };
    impl.Style->SetDeviceInput(zero);
  }
  impl.Style = style;
  impl.AppliedOnce = false;
  if (style)
  {
    style->SetTDxInput(false);
    style->SetStepCallback([this](long long step) { this->StepCallback(step); });
  }
  this->StartPolling();
  this->Modified();
}

vtkInteractorStylePhysicalCamera* vtkSpaceballDevice::GetInteractorStyle()
{
  return this->Impl->Style;
}

void vtkSpaceballDevice::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  Internals& impl = *this->Impl;
  if (impl.Interactor == interactor)
  {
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
  if (impl.Interactor)
  {
    return impl.Interactor;
  }
  return impl.Style ? impl.Style->GetInteractor() : nullptr;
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
    news = impl.Connections != impl.SeenConnections || impl.Losses != impl.SeenLosses ||
      impl.Sequence != impl.SeenSequence;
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
void vtkSpaceballDevice::SetDeadZone(double zone)
{
  if (!(zone >= 0.0 && zone <= 0.9))
  {
    vtkErrorMacro(<< "SetDeadZone: refused, " << zone << " is outside [0, 0.9]");
    return;
  }
  this->Impl->Pipeline.DeadZones.fill(zone);
  this->Modified();
}

double vtkSpaceballDevice::GetDeadZone()
{
  return this->Impl->Pipeline.DeadZones[0]; // one zone for every axis
}

void vtkSpaceballDevice::SetSensitivity(int axis, double sensitivity)
{
  if (axis < 0 || axis > 5 || !(sensitivity >= 0.0 && sensitivity <= 100.0))
  {
    vtkErrorMacro(<< "SetSensitivity: refused, axis " << axis << " sensitivity " << sensitivity
                  << " (axis 0-5, sensitivity in [0, 100])");
    return;
  }
  this->Impl->Pipeline.Sensitivity[axis] = sensitivity;
  this->Modified();
}

double vtkSpaceballDevice::GetSensitivity(int axis)
{
  return axis >= 0 && axis < 6 ? this->Impl->Pipeline.Sensitivity[axis] : 0.0;
}

void vtkSpaceballDevice::SetResponseExponent(double exponent)
{
  if (!(exponent >= 0.1 && exponent <= 10.0))
  {
    vtkErrorMacro(<< "SetResponseExponent: refused, " << exponent << " is outside [0.1, 10]");
    return;
  }
  this->Impl->Pipeline.Exponent.fill(exponent);
  this->Modified();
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
  this->Modified();
}

bool vtkSpaceballDevice::GetAxisInverted(int axis)
{
  return axis >= 0 && axis < 6 && this->Impl->Pipeline.Inverted[axis];
}

void vtkSpaceballDevice::SetDominantAxis(bool on)
{
  this->Impl->Pipeline.Dominant = on;
  this->Modified();
}

bool vtkSpaceballDevice::GetDominantAxis()
{
  return this->Impl->Pipeline.Dominant;
}

void vtkSpaceballDevice::SetButtonAction(int button, int action)
{
  if (button < 0 || button > 31 || action < ACTION_NONE || action > ACTION_FIT_SCENE)
  {
    vtkErrorMacro(<< "SetButtonAction: refused, button " << button << " action " << action
                  << " (button 0-31, action 0-5)");
    return;
  }
  this->Impl->Actions[button] = action;
  this->Modified();
}

int vtkSpaceballDevice::GetButtonAction(int button)
{
  return button >= 0 && button < 32 ? this->Impl->Actions[button] : ACTION_NONE;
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
  os << indent << "HidApi backend: " << HidApiBackendName() << "\n";
}
