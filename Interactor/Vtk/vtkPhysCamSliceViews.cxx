// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhysCamSliceViews.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkContourFilter.h"
#include "vtkDataArray.h"
#include "vtkExtractVOI.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageProperty.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkPhysCamSliceViews);

namespace
{
// The most points of the path drawn; beyond it every other older point goes.
constexpr vtkIdType MaxPathPoints = 100000;

// The world's view of each slice: its direction of projection and view up
// (axial from above, coronal from behind, sagittal from +x).
constexpr double SliceView[3][2][3] = { { { 0, 0, -1 }, { 0, 1, 0 } }, { { 0, 1, 0 }, { 0, 0, 1 } },
  { { -1, 0, 0 }, { 0, 0, 1 } } };

struct Slice
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkImageActor> Image;
  vtkNew<vtkPolyData> Outline;
  vtkNew<vtkActor> OutlineActor;
  vtkNew<vtkPolyData> Marker;
  vtkNew<vtkActor> MarkerActor;
  vtkNew<vtkActor> PathActor;
  vtkNew<vtkMatrix4x4> Flatten; // onto the slice, for the path
  int Axis = 2;                 // the image's axis along the slice's normal
  int Up = 1;                   // its axis up on the screen
  double Toward = 1.0;          // the side of the plane the slice's camera is on
  double UpSign = 1.0;
  int Index = -1; // the voxel plane shown
};
} // namespace

struct vtkPhysCamSliceViews::Internals
{
  Slice Slices[3];
  vtkSmartPointer<vtkImageData> Frame; // the image in its own frame (no direction)
  vtkSmartPointer<vtkImageData> Field; // the field's distance, likewise
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  int Dims[3] = { 0, 0, 0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double Window[2] = { 0.0, 0.0 };
  double Viewport[4] = { 0.7, 0.0, 1.0, 1.0 };
  bool Visible = true;
  vtkWeakPointer<vtkRenderWindow> Window3D;
  vtkWeakPointer<vtkCamera> Camera;
  vtkNew<vtkCallbackCommand> Observer;
  unsigned long ObserverTag = 0;
  vtkNew<vtkPoints> PathPoints;
  vtkNew<vtkPolyData> Path;
  std::string LastError;

  bool HasImage() const { return this->Frame != nullptr; }
  double Voxel() const
  {
    return std::min({ this->Spacing[0], this->Spacing[1], this->Spacing[2] });
  }
  double Plane(const Slice& s) const
  {
    return this->Origin[s.Axis] + s.Index * this->Spacing[s.Axis];
  }
};

vtkPhysCamSliceViews::vtkPhysCamSliceViews()
  : Impl(new Internals)
{
  Internals& impl = *this->Impl;
  impl.Path->SetPoints(impl.PathPoints);
  vtkNew<vtkCellArray> lines;
  impl.Path->SetLines(lines);
  for (Slice& s : impl.Slices)
  {
    s.Renderer->SetBackground(0.06, 0.06, 0.08);
    s.Renderer->InteractiveOff();
    s.Renderer->GetActiveCamera()->ParallelProjectionOn();
    s.Image->GetProperty()->SetInterpolationTypeToLinear();
    s.Image->SetVisibility(false);
    s.Renderer->AddViewProp(s.Image);
    const struct
    {
      vtkPolyData* Data;
      vtkActor* Actor;
      double Color[3];
      double Width;
    } layers[] = { { s.Outline, s.OutlineActor, { 1.0, 0.85, 0.2 }, 1.5 },
      { impl.Path, s.PathActor, { 0.3, 0.8, 1.0 }, 2.0 },
      { s.Marker, s.MarkerActor, { 0.2, 1.0, 0.3 }, 2.5 } };
    for (const auto& layer : layers)
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(layer.Data);
      mapper->ScalarVisibilityOff();
      layer.Actor->SetMapper(mapper);
      layer.Actor->GetProperty()->SetColor(layer.Color[0], layer.Color[1], layer.Color[2]);
      layer.Actor->GetProperty()->SetLineWidth(static_cast<float>(layer.Width));
      layer.Actor->GetProperty()->SetPointSize(7.0f);
      layer.Actor->GetProperty()->LightingOff();
      layer.Actor->SetVisibility(false);
      s.Renderer->AddActor(layer.Actor);
    }
    s.PathActor->SetUserMatrix(s.Flatten);
  }
  impl.Observer->SetClientData(this);
  impl.Observer->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { static_cast<vtkPhysCamSliceViews*>(client)->Update(); });
  this->Layout();
}

vtkPhysCamSliceViews::~vtkPhysCamSliceViews()
{
  this->SetRenderWindow(nullptr);
}

const char* vtkPhysCamSliceViews::GetSliceName(int slice)
{
  static const char* const names[3] = { "axial", "coronal", "sagittal" };
  return slice >= 0 && slice < 3 ? names[slice] : "";
}

bool vtkPhysCamSliceViews::SetImage(vtkImageData* image)
{
  Internals& impl = *this->Impl;
  impl.Frame = nullptr;
  impl.Field = nullptr;
  impl.LastError.clear();
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!image || image->GetNumberOfPoints() == 0)
  {
    impl.LastError = "no slices: no image";
  }
  else if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    std::ostringstream text;
    text << "no slices: a " << dims[0] << " x " << dims[1] << " x " << dims[2]
         << " image is not a volume (slices need at least 2 points along each axis)";
    impl.LastError = text.str();
  }
  else if (!image->GetPointData()->GetScalars())
  {
    impl.LastError = "no slices: the image has no scalars to show";
  }
  if (!impl.LastError.empty())
  {
    vtkErrorMacro(<< impl.LastError);
    this->Layout();
    this->Modified();
    return false;
  }
  std::copy(dims, dims + 3, impl.Dims);
  image->GetOrigin(impl.Origin);
  image->GetSpacing(impl.Spacing);
  std::copy(image->GetDirectionMatrix()->GetData(), image->GetDirectionMatrix()->GetData() + 9,
    impl.Direction);
  impl.Frame = vtkSmartPointer<vtkImageData>::New();
  impl.Frame->ShallowCopy(image);
  impl.Frame->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);
  // Each slice's normal: the image's axis nearest the world's z, y, x; its
  // screen's up, the axis nearest the slice's world up among the others.
  bool taken[3] = { false, false, false };
  const int worldAxis[3] = { 2, 1, 0 };
  for (int i = 0; i < 3; ++i)
  {
    Slice& s = impl.Slices[i];
    const double* row = impl.Direction + 3 * worldAxis[i];
    int best = -1;
    for (int c = 0; c < 3; ++c)
    {
      if (!taken[c] && (best < 0 || std::fabs(row[c]) > std::fabs(row[best])))
      {
        best = c;
      }
    }
    taken[best] = true;
    s.Axis = best;
    // The camera looks along SliceView's direction: it is on the other side.
    double toward = 0.0;
    double up[3] = { 0, 0, 0 };
    for (int r = 0; r < 3; ++r)
    {
      toward -= impl.Direction[3 * r + best] * SliceView[i][0][r];
      for (int c = 0; c < 3; ++c)
      {
        up[c] += impl.Direction[3 * r + c] * SliceView[i][1][r];
      }
    }
    s.Toward = toward >= 0.0 ? 1.0 : -1.0;
    s.Up = -1;
    for (int c = 0; c < 3; ++c)
    {
      if (c != best && (s.Up < 0 || std::fabs(up[c]) > std::fabs(up[s.Up])))
      {
        s.Up = c;
      }
    }
    s.UpSign = up[s.Up] >= 0.0 ? 1.0 : -1.0;
    s.Index = -1;
    s.Image->SetInputData(impl.Frame);
  }
  this->SetWindow(impl.Window[0], impl.Window[1]);
  this->ClearPath();
  this->Layout();
  this->Modified();
  return true;
}

bool vtkPhysCamSliceViews::SetField(vtkImageData* field, const char* arrayName)
{
  Internals& impl = *this->Impl;
  impl.Field = nullptr;
  for (Slice& s : impl.Slices)
  {
    s.Outline->Initialize();
    s.Index = -1;
  }
  if (!field)
  {
    return true;
  }
  const char* name = arrayName ? arrayName : "Distance";
  int dims[3];
  field->GetDimensions(dims);
  vtkDataArray* distance = field->GetPointData()->GetArray(name);
  if (!impl.HasImage() || !std::equal(dims, dims + 3, impl.Dims) || !distance ||
    distance->GetNumberOfComponents() != 1)
  {
    impl.LastError = !impl.HasImage()
      ? "no outline: the slices have no image"
      : (!distance
            ? std::string("no outline: the field has no one-component array \"") + name + "\""
            : "no outline: the field's grid is not the image's");
    vtkErrorMacro(<< impl.LastError);
    return false;
  }
  impl.Field = vtkSmartPointer<vtkImageData>::New();
  impl.Field->SetDimensions(dims);
  impl.Field->SetOrigin(impl.Origin);
  impl.Field->SetSpacing(impl.Spacing);
  impl.Field->GetPointData()->SetScalars(distance);
  this->Modified();
  return true;
}

void vtkPhysCamSliceViews::SetWindow(double low, double high)
{
  Internals& impl = *this->Impl;
  impl.Window[0] = low;
  impl.Window[1] = high;
  if (!impl.HasImage())
  {
    return;
  }
  double range[2] = { low, high };
  if (!(high > low) || !std::isfinite(low) || !std::isfinite(high))
  {
    impl.Frame->GetPointData()->GetScalars()->GetRange(range, 0);
  }
  for (Slice& s : impl.Slices)
  {
    s.Image->GetProperty()->SetColorWindow(std::max(range[1] - range[0], 1e-30));
    s.Image->GetProperty()->SetColorLevel(0.5 * (range[0] + range[1]));
  }
}

void vtkPhysCamSliceViews::SetRenderWindow(vtkRenderWindow* window)
{
  Internals& impl = *this->Impl;
  if (impl.Window3D == window)
  {
    return;
  }
  if (impl.Window3D)
  {
    for (Slice& s : impl.Slices)
    {
      impl.Window3D->RemoveRenderer(s.Renderer);
    }
    impl.Window3D->RemoveObserver(impl.ObserverTag);
  }
  impl.Window3D = window;
  if (window)
  {
    for (Slice& s : impl.Slices)
    {
      window->AddRenderer(s.Renderer);
    }
    impl.ObserverTag = window->AddObserver(vtkCommand::StartEvent, impl.Observer);
  }
  this->Modified();
}

void vtkPhysCamSliceViews::SetViewport(double xmin, double ymin, double xmax, double ymax)
{
  const double v[4] = { xmin, ymin, xmax, ymax };
  if (!std::all_of(v, v + 4, [](double x) { return std::isfinite(x); }) || !(xmax > xmin) ||
    !(ymax > ymin))
  {
    vtkErrorMacro(<< "SetViewport: refused, " << xmin << " " << ymin << " " << xmax << " " << ymax
                  << " is not a part of the window");
    return;
  }
  std::copy(v, v + 4, this->Impl->Viewport);
  this->Layout();
  this->Modified();
}

void vtkPhysCamSliceViews::SetCamera(vtkCamera* camera)
{
  this->Impl->Camera = camera;
  this->Modified();
}

void vtkPhysCamSliceViews::SetVisibility(bool visible)
{
  this->Impl->Visible = visible;
  this->Layout();
  this->Modified();
}

bool vtkPhysCamSliceViews::GetVisibility() const
{
  return this->Impl->Visible && this->Impl->HasImage();
}

void vtkPhysCamSliceViews::Layout()
{
  Internals& impl = *this->Impl;
  const double* v = impl.Viewport;
  const double h = (v[3] - v[1]) / 3.0;
  const bool shown = this->GetVisibility();
  for (int i = 0; i < 3; ++i)
  {
    Slice& s = impl.Slices[i];
    s.Renderer->SetViewport(v[0], v[3] - (i + 1) * h, v[2], v[3] - i * h);
    s.Renderer->SetDraw(shown);
    s.Image->SetVisibility(shown);
    for (vtkActor* a : { s.OutlineActor.Get(), s.MarkerActor.Get(), s.PathActor.Get() })
    {
      a->SetVisibility(shown);
    }
  }
}

void vtkPhysCamSliceViews::ClearPath()
{
  Internals& impl = *this->Impl;
  impl.PathPoints->Initialize();
  impl.Path->GetLines()->Initialize();
  impl.Path->Modified();
}

vtkIdType vtkPhysCamSliceViews::GetNumberOfPathPoints() const
{
  return this->Impl->PathPoints->GetNumberOfPoints();
}

void vtkPhysCamSliceViews::WorldToFrame(const double world[3], double frame[3])
{
  const Internals& impl = *this->Impl;
  for (int c = 0; c < 3; ++c)
  {
    frame[c] = impl.Origin[c];
    for (int r = 0; r < 3; ++r)
    {
      frame[c] += impl.Direction[3 * r + c] * (world[r] - impl.Origin[r]);
    }
  }
}

void vtkPhysCamSliceViews::FrameSliceCamera(int i)
{
  Internals& impl = *this->Impl;
  Slice& s = impl.Slices[i];
  const int right = 3 - s.Axis - s.Up;
  double center[3], extent[3];
  for (int c = 0; c < 3; ++c)
  {
    extent[c] = (impl.Dims[c] - 1) * impl.Spacing[c];
    center[c] = impl.Origin[c] + 0.5 * extent[c];
  }
  const double diagonal =
    std::sqrt(extent[0] * extent[0] + extent[1] * extent[1] + extent[2] * extent[2]) + impl.Voxel();
  vtkCamera* camera = s.Renderer->GetActiveCamera();
  double position[3] = { center[0], center[1], center[2] };
  position[s.Axis] += s.Toward * 2.0 * diagonal;
  double up[3] = { 0, 0, 0 };
  up[s.Up] = s.UpSign;
  camera->SetFocalPoint(center);
  camera->SetPosition(position);
  camera->SetViewUp(up);
  camera->SetClippingRange(diagonal, 3.0 * diagonal);
  // The slice fits its viewport: its height, or its width at the viewport's aspect.
  double aspect = 1.0;
  if (impl.Window3D)
  {
    const int* size = impl.Window3D->GetSize();
    const double* v = s.Renderer->GetViewport();
    if (size[0] > 0 && size[1] > 0)
    {
      aspect = (v[2] - v[0]) * size[0] / std::max(1e-9, (v[3] - v[1]) * size[1]);
    }
  }
  camera->SetParallelScale(0.52 * std::max(extent[s.Up], extent[right] / aspect));
}

void vtkPhysCamSliceViews::MoveSlice(int i, const double frame[3])
{
  Internals& impl = *this->Impl;
  Slice& s = impl.Slices[i];
  const int a = s.Axis;
  const double at = std::round((frame[a] - impl.Origin[a]) / impl.Spacing[a]);
  const int index = static_cast<int>(
    std::max(0.0, std::min<double>(impl.Dims[a] - 1, std::isfinite(at) ? at : 0.0)));
  // The marks just over the slice, toward its camera.
  const double lift = s.Toward * 0.01 * impl.Spacing[a];
  s.Flatten->Identity();
  s.Flatten->SetElement(a, a, 0.0);
  s.Flatten->SetElement(a, 3, impl.Origin[a] + index * impl.Spacing[a] + lift);
  s.Flatten->Modified();
  if (index == s.Index)
  {
    return;
  }
  s.Index = index;
  int extent[6] = { 0, impl.Dims[0] - 1, 0, impl.Dims[1] - 1, 0, impl.Dims[2] - 1 };
  extent[2 * a] = extent[2 * a + 1] = index;
  s.Image->SetDisplayExtent(extent);
  s.Outline->Initialize();
  if (impl.Field)
  {
    vtkNew<vtkExtractVOI> plane;
    plane->SetInputData(impl.Field);
    plane->SetVOI(extent);
    vtkNew<vtkContourFilter> walls;
    walls->SetInputConnection(plane->GetOutputPort());
    walls->SetValue(0, 0.0);
    walls->ComputeScalarsOff();
    walls->ComputeNormalsOff();
    walls->Update();
    s.Outline->ShallowCopy(walls->GetOutput());
  }
  double offset[3] = { 0, 0, 0 };
  offset[a] = lift;
  s.OutlineActor->SetPosition(offset);
}

void vtkPhysCamSliceViews::DrawMarker(int i, const double frame[3], const double direction[3])
{
  Internals& impl = *this->Impl;
  Slice& s = impl.Slices[i];
  const int a = s.Axis;
  const int right = 3 - a - s.Up;
  double p[3] = { frame[0], frame[1], frame[2] };
  p[a] = impl.Plane(s) + s.Toward * 0.02 * impl.Spacing[a];
  // The stroke: the view direction within the plane, a tenth of the view's
  // height long at full length (shorter as the camera looks across the slice).
  const double length = 0.2 * s.Renderer->GetActiveCamera()->GetParallelScale();
  const double n = std::sqrt(
    direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
  double q[3] = { p[0], p[1], p[2] };
  if (n > 0.0)
  {
    q[right] += length * direction[right] / n;
    q[s.Up] += length * direction[s.Up] / n;
  }
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(p);
  points->InsertNextPoint(q);
  vtkNew<vtkCellArray> verts, lines;
  verts->InsertNextCell(1);
  verts->InsertCellPoint(0);
  lines->InsertNextCell(2);
  lines->InsertCellPoint(0);
  lines->InsertCellPoint(1);
  s.Marker->Initialize();
  s.Marker->SetPoints(points);
  s.Marker->SetVerts(verts);
  s.Marker->SetLines(lines);
}

void vtkPhysCamSliceViews::Update()
{
  Internals& impl = *this->Impl;
  if (!this->GetVisibility() || !impl.Camera)
  {
    return;
  }
  double world[3], focal[3], frame[3], ahead[3], direction[3];
  impl.Camera->GetPosition(world);
  impl.Camera->GetFocalPoint(focal);
  this->WorldToFrame(world, frame);
  this->WorldToFrame(focal, ahead);
  for (int c = 0; c < 3; ++c)
  {
    direction[c] = ahead[c] - frame[c];
  }
  if (!std::all_of(frame, frame + 3, [](double v) { return std::isfinite(v); }))
  {
    return;
  }
  // The path: a new point after a move of a quarter of a voxel.
  vtkPoints* path = impl.PathPoints;
  const vtkIdType count = path->GetNumberOfPoints();
  double last[3] = { 0, 0, 0 };
  if (count > 0)
  {
    path->GetPoint(count - 1, last);
  }
  const double moved = std::sqrt((frame[0] - last[0]) * (frame[0] - last[0]) +
    (frame[1] - last[1]) * (frame[1] - last[1]) + (frame[2] - last[2]) * (frame[2] - last[2]));
  if (count == 0 || moved > 0.25 * impl.Voxel())
  {
    if (count >= MaxPathPoints)
    {
      // Full: every other point of the path so far goes.
      vtkNew<vtkPoints> kept;
      for (vtkIdType k = 0; k < count; k += 2)
      {
        kept->InsertNextPoint(path->GetPoint(k));
      }
      path->DeepCopy(kept);
    }
    path->InsertNextPoint(frame);
    vtkNew<vtkCellArray> line;
    const vtkIdType n = path->GetNumberOfPoints();
    line->InsertNextCell(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      line->InsertCellPoint(k);
    }
    impl.Path->SetLines(line);
    path->Modified();
    impl.Path->Modified();
  }
  for (int i = 0; i < 3; ++i)
  {
    this->FrameSliceCamera(i);
    this->MoveSlice(i, frame);
    this->DrawMarker(i, frame, direction);
  }
}

int vtkPhysCamSliceViews::Pick(int x, int y, double world[3])
{
  Internals& impl = *this->Impl;
  if (!this->GetVisibility() || !world)
  {
    return -1;
  }
  for (int i = 0; i < 3; ++i)
  {
    Slice& s = impl.Slices[i];
    if (!s.Renderer->IsInViewport(x, y) || s.Index < 0)
    {
      continue;
    }
    s.Renderer->SetDisplayPoint(x, y, 0.5);
    s.Renderer->DisplayToWorld();
    double h[4];
    s.Renderer->GetWorldPoint(h);
    if (h[3] == 0.0)
    {
      return -1;
    }
    double frame[3] = { h[0] / h[3], h[1] / h[3], h[2] / h[3] };
    frame[s.Axis] = impl.Plane(s);
    for (int c = 0; c < 3; ++c)
    {
      const double low = impl.Origin[c];
      const double high = impl.Origin[c] + (impl.Dims[c] - 1) * impl.Spacing[c];
      if (!(frame[c] >= std::min(low, high) - 1e-9 && frame[c] <= std::max(low, high) + 1e-9))
      {
        return -1; // beside the image
      }
    }
    for (int r = 0; r < 3; ++r)
    {
      world[r] = impl.Origin[r];
      for (int c = 0; c < 3; ++c)
      {
        world[r] += impl.Direction[3 * r + c] * (frame[c] - impl.Origin[c]);
      }
    }
    return i;
  }
  return -1;
}

vtkRenderer* vtkPhysCamSliceViews::GetRenderer(int slice)
{
  return slice >= 0 && slice < 3 ? this->Impl->Slices[slice].Renderer.Get() : nullptr;
}

vtkPolyData* vtkPhysCamSliceViews::GetMarker(int slice)
{
  return slice >= 0 && slice < 3 ? this->Impl->Slices[slice].Marker.Get() : nullptr;
}

vtkPolyData* vtkPhysCamSliceViews::GetOutline(int slice)
{
  return slice >= 0 && slice < 3 ? this->Impl->Slices[slice].Outline.Get() : nullptr;
}

bool vtkPhysCamSliceViews::GetSlicePlane(int slice, double origin[3], double normal[3])
{
  const Internals& impl = *this->Impl;
  if (slice < 0 || slice > 2 || !impl.HasImage() || impl.Slices[slice].Index < 0)
  {
    return false;
  }
  const Slice& s = impl.Slices[slice];
  const double along = impl.Plane(s) - impl.Origin[s.Axis];
  for (int r = 0; r < 3; ++r)
  {
    normal[r] = impl.Direction[3 * r + s.Axis];
    origin[r] = impl.Origin[r] + normal[r] * along;
  }
  return true;
}

const char* vtkPhysCamSliceViews::GetLastError() const
{
  return this->Impl->LastError.c_str();
}

void vtkPhysCamSliceViews::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Internals& impl = *this->Impl;
  os << indent << "Visible: " << this->GetVisibility() << "\n";
  os << indent << "Dimensions: " << impl.Dims[0] << " " << impl.Dims[1] << " " << impl.Dims[2]
     << "\n";
  for (int i = 0; i < 3; ++i)
  {
    os << indent << GetSliceName(i) << ": axis " << impl.Slices[i].Axis << ", plane "
       << impl.Slices[i].Index << "\n";
  }
  os << indent << "PathPoints: " << impl.PathPoints->GetNumberOfPoints() << "\n";
  os << indent << "LastError: " << impl.LastError << "\n";
}
