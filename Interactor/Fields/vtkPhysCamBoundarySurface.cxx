// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhysCamBoundarySurface.h"

#include "vtkPhysCamImageField.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <new>
#include <string>

vtkStandardNewMacro(vtkPhysCamBoundarySurface);

vtkPhysCamBoundarySurface::vtkPhysCamBoundarySurface()
{
  this->SetArrayName("Distance");
}

vtkPhysCamBoundarySurface::~vtkPhysCamBoundarySurface()
{
  this->SetArrayName(nullptr);
}

int vtkPhysCamBoundarySurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkPhysCamBoundarySurface::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole image, whatever was asked of it before.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  if (in && in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

namespace
{
// The distances of image (dims points) with a border of one point on every
// side that holds outside: the image's own frame, its first point at origin,
// without a direction.
vtkSmartPointer<vtkImageData> Bordered(
  vtkImageData* image, vtkDataArray* distance, const int dims[3], float outside)
{
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  auto padded = vtkSmartPointer<vtkImageData>::New();
  padded->SetDimensions(dims[0] + 2, dims[1] + 2, dims[2] + 2);
  padded->SetSpacing(spacing);
  padded->SetOrigin(origin[0] - spacing[0], origin[1] - spacing[1], origin[2] - spacing[2]);
  vtkNew<vtkFloatArray> values;
  values->SetName("distance");
  physcam::AllocateValues(values, padded->GetNumberOfPoints());
  float* to = values->GetPointer(0);
  for (int k = -1; k <= dims[2]; ++k)
  {
    for (int j = -1; j <= dims[1]; ++j)
    {
      for (int i = -1; i <= dims[0]; ++i, ++to)
      {
        const bool border = i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2];
        *to = border
          ? outside
          : static_cast<float>(distance->GetComponent(
              i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k), 0));
      }
    }
  }
  padded->GetPointData()->SetScalars(values);
  return padded;
}
} // namespace

int vtkPhysCamBoundarySurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  try
  {
    return this->MakeWalls(inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "out of memory while making the walls; give a smaller field");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "the walls were not made: " << e.what());
  }
  if (vtkPolyData* output = vtkPolyData::GetData(outputVector))
  {
    output->Initialize();
  }
  return 0;
}

int vtkPhysCamBoundarySurface::MakeWalls(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input)
  {
    vtkErrorMacro(<< "no image to find the walls in");
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro(<< "a " << dims[0] << " x " << dims[1] << " x " << dims[2]
                  << " image has no walls to show: a surface needs a volume, at least 2 points "
                     "along each axis");
    return 0;
  }
  const char* name = this->ArrayName ? this->ArrayName : "";
  vtkDataArray* distance = input->GetPointData()->GetArray(name);
  if (!distance || distance->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "the image has no one-component point array \"" << name
                  << "\" (a signed distance, such as a proximity field's Distance)");
    return 0;
  }
  if (!std::isfinite(this->Value))
  {
    vtkErrorMacro(<< "the surface's distance Value is not finite");
    return 0;
  }
  double spacing[3];
  input->GetSpacing(spacing);
  // Beyond the image, free: half a cell out of the last points, where the
  // walls of a visible border point close.
  const double cell =
    std::min({ std::fabs(spacing[0]), std::fabs(spacing[1]), std::fabs(spacing[2]) });
  vtkSmartPointer<vtkImageData> padded =
    Bordered(input, distance, dims, static_cast<float>(this->Value + 0.5 * cell));
  this->UpdateProgress(0.2);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(padded);
  contour->SetValue(0, this->Value);
  contour->ComputeNormalsOn();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  this->UpdateProgress(0.9);

  // Into the world: origin + direction * (point - origin). The contour's
  // normals (and its triangles' fronts) face the walls: turned to the free
  // space.
  double origin[3];
  input->GetOrigin(origin);
  const double* direction = input->GetDirectionMatrix()->GetData();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  const vtkIdType n = surface->GetNumberOfPoints();
  physcam::AllocateValues(points->GetData(), 3 * n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  physcam::AllocateValues(normals, 3 * n);
  vtkDataArray* contourNormals = surface->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], q[3], m[3] = { 0.0, 0.0, 0.0 }, w[3];
    surface->GetPoint(i, p);
    if (contourNormals)
    {
      contourNormals->GetTuple(i, m);
    }
    for (int r = 0; r < 3; ++r)
    {
      q[r] = origin[r];
      w[r] = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        q[r] += direction[3 * r + c] * (p[c] - origin[c]);
        w[r] -= direction[3 * r + c] * m[c];
      }
    }
    points->SetPoint(i, q);
    normals->SetTuple(i, w);
  }
  output->Initialize();
  output->SetPoints(points);
  // The triangles turned with their normals, so that the side facing the
  // free space is their front (a renderer lighting both sides lights the
  // back with the normal reversed).
  vtkNew<vtkCellArray> triangles;
  vtkCellArray* polys = surface->GetPolys();
  triangles->AllocateExact(polys->GetNumberOfCells(), polys->GetNumberOfConnectivityIds());
  vtkNew<vtkIdList> corners;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, corners);
    triangles->InsertNextCell(corners->GetNumberOfIds());
    for (vtkIdType k = corners->GetNumberOfIds() - 1; k >= 0; --k)
    {
      triangles->InsertCellPoint(corners->GetId(k));
    }
  }
  output->SetPolys(triangles);
  output->GetPointData()->SetNormals(normals);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPhysCamBoundarySurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
  os << indent << "Value: " << this->Value << "\n";
}
