// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamRecording.h"

#include "PhysCamFiles.h"

#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysCamCameraPath.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkAxis.h"
#include "vtkBrush.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCameraInterpolator.h"
#include "vtkCellArray.h"
#include "vtkCharArray.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotArea.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace physcam
{
namespace walkthrough
{
namespace
{
double Norm(const double v[3])
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}
} // namespace

//------------------------------------------------------------------------------
void ApplyPose(const CameraPose& pose, vtkCamera* camera)
{
  camera->SetPosition(pose.Position);
  camera->SetFocalPoint(pose.FocalPoint);
  camera->SetViewUp(pose.ViewUp);
  camera->SetViewAngle(pose.ViewAngle);
}

CameraPose PoseOf(vtkCamera* camera, double time)
{
  CameraPose pose;
  pose.Time = time;
  camera->GetPosition(pose.Position);
  camera->GetFocalPoint(pose.FocalPoint);
  camera->GetViewUp(pose.ViewUp);
  pose.ViewAngle = camera->GetViewAngle();
  return pose;
}

void FlightRecorder::Add(double t, vtkInteractorStylePhysicalCamera* style, vtkCamera* camera)
{
  FlightSample s;
  s.Time = t;
  double v[3], w[3];
  style->GetLinearVelocity(v);
  style->GetAngularVelocity(w);
  s.Speed = Norm(v);
  s.TurnRate = Norm(w) * 180.0 / M_PI;
  vtkPhysicalCameraParameters* p = style->GetParameters();
  s.TranslationHeld = true;
  s.RotationHeld = true;
  for (int axis = 0; axis < 3; ++axis)
  {
    const bool ts = style->GetTranslationStatic(axis);
    const bool rs = style->GetRotationStatic(axis);
    s.StaticAxes += (ts ? 1 : 0) + (rs ? 1 : 0);
    // Locked or kept (keep-height, keep-horizon) counts as held.
    s.TranslationHeld = s.TranslationHeld && (ts || p->IsTranslationConstrained(axis));
    s.RotationHeld = s.RotationHeld && (rs || p->IsRotationConstrained(axis));
  }
  s.Viscosity = style->GetViscosityFieldValue();
  s.Contact = style->GetInContact() || this->ContactSinceSample;
  this->ContactSinceSample = false;
  const double floor = style->GetFloorDistance();
  s.FloorDistance = std::isfinite(floor) && p->GetGravity() > 0.0 ? floor : -1.0;
  s.Metaphor = p->GetMetaphorName();
  this->Log.push_back(s);
  this->Path.push_back(PoseOf(camera, t));
}

void FlightRecorder::Clear()
{
  this->Log.clear();
  this->Path.clear();
}

std::string FlightRecorder::WriteLog(const std::string& path) const
{
  std::ofstream out(path);
  out << "time,speed,turn_rate_deg_per_s,static_axes,held,translation_held,rotation_held,"
         "viscosity,metaphor,x,y,z,dx,dy,dz,contact,floor_distance\n";
  char line[512];
  for (std::size_t i = 0; i < this->Log.size(); ++i)
  {
    const FlightSample& s = this->Log[i];
    const CameraPose& p = this->Path[i];
    double d[3];
    ViewDirection(p, d);
    const double n = Norm(d) > 0.0 ? Norm(d) : 1.0;
    std::snprintf(line, sizeof(line),
      "%.4f,%.6g,%.6g,%d,%d,%d,%d,%.6g,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.4f\n", s.Time,
      s.Speed, s.TurnRate, s.StaticAxes, s.Held() ? 1 : 0, s.TranslationHeld ? 1 : 0,
      s.RotationHeld ? 1 : 0, s.Viscosity, s.Metaphor.c_str(), p.Position[0], p.Position[1],
      p.Position[2], d[0] / n, d[1] / n, d[2] / n, s.Contact ? 1 : 0, s.FloorDistance);
    out << line;
  }
  out.close();
  return out ? "" : "cannot write '" + path + "'";
}

std::string FlightRecorder::WritePlot(const std::string& path, int width, int height) const
{
  if (this->Log.empty())
  {
    return "no flight to plot";
  }
  double top = 0.0, turnTop = 0.0;
  for (const FlightSample& s : this->Log)
  {
    top = std::max(top, s.Speed);
    turnTop = std::max(turnTop, s.TurnRate);
  }
  top = top > 0.0 ? 1.1 * top : 1.0;
  turnTop = turnTop > 0.0 ? 1.1 * turnTop : 10.0;
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> time, speed, turn, lower, upper, middle, contactTop;
  vtkNew<vtkCharArray> held, turning, touching;
  time->SetName("time (s)");
  speed->SetName("speed (m/s)");
  turn->SetName("turn rate (deg/s)");
  lower->SetName("lower");
  upper->SetName("upper");
  middle->SetName("middle");
  held->SetName("translation held");
  turning->SetName("rotation held");
  contactTop->SetName("contact top");
  touching->SetName("in contact");
  for (std::size_t i = 0; i < this->Log.size(); ++i)
  {
    const FlightSample& s = this->Log[i];
    // A contact marks the interval up to the next sample too: a shaded area
    // needs two points, and a touch may last less than a frame.
    const bool contact = s.Contact || (i > 0 && this->Log[i - 1].Contact);
    time->InsertNextValue(s.Time);
    speed->InsertNextValue(s.Speed);
    turn->InsertNextValue(s.TurnRate);
    lower->InsertNextValue(0.0);
    upper->InsertNextValue(top);
    middle->InsertNextValue(0.5 * top);
    held->InsertNextValue(s.TranslationHeld ? 1 : 0);
    turning->InsertNextValue(s.RotationHeld ? 1 : 0);
    contactTop->InsertNextValue(0.12 * top);
    touching->InsertNextValue(contact ? 1 : 0);
  }
  table->AddColumn(time);
  table->AddColumn(speed);
  table->AddColumn(turn);
  table->AddColumn(lower);
  table->AddColumn(upper);
  table->AddColumn(middle);
  table->AddColumn(held);
  table->AddColumn(turning);
  table->AddColumn(contactTop);
  table->AddColumn(touching);

  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  bool anyContact = false;
  for (const FlightSample& s : this->Log)
  {
    anyContact = anyContact || s.Contact;
  }
  chart->SetTitle(anyContact
      ? "Speed and turn rate against time, with the static regime and contact shaded"
      : "Speed and turn rate against time, with the static regime shaded");
  chart->GetTitleProperties()->SetFontSize(14);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);

  // The regimes as bands: the upper half where static friction (or a lock)
  // holds the translation, the lower half where it holds the rotation.
  auto band = [&](const char* from, const char* to, const char* mask, const char* label,
                double r, double g, double b)
  {
    auto* area = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
    area->SetInputData(table);
    area->SetInputArray(0, "time (s)");
    area->SetInputArray(1, from);
    area->SetInputArray(2, to);
    area->SetValidPointMaskName(mask);
    area->SetColor(r, g, b);
    area->SetLabel(label);
    area->GetBrush()->SetOpacity(110);
  };
  band("middle", "upper", "translation held", "translation held (static)", 0.55, 0.65, 0.9);
  band("lower", "middle", "rotation held", "rotation held (static)", 0.65, 0.85, 0.6);
  if (anyContact)
  {
    // Contact with a wall or a floor's edge: a strip along the bottom.
    band("lower", "contact top", "in contact", "in contact (a surface)", 0.85, 0.3, 0.25);
  }

  vtkPlot* speedLine = chart->AddPlot(vtkChart::LINE);
  speedLine->SetInputData(table, "time (s)", "speed (m/s)");
  speedLine->SetColor(200, 60, 30, 255);
  speedLine->SetWidth(2.5);

  vtkPlot* turnLine = chart->AddPlot(vtkChart::LINE);
  turnLine->SetInputData(table, "time (s)", "turn rate (deg/s)");
  turnLine->SetColor(40, 130, 60, 255);
  turnLine->SetWidth(1.5);
  chart->SetPlotCorner(turnLine, 1); // the right axis

  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("time (s)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("speed (m/s)");
  chart->GetAxis(vtkAxis::RIGHT)->SetTitle("turn rate (deg/s)");
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, top);
  chart->GetAxis(vtkAxis::RIGHT)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::RIGHT)->SetRange(0.0, turnTop);
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(this->Log.front().Time, this->Log.back().Time);

  return WriteWindowImage(view->GetRenderWindow(), path) ? "" : "cannot write '" + path + "'";
}

bool WriteWindowImage(vtkRenderWindow* window, const std::string& path)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  // The frame just rendered is read as it is: rendered again, it cost a
  // second render a frame (seconds for a volume under a software OpenGL).
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  struct stat info;
  return stat(path.c_str(), &info) == 0 && info.st_size > 0;
}

//------------------------------------------------------------------------------
std::vector<std::size_t> ChooseKeyframes(
  const std::vector<CameraPose>& poses, double positionTolerance, double angleTolerance)
{
  std::vector<std::size_t> keys;
  if (poses.empty())
  {
    return keys;
  }
  keys.push_back(0);
  if (poses.size() > 1)
  {
    keys.push_back(poses.size() - 1);
  }
  vtkNew<vtkCameraInterpolator> interpolator;
  interpolator->SetInterpolationTypeToSpline();
  vtkNew<vtkCamera> camera;
  vtkNew<vtkCamera> key;
  for (;;)
  {
    interpolator->Initialize();
    for (std::size_t k : keys)
    {
      ApplyPose(poses[k], key);
      interpolator->AddCamera(poses[k].Time, key);
    }
    // In each stretch between two keyframes, the worst pose, if it is out of
    // tolerance, becomes a keyframe; repeat until none is.
    std::vector<std::size_t> added;
    for (std::size_t j = 0; j + 1 < keys.size(); ++j)
    {
      double worst = 1.0;
      std::size_t worstIndex = 0;
      for (std::size_t i = keys[j] + 1; i < keys[j + 1]; ++i)
      {
        interpolator->InterpolateCamera(poses[i].Time, camera);
        CameraPose at = PoseOf(camera, poses[i].Time);
        double d = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          d += (at.Position[c] - poses[i].Position[c]) * (at.Position[c] - poses[i].Position[c]);
        }
        double da[3], db[3];
        ViewDirection(at, da);
        ViewDirection(poses[i], db);
        const double error = std::max({ std::sqrt(d) / positionTolerance,
          AngleBetween(da, db) / angleTolerance,
          AngleBetween(at.ViewUp, poses[i].ViewUp) / angleTolerance });
        if (error > worst)
        {
          worst = error;
          worstIndex = i;
        }
      }
      if (worstIndex != 0)
      {
        added.push_back(worstIndex);
      }
    }
    if (added.empty())
    {
      break;
    }
    keys.insert(keys.end(), added.begin(), added.end());
    std::sort(keys.begin(), keys.end());
  }
  return keys;
}

std::string FlightRecorder::WriteKeyframes(
  const std::string& path, double positionTolerance, double angleTolerance, int* count) const
{
  if (this->Path.empty())
  {
    return "no camera path was recorded";
  }
  const std::vector<std::size_t> keys =
    ChooseKeyframes(this->Path, positionTolerance, angleTolerance);
  std::ofstream out(path);
  out << "physcam-camera-path 1\n"
      << "# Keyframes for vtkCameraInterpolator (spline), within " << positionTolerance
      << " m and " << angleTolerance << " degrees of the flown path.\n"
      << "# time px py pz fx fy fz ux uy uz view-angle\n";
  char line[512];
  for (std::size_t k : keys)
  {
    const CameraPose& p = this->Path[k];
    std::snprintf(line, sizeof(line),
      "%.6f %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", p.Time, p.Position[0],
      p.Position[1], p.Position[2], p.FocalPoint[0], p.FocalPoint[1], p.FocalPoint[2], p.ViewUp[0],
      p.ViewUp[1], p.ViewUp[2], p.ViewAngle);
    out << line;
  }
  out.close();
  if (!out)
  {
    return "cannot write '" + path + "'";
  }
  if (count)
  {
    *count = static_cast<int>(keys.size());
  }
  return "";
}

std::string FlightRecorder::WritePolyline(const std::string& path) const
{
  if (this->Path.empty())
  {
    return "no camera path was recorded";
  }
  // Through the camera path's own file: positions, times, view directions,
  // focal points, view ups and angles, which ParaView's camera track reads.
  vtkNew<vtkPhysCamCameraPath> poses;
  vtkNew<vtkCallbackCommand> quiet;
  poses->AddObserver(vtkCommand::ErrorEvent, quiet);
  if (!poses->SetPoses(this->Path) || !poses->WriteFile(path.c_str()))
  {
    return "cannot write '" + path + "': " + poses->GetLastError();
  }
  return "";
}

std::string ReadKeyframes(const std::string& path, vtkCameraInterpolator* interpolator,
  std::vector<CameraPose>* keyframes)
{
  std::string text;
  const std::string unreadable =
    files::ReadRegularFile(path, MaxCameraPathBytes, "a camera path", text);
  if (!unreadable.empty())
  {
    return unreadable;
  }
  std::vector<CameraPose> poses;
  const std::string bad = ParseCameraPathText(text, path, poses);
  if (!bad.empty())
  {
    return bad;
  }
  interpolator->Initialize();
  interpolator->SetInterpolationTypeToSpline();
  vtkNew<vtkCamera> camera;
  for (const CameraPose& p : poses)
  {
    ApplyPose(p, camera);
    interpolator->AddCamera(p.Time, camera);
  }
  if (keyframes)
  {
    *keyframes = poses;
  }
  return "";
}

//------------------------------------------------------------------------------
OutputFolder::~OutputFolder()
{
  this->Abort();
}

std::string OutputFolder::Open(const std::string& folder)
{
  this->Abort();
  struct stat info;
  if (stat(folder.c_str(), &info) != 0)
  {
    if (mkdir(folder.c_str(), 0755) != 0)
    {
      return "cannot create the folder '" + folder + "': " + std::strerror(errno);
    }
  }
  else if (!S_ISDIR(info.st_mode))
  {
    return "cannot write into '" + folder + "': not a folder";
  }
  if (access(folder.c_str(), W_OK | X_OK) != 0)
  {
    return "cannot write into the folder '" + folder + "': " + std::strerror(errno);
  }
  this->Folder = folder;
  this->Staging = folder + "/.physcam-partial-" + std::to_string(getpid());
  if (mkdir(this->Staging.c_str(), 0755) != 0 && errno != EEXIST)
  {
    const std::string error =
      "cannot write into the folder '" + folder + "': " + std::strerror(errno);
    this->Staging.clear();
    return error;
  }
  return "";
}

std::string OutputFolder::Path(const std::string& name) const
{
  return this->Staging + "/" + name;
}

std::string OutputFolder::FinalPath(const std::string& name) const
{
  return this->Folder + "/" + name;
}

namespace
{
// The names in a folder, hidden ones (and . and ..) left out.
std::vector<std::string> FileNames(const std::string& folder)
{
  std::vector<std::string> names;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (dirent* entry = readdir(dir))
    {
      if (entry->d_name[0] != '.')
      {
        names.push_back(entry->d_name);
      }
    }
    closedir(dir);
  }
  return names;
}
} // namespace

namespace
{
// The list, inside the folder, of the files the last run wrote there: the
// only files a later run may replace or remove.
constexpr const char* ManifestName = ".physcam-walkthrough-files";

std::vector<std::string> ReadManifest(const std::string& folder)
{
  std::vector<std::string> names;
  std::string text;
  if (!files::ReadRegularFile(folder + "/" + ManifestName, 1u << 20, "a file list", text).empty())
  {
    return names;
  }
  std::istringstream lines(text);
  std::string name;
  while (std::getline(lines, name))
  {
    // Plain names only: a list edited to name ../something is not followed.
    if (!name.empty() && name[0] != '.' && name.find('/') == std::string::npos)
    {
      names.push_back(name);
    }
  }
  return names;
}

bool Contains(const std::vector<std::string>& names, const std::string& name)
{
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool IsRegularFile(const std::string& path)
{
  struct stat info;
  return lstat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

bool Exists(const std::string& path)
{
  struct stat info;
  return lstat(path.c_str(), &info) == 0;
}
} // namespace

std::string OutputFolder::Commit()
{
  if (this->Staging.empty())
  {
    return "no output folder is open";
  }
  const std::vector<std::string> written = FileNames(this->Staging);
  const std::vector<std::string> previous = ReadManifest(this->Folder);
  // A file of the same name that this program did not write is the user's:
  // it is neither replaced nor removed, and nothing of this run is moved in.
  for (const std::string& name : written)
  {
    const std::string target = this->FinalPath(name);
    if (Exists(target) && !(Contains(previous, name) && IsRegularFile(target)))
    {
      const std::string error = "'" + target +
        "' was not written by physcam-walkthrough; it is kept and nothing was written (move it, "
        "or give another --output)";
      this->Abort();
      return error;
    }
  }
  // The new list first, so that a run stopped half way still knows its files.
  std::string list;
  for (const std::string& name : previous)
  {
    list += name + "\n";
  }
  for (const std::string& name : written)
  {
    if (!Contains(previous, name))
    {
      list += name + "\n";
    }
  }
  files::FileSet manifest;
  std::string error = manifest.AddContents(this->FinalPath(ManifestName), list);
  if (error.empty())
  {
    error = manifest.Commit();
  }
  if (!error.empty())
  {
    this->Abort();
    return error;
  }
  for (const std::string& name : written)
  {
    if (std::rename(this->Path(name).c_str(), this->FinalPath(name).c_str()) != 0)
    {
      error = "cannot move '" + name + "' into '" + this->Folder + "'";
      this->Abort();
      return error;
    }
  }
  // What the last run wrote and this one did not write again.
  for (const std::string& name : previous)
  {
    if (!Contains(written, name) && IsRegularFile(this->FinalPath(name)))
    {
      std::remove(this->FinalPath(name).c_str());
    }
  }
  list.clear();
  for (const std::string& name : written)
  {
    list += name + "\n";
  }
  files::FileSet final;
  error = final.AddContents(this->FinalPath(ManifestName), list);
  if (error.empty())
  {
    error = final.Commit();
  }
  rmdir(this->Staging.c_str());
  this->Staging.clear();
  return error;
}

void OutputFolder::Abort()
{
  if (this->Staging.empty())
  {
    return;
  }
  for (const std::string& name : FileNames(this->Staging))
  {
    std::remove(this->Path(name).c_str());
  }
  rmdir(this->Staging.c_str());
  this->Staging.clear();
}

} // namespace walkthrough
} // namespace physcam
