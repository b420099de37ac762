// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVolumeProximityField.h"
#include "vtkPhysCamImageField.h"

#include "PhysCamDistanceField.h"
#include "PhysCamParameters.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkMultiProcessController.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkVolumeProximityField);
vtkCxxSetObjectMacro(vtkVolumeProximityField, TransferFunction, vtkPiecewiseFunction);

vtkVolumeProximityField::vtkVolumeProximityField()
{
  this->SetArrayName("Viscosity");
}

vtkVolumeProximityField::~vtkVolumeProximityField()
{
  this->SetArrayName(nullptr);
  this->SetOpacityFunction(nullptr);
  this->SetTransferFunction(nullptr);
}

void vtkVolumeProximityField::SetIsoValue(double value)
{
  if (this->IsoValue != value || !this->UseIsoValue)
  {
    this->IsoValue = value;
    this->UseIsoValue = true;
    this->Modified();
  }
}

void vtkVolumeProximityField::SetOpacityFunction(vtkPiecewiseFunction* function)
{
  if (this->OpacityFunction == function)
  {
    return;
  }
  if (this->OpacityFunction)
  {
    this->OpacityFunction->UnRegister(this);
  }
  this->OpacityFunction = function;
  if (function)
  {
    function->Register(this);
  }
  this->UseIsoValue = function == nullptr;
  this->Modified();
}

bool vtkVolumeProximityField::GetUseIsoValue()
{
  return this->VisibleBy == VISIBLE_BY_LAST_SET ? this->UseIsoValue
                                                : this->VisibleBy == VISIBLE_BY_ISO_VALUE;
}

vtkMTimeType vtkVolumeProximityField::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkPiecewiseFunction* f : { this->OpacityFunction, this->TransferFunction })
  {
    if (f)
    {
      t = std::max(t, f->GetMTime());
    }
  }
  return t;
}

int vtkVolumeProximityField::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkVolumeProximityField::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The output is the input's grid.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (in)
  {
    int extent[6];
    in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  }
  vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_FLOAT, 1);
  return 1;
}

int vtkVolumeProximityField::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The boundary of the filter: a failed allocation or an exception of a
  // dependency is an error of this filter, never a crash of the program.
  try
  {
    return this->ComputeField(request, inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "out of memory while computing the volume's field");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "the volume's field was not computed: " << e.what());
  }
  return 0;
}

int vtkVolumeProximityField::ComputeField(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  // A parallel run splits the volume into pieces, one a process: the
  // boundary of a piece is not the volume's, and its field would be wrong.
  // Refused, on every process alike.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    vtkErrorMacro(<< "the volume's field is computed on one process, and this run has "
                  << controller->GetNumberOfProcesses()
                  << " (each with a piece of the volume): run pvserver on one process for it");
    return 0;
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "no volume: the input is empty");
    return 0;
  }
  if (!this->GetUseIsoValue() && !this->OpacityFunction)
  {
    vtkErrorMacro(<< "VisibleBy is the opacity function, but no opacity function is set "
                     "(SetOpacityFunction)");
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro(<< "the image is " << dims[0] << " x " << dims[1] << " x " << dims[2]
                  << " points: a volume field needs a three-dimensional image (at least 2 "
                     "points on each axis)");
    return 0;
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro(<< "the volume has no scalars (no active point scalars)");
    return 0;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "the volume's scalars '" << (scalars->GetName() ? scalars->GetName() : "")
                  << "' have " << scalars->GetNumberOfComponents()
                  << " components; a volume field needs one");
    return 0;
  }
  // A rotation keeps distances; anything else would not.
  const double* m = input->GetDirectionMatrix()->GetData();
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double dot = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        dot += m[3 * k + i] * m[3 * k + j];
      }
      if (!(std::fabs(dot - (i == j ? 1.0 : 0.0)) <= 1e-6))
      {
        vtkErrorMacro(<< "the volume's direction matrix is not a rotation (its columns are not "
                         "orthonormal), so it does not keep distances");
        return 0;
      }
    }
  }
  const vtkIdType count = input->GetNumberOfPoints();
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  for (vtkIdType n = 0; n < count; ++n)
  {
    const double v = scalars->GetComponent(n, 0);
    if (!std::isfinite(v))
    {
      const vtkIdType i = n % dims[0];
      const vtkIdType j = (n / dims[0]) % dims[1];
      const vtkIdType k = n / (static_cast<vtkIdType>(dims[0]) * dims[1]);
      vtkErrorMacro(<< "the volume's value at point (" << i << ", " << j << ", " << k << ") is "
                    << v << ": values must be finite");
      return 0;
    }
    low = std::min(low, v);
    high = std::max(high, v);
  }
  const std::string range =
    "[" + physcam::FormatExact(low) + ", " + physcam::FormatExact(high) + "]";

  // The level whose zero set is the boundary: >= 0 where visible.
  std::vector<float> level(static_cast<size_t>(count));
  if (this->GetUseIsoValue())
  {
    if (!(this->IsoValue > low && this->IsoValue <= high))
    {
      vtkErrorMacro(<< "IsoValue = " << physcam::FormatExact(this->IsoValue)
                    << " is outside the data's range " << range << ": "
                    << (this->IsoValue > high ? "nothing" : "everything")
                    << " would be visible, and there is no boundary");
      return 0;
    }
    for (vtkIdType n = 0; n < count; ++n)
    {
      level[static_cast<size_t>(n)] =
        static_cast<float>(scalars->GetComponent(n, 0) - this->IsoValue);
    }
  }
  else
  {
    double largest = 0.0;
    std::vector<double> opacity(static_cast<size_t>(count));
    for (vtkIdType n = 0; n < count; ++n)
    {
      const double o = this->OpacityFunction->GetValue(scalars->GetComponent(n, 0));
      opacity[static_cast<size_t>(n)] = std::isfinite(o) ? o : 0.0;
      largest = std::max(largest, opacity[static_cast<size_t>(n)]);
    }
    if (!(largest > 0.0))
    {
      vtkErrorMacro(<< "the opacity function is transparent over the data's range " << range
                    << ": nothing is visible");
      return 0;
    }
    const double threshold = this->OpacityThreshold > 0.0 ? this->OpacityThreshold : 0.5 * largest;
    bool any = false, all = true;
    for (vtkIdType n = 0; n < count; ++n)
    {
      const double l = opacity[static_cast<size_t>(n)] - threshold;
      level[static_cast<size_t>(n)] = static_cast<float>(l);
      any = any || l >= 0.0;
      all = all && l >= 0.0;
    }
    if (!any || all)
    {
      vtkErrorMacro(<< "with the opacity threshold " << physcam::FormatExact(threshold)
                    << (any ? " everything" : " nothing") << " is visible over the data's range "
                    << range << ", so there is no boundary");
      return 0;
    }
  }
  this->UpdateProgress(0.05);

  // The boundary: the level's zero iso-surface, in the frame of the grid's
  // index axes scaled by the spacing (the first point at 0). A border of
  // "not visible" around the image closes it where the visible reaches the
  // image's faces: each border point takes minus the level of the image's
  // point next to it, so that the closing surface passes half a spacing out,
  // where that point's voxel ends. Every point of it is then within half a
  // cell diagonal of a point of the image, as inside, and has a seed within
  // the band.
  double spacing[3];
  input->GetSpacing(spacing);
  vtkNew<vtkImageData> padded;
  padded->SetDimensions(dims[0] + 2, dims[1] + 2, dims[2] + 2);
  padded->SetSpacing(spacing);
  padded->SetOrigin(-spacing[0], -spacing[1], -spacing[2]);
  vtkNew<vtkFloatArray> levels;
  levels->SetName("level");
  levels->SetNumberOfValues(padded->GetNumberOfPoints());
  vtkIdType to = 0;
  for (int k = -1; k <= dims[2]; ++k)
  {
    const int kk = std::min(std::max(k, 0), dims[2] - 1);
    for (int j = -1; j <= dims[1]; ++j)
    {
      const int jj = std::min(std::max(j, 0), dims[1] - 1);
      for (int i = -1; i <= dims[0]; ++i, ++to)
      {
        const int ii = std::min(std::max(i, 0), dims[0] - 1);
        const vtkIdType from = ii + static_cast<vtkIdType>(dims[0]) * (jj + static_cast<vtkIdType>(dims[1]) * kk);
        // A level exactly 0 is visible: nudged up, so that the surface
        // passes beside the point rather than through it, on its outer side.
        float l = level[static_cast<size_t>(from)];
        l = l == 0.0f ? std::numeric_limits<float>::min() : l;
        const bool border = i != ii || j != jj || k != kk;
        levels->SetValue(to, border ? -std::fabs(l) : l);
      }
    }
  }
  padded->GetPointData()->SetScalars(levels);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(padded);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  physcam::TriangleMesh mesh;
  mesh.Points.reserve(static_cast<size_t>(surface->GetNumberOfPoints()));
  for (vtkIdType n = 0; n < surface->GetNumberOfPoints(); ++n)
  {
    double p[3];
    surface->GetPoint(n, p);
    mesh.Points.push_back({ p[0], p[1], p[2] });
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      mesh.Triangles.push_back({ ids->GetId(0), ids->GetId(k), ids->GetId(k + 1) });
    }
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(mesh.Triangles.size());
  if (mesh.Triangles.empty())
  {
    vtkErrorMacro(<< "the volume has no boundary between visible and not at its points");
    return 0;
  }
  this->UpdateProgress(0.2);

  // The distance on the image's own grid (in the same frame), then its sign
  // from the level: negative where visible.
  physcam::Grid grid;
  for (int i = 0; i < 3; ++i)
  {
    grid.Dimensions[i] = dims[i];
    grid.Spacing[i] = spacing[i];
  }
  std::vector<float> distance;
  physcam::DistanceFieldOptions options;
  options.ExactBand = this->ExactBand;
  const bool done = physcam::ComputeDistanceField(mesh, grid, distance,
    [this](double fraction)
    {
      this->UpdateProgress(0.2 + 0.75 * fraction);
      return !this->GetAbortExecute();
    },
    options);
  if (!done)
  {
    return 1; // aborted: an empty output
  }
  output->CopyStructure(input);
  // Negative where visible.
  for (vtkIdType n = 0; n < count; ++n)
  {
    if (level[static_cast<size_t>(n)] >= 0.0f)
    {
      distance[static_cast<size_t>(n)] = -distance[static_cast<size_t>(n)];
    }
  }
  double bounds[6];
  input->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double falloff = this->FalloffDistance > 0.0 ? this->FalloffDistance : 0.05 * diagonal;
  physcam::AddProximityArrays(output, distance,
    this->ArrayName && *this->ArrayName ? this->ArrayName : "Viscosity", this->TransferFunction,
    this->NearValue, falloff);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkVolumeProximityField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VisibleBy: " << this->VisibleBy << "\n";
  os << indent << "UseIsoValue: " << this->GetUseIsoValue() << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "OpacityFunction: " << this->OpacityFunction << "\n";
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "NearValue: " << this->NearValue << "\n";
  os << indent << "FalloffDistance: " << this->FalloffDistance << "\n";
  os << indent << "TransferFunction: " << this->TransferFunction << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
  os << indent << "ExactBand: " << this->ExactBand << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
}
