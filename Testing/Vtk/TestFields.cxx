// SPDX-License-Identifier: BSD-3-Clause
// Parameter fields from vtkImageData through the public API, and the
// proximity field computed from geometry.
#include "ErrorCapture.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkProximityField.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace
{
// A renderer with nothing in it but a camera at position looking down -z,
// and a style driving it.
struct Probe
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkInteractorStylePhysicalCamera> Style;
  Probe()
  {
    this->Style->SetDefaultRenderer(this->Renderer);
    this->Style->AutoCharacteristicLengthOff();
  }
  // The field's value where the camera is: one step from rest samples it there.
  double ValueAt(const double x[3])
  {
    vtkCamera* c = this->Renderer->GetActiveCamera();
    c->SetPosition(x);
    c->SetFocalPoint(x[0], x[1], x[2] - 1.0);
    c->SetViewUp(0.0, 1.0, 0.0);
    this->Style->ResetState();
    this->Style->Advance(this->Style->GetParameters()->GetTimeStep());
    return this->Style->GetViscosityFieldValue();
  }
};

// An image with extent [2,6]x[-1,3]x[0,4], origin, spacing and a rotation as
// direction matrix, and a point array of the given type whose values are the
// linear function f at each point's world position.
template <typename ArrayType>
vtkSmartPointer<vtkImageData> LinearImage(double (*f)(const double*))
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(2, 6, -1, 3, 0, 4);
  image->SetOrigin(1.0, 2.0, 3.0);
  image->SetSpacing(0.5, 0.25, 2.0);
  // A rotation of 30° about z.
  const double c = std::cos(M_PI / 6.0);
  const double s = std::sin(M_PI / 6.0);
  image->SetDirectionMatrix(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
  vtkNew<ArrayType> values;
  values->SetName("F");
  values->SetNumberOfValues(image->GetNumberOfPoints());
  for (int k = 0; k <= 4; ++k)
  {
    for (int j = -1; j <= 3; ++j)
    {
      for (int i = 2; i <= 6; ++i)
      {
        double x[3];
        image->TransformIndexToPhysicalPoint(i, j, k, x);
        const int ijk[3] = { i, j, k };
        values->SetTypedComponent(image->ComputePointId(const_cast<int*>(ijk)), 0, f(x));
      }
    }
  }
  image->GetPointData()->AddArray(values);
  return image;
}

double Linear(const double* x)
{
  return 40.0 + 2.0 * x[0] - 3.0 * x[1] + 1.5 * x[2];
}
} // namespace

// A field linear in space is sampled exactly (to rounding) at every voxel
// corner and inside, for several value types, honouring extent, origin,
// spacing and the direction matrix. (Trilinear interpolation is exact for a
// function linear in the index coordinates, which a linear function of the
// world position is under any affine index-to-world map.)
TEST(Fields, LinearFieldSampledExactly)
{
  Probe probe;
  ErrorCapture errors(probe.Style);
  auto image = LinearImage<vtkDoubleArray>(Linear);
  ASSERT_TRUE(probe.Style->SetViscosityField(image, "F")) << errors.Last();
  for (int k = 0; k <= 4; ++k)
  {
    for (int j = -1; j <= 3; ++j)
    {
      for (int i = 2; i <= 6; ++i)
      {
        double x[3];
        image->TransformIndexToPhysicalPoint(i, j, k, x);
        EXPECT_NEAR(probe.ValueAt(x), Linear(x), 1e-12) << i << " " << j << " " << k;
      }
    }
  }
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 200; ++n)
  {
    double x[3];
    image->TransformContinuousIndexToPhysicalPoint(
      2.0 + 4.0 * u(random), -1.0 + 4.0 * u(random), 4.0 * u(random), x);
    EXPECT_NEAR(probe.ValueAt(x), Linear(x), 1e-12);
  }
  // Float values: exact to their own precision.
  auto asFloat = LinearImage<vtkFloatArray>(Linear);
  ASSERT_TRUE(probe.Style->SetViscosityField(asFloat, "F"));
  double x[3];
  asFloat->TransformContinuousIndexToPhysicalPoint(3.3, 0.7, 2.2, x);
  EXPECT_NEAR(probe.ValueAt(x), Linear(x), 1e-4); // float values: 1e-7 relative
  EXPECT_EQ(errors.Count(), 0u) << errors.Last();
}

TEST(Fields, IntegerValueTypes)
{
  Probe probe;
  // 10 + i + 2j + 3k in index space: integral at every point.
  auto make = [](auto array)
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(3, 3, 3);
    array->SetName("G");
    array->SetNumberOfValues(27);
    for (int n = 0; n < 27; ++n)
    {
      array->SetTypedComponent(n, 0, 10 + (n % 3) + 2 * ((n / 3) % 3) + 3 * (n / 9));
    }
    image->GetPointData()->AddArray(array);
    return image;
  };
  const double x[3] = { 0.5, 1.25, 1.5 };
  const double expected = 10 + 0.5 + 2 * 1.25 + 3 * 1.5;
  auto u8 = make(vtkSmartPointer<vtkUnsignedCharArray>::New());
  ASSERT_TRUE(probe.Style->SetViscosityField(u8, "G"));
  EXPECT_NEAR(probe.ValueAt(x), expected, 1e-12);
  auto i16 = make(vtkSmartPointer<vtkShortArray>::New());
  ASSERT_TRUE(probe.Style->SetViscosityField(i16, "G"));
  EXPECT_NEAR(probe.ValueAt(x), expected, 1e-12);
  auto i32 = make(vtkSmartPointer<vtkIntArray>::New());
  ASSERT_TRUE(probe.Style->SetViscosityField(i32, "G"));
  EXPECT_NEAR(probe.ValueAt(x), expected, 1e-12);
}

// Outside the image: the border's value (clamp, the default), or the outside value.
TEST(Fields, OutsidePolicy)
{
  Probe probe;
  auto image = LinearImage<vtkDoubleArray>(Linear);
  ASSERT_TRUE(probe.Style->SetViscosityField(image, "F"));
  double border[3];
  image->TransformIndexToPhysicalPoint(6, 3, 4, border);
  double beyond[3];
  image->TransformContinuousIndexToPhysicalPoint(9.0, 5.0, 7.0, beyond);
  EXPECT_NEAR(probe.ValueAt(beyond), Linear(border), 1e-12);
  probe.Style->SetViscosityFieldOutsidePolicy(
    vtkPhysicalCameraParameters::FIELD_OUTSIDE_DEFAULT, 2.5);
  EXPECT_EQ(probe.ValueAt(beyond), 2.5);
  EXPECT_NEAR(probe.ValueAt(border), Linear(border), 1e-12);
}

// Coasting through a proximity field. With the field's multiplier s constant
// over the path, the friction is s·k. For m·dv/dt = F - c·v, integrating over
// all time: c·∫v dt = ∫F dt - m·(v(∞) - v(0)) = F·T for a push F of duration T
// from rest. So the camera stops after F·T/(s·k) instead of F·T/k: s times
// sooner.
TEST(Fields, CoastingStopsSoonerByTheFieldsFactor)
{
  auto run = [](bool withField)
  {
    Probe probe;
    probe.Renderer->GetActiveCamera()->SetPosition(0.0, 0.0, 0.0);
    probe.Renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, -1.0);
    vtkPhysicalCameraParameters* p = probe.Style->GetParameters();
    p->SetMass(2.0);
    p->SetViscousFriction(0.5, 0.5, 0.5);
    if (withField)
    {
      vtkNew<vtkImageData> near;
      near->SetOrigin(-50.0, -50.0, -50.0);
      near->SetSpacing(50.0, 50.0, 50.0);
      near->SetDimensions(3, 3, 3);
      vtkNew<vtkFloatArray> v;
      v->SetName("Viscosity");
      v->SetNumberOfValues(27);
      v->Fill(5.0);
      near->GetPointData()->AddArray(v);
      probe.Style->SetViscosityField(near, "Viscosity");
    }
    probe.Style->SetDrivingForce(0.0, 0.0, -3.0);
    probe.Style->Advance(1.0);
    probe.Style->SetDrivingForce(0.0, 0.0, 0.0);
    probe.Style->Advance(200.0);
    return -probe.Renderer->GetActiveCamera()->GetPosition()[2];
  };
  const double without = run(false);
  const double with = run(true);
  EXPECT_NEAR(without, 3.0 * 1.0 / 0.5, 1e-9);
  EXPECT_NEAR(with, 3.0 * 1.0 / (5.0 * 0.5), 1e-9);
}

// Every refused field: a clear error naming what is wrong; the previous field kept.
TEST(Fields, RefusedImagesKeepThePreviousField)
{
  Probe probe;
  ErrorCapture errors(probe.Style);
  auto good = LinearImage<vtkDoubleArray>(Linear);
  ASSERT_TRUE(probe.Style->SetViscosityField(good, "F"));
  auto expectRefused = [&](vtkImageData* image, const char* array, const char* words)
  {
    EXPECT_FALSE(probe.Style->SetViscosityField(image, array)) << words;
    EXPECT_TRUE(errors.LastContains({ "SetViscosityField", words })) << errors.Last();
    EXPECT_EQ(probe.Style->GetViscosityField(), good.GetPointer()) << words;
  };
  expectRefused(good, "Nope", "no point-data array 'Nope'");

  vtkNew<vtkImageData> vector;
  vector->SetDimensions(2, 2, 2);
  vtkNew<vtkDoubleArray> three;
  three->SetName("V");
  three->SetNumberOfComponents(3);
  three->SetNumberOfTuples(8);
  three->Fill(1.0);
  vector->GetPointData()->AddArray(three);
  expectRefused(vector, "V", "3 components");

  vtkNew<vtkImageData> strings;
  strings->SetDimensions(2, 2, 2);
  vtkNew<vtkStringArray> names;
  names->SetName("S");
  names->SetNumberOfValues(8);
  strings->GetPointData()->AddArray(names);
  expectRefused(strings, "S", "not numeric");

  auto withNaN = LinearImage<vtkDoubleArray>(Linear);
  vtkDataArray::SafeDownCast(withNaN->GetPointData()->GetArray("F"))
    ->SetComponent(7, 0, std::numeric_limits<double>::quiet_NaN());
  expectRefused(withNaN, "F", "point (2, 1, 0)");

  auto negative = LinearImage<vtkDoubleArray>(Linear);
  negative->GetPointData()->GetArray("F")->SetComponent(3, 0, -1.0);
  expectRefused(negative, "F", "must be finite and >= 0");

  auto flat = LinearImage<vtkDoubleArray>(Linear);
  flat->SetSpacing(0.5, 0.0, 2.0);
  expectRefused(flat, "F", "spacing along j");

  vtkNew<vtkImageData> empty;
  vtkNew<vtkDoubleArray> none;
  none->SetName("E");
  empty->GetPointData()->AddArray(none);
  expectRefused(empty, "E", "extent is empty");

  vtkNew<vtkImageData> plane;
  plane->SetDimensions(4, 4, 1);
  vtkNew<vtkDoubleArray> planar;
  planar->SetName("P");
  planar->SetNumberOfValues(16);
  planar->Fill(1.0);
  plane->GetPointData()->AddArray(planar);
  expectRefused(plane, "P", "2-dimensional");

  EXPECT_FALSE(probe.Style->SetParameterField(42, good, "F"));
  EXPECT_TRUE(errors.LastContains({ "parameter = 42" })) << errors.Last();
  // nullptr removes.
  EXPECT_TRUE(probe.Style->SetViscosityField(nullptr, nullptr));
  EXPECT_EQ(probe.Style->GetViscosityField(), nullptr);
}

// Values changed behind the field's back are noticed at the next step; once
// invalid, the field is removed with an error and the camera never sees NaN.
TEST(Fields, ChangedValuesAreNoticed)
{
  Probe probe;
  auto image = LinearImage<vtkDoubleArray>(Linear);
  ASSERT_TRUE(probe.Style->SetViscosityField(image, "F"));
  double x[3];
  image->TransformIndexToPhysicalPoint(4, 1, 2, x);
  EXPECT_NEAR(probe.ValueAt(x), Linear(x), 1e-12);
  vtkDataArray* values = image->GetPointData()->GetArray("F");
  for (vtkIdType n = 0; n < values->GetNumberOfTuples(); ++n)
  {
    values->SetComponent(n, 0, 7.0);
  }
  values->Modified();
  EXPECT_NEAR(probe.ValueAt(x), 7.0, 1e-12);
  ErrorCapture errors(probe.Style->GetParameters());
  values->SetComponent(0, 0, std::numeric_limits<double>::infinity());
  values->Modified();
  EXPECT_EQ(probe.ValueAt(x), 1.0);
  EXPECT_TRUE(errors.LastContains({ "ViscousFriction field", "removed" })) << errors.Last();
  EXPECT_EQ(probe.Style->GetViscosityField(), nullptr);
  double position[3];
  probe.Renderer->GetActiveCamera()->GetPosition(position);
  EXPECT_TRUE(std::isfinite(position[0] + position[1] + position[2]));
}

// Fields are saved as .vti beside the parameter file, and loaded back.
TEST(Fields, SavedAndLoadedWithTheParameters)
{
  vtkNew<vtkPhysicalCameraParameters> p;
  auto image = LinearImage<vtkFloatArray>(Linear);
  ASSERT_TRUE(p->SetViscosityField(image, "F"));
  p->SetParameterFieldMode(
    vtkPhysicalCameraParameters::VISCOUS_FRICTION, vtkPhysicalCameraParameters::FIELD_ABSOLUTE);
  p->SetParameterFieldOutsidePolicy(vtkPhysicalCameraParameters::VISCOUS_FRICTION,
    vtkPhysicalCameraParameters::FIELD_OUTSIDE_DEFAULT, 3.0);
  const std::string path = std::string(PHYSCAM_TEST_OUTPUT_DIR) + "/with-field.json";
  ASSERT_TRUE(p->Save(path.c_str()));
  vtkNew<vtkPhysicalCameraParameters> q;
  ErrorCapture errors(q);
  ASSERT_TRUE(q->Load(path.c_str())) << errors.Last();
  vtkImageData* loaded = q->GetParameterField(vtkPhysicalCameraParameters::VISCOUS_FRICTION);
  ASSERT_NE(loaded, nullptr);
  EXPECT_STREQ(q->GetParameterFieldArrayName(vtkPhysicalCameraParameters::VISCOUS_FRICTION), "F");
  EXPECT_EQ(q->GetParameterFieldMode(vtkPhysicalCameraParameters::VISCOUS_FRICTION),
    vtkPhysicalCameraParameters::FIELD_ABSOLUTE);
  EXPECT_EQ(q->GetParameterFieldOutsideValue(vtkPhysicalCameraParameters::VISCOUS_FRICTION), 3.0);
  EXPECT_EQ(loaded->GetPointData()->GetArray("F")->GetComponent(17, 0),
    image->GetPointData()->GetArray("F")->GetComponent(17, 0));
  double direction[9];
  for (int i = 0; i < 9; ++i)
  {
    direction[i] = loaded->GetDirectionMatrix()->GetData()[i];
  }
  EXPECT_NEAR(direction[1], -0.5, 1e-12);

  // A missing field file: the load fails, naming it, and changes nothing.
  std::remove((std::string(PHYSCAM_TEST_OUTPUT_DIR) + "/with-field.ViscousFriction.vti").c_str());
  vtkNew<vtkPhysicalCameraParameters> r;
  ErrorCapture rErrors(r);
  EXPECT_FALSE(r->Load(path.c_str()));
  EXPECT_TRUE(rErrors.LastContains({ "fields[0].file", "with-field.ViscousFriction.vti" }))
    << rErrors.Last();
  EXPECT_EQ(r->GetParameterField(vtkPhysicalCameraParameters::VISCOUS_FRICTION), nullptr);
}

//------------------------------------------------------------------------------
// The proximity field against exact distances. Sphere of radius R at the
// origin: d(p) = | |p| - R | (up to the tessellation, < 3e-4·R at 256
// subdivisions). Box of half sizes h: outside, |max(|p| - h, 0)|; inside,
// min(h - |p|). The bound: half a cell diagonal (one cell diagonal is the
// requirement).
namespace
{
void CheckAgainst(vtkImageData* field, double (*exact)(const double*), double tessellation)
{
  double spacing[3];
  field->GetSpacing(spacing);
  const double halfDiagonal =
    0.5 * std::sqrt(spacing[0] * spacing[0] + spacing[1] * spacing[1] + spacing[2] * spacing[2]);
  vtkDataArray* distance = field->GetPointData()->GetArray("Distance");
  ASSERT_NE(distance, nullptr);
  double worst = 0.0;
  for (vtkIdType n = 0; n < field->GetNumberOfPoints(); ++n)
  {
    double x[3];
    field->GetPoint(n, x);
    worst = std::max(worst, std::fabs(distance->GetComponent(n, 0) - exact(x)));
  }
  EXPECT_LE(worst, halfDiagonal + tessellation) << "half diagonal " << halfDiagonal;
  EXPECT_LE(worst, 2.0 * halfDiagonal);
}
} // namespace

TEST(ProximityField, SphereDistances)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(2.0);
  sphere->SetThetaResolution(256);
  sphere->SetPhiResolution(256);
  vtkNew<vtkProximityField> field;
  field->SetInputConnection(sphere->GetOutputPort());
  field->SetDimensions(40, 40, 40);
  field->SetPadding(0.3);
  int progressEvents = 0;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&progressEvents);
  progress->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  field->AddObserver(vtkCommand::ProgressEvent, progress);
  field->Update();
  vtkImageData* out = field->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 40 * 40 * 40);
  EXPECT_GT(progressEvents, 2);
  CheckAgainst(
    out,
    [](const double* x)
    { return std::fabs(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 2.0); },
    2.0 * (1.0 - std::cos(M_PI / 128.0)));
  // The falloff: NearValue on the surface, 1 + 9·e^{-d/f} elsewhere.
  vtkDataArray* values = out->GetPointData()->GetScalars();
  ASSERT_NE(values, nullptr);
  EXPECT_STREQ(values->GetName(), "Viscosity");
  double range[2];
  values->GetRange(range);
  EXPECT_GT(range[1], 8.0);
  EXPECT_GE(range[0], 1.0);
}

TEST(ProximityField, BoxDistancesFromARenderer)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(4.0);
  cube->SetYLength(2.0);
  cube->SetZLength(1.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetPosition(1.0, 0.0, 0.0); // the renderer's actors with their transforms
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkProximityField> field;
  field->SetRenderer(renderer);
  field->SetVoxelSize(0.1);
  field->SetPadding(0.2);
  vtkNew<vtkPiecewiseFunction> tf;
  tf->AddPoint(0.0, 20.0);
  tf->AddPoint(1.0, 1.0);
  field->SetTransferFunction(tf);
  field->Update();
  vtkImageData* out = field->GetOutput();
  double spacing[3];
  out->GetSpacing(spacing);
  EXPECT_NEAR(spacing[0], 0.1, 1e-12);
  EXPECT_EQ(field->GetNumberOfTriangles(), 12);
  CheckAgainst(
    out,
    [](const double* x)
    {
      const double h[3] = { 2.0, 1.0, 0.5 };
      const double p[3] = { std::fabs(x[0] - 1.0), std::fabs(x[1]), std::fabs(x[2]) };
      double outside = 0.0;
      double inside = 1e300;
      for (int i = 0; i < 3; ++i)
      {
        const double d = p[i] - h[i];
        outside += d > 0.0 ? d * d : 0.0;
        inside = std::min(inside, h[i] - p[i]);
      }
      return outside > 0.0 ? std::sqrt(outside) : inside;
    },
    0.0);
  // The transfer function: 20 - 19·d up to a distance of 1, then 1. The grid
  // point nearest the surface is at the smallest distance.
  double distances[2];
  out->GetPointData()->GetArray("Distance")->GetRange(distances);
  double range[2];
  out->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_NEAR(range[1], 20.0 - 19.0 * distances[0], 1e-4);
  EXPECT_NEAR(range[0], 1.0, 1e-6);
}

TEST(ProximityField, AbortAndBadScenes)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(200);
  sphere->SetPhiResolution(200);
  vtkNew<vtkProximityField> field;
  field->SetInputConnection(sphere->GetOutputPort());
  field->SetDimensions(64, 64, 64);
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(field.GetPointer());
  abort->SetCallback([](vtkObject*, unsigned long, void* f, void*)
    { static_cast<vtkProximityField*>(f)->SetAbortExecute(1); });
  field->AddObserver(vtkCommand::ProgressEvent, abort);
  field->Update();
  EXPECT_EQ(field->GetOutput()->GetPointData()->GetScalars(), nullptr);

  vtkNew<vtkProximityField> nothing;
  ErrorCapture errors(nothing);
  nothing->Update();
  EXPECT_TRUE(errors.LastContains({ "no scene" })) << errors.Last();
}
