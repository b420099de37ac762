// SPDX-License-Identifier: BSD-3-Clause
#include "vtkProximityField.h"

#include "PhysCamDistanceField.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkProximityField);
vtkCxxSetObjectMacro(vtkProximityField, TransferFunction, vtkPiecewiseFunction);

namespace
{
// Appends the triangles of a surface (polygons fanned, strips split), its
// points through matrix (null: as they are).
void AppendSurface(vtkPolyData* surface, vtkMatrix4x4* matrix, physcam::TriangleMesh& mesh)
{
  const std::int64_t base = static_cast<std::int64_t>(mesh.Points.size());
  vtkPoints* points = surface->GetPoints();
  if (!points)
  {
    return;
  }
  const vtkIdType n = points->GetNumberOfPoints();
  mesh.Points.reserve(mesh.Points.size() + static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[4] = { 0, 0, 0, 1 };
    points->GetPoint(i, p);
    if (matrix)
    {
      matrix->MultiplyPoint(p, p);
      p[0] /= p[3];
      p[1] /= p[3];
      p[2] /= p[3];
    }
    mesh.Points.push_back({ p[0], p[1], p[2] });
  }
  auto polys = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    polys->GetCurrentCell(size, ids);
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      mesh.Triangles.push_back({ base + ids[0], base + ids[k], base + ids[k + 1] });
    }
  }
  auto strips = vtk::TakeSmartPointer(surface->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    strips->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k + 2 < size; ++k)
    {
      mesh.Triangles.push_back({ base + ids[k], base + ids[k + 1], base + ids[k + 2] });
    }
  }
}

vtkSmartPointer<vtkPolyData> SurfaceOf(vtkDataSet* data)
{
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    return poly;
  }
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(data);
  surface->Update();
  return surface->GetOutput();
}
} // namespace

//------------------------------------------------------------------------------
vtkProximityField::vtkProximityField()
{
  this->SetArrayName("Viscosity");
}

vtkProximityField::~vtkProximityField()
{
  this->SetArrayName(nullptr);
  this->SetTransferFunction(nullptr);
}

void vtkProximityField::SetRenderer(vtkRenderer* renderer)
{
  // Not reference counted: a renderer often holds the camera style that
  // holds this filter's output.
  if (this->Renderer != renderer)
  {
    this->Renderer = renderer;
    this->Modified();
  }
}

vtkRenderer* vtkProximityField::GetRenderer()
{
  return this->Renderer;
}

vtkPiecewiseFunction* vtkProximityField::GetTransferFunction()
{
  return this->TransferFunction;
}

vtkMTimeType vtkProximityField::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->TransferFunction)
  {
    t = std::max(t, this->TransferFunction->GetMTime());
  }
  return t;
}

int vtkProximityField::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkProximityField::ComputeGrid(vtkInformationVector** inputVector, int extent[6],
  double origin[3], double spacing[3], double& diagonal)
{
  double bounds[6];
  vtkMath::UninitializeBounds(bounds);
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  if (input && input->GetNumberOfPoints() > 0)
  {
    input->GetBounds(bounds);
  }
  else if (!input && this->Renderer)
  {
    this->Renderer->ComputeVisiblePropBounds(bounds);
  }
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return false;
  }
  diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(diagonal > 0.0) || !std::isfinite(diagonal))
  {
    return false;
  }
  const double pad = this->Padding * diagonal;
  for (int i = 0; i < 3; ++i)
  {
    const double lo = bounds[2 * i] - pad;
    const double length = std::max(bounds[2 * i + 1] + pad - lo, 1e-9 * diagonal);
    int n = this->Dimensions[i];
    if (this->VoxelSize > 0.0)
    {
      n = static_cast<int>(std::ceil(length / this->VoxelSize)) + 1;
    }
    n = std::max(2, std::min(n, 2048));
    extent[2 * i] = 0;
    extent[2 * i + 1] = n - 1;
    origin[i] = lo;
    spacing[i] = this->VoxelSize > 0.0 && n < 2048 ? this->VoxelSize : length / (n - 1);
  }
  return true;
}

int vtkProximityField::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* out = outputVector->GetInformationObject(0);
  int extent[6];
  double origin[3];
  double spacing[3];
  double diagonal;
  if (!this->ComputeGrid(inputVector, extent, origin, spacing, diagonal))
  {
    // The scene is not known yet (an input still to be computed): the grid's
    // size comes from Dimensions, its place is set when the data is there.
    for (int i = 0; i < 3; ++i)
    {
      extent[2 * i] = 0;
      extent[2 * i + 1] = std::max(2, std::min(this->Dimensions[i], 2048)) - 1;
      origin[i] = 0.0;
      spacing[i] = 1.0;
    }
  }
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  out->Set(vtkDataObject::ORIGIN(), origin, 3);
  out->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_FLOAT, 1);
  return 1;
}

int vtkProximityField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  const char* name = this->ArrayName && *this->ArrayName ? this->ArrayName : "Viscosity";

  // The scene's triangles.
  physcam::TriangleMesh mesh;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  if (input)
  {
    AppendSurface(SurfaceOf(input), nullptr, mesh);
  }
  else if (this->Renderer)
  {
    vtkActorCollection* actors = this->Renderer->GetActors();
    vtkCollectionSimpleIterator it;
    actors->InitTraversal(it);
    while (vtkActor* actor = actors->GetNextActor(it))
    {
      if (!actor->GetVisibility() || !actor->GetMapper())
      {
        continue;
      }
      vtkDataSet* data = vtkDataSet::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
      if (!data)
      {
        continue;
      }
      actor->GetMapper()->Update();
      data = vtkDataSet::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
      if (data && data->GetNumberOfPoints() > 0)
      {
        vtkNew<vtkMatrix4x4> matrix;
        actor->GetMatrix(matrix);
        AppendSurface(SurfaceOf(data), matrix, mesh);
      }
    }
  }
  else
  {
    vtkErrorMacro(<< "no scene: set an input or a renderer");
    return 0;
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(mesh.Triangles.size());
  int extent[6];
  double origin[3];
  double spacing[3];
  double diagonal = 0.0;
  if (mesh.Triangles.empty() || !this->ComputeGrid(inputVector, extent, origin, spacing, diagonal))
  {
    vtkErrorMacro(<< "the scene has no surface (no triangles, or empty bounds)");
    return 0;
  }
  // The extent was announced in RequestInformation; keep it.
  int announced[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), announced);
  for (int i = 0; i < 3; ++i)
  {
    const int n = announced[2 * i + 1] - announced[2 * i] + 1;
    if (n != extent[2 * i + 1] + 1)
    {
      spacing[i] = spacing[i] * extent[2 * i + 1] / std::max(1, n - 1);
      extent[2 * i + 1] = n - 1;
    }
  }
  physcam::Grid grid;
  for (int i = 0; i < 3; ++i)
  {
    grid.Dimensions[i] = extent[2 * i + 1] + 1;
    grid.Origin[i] = origin[i];
    grid.Spacing[i] = spacing[i];
  }
  std::vector<float> distance;
  const bool done = physcam::ComputeDistanceField(mesh, grid, distance,
    [this](double fraction)
    {
      this->UpdateProgress(0.95 * fraction);
      return !this->GetAbortExecute();
    });
  if (!done)
  {
    return 1; // aborted: an empty output
  }

  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  vtkNew<vtkFloatArray> distances;
  distances->SetName("Distance");
  distances->SetNumberOfValues(static_cast<vtkIdType>(distance.size()));
  vtkNew<vtkFloatArray> values;
  values->SetName(name);
  values->SetNumberOfValues(static_cast<vtkIdType>(distance.size()));
  const double falloff = this->FalloffDistance > 0.0 ? this->FalloffDistance : 0.05 * diagonal;
  for (size_t n = 0; n < distance.size(); ++n)
  {
    const double d = distance[n];
    distances->SetValue(static_cast<vtkIdType>(n), static_cast<float>(d));
    const double v = this->TransferFunction
      ? this->TransferFunction->GetValue(d)
      : 1.0 + (this->NearValue - 1.0) * std::exp(-d / falloff);
    values->SetValue(static_cast<vtkIdType>(n), static_cast<float>(std::max(0.0, v)));
  }
  output->GetPointData()->AddArray(distances);
  output->GetPointData()->SetScalars(values);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkProximityField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "NearValue: " << this->NearValue << "\n";
  os << indent << "FalloffDistance: " << this->FalloffDistance << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
  os << indent << "Renderer: " << this->Renderer << "\n";
  os << indent << "TransferFunction: " << this->TransferFunction << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
}
