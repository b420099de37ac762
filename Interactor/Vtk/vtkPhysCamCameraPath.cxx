// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhysCamCameraPath.h"

#include "PhysCamCameraPath.h"
#include "PhysCamErrorText.h"
#include "PhysCamFiles.h"

#include "vtkCamera.h"
#include "vtkCameraInterpolator.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

vtkStandardNewMacro(vtkPhysCamCameraPath);

namespace
{
// The largest path file read.
constexpr std::uint64_t MaxPathFileBytes = std::uint64_t(64) << 20;

bool EndsWith(const std::string& text, const std::string& end)
{
  return text.size() >= end.size() &&
    std::equal(end.rbegin(), end.rend(), text.rbegin(),
      [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

// The world's +z made square to direction d (+y when d is within 10 degrees
// of +z): a view up for a pose that has none.
void UpFor(const double d[3], double up[3])
{
  const double z[3] = { 0.0, 0.0, 1.0 };
  const double y[3] = { 0.0, 1.0, 0.0 };
  const double angle = physcam::AngleBetween(d, z);
  const double* world = angle < 10.0 || angle > 170.0 ? y : z;
  const double n2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double along = (world[0] * d[0] + world[1] * d[1] + world[2] * d[2]) / n2;
  for (int i = 0; i < 3; ++i)
  {
    up[i] = world[i] - along * d[i];
  }
}
} // namespace

struct vtkPhysCamCameraPath::Internals
{
  std::vector<physcam::CameraPose> Poses;
  vtkNew<vtkCameraInterpolator> Spline;
  bool SplineCurrent = false;
};

vtkPhysCamCameraPath::vtkPhysCamCameraPath()
  : Impl(new Internals)
{
}

vtkPhysCamCameraPath::~vtkPhysCamCameraPath() = default;

bool vtkPhysCamCameraPath::Refuse(const std::string& why)
{
  this->LastError = why;
  vtkErrorMacro(<< why);
  return false;
}

void vtkPhysCamCameraPath::Initialize()
{
  this->Impl->Poses.clear();
  this->Impl->SplineCurrent = false;
  this->LastError.clear();
  this->Modified();
}

bool vtkPhysCamCameraPath::AddPose(double time, const double position[3],
  const double focalPoint[3], const double viewUp[3], double viewAngle)
{
  if (!position || !focalPoint || !viewUp)
  {
    return this->Refuse("AddPose: refused, a position, focal point and view up are needed");
  }
  physcam::CameraPose pose;
  pose.Time = time;
  std::copy(position, position + 3, pose.Position);
  std::copy(focalPoint, focalPoint + 3, pose.FocalPoint);
  std::copy(viewUp, viewUp + 3, pose.ViewUp);
  pose.ViewAngle = viewAngle;
  const std::vector<physcam::CameraPose>& poses = this->Impl->Poses;
  const std::string name = "AddPose: pose " + std::to_string(poses.size() + 1) + " refused: ";
  const std::string bad = physcam::CheckCameraPose(pose);
  if (!bad.empty())
  {
    return this->Refuse(name + bad);
  }
  if (!poses.empty() && !(time > poses.back().Time))
  {
    char text[160];
    std::snprintf(text, sizeof(text), "times must increase (t = %.9g s, the last pose's %.9g s)",
      time, poses.back().Time);
    return this->Refuse(name + text);
  }
  if (poses.size() >= physcam::MaxCameraPathPoses)
  {
    return this->Refuse(
      name + "the path holds its most poses, " + std::to_string(physcam::MaxCameraPathPoses));
  }
  this->Impl->Poses.push_back(pose);
  this->Impl->SplineCurrent = false;
  this->LastError.clear();
  this->Modified();
  return true;
}

bool vtkPhysCamCameraPath::Record(double time, vtkCamera* camera)
{
  if (!camera)
  {
    return this->Refuse("Record: refused, no camera");
  }
  return this->AddPose(time, camera->GetPosition(), camera->GetFocalPoint(), camera->GetViewUp(),
    camera->GetViewAngle());
}

vtkIdType vtkPhysCamCameraPath::GetNumberOfPoses() const
{
  return static_cast<vtkIdType>(this->Impl->Poses.size());
}

namespace
{
const physcam::CameraPose* PoseAt(const std::vector<physcam::CameraPose>& poses, vtkIdType i)
{
  return i >= 0 && static_cast<std::size_t>(i) < poses.size() ? &poses[static_cast<std::size_t>(i)]
                                                              : nullptr;
}
} // namespace

#define PHYSCAM_POSE_OR(i, fallback)                                                               \
  const physcam::CameraPose* pose = PoseAt(this->Impl->Poses, i);                                  \
  if (!pose)                                                                                       \
  {                                                                                                \
    this->Refuse("pose " + std::to_string(i) + " is not one of the path's " +                      \
      std::to_string(this->Impl->Poses.size()));                                                   \
    fallback;                                                                                      \
  }

double vtkPhysCamCameraPath::GetTime(vtkIdType i)
{
  PHYSCAM_POSE_OR(i, return 0.0)
  return pose->Time;
}

void vtkPhysCamCameraPath::GetPosition(vtkIdType i, double position[3])
{
  PHYSCAM_POSE_OR(i, std::fill(position, position + 3, 0.0); return )
  std::copy(pose->Position, pose->Position + 3, position);
}

void vtkPhysCamCameraPath::GetFocalPoint(vtkIdType i, double focalPoint[3])
{
  PHYSCAM_POSE_OR(i, std::fill(focalPoint, focalPoint + 3, 0.0); return )
  std::copy(pose->FocalPoint, pose->FocalPoint + 3, focalPoint);
}

void vtkPhysCamCameraPath::GetViewUp(vtkIdType i, double viewUp[3])
{
  PHYSCAM_POSE_OR(i, std::fill(viewUp, viewUp + 3, 0.0); return )
  std::copy(pose->ViewUp, pose->ViewUp + 3, viewUp);
}

double vtkPhysCamCameraPath::GetViewAngle(vtkIdType i)
{
  PHYSCAM_POSE_OR(i, return 0.0)
  return pose->ViewAngle;
}

bool vtkPhysCamCameraPath::ApplyPose(vtkIdType i, vtkCamera* camera)
{
  PHYSCAM_POSE_OR(i, return false)
  if (!camera)
  {
    return this->Refuse("ApplyPose: refused, no camera");
  }
  camera->SetPosition(pose->Position);
  camera->SetFocalPoint(pose->FocalPoint);
  camera->SetViewUp(pose->ViewUp);
  camera->SetViewAngle(pose->ViewAngle);
  return true;
}
#undef PHYSCAM_POSE_OR

double vtkPhysCamCameraPath::GetDuration() const
{
  const std::vector<physcam::CameraPose>& poses = this->Impl->Poses;
  return poses.size() < 2 ? 0.0 : poses.back().Time - poses.front().Time;
}

bool vtkPhysCamCameraPath::Interpolate(double time, vtkCamera* camera)
{
  const std::vector<physcam::CameraPose>& poses = this->Impl->Poses;
  if (poses.empty() || !camera || !std::isfinite(time))
  {
    return this->Refuse(poses.empty() ? "Interpolate: the path has no poses"
                                      : (!camera ? "Interpolate: refused, no camera"
                                                 : "Interpolate: refused, the time is not finite"));
  }
  // The poses themselves at their times and beyond the ends: the spline's
  // value there is theirs up to rounding, and a pose is asked for exactly.
  const auto at = std::lower_bound(poses.begin(), poses.end(), time,
    [](const physcam::CameraPose& p, double t) { return p.Time < t; });
  if (at == poses.end() || at->Time == time || at == poses.begin())
  {
    return this->ApplyPose(
      at == poses.end() ? this->GetNumberOfPoses() - 1 : at - poses.begin(), camera);
  }
  if (!this->Impl->SplineCurrent)
  {
    vtkCameraInterpolator* spline = this->Impl->Spline;
    spline->Initialize();
    spline->SetInterpolationTypeToSpline();
    vtkNew<vtkCamera> key;
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
      this->ApplyPose(static_cast<vtkIdType>(i), key);
      spline->AddCamera(poses[i].Time, key);
    }
    this->Impl->SplineCurrent = true;
  }
  this->Impl->Spline->InterpolateCamera(time, camera);
  return true;
}

const char* vtkPhysCamCameraPath::GetLastError() const
{
  return this->LastError.c_str();
}

const std::vector<physcam::CameraPose>& vtkPhysCamCameraPath::GetPoses() const
{
  return this->Impl->Poses;
}

bool vtkPhysCamCameraPath::SetPoses(const std::vector<physcam::CameraPose>& poses)
{
  const std::string bad = physcam::CheckCameraPath(poses);
  if (!bad.empty())
  {
    return this->Refuse("SetPoses: refused, " + bad);
  }
  this->Impl->Poses = poses;
  this->Impl->SplineCurrent = false;
  this->LastError.clear();
  this->Modified();
  return true;
}

vtkIdType vtkPhysCamCameraPath::Thin(vtkIdType maximum)
{
  const std::vector<std::size_t> kept = physcam::ThinCameraPath(
    this->Impl->Poses.size(), static_cast<std::size_t>(std::max<vtkIdType>(maximum, 2)));
  if (kept.size() != this->Impl->Poses.size())
  {
    std::vector<physcam::CameraPose> poses;
    poses.reserve(kept.size());
    for (std::size_t i : kept)
    {
      poses.push_back(this->Impl->Poses[i]);
    }
    this->Impl->Poses.swap(poses);
    this->Impl->SplineCurrent = false;
    this->Modified();
  }
  return static_cast<vtkIdType>(kept.size());
}

vtkIdType vtkPhysCamCameraPath::GetNumberOfThinnedPoses(vtkIdType maximum) const
{
  return static_cast<vtkIdType>(physcam::ThinnedCount(
    this->Impl->Poses.size(), static_cast<std::size_t>(std::max<vtkIdType>(maximum, 2))));
}

vtkIdType vtkPhysCamCameraPath::GetThinnedIndex(vtkIdType maximum, vtkIdType k) const
{
  const std::size_t count = this->Impl->Poses.size();
  const std::size_t most = static_cast<std::size_t>(std::max<vtkIdType>(maximum, 2));
  return k >= 0 && static_cast<std::size_t>(k) < physcam::ThinnedCount(count, most)
    ? static_cast<vtkIdType>(physcam::ThinnedIndex(count, most, static_cast<std::size_t>(k)))
    : -1;
}

vtkIdType vtkPhysCamCameraPath::GetMaximumNumberOfPoses()
{
  return static_cast<vtkIdType>(physcam::MaxCameraPathPoses);
}

vtkIdType vtkPhysCamCameraPath::GetMaximumNumberOfTrackKeyframes()
{
  return static_cast<vtkIdType>(physcam::MaxCameraTrackKeyframes);
}

void vtkPhysCamCameraPath::GetPolyData(vtkPolyData* polyline)
{
  if (!polyline)
  {
    return;
  }
  const std::vector<physcam::CameraPose>& poses = this->Impl->Poses;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> time, direction, focal, up, angle;
  time->SetName("Time");
  direction->SetName("ViewDirection");
  focal->SetName("FocalPoint");
  up->SetName("ViewUp");
  angle->SetName("ViewAngle");
  for (vtkDoubleArray* a : { direction.Get(), focal.Get(), up.Get() })
  {
    a->SetNumberOfComponents(3);
  }
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<vtkIdType>(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    const physcam::CameraPose& p = poses[i];
    points->InsertNextPoint(p.Position);
    time->InsertNextValue(p.Time);
    double d[3];
    physcam::ViewDirection(p, d);
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    direction->InsertNextTuple3(d[0] / n, d[1] / n, d[2] / n);
    focal->InsertNextTuple(p.FocalPoint);
    up->InsertNextTuple(p.ViewUp);
    angle->InsertNextValue(p.ViewAngle);
    line->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  polyline->Initialize();
  polyline->SetPoints(points);
  // A line needs two points: a path of one pose is a vertex.
  if (poses.size() > 1)
  {
    polyline->SetLines(line);
  }
  else if (poses.size() == 1)
  {
    polyline->SetVerts(line);
  }
  for (vtkDoubleArray* a : { time.Get(), direction.Get(), focal.Get(), up.Get(), angle.Get() })
  {
    polyline->GetPointData()->AddArray(a);
  }
}

bool vtkPhysCamCameraPath::ReadFile(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    return this->Refuse("ReadFile: refused, no file name");
  }
  const std::string name = fileName;
  if (EndsWith(name, ".vtp"))
  {
    return this->ReadPolyline(name);
  }
  std::string text;
  std::string bad = physcam::files::ReadRegularFile(name, MaxPathFileBytes, "a camera path", text);
  std::vector<physcam::CameraPose> poses;
  if (bad.empty())
  {
    bad = physcam::ParseCameraPathText(text, name, poses);
  }
  if (!bad.empty())
  {
    return this->Refuse(bad);
  }
  return this->SetPoses(poses);
}

bool vtkPhysCamCameraPath::ReadPolyline(const std::string& name)
{
  std::uint64_t size = 0;
  std::string bad =
    physcam::files::CheckRegularFile(name, MaxPathFileBytes, "a camera path", &size);
  if (!bad.empty())
  {
    return this->Refuse(bad);
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  physcam::ErrorText heard;
  heard.Watch(reader, true);
  reader->SetFileName(name.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  const vtkIdType n = data ? data->GetNumberOfPoints() : 0;
  const std::string file = "'" + name + "'";
  if (size == 0 || n == 0)
  {
    return this->Refuse(file + " holds no camera path (a polyline of poses)" + heard.Reason());
  }
  vtkPointData* pd = data->GetPointData();
  struct Needed
  {
    const char* Name;
    int Components;
    bool Required;
    vtkDataArray* Array;
  };
  Needed arrays[] = { { "Time", 1, true, nullptr }, { "ViewDirection", 3, false, nullptr },
    { "FocalPoint", 3, false, nullptr }, { "ViewUp", 3, false, nullptr },
    { "ViewAngle", 1, false, nullptr } };
  for (Needed& a : arrays)
  {
    a.Array = pd->GetArray(a.Name);
    if (!a.Array && a.Required)
    {
      return this->Refuse(file + " has no point array \"" + a.Name + "\": a camera path needs one");
    }
    if (a.Array &&
      (a.Array->GetNumberOfComponents() != a.Components || a.Array->GetNumberOfTuples() != n))
    {
      return this->Refuse(file + ": its array \"" + a.Name + "\" must have " +
        std::to_string(a.Components) + " component" + (a.Components == 1 ? "" : "s") +
        " for each of its " + std::to_string(n) + " points");
    }
  }
  if (!arrays[1].Array && !arrays[2].Array)
  {
    return this->Refuse(
      file + " has neither a \"ViewDirection\" nor a \"FocalPoint\" point array: a pose needs one");
  }
  std::vector<physcam::CameraPose> poses(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    physcam::CameraPose& p = poses[static_cast<std::size_t>(i)];
    data->GetPoint(i, p.Position);
    p.Time = arrays[0].Array->GetComponent(i, 0);
    if (arrays[2].Array)
    {
      arrays[2].Array->GetTuple(i, p.FocalPoint);
    }
    else
    {
      double d[3];
      arrays[1].Array->GetTuple(i, d);
      for (int c = 0; c < 3; ++c)
      {
        p.FocalPoint[c] = p.Position[c] + d[c];
      }
    }
    if (arrays[3].Array)
    {
      arrays[3].Array->GetTuple(i, p.ViewUp);
    }
    else
    {
      double d[3];
      physcam::ViewDirection(p, d);
      UpFor(d, p.ViewUp);
    }
    p.ViewAngle = arrays[4].Array ? arrays[4].Array->GetComponent(i, 0) : 30.0;
  }
  bad = physcam::CheckCameraPath(poses);
  if (!bad.empty())
  {
    return this->Refuse(file + " " + bad);
  }
  return this->SetPoses(poses);
}

bool vtkPhysCamCameraPath::WriteFile(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    return this->Refuse("WriteFile: refused, no file name");
  }
  const std::string name = fileName;
  if (this->Impl->Poses.empty())
  {
    return this->Refuse("WriteFile: the path has no poses to write to '" + name + "'");
  }
  std::string contents;
  if (EndsWith(name, ".vtp"))
  {
    vtkNew<vtkPolyData> polyline;
    this->GetPolyData(polyline);
    vtkNew<vtkXMLPolyDataWriter> writer;
    physcam::ErrorText heard;
    heard.Watch(writer, true);
    writer->SetInputData(polyline);
    writer->SetDataModeToBinary();
    writer->WriteToOutputStringOn();
    if (writer->Write() != 1)
    {
      return this->Refuse("cannot write '" + name + "'" + heard.Reason());
    }
    contents = writer->GetOutputString();
  }
  else if (EndsWith(name, ".txt"))
  {
    contents = physcam::FormatCameraPathText(this->Impl->Poses);
  }
  else
  {
    return this->Refuse("WriteFile: '" + name + "' is neither .vtp nor .txt");
  }
  physcam::files::FileSet files;
  std::string bad = files.AddContents(name, contents);
  if (bad.empty())
  {
    bad = files.Commit();
  }
  if (!bad.empty())
  {
    return this->Refuse(bad);
  }
  this->LastError.clear();
  return true;
}

void vtkPhysCamCameraPath::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPoses: " << this->Impl->Poses.size() << "\n";
  os << indent << "Duration: " << this->GetDuration() << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
