// SPDX-License-Identifier: BSD-3-Clause
#include "vtkProximityField.h"
#include "vtkPhysCamImageField.h"

#include "PhysCamDistanceField.h"
#include "PhysCamMemory.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCellArray.h"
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
#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkProximityField);
vtkCxxSetObjectMacro(vtkProximityField, TransferFunction, vtkPiecewiseFunction);

namespace
{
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
  // A weak reference: a renderer often holds the camera style that holds this
  // filter's output, and one deleted meanwhile reads as null, never dangles.
  if (this->Renderer != renderer)
  {
    this->Renderer = renderer;
    this->RendererWasSet = renderer != nullptr;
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
namespace
{
std::string FormatNumber(double v)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

} // namespace

std::string vtkProximityField::CheckConnectivity(vtkDataSet* data)
{
  if (!data)
  {
    return "";
  }
  const vtkIdType points = data->GetNumberOfPoints();
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    std::string bad = physcam::CheckCells(poly->GetVerts(), points, "vertex cell");
    if (bad.empty())
    {
      bad = physcam::CheckCells(poly->GetLines(), points, "line");
    }
    if (bad.empty())
    {
      bad = physcam::CheckCells(poly->GetPolys(), points, "polygon");
    }
    if (bad.empty())
    {
      bad = physcam::CheckCells(poly->GetStrips(), points, "triangle strip");
    }
    return bad;
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    return physcam::CheckCells(grid->GetCells(), points, "cell");
  }
  return ""; // structured data sets name their points implicitly
}

//------------------------------------------------------------------------------
std::string vtkProximityField::ComputeGrid(
  const double bounds[6], int extent[6], double origin[3], double spacing[3], double& diagonal)
{
  if (!vtkMath::AreBoundsInitialized(const_cast<double*>(bounds)))
  {
    return "the scene has no points";
  }
  for (int i = 0; i < 6; ++i)
  {
    if (!std::isfinite(bounds[i]))
    {
      return "the scene's bounds are not finite (a point at infinity or NaN)";
    }
  }
  diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(diagonal > 0.0) || !std::isfinite(diagonal))
  {
    return "the scene's bounds are empty or too large (diagonal " + FormatNumber(diagonal) + ")";
  }
  const double pad = this->Padding * diagonal;
  for (int i = 0; i < 3; ++i)
  {
    const double lo = bounds[2 * i] - pad;
    const double length = std::max(bounds[2 * i + 1] + pad - lo, 1e-9 * diagonal);
    double n = std::max(2, std::min(this->Dimensions[i], MaximumDimension));
    if (this->VoxelSize > 0.0)
    {
      // In double first: a tiny voxel size must not overflow an int.
      n = std::ceil(length / this->VoxelSize) + 1.0;
      if (!(n <= MaximumDimension))
      {
        return "a VoxelSize of " + FormatNumber(this->VoxelSize) + " gives " + FormatNumber(n) +
          " grid points along " + "xyz"[i] + ", more than " + std::to_string(MaximumDimension) +
          "; give a larger VoxelSize";
      }
      n = std::max(2.0, n);
    }
    extent[2 * i] = 0;
    extent[2 * i + 1] = static_cast<int>(n) - 1;
    origin[i] = lo;
    spacing[i] = this->VoxelSize > 0.0 ? this->VoxelSize : length / (n - 1);
    // The distances are floats, and a camera takes a field whose cells are
    // from 1e-30 to 1e30: a VoxelSize of 1e40 gave a grid of two points a
    // side, all but one of whose distances were the largest float.
    if (!physcam::IsFloatDistanceCell(spacing[i]))
    {
      return std::string("a cell of ") + FormatNumber(spacing[i]) + " along " + "xyz"[i] +
        (this->VoxelSize > 0.0 ? " (the VoxelSize)" : " (the scene's size over the Dimensions)") +
        ": a cell's size must be from 1e-30 to 1e25 (the field's distances are floats)";
    }
  }
  physcam::Grid grid;
  for (int i = 0; i < 3; ++i)
  {
    grid.Dimensions[i] = extent[2 * i + 1] + 1;
  }
  // The distance field's work, and the two float arrays of the output.
  const std::uint64_t points = static_cast<std::uint64_t>(grid.Dimensions[0]) *
    static_cast<std::uint64_t>(grid.Dimensions[1]) * static_cast<std::uint64_t>(grid.Dimensions[2]);
  return physcam::CheckMemory(physcam::DistanceFieldBytes(grid) + 8 * points,
    "a grid of " + std::to_string(grid.Dimensions[0]) + " x " +
      std::to_string(grid.Dimensions[1]) + " x " + std::to_string(grid.Dimensions[2]) +
      " points");
}

bool vtkProximityField::SceneBounds(vtkDataSet* input, double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  const double* m = this->ModelBounds;
  if (!(m[0] > m[1]) && !(m[2] > m[3]) && !(m[4] > m[5]))
  {
    // Set (a NaN counts as set): bounds that are not finite are refused
    // where the grid is made, with what is wrong.
    std::copy(m, m + 6, bounds);
    return true;
  }
  if (input && input->GetNumberOfPoints() > 0)
  {
    input->GetBounds(bounds);
  }
  else if (!input)
  {
    vtkSmartPointer<vtkRenderer> renderer = this->Renderer.GetPointer();
    if (renderer)
    {
      renderer->ComputeVisiblePropBounds(bounds);
    }
  }
  return vtkMath::AreBoundsInitialized(bounds);
}

int vtkProximityField::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* out = outputVector->GetInformationObject(0);
  int extent[6];
  double origin[3];
  double spacing[3];
  double diagonal;
  double bounds[6];
  // The input's data may still be to come (an upstream filter runs after this
  // pass): then the grid is announced from Dimensions, and RequestData gives
  // the output the grid of the data it finds, whole extent included.
  if (!this->SceneBounds(vtkDataSet::GetData(inputVector[0], 0), bounds) ||
    !this->ComputeGrid(bounds, extent, origin, spacing, diagonal).empty())
  {
    for (int i = 0; i < 3; ++i)
    {
      extent[2 * i] = 0;
      extent[2 * i + 1] = std::max(2, std::min(this->Dimensions[i], MaximumDimension)) - 1;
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
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The boundary of the filter: an allocation that fails (or any exception of
  // a dependency) is an error of this filter, never a crash of the program.
  try
  {
    return this->ComputeField(request, inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "out of memory while computing the field; give a smaller grid");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "the field was not computed: " << e.what());
  }
  return 0;
}

int vtkProximityField::ComputeField(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  const char* name = this->ArrayName && *this->ArrayName ? this->ArrayName : "Viscosity";
  // The same on every process of a parallel run: refused on all, before any
  // collective.
  const std::string nan = physcam::FirstNaNSetting({ { "VoxelSize", this->VoxelSize },
    { "Padding", this->Padding }, { "NearValue", this->NearValue },
    { "FalloffDistance", this->FalloffDistance }, { "ExactBand", this->ExactBand } });
  if (!nan.empty())
  {
    vtkErrorMacro(<< "refused: " << nan << "; every setting must be a number");
    return 0;
  }

  // The scene's triangles.
  physcam::TriangleMesh mesh;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkSmartPointer<vtkRenderer> renderer = this->Renderer.GetPointer();
  // A parallel run (a pvserver on several processes): each process holds a
  // piece of the input, and the field of a piece alone would be wrong. Every
  // process gathers all the pieces' surfaces, and each computes the field of
  // the whole surface (on the grid of the whole scene's bounds).
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool parallel = input && controller && controller->GetNumberOfProcesses() > 1;
  double gatheredBounds[6];
  vtkMath::UninitializeBounds(gatheredBounds);
  if (input)
  {
    std::string bad = CheckConnectivity(input);
    vtkSmartPointer<vtkPolyData> surface = bad.empty() ? SurfaceOf(input) : nullptr;
    if (parallel)
    {
      // Collectives first, on every process whatever its piece: a process
      // that left early would leave the others waiting.
      const int refusedHere = bad.empty() ? 0 : 1;
      int refusedAnywhere = 0;
      controller->AllReduce(&refusedHere, &refusedAnywhere, 1, vtkCommunicator::MAX_OP);
      double mine[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
        VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
      if (input->GetNumberOfPoints() > 0)
      {
        input->GetBounds(mine);
      }
      double low[3] = { mine[0], mine[2], mine[4] };
      double high[3] = { mine[1], mine[3], mine[5] };
      double lowest[3], highest[3];
      controller->AllReduce(low, lowest, 3, vtkCommunicator::MIN_OP);
      controller->AllReduce(high, highest, 3, vtkCommunicator::MAX_OP);
      vtkNew<vtkPolyData> piece;
      if (surface && refusedAnywhere == 0)
      {
        piece->ShallowCopy(surface);
      }
      vtkSmartPointer<vtkPolyData> whole;
      if (!physcam::GatherSurfaces(controller, piece, whole))
      {
        vtkErrorMacro(<< "the input's pieces could not be gathered from the "
                      << controller->GetNumberOfProcesses() << " processes");
        return 0;
      }
      if (refusedAnywhere)
      {
        vtkErrorMacro(<< "the input is refused: "
                      << (bad.empty() ? std::string("the piece of another process is refused") : bad));
        return 0;
      }
      surface = whole;
      for (int i = 0; i < 3; ++i)
      {
        gatheredBounds[2 * i] = lowest[i];
        gatheredBounds[2 * i + 1] = highest[i];
      }
    }
    if (bad.empty() && surface)
    {
      bad = physcam::AppendSurface(surface, nullptr, mesh);
    }
    if (!bad.empty())
    {
      vtkErrorMacro(<< "the input is refused: " << bad);
      return 0;
    }
  }
  else if (renderer)
  {
    vtkActorCollection* actors = renderer->GetActors();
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
        std::string bad = CheckConnectivity(data);
        vtkNew<vtkMatrix4x4> matrix;
        actor->GetMatrix(matrix);
        if (bad.empty())
        {
          bad = physcam::AppendSurface(SurfaceOf(data), matrix, mesh);
        }
        if (!bad.empty())
        {
          vtkErrorMacro(<< "an actor's data is refused: " << bad);
          return 0;
        }
      }
    }
  }
  else
  {
    vtkErrorMacro(<< (this->RendererWasSet ? "no scene: the renderer was deleted"
                                           : "no scene: set an input or a renderer"));
    return 0;
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(mesh.Triangles.size());
  if (mesh.Triangles.empty())
  {
    vtkErrorMacro(<< "the scene has no surface (no polygons or triangle strips)");
    return 0;
  }
  // VTK's bounds pass over a point at NaN, so the grid's check does not see
  // it; the triangles' corners are checked here.
  const std::string invalid = physcam::ValidateMesh(mesh);
  if (!invalid.empty())
  {
    vtkErrorMacro(<< "the scene is refused: " << invalid);
    return 0;
  }
  int extent[6];
  double origin[3];
  double spacing[3];
  double diagonal = 0.0;
  double bounds[6];
  if (!this->SceneBounds(input, bounds) && !parallel)
  {
    vtkErrorMacro(<< "the scene has no surface (empty bounds)");
    return 0;
  }
  const double* m = this->ModelBounds;
  const bool modelBoundsSet = !(m[0] > m[1]) && !(m[2] > m[3]) && !(m[4] > m[5]);
  if (parallel && !modelBoundsSet)
  {
    // The whole scene's bounds, over every process's piece.
    if (!vtkMath::AreBoundsInitialized(gatheredBounds))
    {
      vtkErrorMacro(<< "the scene has no surface (empty bounds)");
      return 0;
    }
    std::copy(gatheredBounds, gatheredBounds + 6, bounds);
  }
  const std::string refused = this->ComputeGrid(bounds, extent, origin, spacing, diagonal);
  if (!refused.empty())
  {
    vtkErrorMacro(<< "the grid is refused: " << refused);
    return 0;
  }
  // The grid follows the data found now, also when RequestInformation could
  // not see it yet (the first update of a pipeline).
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  physcam::Grid grid;
  for (int i = 0; i < 3; ++i)
  {
    grid.Dimensions[i] = extent[2 * i + 1] + 1;
    grid.Origin[i] = origin[i];
    grid.Spacing[i] = spacing[i];
  }
  physcam::DistanceFieldOptions options;
  options.ExactBand = this->ExactBand;
  if (this->Signed)
  {
    // Faces that only share places (a box's repeated corners) share edges.
    mesh = physcam::MergeCoincidentPoints(mesh);
    const std::string open = physcam::CheckClosed(mesh);
    if (!open.empty())
    {
      vtkErrorMacro(<< "a signed distance is refused: " << open
                    << "; it needs a closed surface (SignedOff gives the distance)");
      return 0;
    }
    options.Signed = true;
  }
  // The distances go straight into the output's array.
  vtkNew<vtkFloatArray> distances;
  distances->SetName("Distance");
  physcam::AllocateValues(distances,
    static_cast<vtkIdType>(grid.Dimensions[0]) * grid.Dimensions[1] * grid.Dimensions[2]);
  const bool done = physcam::ComputeDistanceField(mesh, grid, distances->GetPointer(0),
    [this](double fraction)
    {
      this->UpdateProgress(0.95 * fraction);
      return !this->GetAbortExecute();
    },
    options);
  if (!done)
  {
    return 1; // aborted: an empty output
  }

  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  const double falloff = this->FalloffDistance > 0.0 ? this->FalloffDistance : 0.05 * diagonal;
  physcam::AddProximityArrays(output, distances, name, this->TransferFunction, this->NearValue,
    falloff, physcam::DistanceFieldBand(grid, this->ExactBand));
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
  os << indent << "ExactBand: " << this->ExactBand << "\n";
  os << indent << "Signed: " << this->Signed << "\n";
  os << indent << "ModelBounds: " << this->ModelBounds[0] << " " << this->ModelBounds[1] << " "
     << this->ModelBounds[2] << " " << this->ModelBounds[3] << " " << this->ModelBounds[4] << " "
     << this->ModelBounds[5] << "\n";
  os << indent << "NearValue: " << this->NearValue << "\n";
  os << indent << "FalloffDistance: " << this->FalloffDistance << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
  os << indent << "Renderer: " << this->Renderer.GetPointer() << "\n";
  os << indent << "TransferFunction: " << this->TransferFunction << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
}
