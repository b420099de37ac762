// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to vtkSpaceballDevice: its state, shared by its source files
 * (vtkSpaceballDevice.cxx: the device, its polling and its pipeline;
 * vtkSpaceballDeviceProfiles.cxx: the profiles).
 */
#ifndef vtkSpaceballDeviceInternals_h
#define vtkSpaceballDeviceInternals_h

#include "vtkSpaceballDevice.h"

#include "PhysCamDeviceBackend.h"
#include "PhysCamDeviceProfile.h"
#include "PhysCamDeviceReader.h"
#include "PhysCamPushedHid.h"

#include "vtkCallbackCommand.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

// The state the reader thread shares with the main thread lives in
// DeviceReader (PhysCamDeviceReader.h); the rest is the main thread's.
struct vtkSpaceballDevice::Internals : public physcam::devices::DeviceReader
{
  std::string SerialPort;
  std::string HidPath;
  std::string ReplayFile;
  std::string RecordFile;
  std::shared_ptr<physcam::devices::HidApi> Hid;
  // The device whose reports the application hands over (OpenHidReports),
  // while it is the chosen one (Hid is then it).
  std::shared_ptr<physcam::devices::PushedHid> Pushed;
  void DropPushedHid()
  {
    if (this->Pushed && this->Hid == this->Pushed)
    {
      this->Hid.reset();
    }
    this->Pushed.reset();
  }

  // The pipeline, set on the main thread; the frame and scales come from the
  // backend when it opens.
  physcam::devices::PipelineSettings Pipeline;

  // Main thread only.
  bool WasConnected = false;
  std::uint64_t SeenConnections = 0;
  std::uint64_t SeenLosses = 0;
  std::uint64_t SeenSequence = 0;
  /// Found, lost or moved since the last Poll (on the main thread, under Lock).
  bool HasNews() const
  {
    return this->Connections != this->SeenConnections || this->Losses != this->SeenLosses ||
      this->Sequence != this->SeenSequence;
  }
  physcam::devices::DeviceReader::Clock::time_point SeenTime;
  physcam::devices::DeviceReader::Clock::time_point
    SampledAt; // the time of the last step sampled, on the reports' clock
  double Axes[6] = { 0, 0, 0, 0, 0, 0 };
  std::uint32_t Buttons = 0;        // as the last poll saw them (its events, GetButtons)
  std::uint32_t SampledButtons = 0; // as the last step took them
  // The sample a style last took (Record), and whether the device's now differs.
  double Applied[6] = { 0, 0, 0, 0, 0, 0 };
  std::uint32_t AppliedButtons = 0;
  bool AppliedOnce = false;
  bool ChangedSinceSampled() const
  {
    return !this->AppliedOnce || this->AppliedButtons != this->Buttons ||
      !std::equal(this->Axes, this->Axes + 6, this->Applied);
  }
  // The newest input as forces and torques, and as counts (Poll).
  double Forces[6] = { 0, 0, 0, 0, 0, 0 };
  double Counts[6] = { 0, 0, 0, 0, 0, 0 };
  // The connected device and its profile (main thread; Poll copies the identity).
  physcam::devices::DeviceIdentity Present; // the connected device, when HaveConnected
  bool HaveConnected = false;
  physcam::devices::DeviceIdentity ProfileDevice; // the device whose profile the settings are
  bool HaveProfileDevice = false;
  std::string ProfileFolder;
  std::string ProfilePath;
  std::string ProfileSource;
  std::string SerialNumber;
  std::string LastMessage;
  std::string LastError; // why the last Open failed
  std::string DisplayName;
  vtkWeakPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkCallbackCommand> PollObserver;
  vtkSmartPointer<vtkCallbackCommand> WakeObserver;
  int PollTimer = -1;
  vtkWeakPointer<vtkRenderWindowInteractor> Polling; // whose timers poll
  std::ofstream Record;
  physcam::devices::DeviceReader::Clock::time_point OpenedAt;

  // Replay.
  bool Replaying = false;
  std::vector<physcam::devices::SessionSample> Session;
  size_t Cursor = 0;

  // The user's pipeline changed: the reader's copy too, and what it processed.
  void PipelineChanged()
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    this->SetUserPipeline(this->Pipeline);
  }
};

#endif
