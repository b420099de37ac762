// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamDeviceReader.h"

#include <cmath>

namespace physcam
{
namespace devices
{

void DeviceReader::Push(const std::string& message)
{
  this->Messages.push_back(message);
  while (this->Messages.size() > MaxMessages)
  {
    this->Messages.pop_front();
  }
}

void DeviceReader::Keep(double steadySeconds)
{
  this->RawTime = std::isfinite(steadySeconds) ? ClockInstant(steadySeconds) : Clock::now();
  ++this->Sequence;
  Report r;
  r.Time = this->RawTime;
  r.Raw = this->Raw;
  r.Buttons = this->RawButtons;
  this->ProcessRaw();
  r.Processed = this->RawProcessed;
  this->History.push_back(r);
  while (this->History.size() > MaxHistory)
  {
    this->History.pop_front();
  }
}

void DeviceReader::Configure(const Backend& device)
{
  this->Name = device.DeviceName();
  this->Identity = device.Identity();
  this->DevicePipeline = PipelineSettings();
  device.ConfigurePipeline(this->DevicePipeline);
  this->DevicePipeline.CountsPerUnit =
    ModelProfile(this->Identity, this->DevicePipeline).Settings.CountsPerUnit;
}

PipelineSettings DeviceReader::Effective() const
{
  PipelineSettings s = this->UserPipeline;
  s.Frame = this->DevicePipeline.Frame;
  s.TranslationFullScale = this->DevicePipeline.TranslationFullScale;
  s.RotationFullScale = this->DevicePipeline.RotationFullScale;
  for (int i = 0; i < 6; ++i)
  {
    if (!(s.CountsPerUnit[i] > 0.0))
    {
      s.CountsPerUnit[i] = this->DevicePipeline.CountsPerUnit[i];
    }
  }
  return s;
}

void DeviceReader::ProcessRaw()
{
  this->RawForces = ProcessForces(this->Raw, this->Effective());
  this->RawProcessed = PushFractions(this->RawForces);
}

Axes DeviceReader::Process(const RawAxes& raw) const
{
  return physcam::devices::Process(raw, this->Effective());
}

void DeviceReader::SetUserPipeline(const PipelineSettings& settings)
{
  this->UserPipeline = settings;
  for (Report& r : this->History)
  {
    r.Processed = this->Process(r.Raw);
  }
  this->ProcessRaw();
}

void DeviceReader::WakeMain(std::unique_lock<std::mutex>& guard)
{
  if (this->WakeOnReport.exchange(false))
  {
    const std::function<void()> call = this->WakeCall;
    if (!call)
    {
      this->Woken = true;
    }
    guard.unlock();
    if (call)
    {
      call();
    }
    else
    {
      this->Waker.Wake();
    }
    guard.lock();
  }
}

void DeviceReader::Run(std::function<std::unique_ptr<Backend>(std::string&)> search)
{
  // An exception of a backend, of the search or of an allocation would leave
  // the thread and end the program: it is said, the device is dropped and
  // looked for again, as one that went away.
  for (;;)
  {
    std::string what;
    try
    {
      this->ReadUntilStopped(search);
      return;
    }
    catch (const std::exception& e)
    {
      what = e.what();
    }
    catch (...)
    {
      what = "an error that is not a std::exception";
    }
    try
    {
      std::unique_ptr<Backend> dropped;
      {
        std::unique_lock<std::mutex> guard(this->Lock);
        dropped = std::move(this->Device);
        if (this->Connected)
        {
          this->Connected = false;
          ++this->Losses;
          this->Raw = RawAxes{};
          this->RawButtons = 0;
          this->Keep();
        }
        this->Push("the device's reader failed (" + what + "); looking for the device again");
        this->WakeMain(guard); // may leave the lock released
      }
      if (dropped)
      {
        dropped->Close(); // without the lock, so that the main thread's polls do not wait on it
      }
      std::unique_lock<std::mutex> guard(this->Lock);
      if (!this->Running || this->Stopping)
      {
        return;
      }
      this->Wake.wait_for(guard, std::chrono::milliseconds(RetryMs));
    }
    catch (...)
    {
      return; // not even that could be done: the reader stops, the program goes on
    }
  }
}

void DeviceReader::ReadUntilStopped(
  const std::function<std::unique_ptr<Backend>(std::string&)>& search)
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
        this->Configure(*this->Device);
        this->Raw = RawAxes{};
        this->Keep();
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
        this->Keep(r.Time);
        break;
      case Reading::Result::Gone:
        this->Connected = false;
        ++this->Losses;
        this->Raw = RawAxes{};
        this->RawButtons = 0;
        this->Keep();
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

} // namespace devices
} // namespace physcam
