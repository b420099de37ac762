// SPDX-License-Identifier: BSD-3-Clause
/**
 * physcam-walkthrough: walk through a building, or explore your own data,
 * with the physical camera.
 *
 *   physcam-walkthrough [options] [FILE]
 *
 * Without FILE: the built-in building of Data/ with its viscosity field (the
 * camera glides through the halls and slows near walls and furniture). FILE:
 * a surface, a scene or a volume (see PhysCamScene.h for the formats).
 *
 * With a display a window opens: the keys and mouse of the physical camera
 * (H shows them), a 6-DOF device when one is found (now or later), the status
 * line and the regime of each axis, sliders for the main parameters (V), P and
 * O to save and load the parameters, C to record the camera path and export it.
 *
 * Without a display (or with --headless) a recorded input session drives the
 * physics: Data/sessions/building-tour.txt on the building,
 * volume-inspection.txt on a file, or the one given by --replay. Written to
 * the output folder, all or nothing: frame-NNNN.png, speed-plot.png (speed
 * against time, the regimes shaded), flight-log.csv, camera-path.txt
 * (keyframes for vtkCameraInterpolator), camera-path.vtp (the polyline), and
 * walkthrough.mp4 when ffmpeg is on the PATH.
 *
 * --play-path FILE plays a camera path back through vtkCameraInterpolator
 * instead (in the window, or to frames).
 */
#include "PhysCamBuilding.h"
#include "PhysCamErrorText.h"
#include "PhysCamFiles.h"
#include "PhysCamHud.h"
#include "PhysCamProgress.h"
#include "PhysCamRecording.h"
#include "PhysCamScene.h"
#include "PhysCamTargetCycle.h"
#include "PhysCamVolumeViews.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraController.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkProximityField.h"
#include "vtkSpaceballDevice.h"
#include "vtkVolumeProximityField.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCameraInterpolator.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkLightKit.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataReader.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <spawn.h>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace
{
namespace wt = physcam::walkthrough;
using physcam::ErrorText;

struct Options
{
  std::string File;
  std::string Output = "walkthrough-output";
  std::string Preset;
  std::string Parameters;
  std::string SaveParameters = "physcam-parameters.json";
  std::string Serial;
  std::string Replay;
  std::string Field;
  std::string FieldArray;
  std::string PlayPath;
  std::string Screenshot;
  std::string ButtonValuator; // NAME:DOWN:UP, the device's buttons counted from 1
  std::string WheelValuator;
  std::string View; // a volume's: surface, volume, both ("": by --inside)
  int Slices = -1; // the volume's slices: 1 shown, 0 not, -1 with --inside
  double QuitAfter = 0.0;
  double DeadZone = -1.0;                 // -1: the device's default
  double Sensitivity[2] = { -1.0, -1.0 }; // translation, rotation
  bool DominantAxis = false;
  bool NoField = false;
  bool NoCollision = false;
  bool HasIso = false;
  double Iso = 0.0;
  bool HasInside = false;
  double Inside[3] = { 0.0, 0.0, 0.0 };
  bool Headless = false;
  bool Sliders = false;
  bool NoHud = false;
  bool Video = true;
  double FrameRate = 10.0;
  double Coast = 3.0;
  int Width = 960;
  int Height = 600;
};

const char* const UsageText =
  "usage: physcam-walkthrough [options] [FILE]\n"
  "  FILE                 a surface, scene or volume (%s);\n"
  "                       without it, the built-in building\n"
  "  --headless           no window: replay a session and write frames (also\n"
  "                       without a display)\n"
  "  --replay SESSION     the recorded input session that drives the camera\n"
  "  --output DIR         where the frames, plot and path go (walkthrough-output)\n"
  "  --frame-rate N       frames per second of simulated time, 1-60 (10)\n"
  "  --coast SECONDS      simulated after the session's last sample, 0-60 (3)\n"
  "  --size WxH           the window or frame size (960x600)\n"
  "  --preset NAME        the metaphor to start with (walk on the building,\n"
  "                       velocity on a file)\n"
  "  --parameters FILE    load camera parameters (JSON) at the start\n"
  "  --save-parameters F  where P saves them (physcam-parameters.json)\n"
  "  --field FILE.vti     a viscosity field for the scene (its first array, or\n"
  "  --field-array NAME)  this one); a surface gets a proximity field otherwise\n"
  "  --no-field           no viscosity field\n"
  "  --iso VALUE          a volume's field from this iso-value (by default from\n"
  "                       its transfer function: what is visible)\n"
  "  --inside X,Y,Z       start the camera there with a body that collides with\n"
  "                       the volume's walls (inside a cavity, it stays in it)\n"
  "  --no-collision       the camera's body passes through the scene (it\n"
  "                       collides with it in walk, flying-vehicle, explore)\n"
  "  --view MODE          a volume's view: surface (its walls lit from the eye),\n"
  "                       volume or both (surface with --inside, else volume)\n"
  "  --slices, --no-slices  a volume's three slices beside the view, or not\n"
  "                       (shown with --inside)\n"
  "  --sliders            show the sliders in headless frames too\n"
  "  --no-hud             frames without the status line and regimes\n"
  "  --no-video           no walkthrough.mp4 even when ffmpeg is there\n"
  "  --play-path FILE     play a camera path (camera-path.txt) back instead\n"
  "  --serial PORT        a serial Spaceball or Magellan on this port\n"
  "  --dead-zone X        a live device's dead zone, 0-0.9 (0.03)\n"
  "  --sensitivity T[,R]  its sensitivity, translation and rotation, 0-100 (1)\n"
  "  --dominant-axis      only its largest axis moves the camera\n"
  "  --button-valuator NAME:DOWN:UP  the device's buttons DOWN and UP (from 1)\n"
  "                       nudge a parameter's valuator (\"brake:3:4\")\n"
  "  --wheel-valuator NAME  the mouse wheel nudges it instead of pushing\n"
  "  --quit-after SECONDS close the window after this long (demos, tests)\n"
  "  --screenshot FILE    write the window to this PNG when it closes\n";

int Usage(const std::string& message)
{
  std::fprintf(stderr, "physcam-walkthrough: %s\n", message.c_str());
  std::fprintf(stderr, UsageText, wt::ReadableFormats());
  return 2;
}

int Fail(const std::string& message)
{
  std::fprintf(stderr, "physcam-walkthrough: %s\n", message.c_str());
  return 1;
}

bool ParseNumber(const char* text, double low, double high, double& value)
{
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v) || v < low || v > high)
  {
    return false;
  }
  value = v;
  return true;
}

// WxH, each a whole number in [64, 8192]. Read as digits, checked before any
// conversion to int: sscanf's %d would wrap 4294967360 to 64.
bool ParseSize(const char* text, int& width, int& height)
{
  auto whole = [](const char*& p, int& out)
  {
    long long v = 0;
    const char* start = p;
    while (*p >= '0' && *p <= '9')
    {
      v = v * 10 + (*p - '0');
      if (v > 8192)
      {
        return false;
      }
      ++p;
    }
    if (p == start || v < 64)
    {
      return false;
    }
    out = static_cast<int>(v);
    return true;
  };
  const char* p = text;
  int w = 0;
  int h = 0;
  if (!whole(p, w) || *p++ != 'x' || !whole(p, h) || *p != '\0')
  {
    return false;
  }
  width = w;
  height = h;
  return true;
}

// The most frames a headless run writes (3 hours at 10 frames a second).
constexpr int MaxFrames = 100000;

// Parses the command line; returns -1 to go on, else the exit code.
int ParseOptions(int argc, char* argv[], Options& o)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto flag = [&](const char* name, bool& target, bool value)
    {
      if (a == name)
      {
        target = value;
        return true;
      }
      return false;
    };
    if (flag("--headless", o.Headless, true) || flag("--no-field", o.NoField, true) ||
      flag("--no-collision", o.NoCollision, true) || flag("--sliders", o.Sliders, true) ||
      flag("--no-hud", o.NoHud, true) || flag("--no-video", o.Video, false) ||
      flag("--dominant-axis", o.DominantAxis, true))
    {
      continue;
    }
    if (a == "--slices" || a == "--no-slices")
    {
      o.Slices = a == "--slices" ? 1 : 0;
      continue;
    }
    if (a == "--help" || a == "-h")
    {
      std::printf(UsageText, wt::ReadableFormats());
      return 0;
    }
    struct Text
    {
      const char* Name;
      std::string* Target;
    };
    const Text texts[] = { { "--output", &o.Output }, { "--preset", &o.Preset },
      { "--parameters", &o.Parameters }, { "--save-parameters", &o.SaveParameters },
      { "--serial", &o.Serial }, { "--replay", &o.Replay }, { "--field", &o.Field },
      { "--field-array", &o.FieldArray }, { "--play-path", &o.PlayPath },
      { "--screenshot", &o.Screenshot }, { "--button-valuator", &o.ButtonValuator },
      { "--wheel-valuator", &o.WheelValuator }, { "--view", &o.View } };
    bool taken = false;
    for (const Text& t : texts)
    {
      if (a == t.Name)
      {
        if (i + 1 >= argc)
        {
          return Usage(a + " needs a value");
        }
        *t.Target = argv[++i];
        taken = true;
      }
    }
    if (taken)
    {
      continue;
    }
    if (a == "--size" || a == "--frame-rate" || a == "--coast" || a == "--quit-after" ||
      a == "--dead-zone" || a == "--sensitivity" || a == "--iso" || a == "--inside")
    {
      if (i + 1 >= argc)
      {
        return Usage(a + " needs a value");
      }
      const char* v = argv[++i];
      if (a == "--size")
      {
        if (!ParseSize(v, o.Width, o.Height))
        {
          return Usage("--size takes WxH from 64x64 to 8192x8192, for example 960x600");
        }
      }
      else if (a == "--frame-rate" && !ParseNumber(v, 1.0, 60.0, o.FrameRate))
      {
        return Usage("--frame-rate takes a number of frames per second from 1 to 60");
      }
      else if (a == "--coast" && !ParseNumber(v, 0.0, 60.0, o.Coast))
      {
        return Usage("--coast takes a number of seconds from 0 to 60");
      }
      else if (a == "--quit-after" && !ParseNumber(v, 0.1, 86400.0, o.QuitAfter))
      {
        return Usage("--quit-after takes a number of seconds from 0.1 to 86400");
      }
      else if (a == "--inside")
      {
        const std::string text = v;
        const std::size_t c1 = text.find(',');
        const std::size_t c2 = c1 == std::string::npos ? c1 : text.find(',', c1 + 1);
        if (c2 == std::string::npos ||
          !ParseNumber(text.substr(0, c1).c_str(), -1e15, 1e15, o.Inside[0]) ||
          !ParseNumber(text.substr(c1 + 1, c2 - c1 - 1).c_str(), -1e15, 1e15, o.Inside[1]) ||
          !ParseNumber(text.substr(c2 + 1).c_str(), -1e15, 1e15, o.Inside[2]))
        {
          return Usage("--inside takes X,Y,Z, three numbers (a point in the scene)");
        }
        o.HasInside = true;
      }
      else if (a == "--iso")
      {
        if (!ParseNumber(v, -1e30, 1e30, o.Iso))
        {
          return Usage("--iso takes a number (a value of the volume's scalars)");
        }
        o.HasIso = true;
      }
      else if (a == "--dead-zone" && !ParseNumber(v, 0.0, 0.9, o.DeadZone))
      {
        return Usage("--dead-zone takes a number from 0 to 0.9");
      }
      else if (a == "--sensitivity")
      {
        const std::string text = v;
        const std::size_t comma = text.find(',');
        const std::string t = text.substr(0, comma);
        const std::string r = comma == std::string::npos ? t : text.substr(comma + 1);
        if (!ParseNumber(t.c_str(), 0.0, 100.0, o.Sensitivity[0]) ||
          !ParseNumber(r.c_str(), 0.0, 100.0, o.Sensitivity[1]))
        {
          return Usage("--sensitivity takes T or T,R, numbers from 0 to 100");
        }
      }
      continue;
    }
    if (!a.empty() && a[0] == '-')
    {
      return Usage("unknown option " + a);
    }
    if (!o.File.empty())
    {
      return Usage("only one file can be opened");
    }
    o.File = a;
  }
  if (!o.FieldArray.empty() && o.Field.empty())
  {
    return Usage("--field-array goes with --field");
  }
  if (o.NoField && !o.Field.empty())
  {
    return Usage("--field and --no-field contradict each other");
  }
  return -1;
}

// Whether a visible actor shows polygons or triangle strips.
bool HasSurfaces(vtkRenderer* renderer)
{
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    auto* data = actor->GetVisibility() && actor->GetMapper()
      ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0))
      : nullptr;
    if (data && (data->GetNumberOfPolys() > 0 || data->GetNumberOfStrips() > 0))
    {
      return true;
    }
  }
  return false;
}

// The body's radius before it is fitted where it starts (StartInside): the
// preset's, or explore's size, a hundredth of the scene, when it has none.
double PresetBodyRadius(vtkPhysicalCameraParameters* parameters)
{
  const double radius = parameters->GetCollisionRadius();
  return radius > 0.0 ? radius : 0.01 * parameters->GetCharacteristicLength();
}

// The viscosity field asked for: the building's, a file, a proximity field
// of a surface, or none.
std::string SetUpField(const Options& o, wt::Scene& scene, vtkRenderer* renderer,
  vtkInteractorStylePhysicalCamera* style)
{
  if (o.NoField)
  {
    return "";
  }
  vtkSmartPointer<vtkImageData> field = scene.Viscosity;
  std::string array = "Viscosity";
  bool volumesOwn = false; // the field made from the volume's data
  if (!o.Field.empty())
  {
    std::uint64_t size = 0;
    const std::string unreadable =
      physcam::files::CheckRegularFile(o.Field, std::uint64_t(4) << 30, "a field file", &size);
    if (!unreadable.empty())
    {
      return "the field is refused: " + unreadable;
    }
    if (size == 0)
    {
      return "the field '" + o.Field + "' is an empty file, not a VTK image (.vti)";
    }
    vtkNew<vtkXMLImageDataReader> reader;
    ErrorText readError;
    readError.Watch(reader, true);
    reader->SetFileName(o.Field.c_str());
    reader->Update();
    field = reader->GetOutput();
    if (field->GetNumberOfPoints() == 0)
    {
      return "the field '" + o.Field + "' holds no image that can be read (a .vti is needed)" +
        readError.Reason();
    }
    if (field->GetPointData()->GetNumberOfArrays() == 0)
    {
      return "the field '" + o.Field + "' is an image without point data; a field needs an array" +
        readError.Reason();
    }
    array = o.FieldArray.empty() ? field->GetPointData()->GetArrayName(0) : o.FieldArray;
    if (!field->GetPointData()->GetArray(array.c_str()))
    {
      return "the field '" + o.Field + "' has no point array '" + array + "'";
    }
  }
  else if (!field && (scene.Kind == wt::Scene::SURFACE || scene.Kind == wt::Scene::IMPORTED))
  {
    // The camera slows near the user's surfaces too.
    // A scene of points or lines only has no surface to slow near: it is
    // shown and flown all the same, without a field.
    if (!HasSurfaces(renderer))
    {
      std::printf("physcam-walkthrough: no viscosity field: the scene has no surfaces\n");
      return "";
    }
    vtkNew<vtkProximityField> proximity;
    proximity->SetRenderer(renderer);
    proximity->SetDimensions(96, 96, 96);
    proximity->SetPadding(0.2);
    proximity->SetNearValue(6.0);
    ErrorText proximityError;
    proximityError.Watch(proximity, true);
    wt::ReportProgress(proximity, "computing the viscosity field");
    proximity->Update();
    field = proximity->GetOutput();
    if (!field->GetPointData()->GetArray("Viscosity"))
    {
      return "no viscosity field could be made from the surfaces" + proximityError.Reason();
    }
  }
  else if (!field && scene.Kind == wt::Scene::VOLUME && scene.Image)
  {
    // A volume's own field: the signed distance to what is visible (its
    // transfer function, or --iso), slow inside it and near it.
    vtkNew<vtkVolumeProximityField> volumeField;
    volumeField->SetInputData(scene.Image);
    if (o.HasIso)
    {
      volumeField->SetIsoValue(o.Iso);
      wt::ShowValuesAbove(scene, o.Iso);
    }
    else
    {
      volumeField->SetOpacityFunction(scene.Volume->GetProperty()->GetScalarOpacity());
    }
    volumeField->SetNearValue(6.0);
    // Its Distance is the body's collision field: exact out to the body's
    // radius and two cell diagonals (the radius the body will have at most:
    // StartInside may only make it smaller).
    double spacing[3];
    scene.Image->GetSpacing(spacing);
    volumeField->SetExactBand(PresetBodyRadius(style->GetParameters()) +
      2.0 * std::sqrt(spacing[0] * spacing[0] + spacing[1] * spacing[1] + spacing[2] * spacing[2]));
    ErrorText volumeError;
    volumeError.Watch(volumeField, true);
    // The pipeline's own "returned failure" after the filter's error says
    // nothing more: kept off the console.
    ErrorText pipelineError;
    pipelineError.Watch(volumeField->GetExecutive());
    wt::ReportProgress(volumeField, "computing the volume's field");
    volumeField->Update();
    field = volumeField->GetOutput();
    if (!field->GetPointData()->GetArray("Viscosity"))
    {
      if (o.HasIso || o.HasInside)
      {
        return "no field could be made from the volume" + volumeError.Reason();
      }
      // Shown and flown all the same, without a field of its own.
      std::printf("physcam-walkthrough: no field for the volume%s\n", volumeError.Reason().c_str());
      return "";
    }
    scene.Collision = field; // its Distance: the walls of what is visible
    volumesOwn = true;
  }
  else if (o.HasIso)
  {
    return "--iso is for a volume; the scene is not one";
  }
  if (!field)
  {
    return "";
  }
  ErrorText reason;
  reason.Watch(style);
  reason.Watch(style->GetParameters());
  const bool ok = style->SetViscosityField(field, array.c_str());
  if (ok && volumesOwn)
  {
    // A volume's own field ends at the image, which holds its data tightly:
    // beyond it is the air, far from what is visible.
    style->SetViscosityFieldOutsidePolicy(vtkPhysicalCameraParameters::FIELD_OUTSIDE_DEFAULT, 1.0);
  }
  reason.Forget(style);
  reason.Forget(style->GetParameters());
  if (!ok)
  {
    return "the viscosity field was refused: " + reason.Get();
  }
  return "";
}

std::string FindOnPath(const char* program)
{
  const char* path = std::getenv("PATH");
  std::string all = path ? path : "";
  std::size_t start = 0;
  while (start <= all.size())
  {
    const std::size_t end = all.find(':', start);
    const std::string dir =
      all.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0)
    {
      return candidate;
    }
    if (end == std::string::npos)
    {
      break;
    }
    start = end + 1;
  }
  return "";
}

// The frames as an H.264 video, when ffmpeg is there. Returns "" or the error.
std::string MakeVideo(const std::string& ffmpeg, const wt::OutputFolder& out, double frameRate)
{
  const std::string rate = std::to_string(frameRate);
  const std::string frames = out.Path("frame-%04d.png");
  const std::string video = out.Path("walkthrough.mp4");
  std::vector<std::string> args = { ffmpeg, "-loglevel", "error", "-y", "-framerate", rate, "-i",
    frames, "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
    video };
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
  {
    return "cannot run '" + ffmpeg + "'";
  }
  int status = 0;
  waitpid(pid, &status, 0);
  struct stat info;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || stat(video.c_str(), &info) != 0 ||
    info.st_size == 0)
  {
    std::remove(video.c_str());
    return "ffmpeg could not make the video (exit " +
      std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  }
  return "";
}

// Frames per second of the display, from the time between renders; and the
// mean while moving (frames one after the other, less than a second apart),
// which idle time does not dilute.
struct FrameClock
{
  std::chrono::steady_clock::time_point Last;
  double Rate = 0.0;
  bool Started = false;
  double MovingSeconds = 0.0;
  long long MovingFrames = 0;
  void Tick()
  {
    const auto now = std::chrono::steady_clock::now();
    if (this->Started)
    {
      const double dt = std::chrono::duration<double>(now - this->Last).count();
      if (dt > 0.0 && dt < 1.0)
      {
        this->Rate = this->Rate > 0.0 ? 0.9 * this->Rate + 0.1 / dt : 1.0 / dt;
        this->MovingSeconds += dt;
        ++this->MovingFrames;
      }
    }
    this->Last = now;
    this->Started = true;
  }
  double MovingRate() const
  {
    return this->MovingSeconds > 0.0 ? this->MovingFrames / this->MovingSeconds : 0.0;
  }
};

struct App
{
  Options Opt;
  wt::Scene Scene;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkInteractorStylePhysicalCamera> Style;
  vtkNew<vtkSpaceballDevice> Device;
  wt::Hud Hud;
  wt::TargetCycle Targets;
  wt::FlightRecorder Path;
  wt::VolumeViews Views;
  bool RecordingPath = false;
  double PathStart = 0.0;
  FrameClock Clock;
  long long FramesRendered = 0;
  int QuitTimer = -1;
  std::chrono::steady_clock::time_point Started = std::chrono::steady_clock::now();

  bool Windowed = false;  // in a window, where what happens is told on standard output
  bool HelpShown = false; // as last told (the first frame tells)

  double Now() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Started).count();
  }

  // The status line's message, also on standard output (for scripts and tests).
  void Tell(const std::string& message)
  {
    this->Hud.SetMessage(message);
    std::printf("physcam-walkthrough: %s\n", message.c_str());
    std::fflush(stdout);
  }

  void OnKey(vtkRenderWindowInteractor* interactor)
  {
    const std::string key = interactor->GetKeySym() ? interactor->GetKeySym() : "";
    if (key == "v" || key == "V")
    {
      this->Hud.SetSlidersVisible(!this->Hud.GetSlidersVisible());
    }
    else if (key == "p" || key == "P")
    {
      const bool ok = this->Style->GetParameters()->Save(this->Opt.SaveParameters.c_str());
      this->Tell(ok ? "parameters saved to " + this->Opt.SaveParameters
                    : "could not save " + this->Opt.SaveParameters + " (see the terminal)");
    }
    else if (key == "o" || key == "O")
    {
      const bool ok = this->Style->GetParameters()->Load(this->Opt.SaveParameters.c_str());
      this->Tell(ok ? "parameters loaded from " + this->Opt.SaveParameters
                    : "could not load " + this->Opt.SaveParameters + "; kept the parameters");
    }
    else if (key == "Next" || key == "Prior")
    {
      const int pages = this->Hud.GetNumberOfSliderPages();
      const int page = (this->Hud.GetSliderPage() + (key == "Next" ? 1 : pages - 1)) % pages;
      this->Hud.SetSliderPage(page);
      this->Hud.SetSlidersVisible(true);
      this->Tell(this->Hud.GetSliderPageTitle(page));
    }
    else if (key == "b" || key == "B")
    {
      this->Tell(this->BindParameters());
    }
    else if (key == "c" || key == "C")
    {
      this->TogglePathRecording();
    }
    else if ((key == "i" || key == "I") && this->Views.Attached())
    {
      this->Tell(this->Views.NextMode());
    }
    else if ((key == "l" || key == "L") && this->Views.Attached())
    {
      this->Tell(this->Views.ToggleSlices());
      const int* size = this->Window->GetSize();
      this->Hud.Resize(this->Views.Resize(size[0], size[1]), size[1]);
    }
    else if (key == "Print")
    {
      this->Tell(this->WriteScreenshot());
    }
    else
    {
      return;
    }
    this->Window->Render();
  }

  // The B key: the parameters as they are now bound to the file opened, so
  // that opening it again restores them. What happened, for the HUD.
  std::string BindParameters()
  {
    if (this->Opt.File.empty())
    {
      return "the built-in building is no file to bind parameters to: open a file";
    }
    vtkPhysicalCameraParameters* parameters = this->Style->GetParameters();
    vtkNew<vtkCallbackCommand> quiet;
    const unsigned long tag = parameters->AddObserver(vtkCommand::ErrorEvent, quiet);
    const bool ok = parameters->BindToFile(this->Opt.File.c_str());
    parameters->RemoveObserver(tag);
    return ok ? "parameters bound to " + physcam::files::NameOf(this->Opt.File) +
        ": opening it restores them"
              : std::string("could not bind the parameters: ") + parameters->GetLastError();
  }

  // The Print key: the window as it is now into physcam-screenshot-NNN.png
  // in the working folder, the first name that is free (never over a file).
  std::string WriteScreenshot()
  {
    for (int n = 1; n <= 999; ++n)
    {
      char name[64];
      std::snprintf(name, sizeof(name), "physcam-screenshot-%03d.png", n);
      struct stat info;
      if (lstat(name, &info) == 0)
      {
        continue;
      }
      return wt::WriteWindowImage(this->Window, name) ? std::string("screenshot ") + name
                                                      : std::string("cannot write ") + name;
    }
    return "no screenshot: physcam-screenshot-001.png to -999.png are all taken";
  }

  void TogglePathRecording()
  {
    if (!this->RecordingPath)
    {
      this->Path.Clear();
      this->RecordingPath = true;
      this->PathStart = this->Now();
      this->Tell("recording the camera path (C stops and exports it)");
      return;
    }
    this->RecordingPath = false;
    int keys = 0;
    const double length = this->Style->GetParameters()->GetCharacteristicLength();
    std::string error = this->Path.WriteKeyframes("camera-path.txt", 0.005 * length, 0.5, &keys);
    if (error.empty())
    {
      error = this->Path.WritePolyline("camera-path.vtp");
    }
    this->Tell(error.empty()
        ? "camera path: " + std::to_string(keys) + " keyframes in camera-path.txt, camera-path.vtp"
        : error);
  }

  void BeforeRender()
  {
    this->Clock.Tick();
    ++this->FramesRendered;
    if (this->RecordingPath)
    {
      const double t = this->Now() - this->PathStart;
      if (this->Path.Poses().empty() || t - this->Path.Poses().back().Time >= 1.0 / 30.0)
      {
        this->Path.Add(t, this->Style, this->Renderer->GetActiveCamera());
      }
    }
    this->Hud.SetFrameRate(this->Clock.Rate);
    this->Hud.Update();
    if (this->Windowed && this->Style->GetHelpVisible() != this->HelpShown)
    {
      this->HelpShown = this->Style->GetHelpVisible();
      std::printf("physcam-walkthrough: help %s\n", this->HelpShown ? "shown" : "hidden");
      std::fflush(stdout);
    }
  }
};

// "physcam-walkthrough: <what>: position x y z focal x y z up x y z", flushed.
void PrintPose(const char* what, vtkCamera* camera)
{
  double p[3], f[3], u[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  camera->GetViewUp(u);
  std::printf("physcam-walkthrough: %s: position %.17g %.17g %.17g focal %.17g %.17g %.17g up "
              "%.17g %.17g %.17g\n",
    what, p[0], p[1], p[2], f[0], f[1], f[2], u[0], u[1], u[2]);
  std::fflush(stdout);
}

// The device's panel: four pages of sliders after the parameters', one
// setting of each of the six axes a page (dead zone, sensitivity, on/off,
// inversion). A change takes effect at the next step; the new value is said.
void AddDevicePages(App& app)
{
  vtkSpaceballDevice* device = app.Device;
  const char* axes[6] = { "tx", "ty", "tz", "rx", "ry", "rz" };
  std::vector<wt::Hud::Valuator> zones, sensitivity, enabled, inverted;
  for (int a = 0; a < 6; ++a)
  {
    wt::Hud::Valuator v;
    v.Name = std::string("dead zone ") + axes[a];
    v.Get = [device, a]() { return device->GetAxisDeadZone(a); };
    v.Set = [device, a](double x) { device->SetAxisDeadZone(a, x); };
    v.Max = 0.5;
    zones.push_back(v);
    v = wt::Hud::Valuator();
    v.Name = std::string("sensitivity ") + axes[a];
    v.Get = [device, a]() { return device->GetSensitivity(a); };
    v.Set = [device, a](double x) { device->SetSensitivity(a, x); };
    v.Min = 0.01;
    v.Max = 100.0;
    v.Logarithmic = true;
    sensitivity.push_back(v);
    v = wt::Hud::Valuator();
    v.Name = axes[a];
    v.Get = [device, a]() { return device->GetAxisEnabled(a) ? 1.0 : 0.0; };
    v.Set = [device, a](double x) { device->SetAxisEnabled(a, x >= 0.5); };
    v.Switch = true;
    enabled.push_back(v);
    v.Name = std::string("inverted ") + axes[a];
    v.Get = [device, a]() { return device->GetAxisInverted(a) ? 1.0 : 0.0; };
    v.Set = [device, a](double x) { device->SetAxisInverted(a, x >= 0.5); };
    inverted.push_back(v);
  }
  app.Hud.AddValuatorPage("the device's dead zones", zones);
  app.Hud.AddValuatorPage("the device's sensitivity", sensitivity);
  app.Hud.AddValuatorPage("the device's axes on and off", enabled);
  app.Hud.AddValuatorPage("the device's inversions", inverted);
  App* self = &app;
  app.Hud.SetChangedCallback([self](const std::string& title) { self->Tell(title); });
}

// A left click on a slice: the camera set there (or refused, said), and the
// click kept from the style.
struct ClickOnSlices : vtkCommand
{
  static ClickOnSlices* New() { return new ClickOnSlices; }
  App* Application = nullptr;
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
    const int* at = interactor->GetEventPosition();
    const std::string said = this->Application->Views.Click(at[0], at[1]);
    if (!said.empty())
    {
      this->Application->Tell(said);
      PrintPose("clicked", this->Application->Renderer->GetActiveCamera());
      this->AbortFlagOn();
      this->Application->Window->Render();
    }
  }
};

// A 6-DOF device: the one asked for, or the first found (quietly: most
// machines have none), now or when plugged in; the user's pipeline settings
// and its messages on the status line. Returns -1 to go on, else the exit code.
int OpenDevice(App& app)
{
  vtkNew<vtkCallbackCommand> quiet; // the device holds it
  const bool asked = !app.Opt.Replay.empty() || !app.Opt.Serial.empty();
  if (!app.Opt.Replay.empty())
  {
    app.Device->SetReplayFile(app.Opt.Replay.c_str());
  }
  else if (!app.Opt.Serial.empty())
  {
    app.Device->SetSerialPort(app.Opt.Serial.c_str());
  }
  else
  {
    app.Device->AddObserver(vtkCommand::WarningEvent, quiet);
  }
  if (!app.Device->Open() && asked)
  {
    return Fail(app.Device->GetLastError());
  }
  // The user's pipeline settings, for a live device (a replay is recorded
  // after the pipeline).
  if (app.Opt.DeadZone >= 0.0)
  {
    app.Device->SetDeadZone(app.Opt.DeadZone);
  }
  for (int axis = 0; axis < 6; ++axis)
  {
    if (app.Opt.Sensitivity[axis / 3] >= 0.0)
    {
      app.Device->SetSensitivity(axis, app.Opt.Sensitivity[axis / 3]);
    }
  }
  app.Device->SetDominantAxis(app.Opt.DominantAxis);
  vtkNew<vtkCallbackCommand> deviceMessage;
  deviceMessage->SetClientData(&app);
  deviceMessage->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void* data)
    {
      auto* a = static_cast<App*>(client);
      if (event == vtkSpaceballDevice::DeviceConnectedEvent)
      {
        a->Tell(std::string("device: ") + a->Device->GetDeviceName());
      }
      else if (event == vtkSpaceballDevice::DeviceDisconnectedEvent)
      {
        a->Tell("device unplugged; the camera coasts");
      }
      else if (data)
      {
        a->Tell(static_cast<const char*>(data));
      }
    });
  app.Device->AddObserver(vtkSpaceballDevice::DeviceConnectedEvent, deviceMessage);
  app.Device->AddObserver(vtkSpaceballDevice::DeviceDisconnectedEvent, deviceMessage);
  return -1;
}

int RunInteractive(App& app)
{
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(app.Window);
  interactor->SetInteractorStyle(app.Style);
  interactor->SetDesiredUpdateRate(25.0); // volumes lower their sampling to keep this
  interactor->SetStillUpdateRate(0.5);
  app.Style->SetHelpVisible(true);
  app.Windowed = true;
  if (!app.Opt.NoHud)
  {
    AddDevicePages(app);
    app.Hud.CreateSliders(interactor); // shown: V hides them
  }
  vtkNew<vtkCallbackCommand> keys;
  keys->SetClientData(&app);
  keys->SetCallback([](vtkObject* caller, unsigned long, void* client, void*)
    { static_cast<App*>(client)->OnKey(static_cast<vtkRenderWindowInteractor*>(caller)); });
  interactor->AddObserver(vtkCommand::KeyPressEvent, keys);
  vtkNew<vtkCallbackCommand> resize;
  resize->SetClientData(&app);
  resize->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*)
    {
      auto* a = static_cast<App*>(client);
      const int* size = a->Window->GetSize();
      a->Hud.Resize(a->Views.Resize(size[0], size[1]), size[1]);
    });
  app.Window->AddObserver(vtkCommand::WindowResizeEvent, resize);
  // A click on a slice sets the camera there: before the style, which then
  // does not turn on it.
  vtkNew<ClickOnSlices> click;
  click->Application = &app;
  interactor->AddObserver(vtkCommand::LeftButtonPressEvent, click, 1.0);

  const int opened = OpenDevice(app);
  if (opened >= 0)
  {
    return opened;
  }
  app.Style->AddInputSource(app.Device); // the style hands it its interactor
  interactor->Initialize();
  if (app.Device->IsConnected())
  {
    app.Tell(std::string("device: ") + app.Device->GetDeviceName());
  }
  // Closing by itself after --quit-after seconds, with a screenshot if asked.
  vtkNew<vtkCallbackCommand> quit;
  quit->SetClientData(&app);
  quit->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void* data)
    {
      auto* a = static_cast<App*>(client);
      if (data && *static_cast<int*>(data) == a->QuitTimer)
      {
        static_cast<vtkRenderWindowInteractor*>(caller)->TerminateApp();
      }
    });
  // What the window does, on standard output for scripts and tests: the pose
  // when it opens and each time the camera comes to rest, in full precision.
  vtkNew<vtkCallbackCommand> rest;
  rest->SetClientData(&app);
  rest->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*)
    {
      auto* a = static_cast<App*>(client);
      PrintPose("at rest", a->Renderer->GetActiveCamera());
      const std::string target = a->Targets.Describe();
      if (!target.empty())
      {
        std::printf("physcam-walkthrough: %s\n", target.c_str());
        std::fflush(stdout);
      }
    });
  app.Style->AddObserver(vtkCommand::EndInteractionEvent, rest);
  app.Window->Render();
  PrintPose("window open", app.Renderer->GetActiveCamera());
  const std::string slices = app.Views.DescribeSlices();
  if (!slices.empty())
  {
    std::printf("physcam-walkthrough: %s\n", slices.c_str());
    std::fflush(stdout);
  }
  // The window's time counts from here: loading the scene (and making its
  // collision field) and the first frame are not part of it, and --quit-after
  // counts from here too (its timer armed now, not before the first frame).
  app.Started = std::chrono::steady_clock::now();
  if (app.Opt.QuitAfter > 0.0)
  {
    interactor->AddObserver(vtkCommand::TimerEvent, quit);
    app.QuitTimer = interactor->CreateOneShotTimer(
      static_cast<unsigned long>(std::lround(1000.0 * app.Opt.QuitAfter)));
  }
  interactor->Start();
  if (!app.Opt.Screenshot.empty() && !wt::WriteWindowImage(app.Window, app.Opt.Screenshot))
  {
    return Fail("cannot write the screenshot '" + app.Opt.Screenshot + "'");
  }
  double x[3];
  app.Renderer->GetActiveCamera()->GetPosition(x);
  const double seconds = app.Now();
  std::printf("physcam-walkthrough: window closed after %.1f s, %lld frames rendered "
              "(%.0f fps while moving), camera at %.2f %.2f %.2f\n",
    seconds, app.FramesRendered, app.Clock.MovingRate(), x[0], x[1], x[2]);
  return 0;
}

// Plays a keyframe file back through vtkCameraInterpolator.
int PlayPath(App& app, bool interactive)
{
  vtkNew<vtkCameraInterpolator> interpolator;
  std::vector<wt::CameraPose> keyframes;
  const std::string error = wt::ReadKeyframes(app.Opt.PlayPath, interpolator, &keyframes);
  if (!error.empty())
  {
    return Fail(error);
  }
  const double t0 = interpolator->GetMinimumT(), t1 = interpolator->GetMaximumT();
  vtkCamera* camera = app.Renderer->GetActiveCamera();
  if (interactive)
  {
    // In the window, in real time: a one-shot timer re-armed at every frame
    // keeps the window responsive (Esc or closing it stops the playback).
    struct Playback
    {
      vtkCameraInterpolator* Interpolator;
      App* Application;
      double T0, T1;
      std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
    } playback{ interpolator, &app, t0, t1 };
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(app.Window);
    interactor->SetInteractorStyle(nullptr); // the path moves the camera, nothing else
    vtkNew<vtkCallbackCommand> tick;
    tick->SetClientData(&playback);
    tick->SetCallback(
      [](vtkObject* caller, unsigned long, void* client, void*)
      {
        auto* p = static_cast<Playback*>(client);
        auto* iren = static_cast<vtkRenderWindowInteractor*>(caller);
        const double t = p->T0 +
          std::chrono::duration<double>(std::chrono::steady_clock::now() - p->Start).count();
        p->Interpolator->InterpolateCamera(
          std::min(t, p->T1), p->Application->Renderer->GetActiveCamera());
        p->Application->Renderer->ResetCameraClippingRange();
        iren->Render();
        if (t < p->T1)
        {
          iren->CreateOneShotTimer(10);
        }
        else
        {
          iren->TerminateApp();
        }
      });
    vtkNew<vtkCallbackCommand> escape;
    escape->SetCallback(
      [](vtkObject* caller, unsigned long, void*, void*)
      {
        auto* iren = static_cast<vtkRenderWindowInteractor*>(caller);
        if (iren->GetKeySym() && std::string(iren->GetKeySym()) == "Escape")
        {
          iren->TerminateApp();
        }
      });
    interactor->AddObserver(vtkCommand::TimerEvent, tick);
    interactor->AddObserver(vtkCommand::KeyPressEvent, escape);
    interactor->Initialize();
    interactor->CreateOneShotTimer(10);
    interactor->Start();
    std::printf(
      "physcam-walkthrough: played %zu keyframes over %.1f s\n", keyframes.size(), t1 - t0);
    return 0;
  }
  wt::OutputFolder out;
  std::string problem = out.Open(app.Opt.Output);
  if (!problem.empty())
  {
    return Fail(problem);
  }
  int frame = 0;
  for (double t = t0; t <= t1 + 1e-9; t = t0 + frame / app.Opt.FrameRate)
  {
    interpolator->InterpolateCamera(t, camera);
    app.Renderer->ResetCameraClippingRange();
    char name[64];
    std::snprintf(name, sizeof(name), "frame-%04d.png", frame++);
    if (!wt::WriteWindowImage(app.Window, out.Path(name)))
    {
      return Fail("cannot write '" + out.FinalPath(name) + "'");
    }
  }
  problem = out.Commit();
  if (!problem.empty())
  {
    return Fail(problem);
  }
  std::printf("physcam-walkthrough: %d frames of the camera path (%zu keyframes, %.1f s) in %s/\n",
    frame, keyframes.size(), t1 - t0, app.Opt.Output.c_str());
  return 0;
}

int RunHeadless(App& app, const std::string& dataFolder)
{
  Options& o = app.Opt;
  // The session: the one given, else the tour that fits the scene.
  std::string session = o.Replay;
  if (session.empty())
  {
    session = dataFolder + "/sessions/" +
      (app.Scene.Kind == wt::Scene::BUILDING ? "building-tour.txt" : "volume-inspection.txt");
  }
  app.Device->SetReplayFile(session.c_str());
  if (!app.Device->Open())
  {
    const std::string why = app.Device->GetLastError();
    return Fail(!why.empty() ? why : "cannot replay '" + session + "'");
  }
  app.Style->AddInputSource(app.Device);

  wt::OutputFolder out;
  std::string problem = out.Open(o.Output);
  if (!problem.empty())
  {
    return Fail(problem);
  }
  // The sliders belong to an interactor, which is never started here.
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(app.Window);
  if (!o.NoHud && o.Sliders)
  {
    app.Hud.CreateSliders(interactor);
  }
  app.Hud.SetFrameRate(o.FrameRate);

  const double duration = app.Device->GetReplayDuration() + o.Coast;
  const double frameCount = std::floor(duration * o.FrameRate + 1e-9) + 1.0;
  if (!(frameCount <= MaxFrames))
  {
    return Fail("the session '" + session + "' lasts " + std::to_string(duration) +
      " s: " + std::to_string(frameCount) + " frames at " + std::to_string(o.FrameRate) +
      " a second, more than the " + std::to_string(MaxFrames) + " this program writes");
  }
  const int frames = static_cast<int>(frameCount);
  wt::ProgressLine progress("rendering");
  for (int frame = 0; frame < frames; ++frame)
  {
    progress.Update(static_cast<double>(frame) / frames,
      "frame " + std::to_string(frame + 1) + " of " + std::to_string(frames));
    const double t = frame / o.FrameRate;
    if (frame > 0)
    {
      app.Style->Advance(1.0 / o.FrameRate);
    }
    app.Path.Add(t, app.Style, app.Renderer->GetActiveCamera());
    if (!o.NoHud)
    {
      app.Hud.Update();
    }
    char name[64];
    std::snprintf(name, sizeof(name), "frame-%04d.png", frame);
    if (!wt::WriteWindowImage(app.Window, out.Path(name)))
    {
      return Fail("cannot write '" + out.FinalPath(name) + "'");
    }
  }
  const double length = app.Style->GetParameters()->GetCharacteristicLength();
  int keys = 0;
  for (const std::string& error : { app.Path.WritePlot(out.Path("speed-plot.png"), 900, 420),
         app.Path.WriteLog(out.Path("flight-log.csv")),
         app.Path.WriteKeyframes(out.Path("camera-path.txt"), 0.005 * length, 0.5, &keys),
         app.Path.WritePolyline(out.Path("camera-path.vtp")) })
  {
    if (!error.empty())
    {
      return Fail(error);
    }
  }
  std::string video;
  const std::string ffmpeg = o.Video ? FindOnPath("ffmpeg") : "";
  if (!ffmpeg.empty())
  {
    problem = MakeVideo(ffmpeg, out, o.FrameRate);
    if (!problem.empty())
    {
      return Fail(problem);
    }
    video = ", walkthrough.mp4";
  }
  problem = out.Commit();
  if (!problem.empty())
  {
    return Fail(problem);
  }
  double x[3];
  app.Renderer->GetActiveCamera()->GetPosition(x);
  std::printf("physcam-walkthrough: %d frames of %.1f s in %s/ (camera at %.2f %.2f %.2f)\n",
    frames, (frames - 1) / o.FrameRate, o.Output.c_str(), x[0], x[1], x[2]);
  std::printf("physcam-walkthrough: speed-plot.png, flight-log.csv, camera-path.txt (%d "
              "keyframes), camera-path.vtp%s\n",
    keys, video.c_str());
  return 0;
}
// --button-valuator NAME:DOWN:UP and --wheel-valuator NAME: -1 to go on, else
// the exit code (a name that is no valuator, buttons that are not two of 1-32).
int BindValuators(App& app)
{
  vtkPhysicalCameraController* controller = app.Style->GetController();
  vtkNew<vtkCallbackCommand> quiet;
  const unsigned long tag = controller->AddObserver(vtkCommand::ErrorEvent, quiet);
  std::string problem;
  const std::string& b = app.Opt.ButtonValuator;
  if (!b.empty())
  {
    const std::size_t second = b.rfind(':');
    const std::size_t first = second == std::string::npos ? second : b.rfind(':', second - 1);
    int down = 0, up = 0;
    char rest = 0;
    if (first == std::string::npos || first == 0 ||
      std::sscanf(b.c_str() + first, ":%d:%d%c", &down, &up, &rest) != 2 ||
      !controller->BindValuatorToButtons(b.substr(0, first).c_str(), down - 1, up - 1))
    {
      problem = "--button-valuator takes NAME:DOWN:UP, a valuator and two buttons of 1-32 (the "
                "valuators: ";
    }
  }
  if (problem.empty() && !app.Opt.WheelValuator.empty() &&
    !controller->BindValuatorToWheel(app.Opt.WheelValuator.c_str()))
  {
    problem = "--wheel-valuator takes a valuator's name (the valuators: ";
  }
  controller->RemoveObserver(tag);
  if (problem.empty())
  {
    return -1;
  }
  for (int k = 0; k < vtkPhysicalCameraController::GetNumberOfValuators(); ++k)
  {
    problem += std::string(k ? ", " : "") + vtkPhysicalCameraController::GetValuatorName(k);
  }
  return Usage(problem + ")");
}

// The parameters bound to the file opened (B binds them), unless the user
// chose a preset or a parameter file: that choice wins. Said either way; a
// bad binding is said and changes nothing.
void RestoreBoundParameters(App& app)
{
  const Options& o = app.Opt;
  if (o.File.empty())
  {
    return;
  }
  vtkPhysicalCameraParameters* parameters = app.Style->GetParameters();
  const std::string binding = parameters->GetBindingFile(o.File.c_str());
  struct stat st;
  const bool bound = !binding.empty() && ::stat(binding.c_str(), &st) == 0;
  if (!o.Preset.empty() || !o.Parameters.empty())
  {
    if (bound)
    {
      std::printf("physcam-walkthrough: kept the %s you chose; the parameters bound to '%s' "
                  "were not restored\n",
        o.Parameters.empty() ? "preset" : "parameters", o.File.c_str());
    }
    return;
  }
  vtkNew<vtkCallbackCommand> quiet;
  const unsigned long tag = parameters->AddObserver(vtkCommand::ErrorEvent, quiet);
  const int restored = parameters->RestoreBoundTo(o.File.c_str());
  parameters->RemoveObserver(tag);
  if (restored == vtkPhysicalCameraParameters::RESTORED)
  {
    std::printf("physcam-walkthrough: restored the camera parameters bound to '%s' (%s)\n",
      o.File.c_str(), binding.c_str());
  }
  else if (restored == vtkPhysicalCameraParameters::REFUSED)
  {
    // One line: a JSON reader's message spans several.
    std::string why = parameters->GetLastError();
    for (char& c : why)
    {
      c = c == '\n' || c == '\r' || c == '\t' ? ' ' : c;
    }
    std::printf("physcam-walkthrough: the parameters bound to '%s' were refused: %s; kept the "
                "preset\n",
      o.File.c_str(), why.c_str());
  }
  std::fflush(stdout);
}

// The camera: the scene's length, the preset, a parameter file, the body and
// its collision, the viscosity field. Returns -1 to go on, else the exit code.
int SetUpCamera(App& app)
{
  Options& o = app.Opt;
  std::string error;
  app.Style->SetDefaultRenderer(app.Renderer);
  vtkPhysicalCameraParameters* parameters = app.Style->GetParameters();
  if (app.Scene.CharacteristicLength > 0.0)
  {
    // The presets fit the scene's own size (the building: walking at 1.5 m/s).
    app.Style->AutoCharacteristicLengthOff();
    parameters->SetCharacteristicLength(app.Scene.CharacteristicLength);
  }
  const std::string preset =
    !o.Preset.empty() ? o.Preset : (app.Scene.Kind == wt::Scene::BUILDING ? "walk" : "velocity");
  if (!parameters->ApplyPreset(preset.c_str()))
  {
    std::string names;
    for (int k = 0; k < vtkPhysicalCameraParameters::GetNumberOfPresets(); ++k)
    {
      names += std::string(k ? ", " : "") + vtkPhysicalCameraParameters::GetPresetName(k);
    }
    return Usage("unknown preset '" + preset + "' (the presets: " + names + ")");
  }
  parameters->SetWorldUp(app.Scene.WorldUp);
  if (!o.Parameters.empty())
  {
    if (!parameters->Load(o.Parameters.c_str()))
    {
      return Fail(
        "the parameters in '" + o.Parameters + "' were refused: " + parameters->GetLastError());
    }
  }
  RestoreBoundParameters(app);
  // The body collides with the building's own field, or with a file's
  // actors (their field is made when the camera first moves with a body);
  // a volume has no surfaces to collide with.
  if (!o.NoCollision)
  {
    if (app.Scene.Collision)
    {
      if (!app.Style->SetCollisionField(app.Scene.Collision, "Distance"))
      {
        return Fail("the building's collision field was refused");
      }
    }
    else if (app.Scene.Kind == wt::Scene::SURFACE || app.Scene.Kind == wt::Scene::IMPORTED)
    {
      app.Style->SetCollideWithScene(true);
    }
  }
  vtkNew<vtkCallbackCommand> contact;
  contact->SetClientData(&app);
  contact->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { static_cast<App*>(client)->Path.MarkContact(); });
  app.Style->AddObserver(vtkInteractorStylePhysicalCamera::ContactEvent, contact);
  app.Style->Advance(0.0); // attach: the characteristic length comes from the scene
  error = SetUpField(o, app.Scene, app.Renderer, app.Style);
  if (!error.empty())
  {
    return Fail(error);
  }
  if (app.Scene.Kind == wt::Scene::VOLUME && app.Scene.Collision && !o.NoCollision &&
    !app.Style->SetCollisionField(app.Scene.Collision, "Distance"))
  {
    return Fail("the volume's collision field was refused");
  }
  return -1;
}

// --inside: the camera placed there, looking the same way, with a body that
// fits where it starts. Returns -1 to go on, else the exit code.
int StartInside(App& app)
{
  Options& o = app.Opt;
  vtkPhysicalCameraParameters* parameters = app.Style->GetParameters();
  // There, looking the same way, with a body (explore's size when the
  // preset has none) that the scene's walls hold.
  if (o.NoCollision || !(app.Scene.Collision || app.Style->GetCollideWithScene()))
  {
    return Fail("--inside needs the scene's walls: a volume's field or a surface's collision");
  }
  // How far the walls are there: a start inside what is visible (or on
  // its surface) has no cavity to stay in.
  const auto measure = [&](double v)
  {
    char text[64];
    std::snprintf(text, sizeof(text), "%.3g%s%s", v, app.Scene.LengthUnit.empty() ? "" : " ",
      app.Scene.LengthUnit.c_str());
    return std::string(text);
  };
  char insideText[96];
  std::snprintf(insideText, sizeof(insideText), "%g,%g,%g", o.Inside[0], o.Inside[1], o.Inside[2]);
  double clearance = std::numeric_limits<double>::infinity();
  if (app.Scene.Collision)
  {
    clearance = wt::DistanceAt(app.Scene.Collision, o.Inside);
    if (std::isnan(clearance))
    {
      return Fail(std::string("--inside ") + insideText + " is outside the volume");
    }
    if (!(clearance > 0.0))
    {
      return Fail(std::string("--inside ") + insideText + " is in what the volume shows (" +
        measure(-clearance) +
        " deep), not in a cavity: choose a point where the values are below the iso-value");
    }
  }
  // A body that fits where it starts: the preset's, at most half the
  // distance to the walls there.
  double radius = PresetBodyRadius(parameters);
  if (radius > 0.5 * clearance)
  {
    radius = 0.5 * clearance;
    std::printf("physcam-walkthrough: a body of radius %s, to fit where it starts (%s from the "
                "walls)\n",
      measure(radius).c_str(), measure(clearance).c_str());
  }
  parameters->SetCollisionRadius(radius);
  vtkCamera* camera = app.Renderer->GetActiveCamera();
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->SetPosition(o.Inside);
  camera->SetFocalPoint(o.Inside[0] + focal[0] - position[0], o.Inside[1] + focal[1] - position[1],
    o.Inside[2] + focal[2] - position[2]);
  app.Renderer->ResetCameraClippingRange();
  app.Style->Advance(0.0);
  return -1;
}

// What is shown over the scene: the HUD, the targets' cycle and, in the
// window, the HUD brought up to date before each render.
void SetUpOverlays(App& app, bool interactive)
{
  Options& o = app.Opt;
  if (!o.NoHud)
  {
    app.Hud.Attach(app.Renderer, app.Style);
    app.Hud.Resize(app.Views.Resize(o.Width, o.Height), o.Height);
    app.Hud.SetSceneDescription(app.Scene.Description);
    app.Hud.SetLengthUnit(app.Scene.LengthUnit);
  }
  // What the controller moves besides the camera: T and the device's third
  // button walk the cycle. Told on standard output; in the window, on the
  // status line too (headless frames show only the HUD's tag: a message
  // lasts a while of real time).
  app.Targets.Attach(app.Renderer, app.Style, app.Scene.Kind != wt::Scene::VOLUME,
    app.Scene.Sculpture, o.NoHud ? nullptr : &app.Hud,
    [&app, interactive](const std::string& message)
    {
      if (interactive)
      {
        app.Tell(message);
      }
      else
      {
        std::printf("physcam-walkthrough: %s\n", message.c_str());
        std::fflush(stdout);
      }
    });
  vtkNew<vtkCallbackCommand> beforeRender;
  beforeRender->SetClientData(&app);
  beforeRender->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { static_cast<App*>(client)->BeforeRender(); });
  if (interactive && !o.NoHud)
  {
    app.Renderer->AddObserver(vtkCommand::StartEvent, beforeRender);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  App app;
  Options& o = app.Opt;
  const int parsed = ParseOptions(argc, argv, o);
  if (parsed >= 0)
  {
    return parsed;
  }
  const char* display = std::getenv("DISPLAY");
  const bool interactive = !o.Headless && display && *display;
  if (!display || !*display)
  {
    // VTK renders through X here, also off screen.
    return Fail("rendering needs an X display, also off screen; without a screen run it under "
                "a virtual one: xvfb-run -a physcam-walkthrough ... (scripts/walkthrough does)");
  }

  const std::string dataFolder = wt::FindDataFolder(argv[0]);
  app.Renderer->SetBackground(0.56, 0.66, 0.8);
  app.Renderer->SetBackground2(0.2, 0.26, 0.4);
  app.Renderer->GradientBackgroundOn();
  app.Window->SetSize(o.Width, o.Height);
  app.Window->SetWindowName("PhysCam walkthrough");
  app.Window->SetMultiSamples(0);
  app.Window->AddRenderer(app.Renderer);
  if (!interactive)
  {
    app.Window->SetOffScreenRendering(1);
  }

  // The scene.
  std::string error;
  if (o.File.empty())
  {
    if (dataFolder.empty())
    {
      return Fail("the built-in building is not found: set PHYSCAM_DATA_DIR to the Data folder "
                  "(physcam-make-data remakes it)");
    }
    error = wt::LoadBuilding(dataFolder, app.Renderer, app.Scene);
  }
  else
  {
    error = wt::LoadFile(o.File, app.Renderer, app.Window, app.Scene);
  }
  if (!error.empty())
  {
    return Fail(error);
  }
  if (app.Scene.Kind != wt::Scene::VOLUME)
  {
    vtkNew<vtkLightKit> lights;
    lights->SetKeyLightIntensity(0.9);
    lights->AddLightsToRenderer(app.Renderer);
  }
  const int configured = SetUpCamera(app);
  if (configured >= 0)
  {
    return configured;
  }
  if (o.HasInside)
  {
    const int placed = StartInside(app);
    if (placed >= 0)
    {
      return placed;
    }
  }
  const std::string refused = app.Views.Attach(app.Scene, app.Renderer, app.Window, app.Style,
    o.View, o.Slices < 0 ? o.HasInside : o.Slices == 1, o.HasInside,
    [](void* client, const std::string& message)
    {
      (void)client;
      std::printf("physcam-walkthrough: %s\n", message.c_str());
      std::fflush(stdout);
    },
    nullptr);
  if (!refused.empty())
  {
    return Usage(refused);
  }
  SetUpOverlays(app, interactive);
  // After the target cycle took its button: a valuator's buttons are theirs.
  const int bound = BindValuators(app);
  if (bound >= 0)
  {
    return bound;
  }

  if (!o.PlayPath.empty())
  {
    return PlayPath(app, interactive);
  }
  if (interactive)
  {
    return RunInteractive(app);
  }
  if (dataFolder.empty() && o.Replay.empty())
  {
    return Fail("no session to replay: give one with --replay, or set PHYSCAM_DATA_DIR to the Data "
                "folder that has sessions/");
  }
  return RunHeadless(app, dataFolder);
}
