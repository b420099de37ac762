// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhysCamImageField.h"

#include "PhysCamParallel.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <new>

namespace physcam
{

std::string CheckCells(vtkCellArray* cells, vtkIdType points, const char* kind)
{
  if (!cells || cells->GetNumberOfConnectivityIds() == 0)
  {
    return "";
  }
  double range[2];
  cells->GetConnectivityArray()->GetRange(range, 0);
  if (range[0] >= 0.0 && range[1] < static_cast<double>(points))
  {
    return "";
  }
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (ids[k] < 0 || ids[k] >= points)
      {
        return std::string(kind) + " " + std::to_string(it->GetCurrentCellId()) +
          " names point " + std::to_string(ids[k]) + ", but the data set has " +
          std::to_string(points) + " points";
      }
    }
  }
  return "";
}

bool IsFloatDistanceCell(double size)
{
  return size >= ScalarField::MinimumSpacing && size <= 1e25;
}

std::string FirstNaNSetting(std::initializer_list<std::pair<const char*, double>> settings)
{
  for (const auto& setting : settings)
  {
    if (std::isnan(setting.second))
    {
      return std::string(setting.first) + " is nan";
    }
  }
  return "";
}

std::string AppendSurface(vtkPolyData* surface, vtkMatrix4x4* matrix, TriangleMesh& mesh)
{
  const std::int64_t base = static_cast<std::int64_t>(mesh.Points.size());
  vtkPoints* points = surface->GetPoints();
  if (!points)
  {
    return "";
  }
  const vtkIdType n = points->GetNumberOfPoints();
  std::string bad = CheckCells(surface->GetPolys(), n, "polygon");
  if (bad.empty())
  {
    bad = CheckCells(surface->GetStrips(), n, "triangle strip");
  }
  if (!bad.empty())
  {
    return bad;
  }
  // A polygon fanned from its first point, a strip split along its length.
  const auto append = [&](vtkCellArray* cells, bool strip)
  {
    auto cell = vtk::TakeSmartPointer(cells->NewIterator());
    for (cell->GoToFirstCell(); !cell->IsDoneWithTraversal(); cell->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      cell->GetCurrentCell(size, ids);
      for (vtkIdType k = 0; k + 2 < size; ++k)
      {
        mesh.Triangles.push_back({ base + ids[strip ? k : 0], base + ids[k + 1], base + ids[k + 2] });
      }
    }
  };
  append(surface->GetPolys(), false);
  append(surface->GetStrips(), true);
  mesh.Points.reserve(mesh.Points.size() + static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[4] = { 0, 0, 0, 1 };
    points->GetPoint(i, p);
    // A point that is not finite stays as the data has it: refused if a
    // triangle uses it (ValidateMesh), it is named as the user wrote it.
    if (matrix && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      matrix->MultiplyPoint(p, p);
      p[0] /= p[3];
      p[1] /= p[3];
      p[2] /= p[3];
    }
    mesh.Points.push_back({ p[0], p[1], p[2] });
  }
  return "";
}

bool GatherSurfaces(
  vtkMultiProcessController* controller, vtkPolyData* piece, vtkSmartPointer<vtkPolyData>& whole)
{
  whole = vtkSmartPointer<vtkPolyData>::New();
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  const int failedHere = controller->AllGather(piece, pieces) ? 0 : 1;
  // Agreed, so that no process goes on to a collective the others left.
  int failedAnywhere = failedHere;
  controller->AllReduce(&failedHere, &failedAnywhere, 1, vtkCommunicator::MAX_OP);
  if (failedAnywhere != 0)
  {
    return false;
  }
  vtkNew<vtkAppendPolyData> append;
  for (const auto& p : pieces)
  {
    vtkPolyData* data = vtkPolyData::SafeDownCast(p);
    if (data && data->GetNumberOfPoints() > 0)
    {
      append->AddInputData(data);
    }
  }
  if (append->GetNumberOfInputConnections(0) > 0)
  {
    append->Update();
    // The pieces repeat the points of their seams, and a piece may have
    // rounded a seam point to the next float (it sums its coordinates from
    // its own first point): points within a few floats of one another are
    // one point, so that the gathered surface is the surface, closed across
    // its seams. Nothing else changes: no triangle is dropped or made a line.
    vtkPolyData* appended = append->GetOutput();
    double bounds[6];
    appended->GetBounds(bounds);
    double largest = 0.0;
    for (double b : bounds)
    {
      largest = std::max(largest, std::fabs(b));
    }
    vtkNew<vtkStaticCleanPolyData> merge;
    merge->SetInputData(appended);
    merge->ToleranceIsAbsoluteOn();
    merge->SetAbsoluteTolerance(8.0 * std::numeric_limits<float>::epsilon() * largest);
    merge->ConvertLinesToPointsOff();
    merge->ConvertPolysToLinesOff();
    merge->ConvertStripsToPolysOff();
    merge->Update();
    whole = merge->GetOutput();
  }
  return true;
}

vtkDataArray* FieldArray(vtkImageData* image, const char* arrayName)
{
  if (!image || !arrayName)
  {
    return nullptr;
  }
  return vtkDataArray::SafeDownCast(image->GetPointData()->GetAbstractArray(arrayName));
}

std::string FieldFromImage(vtkImageData* image, const char* arrayName, ScalarField& field)
{
  if (!image)
  {
    return "no image";
  }
  const std::string name = arrayName ? arrayName : "";
  if (name.empty())
  {
    return "no array name";
  }
  vtkAbstractArray* abstract = image->GetPointData()->GetAbstractArray(name.c_str());
  if (!abstract)
  {
    return image->GetNumberOfPoints() == 0
      ? "the image is empty (no points, no arrays: an empty or unreadable file?)"
      : "the image has no point-data array '" + name + "'";
  }
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array)
  {
    return "the array '" + name + "' is not numeric";
  }
  if (array->GetNumberOfComponents() != 1)
  {
    return "the array '" + name + "' has " + std::to_string(array->GetNumberOfComponents()) +
      " components; a field needs one";
  }
  int extent[6];
  image->GetExtent(extent);
  int dims[3];
  for (int i = 0; i < 3; ++i)
  {
    dims[i] = extent[2 * i + 1] - extent[2 * i] + 1;
  }
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    return "the image's extent is empty";
  }
  if (image->GetDataDimension() != 3)
  {
    return "the image is " + std::to_string(image->GetDataDimension()) +
      "-dimensional; a field needs a three-dimensional image (at least 2 points on each axis)";
  }
  const vtkIdType points = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (array->GetNumberOfTuples() != points)
  {
    return "the array '" + name + "' has " + std::to_string(array->GetNumberOfTuples()) +
      " values for " + std::to_string(points) + " points";
  }
  ScalarField f;
  f.Outside = field.Outside;
  f.OutsideValue = field.OutsideValue;
  f.AllowNegative = field.AllowNegative;
  switch (array->GetDataType())
  {
    case VTK_DOUBLE:
      f.Type = ScalarField::ValueType::Float64;
      break;
    case VTK_FLOAT:
      f.Type = ScalarField::ValueType::Float32;
      break;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      f.Type = ScalarField::ValueType::Int8;
      break;
    case VTK_UNSIGNED_CHAR:
      f.Type = ScalarField::ValueType::UInt8;
      break;
    case VTK_SHORT:
      f.Type = ScalarField::ValueType::Int16;
      break;
    case VTK_UNSIGNED_SHORT:
      f.Type = ScalarField::ValueType::UInt16;
      break;
    case VTK_INT:
      f.Type = ScalarField::ValueType::Int32;
      break;
    case VTK_UNSIGNED_INT:
      f.Type = ScalarField::ValueType::UInt32;
      break;
    case VTK_LONG:
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      f.Type = sizeof(long) == 8 || array->GetDataType() != VTK_LONG
        ? ScalarField::ValueType::Int64
        : ScalarField::ValueType::Int32;
      break;
    case VTK_UNSIGNED_LONG:
    case VTK_UNSIGNED_LONG_LONG:
      f.Type = sizeof(unsigned long) == 8 || array->GetDataType() != VTK_UNSIGNED_LONG
        ? ScalarField::ValueType::UInt64
        : ScalarField::ValueType::UInt32;
      break;
    default:
      return "the array '" + name + "' has a value type (" + array->GetDataTypeAsString() +
        ") a field cannot read";
  }
  double origin[3];
  double spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  const double* direction = image->GetDirectionMatrix()->GetData();
  for (int i = 0; i < 3; ++i)
  {
    f.Dimensions[i] = dims[i];
    f.Spacing[i] = spacing[i];
    for (int j = 0; j < 3; ++j)
    {
      f.Direction.m[i][j] = direction[3 * i + j];
    }
  }
  // The first point of the extent, (e0, e2, e4), sits at origin + D·(spacing ⊙ e).
  const Vec3 firstIndex{ extent[0] * spacing[0], extent[2] * spacing[1], extent[4] * spacing[2] };
  f.Origin = Vec3{ origin[0], origin[1], origin[2] } + f.Direction * firstIndex;
  f.Data = array->GetVoidPointer(0);
  f.Stride = 1;
  // Keeps the array (not the image) alive for as long as the field is used.
  vtkSmartPointer<vtkDataArray> hold = array;
  f.Keep = std::shared_ptr<const void>(array, [hold](const void*) mutable { hold = nullptr; });
  std::string error = f.Validate();
  if (!error.empty())
  {
    return error;
  }
  field = f;
  return {};
}

void ImageFieldRecord::Record(vtkImageData* image, const char* arrayName)
{
  vtkDataArray* a = FieldArray(image, arrayName);
  this->ImageTime = image ? image->GetMTime() : 0;
  this->ArrayTime = a ? a->GetMTime() : 0;
  this->Pointer = a ? a->GetVoidPointer(0) : nullptr;
  this->Tuples = a ? a->GetNumberOfTuples() : 0;
}

bool ImageFieldRecord::Changed(vtkImageData* image, const char* arrayName) const
{
  vtkDataArray* a = FieldArray(image, arrayName);
  return !a || image->GetMTime() != this->ImageTime || a->GetMTime() != this->ArrayTime ||
    a->GetVoidPointer(0) != this->Pointer || a->GetNumberOfTuples() != this->Tuples;
}

void AllocateValues(vtkDataArray* array, vtkIdType count)
{
  if (!array->SetNumberOfValues(count))
  {
    throw std::bad_alloc();
  }
}

void AddProximityArrays(vtkImageData* output, vtkFloatArray* distances, const char* name,
  vtkPiecewiseFunction* transferFunction, double nearValue, double falloff, double exactBand)
{
  vtkNew<vtkDoubleArray> band;
  band->SetName("ExactBand");
  band->InsertNextValue(exactBand);
  output->GetFieldData()->AddArray(band);
  const vtkIdType count = distances->GetNumberOfValues();
  vtkNew<vtkFloatArray> values;
  values->SetName(name);
  AllocateValues(values, count);
  float* d = distances->GetPointer(0);
  float* v = values->GetPointer(0);
  // Values are floats: a transfer function's value beyond float range is
  // held at the largest float, never written as infinity; so is a distance.
  const double largest = std::numeric_limits<float>::max();
  const auto compute = [&](std::int64_t begin, std::int64_t end)
  {
    for (std::int64_t n = begin; n < end; ++n)
    {
      const double distance = d[n];
      d[n] = static_cast<float>(std::max(-largest, std::min(distance, largest)));
      const double outside = std::max(distance, 0.0);
      const double value = transferFunction
        ? transferFunction->GetValue(outside)
        : 1.0 + (nearValue - 1.0) * std::exp(-outside / falloff);
      v[n] = static_cast<float>(std::isnan(value) ? 1.0 : std::max(0.0, std::min(value, largest)));
    }
  };
  if (transferFunction)
  {
    compute(0, count); // a transfer function is read by one thread
  }
  else
  {
    fields::Parallel(fields::PassThreads(0), count,
      [&compute](int, std::int64_t begin, std::int64_t end) { compute(begin, end); });
  }
  output->GetPointData()->AddArray(distances);
  output->GetPointData()->SetScalars(values);
}

double ProximityExactBand(vtkImageData* field)
{
  vtkFieldData* data = field ? field->GetFieldData() : nullptr;
  vtkDataArray* band = data ? data->GetArray("ExactBand") : nullptr;
  return band && band->GetNumberOfTuples() == 1 && band->GetNumberOfComponents() == 1
    ? band->GetTuple1(0)
    : std::numeric_limits<double>::quiet_NaN();
}

} // namespace physcam
