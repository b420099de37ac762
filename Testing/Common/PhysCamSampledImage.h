// SPDX-License-Identifier: BSD-3-Clause
// Analytic volumes for the checks of what a volume shows from inside: an
// image sampled from a function of the world point, centred on the origin
// and turned about z, and its volume field.
#ifndef PhysCamSampledImage_h
#define PhysCamSampledImage_h

#include "vtkVolumeProximityField.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <functional>

namespace physcam
{
namespace testing
{
// The scalars f(world point) on dims points of spacing h about the origin,
// the index axes turned by angle (radians) about z.
inline vtkSmartPointer<vtkImageData> SampledImage(
  const int dims[3], const double h[3], double angle, const std::function<double(const double*)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetSpacing(h);
  image->SetOrigin(
    -0.5 * (dims[0] - 1) * h[0], -0.5 * (dims[1] - 1) * h[1], -0.5 * (dims[2] - 1) * h[2]);
  const double d[9] = { std::cos(angle), -std::sin(angle), 0.0, std::sin(angle), std::cos(angle),
    0.0, 0.0, 0.0, 1.0 };
  image->SetDirectionMatrix(d);
  vtkNew<vtkDoubleArray> values;
  values->SetName("scalars");
  values->SetNumberOfValues(image->GetNumberOfPoints());
  for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
  {
    double x[3];
    image->GetPoint(n, x); // in world: the direction applied
    values->SetValue(n, f(x));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// Its volume field: the walls where the scalars are at or above 0.
inline vtkSmartPointer<vtkImageData> VolumeFieldOf(vtkImageData* image)
{
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(image);
  field->SetIsoValue(0.0);
  field->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(field->GetOutput());
  return out;
}
} // namespace testing
} // namespace physcam

#endif
