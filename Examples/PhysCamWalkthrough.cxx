// SPDX-License-Identifier: BSD-3-Clause
/**
 * physcam-walkthrough: a scene with the physical camera.
 *
 *   physcam-walkthrough [options] [FILE]
 *
 * FILE: a VTK XML file (.vtp .vtu .vts .vtr .vti), a legacy .vtk file, .stl,
 * .ply or .obj. Without FILE, the built-in corridor. With a display the window
 * opens with the physical camera (keys: H); without one (or with --headless)
 * a scripted tour is simulated and its frames are written as PNG files.
 *
 * Options:
 *   --headless          render off screen and write frames, even with a display
 *   --output DIR        where the frames go (default: walkthrough-frames)
 *   --preset NAME       the metaphor to start with (default: walk for the
 *                       corridor, explore for a file)
 *   --parameters FILE   load camera parameters from a JSON file
 *   --size WxH          window size (default 800x600)
 *   --serial PORT       a serial Spaceball or Magellan on this port
 *   --replay FILE       a recorded device session drives the camera (also headless:
 *                       then instead of the built-in tour)
 * With a display, a 6-DOF device (USB, Bluetooth, spacenavd) is used when one is
 * found, now or when it is plugged in later.
 */
#include "PhysCamCorridorScene.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkSpaceballDevice.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
struct Options
{
  std::string File;
  std::string Output = "walkthrough-frames";
  std::string Preset;
  std::string Parameters;
  std::string Serial;
  std::string Replay;
  bool Headless = false;
  int Width = 800;
  int Height = 600;
};

int Usage(const char* message)
{
  std::fprintf(stderr,
    "physcam-walkthrough: %s\n"
    "usage: physcam-walkthrough [--headless] [--output DIR] [--preset NAME]\n"
    "                           [--parameters FILE] [--size WxH] [--serial PORT]\n"
    "                           [--replay SESSION] [FILE]\n",
    message);
  return 2;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

template <typename Reader>
vtkSmartPointer<vtkDataObject> ReadWith(const std::string& file)
{
  vtkNew<Reader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  return reader->GetOutputDataObject(0);
}

// Reads FILE into surface geometry, or says why it cannot.
vtkSmartPointer<vtkPolyData> ReadScene(const std::string& file, std::string& error)
{
  struct stat info;
  if (stat(file.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
  {
    error = "cannot open '" + file + "': no such file";
    return nullptr;
  }
  const std::string name = Lower(file);
  vtkSmartPointer<vtkDataObject> data;
  if (EndsWith(name, ".stl"))
  {
    data = ReadWith<vtkSTLReader>(file);
  }
  else if (EndsWith(name, ".ply"))
  {
    data = ReadWith<vtkPLYReader>(file);
  }
  else if (EndsWith(name, ".obj"))
  {
    data = ReadWith<vtkOBJReader>(file);
  }
  else if (EndsWith(name, ".vtk"))
  {
    data = ReadWith<vtkDataSetReader>(file);
  }
  else if (EndsWith(name, ".vtp") || EndsWith(name, ".vtu") || EndsWith(name, ".vts") ||
    EndsWith(name, ".vtr") || EndsWith(name, ".vti"))
  {
    data = ReadWith<vtkXMLGenericDataObjectReader>(file);
  }
  else
  {
    error = "'" + file +
      "' is not a format this program reads (.vtp .vtu .vts .vtr .vti .vtk "
      ".stl .ply .obj)";
    return nullptr;
  }
  auto* dataset = vtkDataSet::SafeDownCast(data);
  if (!dataset || dataset->GetNumberOfPoints() == 0)
  {
    error = "'" + file + "' holds no geometry (unreadable or empty)";
    return nullptr;
  }
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(dataset);
  surface->Update();
  vtkSmartPointer<vtkPolyData> result = surface->GetOutput();
  if (result->GetNumberOfCells() == 0)
  {
    error = "'" + file + "' has no surface to show";
    return nullptr;
  }
  return result;
}

// The status line: metaphor, speed and the regime of each axis.
void UpdateStatus(vtkInteractorStylePhysicalCamera* style, vtkTextActor* status)
{
  double v[3];
  style->GetLinearVelocity(v);
  std::string regimes;
  for (int axis = 0; axis < 3; ++axis)
  {
    regimes += style->GetTranslationStatic(axis) ? 'S' : 'D';
  }
  regimes += ' ';
  for (int axis = 0; axis < 3; ++axis)
  {
    regimes += style->GetRotationStatic(axis) ? 'S' : 'D';
  }
  char text[256];
  std::snprintf(text, sizeof(text), "%s   speed %.2f /s   regimes (x y z, rx ry rz) %s   H: help",
    style->GetParameters()->GetMetaphorName(), std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]),
    regimes.c_str());
  status->SetInput(text);
}

bool WriteFrame(vtkRenderWindow* window, const std::string& path)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  struct stat info;
  return stat(path.c_str(), &info) == 0 && info.st_size > 0;
}

// One segment of the scripted tour: normalized push (x, y, z) and turn
// (pitch, yaw) held for a duration.
struct Segment
{
  double Seconds;
  double Push[3];
  double Turn[2];
};
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--headless")
    {
      options.Headless = true;
    }
    else if (a == "--output" || a == "--preset" || a == "--parameters" || a == "--size" ||
      a == "--serial" || a == "--replay")
    {
      const char* v = value();
      if (!v)
      {
        return Usage((a + " needs a value").c_str());
      }
      if (a == "--output")
      {
        options.Output = v;
      }
      else if (a == "--preset")
      {
        options.Preset = v;
      }
      else if (a == "--parameters")
      {
        options.Parameters = v;
      }
      else if (a == "--serial")
      {
        options.Serial = v;
      }
      else if (a == "--replay")
      {
        options.Replay = v;
      }
      else if (std::sscanf(v, "%dx%d", &options.Width, &options.Height) != 2 ||
        options.Width < 16 || options.Height < 16 || options.Width > 8192 || options.Height > 8192)
      {
        return Usage("--size takes WxH, for example 800x600");
      }
    }
    else if (a == "--help" || a == "-h")
    {
      Usage("a scene with the physical camera");
      return 0;
    }
    else if (!a.empty() && a[0] == '-')
    {
      return Usage(("unknown option " + a).c_str());
    }
    else if (options.File.empty())
    {
      options.File = a;
    }
    else
    {
      return Usage("only one file can be opened");
    }
  }
  const char* display = std::getenv("DISPLAY");
  const bool interactive = !options.Headless && display && *display;

  // The scene.
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  vtkCamera* camera = renderer->GetActiveCamera();
  const bool corridor = options.File.empty();
  if (corridor)
  {
    renderer->AddActor(physcam::MakeCorridorActor());
    camera->SetViewAngle(60.0);
    camera->SetPosition(0.0, 1.7, -0.5);
    camera->SetFocalPoint(0.0, 1.7, -5.5);
    camera->SetViewUp(0.0, 1.0, 0.0);
  }
  else
  {
    std::string error;
    vtkSmartPointer<vtkPolyData> geometry = ReadScene(options.File, error);
    if (!geometry)
    {
      std::fprintf(stderr, "physcam-walkthrough: %s\n", error.c_str());
      return 1;
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(geometry);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetAmbient(0.3);
    renderer->AddActor(actor);
    renderer->ResetCamera();
  }

  vtkNew<vtkInteractorStylePhysicalCamera> style;
  style->SetDefaultRenderer(renderer);
  vtkPhysicalCameraParameters* parameters = style->GetParameters();
  const std::string preset =
    !options.Preset.empty() ? options.Preset : (corridor ? "walk" : "explore");
  if (!parameters->ApplyPreset(preset.c_str()))
  {
    return Usage(("unknown preset '" + preset + "'").c_str());
  }
  if (!options.Parameters.empty() && !parameters->Load(options.Parameters.c_str()))
  {
    std::fprintf(stderr, "physcam-walkthrough: the parameters in '%s' were refused\n",
      options.Parameters.c_str());
    return 1;
  }
  style->Advance(0.0); // attach: the characteristic length comes from the scene

  vtkNew<vtkTextActor> status;
  status->GetTextProperty()->SetFontSize(16);
  status->GetTextProperty()->SetColor(1.0, 1.0, 0.85);
  status->SetPosition(10, options.Height - 28);
  renderer->AddViewProp(status);
  UpdateStatus(style, status);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(options.Width, options.Height);
  window->SetWindowName("PhysCam walkthrough");
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  // A 6-DOF device: the one asked for, or the first found (quietly: most
  // machines have none); a recorded session when one is given.
  vtkNew<vtkSpaceballDevice> device;
  vtkNew<vtkCallbackCommand> quiet;
  if (!options.Replay.empty())
  {
    device->SetReplayFile(options.Replay.c_str());
  }
  else if (!options.Serial.empty())
  {
    device->SetSerialPort(options.Serial.c_str());
  }
  else
  {
    device->AddObserver(vtkCommand::WarningEvent, quiet);
  }
  const bool deviceAsked = !options.Replay.empty() || !options.Serial.empty();
  if ((interactive || deviceAsked) && !device->Open() && deviceAsked)
  {
    std::fprintf(stderr, "physcam-walkthrough: %s\n", device->GetLastMessage());
    return 1;
  }
  if (interactive || deviceAsked)
  {
    device->SetInteractorStyle(style); // the scripted tour below drives the style itself
  }

  if (interactive)
  {
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(window);
    interactor->SetInteractorStyle(style);
    style->SetHelpVisible(true);
    vtkNew<vtkCallbackCommand> onMove;
    onMove->SetClientData(status.GetPointer());
    struct Hud
    {
      vtkInteractorStylePhysicalCamera* Style;
      vtkTextActor* Status;
    } hud{ style, status };
    onMove->SetClientData(&hud);
    onMove->SetCallback(
      [](vtkObject*, unsigned long, void* client, void*)
      {
        auto* h = static_cast<Hud*>(client);
        UpdateStatus(h->Style, h->Status);
      });
    style->AddObserver(vtkCommand::InteractionEvent, onMove);
    style->AddObserver(vtkCommand::EndInteractionEvent, onMove);
    interactor->Initialize();
    device->SetInteractor(interactor); // the device polls itself from here on
    window->Render();
    interactor->Start();
    return 0;
  }

  // Headless: a scripted tour through the physics, frames written as PNG.
  window->SetOffScreenRendering(1);
  if (mkdir(options.Output.c_str(), 0755) != 0 && errno != EEXIST)
  {
    std::fprintf(
      stderr, "physcam-walkthrough: cannot create the folder '%s'\n", options.Output.c_str());
    return 1;
  }
  const std::vector<Segment> tour = {
    { 3.0, { 0.0, 0.0, -1.0 }, { 0.0, 0.0 } },  // walk ahead
    { 1.5, { 0.0, 0.0, -0.5 }, { 0.0, 0.25 } }, // bear left while walking
    { 1.5, { 0.0, 0.0, 0.0 }, { 0.0, -0.5 } },  // stop and look right
    { 2.0, { 0.0, 0.0, -1.0 }, { 0.1, 0.25 } }, // on again, looking up a little
    { 2.0, { 0.0, 0.0, 0.0 }, { 0.0, 0.0 } },   // coast to rest
  };
  const double frameInterval = 0.5;
  int frame = 0;
  double clock = 0.0;
  auto writeNext = [&]()
  {
    char path[4096];
    std::snprintf(path, sizeof(path), "%s/frame-%04d.png", options.Output.c_str(), frame++);
    if (!WriteFrame(window, path))
    {
      std::fprintf(stderr, "physcam-walkthrough: cannot write '%s'\n", path);
      return false;
    }
    return true;
  };
  // A frame every half second of simulated time, for the given seconds.
  auto fly = [&](double seconds)
  {
    for (double t = 0.0; t + 1e-9 < seconds; t += frameInterval)
    {
      style->Advance(frameInterval);
      clock += frameInterval;
      UpdateStatus(style, status);
      if (!writeNext())
      {
        return false;
      }
    }
    return true;
  };
  if (!writeNext())
  {
    return 1;
  }
  if (!options.Replay.empty())
  {
    // The recorded session drives the camera, step by step.
    if (!fly(10.0))
    {
      return 1;
    }
  }
  else
  {
    for (const Segment& s : tour)
    {
      double axes[6] = { s.Push[0], s.Push[1], s.Push[2], s.Turn[0], s.Turn[1], 0.0 };
      style->SetDeviceInput(axes);
      if (!fly(s.Seconds))
      {
        return 1;
      }
    }
  }
  double x[3];
  camera->GetPosition(x);
  std::printf("physcam-walkthrough: %d frames of %.1f s in %s/ (camera at %.2f %.2f %.2f)\n", frame,
    clock, options.Output.c_str(), x[0], x[1], x[2]);
  return 0;
}
