// SPDX-License-Identifier: BSD-3-Clause
// vtkVolumeProximityField: the signed distance to what is visible in a
// volume, from its iso-value or its opacity function, on an analytic sphere
// in an image with spacing, origin and a rotated direction matrix; the
// viscosity from it; what it refuses.
#include "ErrorCapture.h"
#include "vtkVolumeProximityField.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
// A ball of radius R about c: the values R - |x - c| (>= 0 inside, as a
// density that is visible above 0), on 41 x 37 x 45 points with spacing
// (0.9, 1.1, 1.3), an origin away from 0 and the index axes rotated 30°
// about z: world = origin + D·(spacing ⊙ index).
struct Ball
{
  vtkNew<vtkImageData> Image;
  double Centre[3];
  double Radius = 12.0;

  Ball()
  {
    this->Image->SetDimensions(41, 37, 45);
    this->Image->SetSpacing(0.9, 1.1, 1.3);
    this->Image->SetOrigin(-20.0, 5.0, 3.0);
    const double a = M_PI / 6.0;
    const double d[9] = { std::cos(a), -std::sin(a), 0.0, std::sin(a), std::cos(a), 0.0, 0.0, 0.0,
      1.0 };
    this->Image->SetDirectionMatrix(d);
    // The centre: the image's middle point, in world.
    double index[3] = { 20.0, 18.0, 22.0 };
    this->Image->TransformContinuousIndexToPhysicalPoint(index, this->Centre);
    vtkNew<vtkDoubleArray> values;
    values->SetName("density");
    values->SetNumberOfValues(this->Image->GetNumberOfPoints());
    for (vtkIdType n = 0; n < this->Image->GetNumberOfPoints(); ++n)
    {
      double x[3];
      this->Image->GetPoint(n, x);
      values->SetValue(n, this->Radius - this->DistanceToCentre(x));
    }
    this->Image->GetPointData()->SetScalars(values);
  }
  double DistanceToCentre(const double x[3]) const
  {
    return std::sqrt((x[0] - this->Centre[0]) * (x[0] - this->Centre[0]) +
      (x[1] - this->Centre[1]) * (x[1] - this->Centre[1]) +
      (x[2] - this->Centre[2]) * (x[2] - this->Centre[2]));
  }
};

// The signed distance at every image point against |x - c| - R. The
// boundary is the iso-surface of the sampled values, interpolated linearly
// along the cells' edges: where the surface crosses an edge, the linear
// interpolation of R - |x - c| is off by at most (edge length)²/(8·R), the
// chord's sag: 1.3²/96 = 0.018, and the facets between the crossings sag by
// as much again. So the distance is within 0.04 of the exact one, below 0.1
// of the smallest spacing (0.09), everywhere: sub-voxel.
void CheckBall(const Ball& ball, vtkImageData* out)
{
  vtkDataArray* d = out->GetPointData()->GetArray("Distance");
  ASSERT_NE(d, nullptr);
  double worst = 0.0;
  int inside = 0;
  for (vtkIdType n = 0; n < out->GetNumberOfPoints(); ++n)
  {
    double x[3];
    out->GetPoint(n, x);
    const double exact = ball.DistanceToCentre(x) - ball.Radius;
    worst = std::max(worst, std::fabs(d->GetTuple1(n) - exact));
    inside += d->GetTuple1(n) < 0.0 ? 1 : 0;
  }
  EXPECT_LT(worst, 0.09) << "worst " << worst;
  EXPECT_GT(inside, 1000);
}
} // namespace

TEST(VolumeField, IsoValueOnARotatedBall)
{
  Ball ball;
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(ball.Image);
  field->SetIsoValue(0.0);
  field->SetNearValue(8.0);
  field->SetFalloffDistance(2.0);
  field->Update();
  vtkImageData* out = field->GetOutput();
  // The output keeps the grid: extent, origin, spacing, direction.
  EXPECT_EQ(out->GetNumberOfPoints(), ball.Image->GetNumberOfPoints());
  for (int i = 0; i < 9; ++i)
  {
    EXPECT_EQ(out->GetDirectionMatrix()->GetData()[i], ball.Image->GetDirectionMatrix()->GetData()[i]);
  }
  CheckBall(ball, out);
  // The viscosity is the falloff of the distance outside, 8 inside: the
  // stored float distance gives the stored float value to 1e-6 relative.
  vtkDataArray* d = out->GetPointData()->GetArray("Distance");
  vtkDataArray* v = out->GetPointData()->GetScalars();
  ASSERT_STREQ(v->GetName(), "Viscosity");
  for (vtkIdType n = 0; n < out->GetNumberOfPoints(); n += 7)
  {
    const double expected = 1.0 + 7.0 * std::exp(-std::max(d->GetTuple1(n), 0.0) / 2.0);
    EXPECT_NEAR(v->GetTuple1(n), expected, 1e-6 * expected);
  }
}

// The same ball through an opacity function: opaque above density 0.
TEST(VolumeField, OpacityFunctionOnARotatedBall)
{
  Ball ball;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-100.0, 0.0);
  opacity->AddPoint(-1.0, 0.0);
  opacity->AddPoint(1.0, 0.8);
  opacity->AddPoint(100.0, 0.8);
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(ball.Image);
  field->SetOpacityFunction(opacity);
  EXPECT_FALSE(field->GetUseIsoValue());
  field->Update();
  // Half the largest opacity, 0.4, is where the ramp from -1 to 1 is at 0:
  // density 0, the same boundary (the opacity is linear there too).
  CheckBall(ball, field->GetOutput());
}

// Refused, each with what is wrong, and no crash.
TEST(VolumeField, Refusals)
{
  struct Case
  {
    const char* Name;
    std::function<void(vtkImageData*, vtkVolumeProximityField*)> Make;
    std::vector<const char*> Words;
  };
  const std::vector<Case> cases = {
    { "no scalars",
      [](vtkImageData* image, vtkVolumeProximityField*) { image->GetPointData()->SetScalars(nullptr); },
      { "no scalars" } },
    { "two components",
      [](vtkImageData* image, vtkVolumeProximityField*) {
        vtkNew<vtkDoubleArray> pairs;
        pairs->SetNumberOfComponents(2);
        pairs->SetNumberOfTuples(image->GetNumberOfPoints());
        pairs->Fill(1.0);
        image->GetPointData()->SetScalars(pairs);
      },
      { "2 components" } },
    { "iso above the range",
      [](vtkImageData*, vtkVolumeProximityField* f) { f->SetIsoValue(1e6); },
      { "IsoValue = 1000000", "outside the data's range", "nothing" } },
    { "iso below the range",
      [](vtkImageData*, vtkVolumeProximityField* f) { f->SetIsoValue(-1e6); },
      { "IsoValue = -1000000", "everything" } },
    { "transparent",
      [](vtkImageData*, vtkVolumeProximityField* f) {
        vtkNew<vtkPiecewiseFunction> clear;
        clear->AddPoint(-100.0, 0.0);
        clear->AddPoint(100.0, 0.0);
        f->SetOpacityFunction(clear);
      },
      { "transparent", "nothing is visible" } },
    { "flat image",
      [](vtkImageData* image, vtkVolumeProximityField*) {
        image->SetDimensions(41, 37, 1);
        image->AllocateScalars(VTK_DOUBLE, 1);
      },
      { "three-dimensional" } },
    { "nan",
      [](vtkImageData* image, vtkVolumeProximityField*) {
        image->GetPointData()->GetScalars()->SetTuple1(100, std::nan(""));
      },
      { "nan", "finite" } },
    { "sheared direction",
      [](vtkImageData* image, vtkVolumeProximityField*) {
        const double shear[9] = { 1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
        image->SetDirectionMatrix(shear);
      },
      { "not a rotation" } },
  };
  for (const Case& c : cases)
  {
    Ball ball;
    vtkNew<vtkVolumeProximityField> field;
    field->SetInputData(ball.Image);
    field->SetIsoValue(0.0);
    c.Make(ball.Image, field);
    ErrorCapture errors(field);
    field->Update();
    ASSERT_GT(errors.Count(), 0u) << c.Name;
    for (const char* word : c.Words)
    {
      EXPECT_NE(errors.Last().find(word), std::string::npos) << c.Name << ": " << errors.Last();
    }
  }
}
