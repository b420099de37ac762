// SPDX-License-Identifier: BSD-3-Clause
/**
 * physcam-devices: the 6-DOF devices this machine has, live axes and
 * buttons, recording a session, and calibrating a device.
 *
 *   physcam-devices --list                  HID devices found, with permission problems
 *   physcam-devices [DEVICE] --show [SEC]   live axes (camera frame), forces and buttons
 *   physcam-devices [DEVICE] --record FILE [SEC]
 *                                           record a session (for --replay, tests, demos)
 *   physcam-devices [DEVICE] --record-counts FILE [SEC]
 *                                           record counts (for a calibration from files)
 *   physcam-devices [DEVICE] calibrate [--seconds S] [--grams G] [--axis A] [--lever-mm L]
 *                                      [--timeout S] [--profile-folder DIR]
 *   physcam-devices calibrate --rest FILE [--load FILE --grams G ...] [--profile-folder DIR]
 *
 * DEVICE: --serial PORT, --hid PATH or --replay FILE; none: the automatic search.
 *
 * A calibration reads the device at rest (each axis's offset and noise: its
 * dead zone), then, with a known load (a mass of G grams placed on the cap:
 * the axis A, by default ty, pressed down), the counts per newton of that
 * axis (per newton-metre for a rotation axis, with the load's lever). It
 * saves the device's profile, which vtkSpaceballDevice loads whenever that
 * device connects. Without --grams it asks for them; Enter alone skips the
 * load. Nothing is saved when anything fails (the device unplugged, a load
 * that is no load, a profile folder that cannot be written).
 */
#include "PhysCamDeviceBackend.h"
#include "PhysCamDeviceProfile.h"
#include "PhysCamFiles.h"
#include "PhysCamProfileFiles.h"
#include "vtkSpaceballDevice.h"

#include "vtkNew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <iostream>
#include <poll.h>
#include <string>
#include <sys/stat.h>
#include <thread>

namespace
{
int Usage(const char* message)
{
  std::fprintf(stderr,
    "physcam-devices: %s\n"
    "usage: physcam-devices --list\n"
    "       physcam-devices [--serial PORT | --hid PATH | --replay FILE] --show [SECONDS]\n"
    "       physcam-devices [--serial PORT | --hid PATH] --record FILE [SECONDS]\n"
    "       physcam-devices [--serial PORT | --hid PATH] --record-counts FILE [SECONDS]\n"
    "       physcam-devices [--serial PORT | --hid PATH] calibrate [--seconds S] [--grams G]\n"
    "                       [--axis tx|ty|tz|rx|ry|rz] [--lever-mm L] [--timeout S]\n"
    "                       [--profile-folder DIR]\n"
    "       physcam-devices calibrate --rest FILE [--load FILE --grams G ...]\n",
    message);
  return 2;
}

int Fail(const std::string& message)
{
  std::fprintf(stderr, "physcam-devices: %s\n", message.c_str());
  return 1;
}

// The options of a calibration.
struct Calibration
{
  double Seconds = 3.0;   // of each reading
  double Timeout = 300.0; // for the user: typing the grams, placing the load
  bool HaveGrams = false;
  double Grams = 0.0;
  int Axis = 1; // ty: pressed down
  double LeverMetres = 0.0;
  std::string RestFile;
  std::string LoadFile;
  std::string Folder;
};

// The live device as a recording of counts: its identity and full scales.
physcam::devices::CountsRecording DeviceRecording(vtkSpaceballDevice* device)
{
  physcam::devices::CountsRecording r;
  r.Device.VendorId = static_cast<std::uint16_t>(device->GetVendorId());
  r.Device.ProductId = static_cast<std::uint16_t>(device->GetProductId());
  r.Device.Serial = device->GetSerialNumber();
  r.Device.Model = device->GetDeviceName();
  r.TranslationFullScale = device->GetFullScale(0);
  r.RotationFullScale = device->GetFullScale(3);
  return r;
}

// Reads the device's counts for seconds (every 4 ms); "" or why not (the
// device went away: what names the reading).
std::string ReadCounts(vtkSpaceballDevice* device, double seconds, const char* what,
  std::vector<physcam::devices::CountsSample>& samples)
{
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  while (Clock::now() < end)
  {
    device->Poll();
    if (!device->IsConnected())
    {
      return std::string("the device went away during ") + what +
        " (unplugged?): nothing was saved";
    }
    physcam::devices::CountsSample s;
    s.Time = std::chrono::duration<double>(Clock::now() - start).count();
    device->GetCounts(s.Counts.data());
    samples.push_back(s);
    if (samples.size() >= physcam::devices::MaxCountsSamples)
    {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
  }
  return {};
}

// Before the rest is read: the counts the device had before its first
// report (zero) are not its rest. Waits until they have not changed for
// 0.3 s, at most 2 s (a device at rest may send nothing at all).
std::string Settle(vtkSpaceballDevice* device)
{
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::seconds(2);
  auto since = Clock::now();
  double last[6];
  device->GetCounts(last);
  while (Clock::now() < end && Clock::now() - since < std::chrono::milliseconds(300))
  {
    device->Poll();
    if (!device->IsConnected())
    {
      return "the device went away before the rest reading (unplugged?): nothing was saved";
    }
    double counts[6];
    device->GetCounts(counts);
    if (!std::equal(counts, counts + 6, last))
    {
      std::copy(counts, counts + 6, last);
      since = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
  }
  return {};
}

// A line from standard input within timeout seconds: false on a timeout or
// the end of the input.
bool ReadLine(double timeout, std::string& line)
{
  pollfd in{ 0, POLLIN, 0 };
  const int ms = static_cast<int>(std::min(timeout, 86400.0) * 1000.0);
  if (::poll(&in, 1, ms) <= 0)
  {
    return false;
  }
  return static_cast<bool>(std::getline(std::cin, line)) && line.size() < 256;
}

// Waits until the load moves the axis clearly and holds still for half a
// second, polling the device; "" or why not.
std::string WaitForLoad(
  vtkSpaceballDevice* device, const physcam::devices::RestReading& rest, int axis, double timeout)
{
  using Clock = std::chrono::steady_clock;
  const double threshold = 10.0 * std::max(rest.Noise[axis], 1.0);
  const auto end = Clock::now() + std::chrono::duration<double>(timeout);
  auto steadySince = Clock::now();
  double last = rest.Offset[axis];
  bool loaded = false;
  while (Clock::now() < end)
  {
    device->Poll();
    if (!device->IsConnected())
    {
      return "the device went away while waiting for the load (unplugged?): nothing was saved";
    }
    double counts[6];
    device->GetCounts(counts);
    const double c = counts[axis];
    const bool on = std::fabs(c - rest.Offset[axis]) >= threshold;
    if (!on || !loaded ||
      std::fabs(c - last) > 0.05 * std::fabs(last - rest.Offset[axis]) + rest.Noise[axis])
    {
      steadySince = Clock::now();
      last = c;
    }
    loaded = on;
    if (loaded && Clock::now() - steadySince > std::chrono::milliseconds(500))
    {
      return {};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
  }
  return "no load was seen on " + std::string(physcam::devices::AxisName(axis)) + " within " +
    std::to_string(static_cast<int>(timeout)) + " s: nothing was saved";
}

// The rest (and the load) applied to the device's profile (the saved one,
// else the model's), saved to its file in folder. Returns the exit code.
int CalibrateAndSave(const physcam::devices::CountsRecording& restRecording,
  const physcam::devices::CountsRecording* loadRecording, const Calibration& c)
{
  using namespace physcam::devices;
  PipelineSettings scales;
  scales.TranslationFullScale = restRecording.TranslationFullScale;
  scales.RotationFullScale = restRecording.RotationFullScale;
  RestReading rest;
  std::string error = CalibrateRest(restRecording.Samples, scales, rest);
  if (!error.empty())
  {
    return Fail("the rest: " + error + "; nothing was saved");
  }
  double perUnit = 0.0;
  if (loadRecording)
  {
    if (!loadRecording->Device.Same(restRecording.Device))
    {
      return Fail("the load was read from " + loadRecording->Device.Describe() +
        " and the rest from " + restRecording.Device.Describe() + ": nothing was saved");
    }
    error = CalibrateLoad(loadRecording->Samples, rest, c.Axis, c.Grams, c.LeverMetres, perUnit);
    if (!error.empty())
    {
      return Fail("the load: " + error + "; nothing was saved");
    }
  }
  const std::string folder = c.Folder.empty() ? DefaultProfileFolder() : c.Folder;
  if (folder.empty())
  {
    return Fail("no profile folder (no $HOME): give --profile-folder; nothing was saved");
  }
  const std::string path = folder + "/" + restRecording.Device.FileName();
  DeviceProfile profile = ModelProfile(restRecording.Device, scales);
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0)
  {
    error = ReadProfileFile(path, profile);
    if (error.empty())
    {
      error = ProfileMismatch(profile, restRecording.Device);
    }
    if (!error.empty())
    {
      return Fail("the profile '" + path + "' is refused: " + error +
        "; it was left as it is and nothing was saved");
    }
  }
  profile.Device = restRecording.Device;
  for (int i = 0; i < 6; ++i)
  {
    profile.Settings.RestOffset[i] = rest.Offset[i];
    profile.Settings.DeadZones[i] = rest.DeadZone[i];
  }
  char when[32] = "";
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof(when), "%Y-%m-%d", std::gmtime(&now));
  char source[128];
  if (loadRecording)
  {
    profile.Settings.CountsPerUnit[c.Axis] = perUnit;
    std::snprintf(source, sizeof(source), "calibrated %s: %s %.6g counts/%s under %.6g g", when,
      AxisName(c.Axis), perUnit, c.Axis < 3 ? "N" : "N.m", c.Grams);
    profile.Source = source;
  }
  error = WriteProfileFile(path, profile);
  if (!error.empty())
  {
    return Fail("cannot save the profile: " + error + "; nothing was changed");
  }
  std::printf("rest: %zu samples\n", restRecording.Samples.size());
  for (int i = 0; i < 6; ++i)
  {
    std::printf("  %s  offset %+9.3f counts  noise %7.3f counts  dead zone %.4f\n", AxisName(i),
      rest.Offset[i], rest.Noise[i], rest.DeadZone[i]);
  }
  if (loadRecording)
  {
    std::printf("load: %.6g g on %s: %.6g counts per %s\n", c.Grams, AxisName(c.Axis), perUnit,
      c.Axis < 3 ? "newton" : "newton-metre");
  }
  std::printf(
    "saved the profile of %s to %s\n", restRecording.Device.Describe().c_str(), path.c_str());
  return 0;
}

// A recording of counts from a file; "" or why not.
std::string ReadRecording(const std::string& path, physcam::devices::CountsRecording& r)
{
  std::string text;
  std::string error =
    physcam::files::ReadRegularFile(path, 64u << 20, "a recording of counts", text);
  if (error.empty())
  {
    error = physcam::devices::ParseCounts(text, r);
    if (!error.empty())
    {
      error = "'" + path + "', " + error;
    }
  }
  return error;
}

int CalibrateFromFiles(const Calibration& c)
{
  physcam::devices::CountsRecording rest, load;
  std::string error = ReadRecording(c.RestFile, rest);
  if (error.empty() && !c.LoadFile.empty())
  {
    if (!c.HaveGrams)
    {
      return Usage("a load file needs --grams, the load's mass");
    }
    error = ReadRecording(c.LoadFile, load);
  }
  if (!error.empty())
  {
    return Fail(error + "; nothing was saved");
  }
  return CalibrateAndSave(rest, c.LoadFile.empty() ? nullptr : &load, c);
}

int CalibrateLive(vtkSpaceballDevice* device, const Calibration& c)
{
  using namespace physcam::devices;
  if (c.HaveGrams)
  {
    const std::string bad = CheckLoad(c.Axis, c.Grams, c.LeverMetres);
    if (!bad.empty())
    {
      return Fail(bad + "; nothing was read or saved");
    }
  }
  std::printf("Calibrating %s. Leave the cap untouched.\n", device->GetDeviceName());
  std::fflush(stdout);
  std::string error = Settle(device);
  if (!error.empty())
  {
    return Fail(error);
  }
  std::printf("Reading the rest for %g s...\n", c.Seconds);
  std::fflush(stdout);
  CountsRecording rest = DeviceRecording(device);
  error = ReadCounts(device, c.Seconds, "the rest reading", rest.Samples);
  if (!error.empty())
  {
    return Fail(error);
  }
  PipelineSettings scales;
  scales.TranslationFullScale = rest.TranslationFullScale;
  scales.RotationFullScale = rest.RotationFullScale;
  RestReading reading;
  error = CalibrateRest(rest.Samples, scales, reading);
  if (!error.empty())
  {
    return Fail("the rest: " + error + "; nothing was saved");
  }
  Calibration withLoad = c;
  if (!c.HaveGrams)
  {
    std::printf("Put a known mass on the cap (pressing %s), type its grams and press Enter "
                "(Enter alone: no load): ",
      AxisName(c.Axis));
    std::fflush(stdout);
    std::string line;
    if (!ReadLine(c.Timeout, line))
    {
      return Fail("no answer within the timeout: nothing was saved");
    }
    if (!line.empty())
    {
      char* end = nullptr;
      withLoad.Grams = std::strtod(line.c_str(), &end);
      if (end == line.c_str() || *end != '\0')
      {
        return Fail("'" + line + "' is not a number of grams: nothing was saved");
      }
      withLoad.HaveGrams = true;
      const std::string bad = CheckLoad(c.Axis, withLoad.Grams, c.LeverMetres);
      if (!bad.empty())
      {
        return Fail(bad + "; nothing was saved");
      }
    }
  }
  if (!withLoad.HaveGrams)
  {
    return CalibrateAndSave(rest, nullptr, withLoad);
  }
  std::printf("Waiting for %g g on the cap...\n", withLoad.Grams);
  std::fflush(stdout);
  error = WaitForLoad(device, reading, c.Axis, c.Timeout);
  if (!error.empty())
  {
    return Fail(error);
  }
  std::printf("Hold still: reading the load for %g s...\n", c.Seconds);
  std::fflush(stdout);
  CountsRecording load = DeviceRecording(device);
  error = ReadCounts(device, c.Seconds, "the load reading", load.Samples);
  if (!error.empty())
  {
    return Fail(error);
  }
  return CalibrateAndSave(rest, &load, withLoad);
}

// Records the device's counts to path for seconds.
int RecordCounts(vtkSpaceballDevice* device, const std::string& path, double seconds)
{
  physcam::devices::CountsRecording r = DeviceRecording(device);
  const std::string error = ReadCounts(device, seconds, "the recording", r.Samples);
  if (!error.empty())
  {
    return Fail(error);
  }
  std::string text = physcam::devices::FormatCountsHeader(r);
  for (const physcam::devices::CountsSample& s : r.Samples)
  {
    text += physcam::devices::FormatCountsSample(s);
  }
  physcam::files::FileSet files;
  std::string bad = files.AddContents(path, text);
  if (bad.empty())
  {
    bad = files.Commit();
  }
  if (!bad.empty())
  {
    return Fail("cannot write '" + path + "': " + bad);
  }
  std::printf("%zu samples of counts in %s\n", r.Samples.size(), path.c_str());
  return 0;
}

int List()
{
  using namespace physcam::devices;
  std::unique_ptr<HidApi> api = MakeHidApi();
  const std::vector<HidDeviceInfo> all = api->Enumerate();
  const std::vector<HidDeviceInfo> found = SixDofDevices(all);
  std::printf(
    "hidapi (%s): %zu HID devices, %zu 6-DOF\n", HidApiBackendName(), all.size(), found.size());
  for (const HidDeviceInfo& d : all)
  {
    const UsbDevice* known = FindUsbDevice(d.VendorId, d.ProductId);
    const bool sixDof = std::any_of(
      found.begin(), found.end(), [&d](const HidDeviceInfo& f) { return f.Path == d.Path; });
    if (!sixDof && !IsBlacklisted(d.VendorId, d.ProductId) && d.VendorId != 0x256f &&
      d.VendorId != 0x046d)
    {
      continue;
    }
    const std::string problem = AccessProblem(d.Path,
      "install Devices/udev/69-physcam.rules (see Documentation/DEVICES.md, \"Permissions\") and plug the device in again");
    std::printf("  %s  %04x:%04x  %-36s %s%s\n", d.Path.c_str(), d.VendorId, d.ProductId,
      known ? known->Model : d.Product.c_str(),
      IsBlacklisted(d.VendorId, d.ProductId) ? "not a 6-DOF device"
        : sixDof                             ? "6-DOF"
                                             : "",
      problem.empty() ? "" : ("  " + problem).c_str());
  }
  std::printf("spacenavd: %s\n",
    HaveSpnav() ? (MakeSpnavBackend()->Open().empty() ? "running" : "not reachable")
                : "not built in");
  return 0;
}
} // namespace

namespace
{
// A number option's value within [low, high]; false with a message.
bool NumberOption(const std::string& name, const char* text, double low, double high, double& v)
{
  if (!text)
  {
    Usage((name + " needs a value").c_str());
    return false;
  }
  char* end = nullptr;
  v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v) || v < low || v > high)
  {
    std::fprintf(stderr, "physcam-devices: %s %s is not a number within [%g, %g]\n", name.c_str(),
      text, low, high);
    return false;
  }
  return true;
}
} // namespace

// A calibration's option a (its value from next): -1 when a is none of
// them, 0 when taken, else the exit code of a bad value.
int CalibrationOption(
  const std::string& a, const std::function<const char*()>& next, Calibration& calibration)
{
  if (a == "--seconds")
  {
    if (!NumberOption(a, next(), 0.1, 600.0, calibration.Seconds))
    {
      return 2;
    }
  }
  else if (a == "--timeout")
  {
    if (!NumberOption(a, next(), 0.1, 86400.0, calibration.Timeout))
    {
      return 2;
    }
  }
  else if (a == "--grams")
  {
    // Any number: the calibration says why a load is no load.
    const char* v = next();
    if (!v)
    {
      return Usage("--grams needs a value");
    }
    char* end = nullptr;
    calibration.Grams = std::strtod(v, &end);
    if (end == v || *end != '\0')
    {
      return Fail(std::string("--grams ") + v + " is not a number of grams");
    }
    calibration.HaveGrams = true;
  }
  else if (a == "--lever-mm")
  {
    double mm = 0.0;
    if (!NumberOption(a, next(), 0.0, 1e6, mm))
    {
      return 2;
    }
    calibration.LeverMetres = mm / 1000.0;
  }
  else if (a == "--axis")
  {
    const char* v = next();
    calibration.Axis = v ? physcam::devices::AxisFromName(v) : -1;
    if (calibration.Axis < 0)
    {
      return Usage("--axis is one of tx ty tz rx ry rz");
    }
  }
  else if (a == "--rest" || a == "--load" || a == "--profile-folder")
  {
    const char* v = next();
    if (!v)
    {
      return Usage((a + " needs a value").c_str());
    }
    (a == "--rest"      ? calibration.RestFile
        : a == "--load" ? calibration.LoadFile
                        : calibration.Folder) = v;
  }
  else
  {
    return -1;
  }
  return 0;
}

// --show: the live forces and buttons for seconds.
int Show(vtkSpaceballDevice* device, double seconds)
{
  std::printf("%s\n", device->GetDeviceName());
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end)
  {
    device->Poll();
    double f[6];
    device->GetForces(f);
    std::printf("\rF %+7.3f %+7.3f %+7.3f N  T %+7.4f %+7.4f %+7.4f N.m  buttons %08x %s", f[0],
      f[1], f[2], f[3], f[4], f[5], device->GetButtons(),
      device->IsConnected() ? "" : "(disconnected)");
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  }
  std::printf("\n");
  return 0;
}

int main(int argc, char* argv[])
{
  vtkNew<vtkSpaceballDevice> device;
  std::string mode;
  std::string record;
  double seconds = 10.0;
  Calibration calibration;
  bool chosen = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--list")
    {
      return List();
    }
    else if (a == "--serial" || a == "--hid" || a == "--replay")
    {
      const char* v = next();
      if (!v)
      {
        return Usage((a + " needs a value").c_str());
      }
      chosen = true;
      if (a == "--serial")
      {
        device->SetSerialPort(v);
      }
      else if (a == "--hid")
      {
        device->SetHidPath(v);
      }
      else
      {
        device->SetReplayFile(v);
      }
    }
    else if (a == "--show" || a == "--record" || a == "--record-counts")
    {
      mode = a;
      if (a != "--show")
      {
        const char* v = next();
        if (!v)
        {
          return Usage((a + " needs a file").c_str());
        }
        record = v;
      }
      if (i + 1 < argc && argv[i + 1][0] != '-')
      {
        char* end = nullptr;
        seconds = std::strtod(argv[++i], &end);
        if (!end || *end || !(seconds > 0.0) || seconds > 86400.0)
        {
          return Usage("the duration is a number of seconds");
        }
      }
    }
    else if (a == "calibrate" || a == "--calibrate")
    {
      mode = "calibrate";
    }
    else if (const int taken = CalibrationOption(a, next, calibration); taken >= 0)
    {
      if (taken > 0)
      {
        return taken;
      }
    }
    else if (a == "--help" || a == "-h")
    {
      Usage("6-DOF devices");
      return 0;
    }
    else
    {
      return Usage(("unknown argument " + a).c_str());
    }
  }
  if (mode.empty())
  {
    return Usage("say --list, --show, --record, --record-counts or calibrate");
  }
  if (mode == "calibrate" && !calibration.RestFile.empty())
  {
    if (chosen)
    {
      return Usage("calibrate reads either a device or the files --rest and --load, not both");
    }
    return CalibrateFromFiles(calibration);
  }
  if (mode == "calibrate" && !calibration.LoadFile.empty())
  {
    return Usage("a --load file needs its --rest file");
  }
  if (!calibration.Folder.empty())
  {
    device->SetProfileFolder(calibration.Folder.c_str());
  }
  if (mode == "--record")
  {
    device->SetRecordFile(record.c_str());
  }
  device->SetAutoConnect(false);
  if (!device->Open())
  {
    std::fprintf(stderr, "physcam-devices: %s\n", device->GetLastMessage());
    return 1;
  }
  device->Poll(); // the connection, and the device's profile
  if (mode == "calibrate")
  {
    const int code = CalibrateLive(device, calibration);
    device->Close();
    return code;
  }
  if (mode == "--record-counts")
  {
    const int code = RecordCounts(device, record, seconds);
    device->Close();
    return code;
  }
  const int code = Show(device, seconds);
  device->Close();
  return code;
}
