// SPDX-License-Identifier: BSD-3-Clause
// vtkVolumeProximityField: the signed distance to what is visible in a
// volume, from its iso-value or its opacity function, on an analytic sphere
// in an image with spacing, origin and a rotated direction matrix; the
// viscosity from it; what it refuses.
#include "BruteForceDistance.h"
#include "ErrorCapture.h"
#include "PhysCamCellBins.h"
#include "PhysCamDistanceField.h"
#include "PhysCamMemory.h"
#include "PhysCamModel.h"
#include "vtkPhysCamImageField.h"
#include "vtkVolumeProximityField.h"

#include "vtkBitArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkLongLongArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
// An opacity function of one value over the ball's values (transparent at
// 0, opaque at 1).
vtkSmartPointer<vtkPiecewiseFunction> ConstantOpacity(double opacity)
{
  auto function = vtkSmartPointer<vtkPiecewiseFunction>::New();
  function->AddPoint(-100.0, opacity);
  function->AddPoint(100.0, opacity);
  return function;
}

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
// as much again. So within the exact band (3 cells, 3.9 here) the distance
// is within 0.04 of the exact one, below 0.1 of the smallest spacing (0.09):
// sub-voxel. Beyond it the far tier adds less than r, the half cell diagonal
// (0.96), and never takes away: |d| is at least the facets' distance there.
void CheckBall(const Ball& ball, vtkImageData* out)
{
  vtkDataArray* d = out->GetPointData()->GetArray("Distance");
  ASSERT_NE(d, nullptr);
  double spacing[3];
  out->GetSpacing(spacing);
  const double band = 3.0 * std::max(spacing[0], std::max(spacing[1], spacing[2]));
  const double r = 0.5 * std::sqrt(spacing[0] * spacing[0] + spacing[1] * spacing[1] + spacing[2] * spacing[2]);
  double worst = 0.0;
  double worstBeyond = 0.0;
  int inside = 0;
  int beyond = 0;
  for (vtkIdType n = 0; n < out->GetNumberOfPoints(); ++n)
  {
    double x[3];
    out->GetPoint(n, x);
    const double exact = ball.DistanceToCentre(x) - ball.Radius;
    const double got = d->GetTuple1(n);
    if (std::fabs(exact) < band - 0.04)
    {
      worst = std::max(worst, std::fabs(got - exact));
    }
    else if (std::fabs(exact) > band + 0.04)
    {
      ++beyond;
      EXPECT_GT(got * exact, 0.0) << "the sign beyond the band, point " << n;
      worstBeyond = std::max(worstBeyond, std::fabs(got) - std::fabs(exact));
      EXPECT_GT(std::fabs(got), std::fabs(exact) - 0.04) << "point " << n;
    }
    inside += got < 0.0 ? 1 : 0;
  }
  EXPECT_LT(worst, 0.09) << "worst " << worst;
  EXPECT_LT(worstBeyond, r + 0.04) << "worst beyond the band " << worstBeyond;
  EXPECT_GT(beyond, 1000);
  EXPECT_GT(inside, 1000);
}

// An image of the values f(x) (visible where f >= 0) on n points a side with
// spacing h, centred on the world origin, its index axes turned 25° about x.
vtkSmartPointer<vtkImageData> ImageOf(const int n[3], double h, double (*f)(const double x[3]))
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n[0], n[1], n[2]);
  image->SetSpacing(h, h, h);
  const double a = 25.0 * M_PI / 180.0;
  const double d[9] = { 1.0, 0.0, 0.0, 0.0, std::cos(a), -std::sin(a), 0.0, std::sin(a),
    std::cos(a) };
  image->SetDirectionMatrix(d);
  // The origin that puts the middle index at the world origin.
  const double middle[3] = { 0.5 * h * (n[0] - 1), 0.5 * h * (n[1] - 1), 0.5 * h * (n[2] - 1) };
  double turned[3];
  image->GetDirectionMatrix()->MultiplyPoint(middle, turned);
  image->SetOrigin(-turned[0], -turned[1], -turned[2]);
  vtkNew<vtkDoubleArray> values;
  values->SetName("density");
  values->SetNumberOfValues(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    values->SetValue(p, f(x));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// A hollow sphere: a shell of high values from radius 6 to 8 about the origin.
constexpr double ShellInner = 6.0;
double HollowSphere(const double x[3])
{
  const double rho = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  return std::min(rho - ShellInner, 8.0 - rho);
}

// A torus's tube (radius 2.5 about the circle of radius 5 in the z = 0 plane)
// is empty; everything around it is visible.
constexpr double TorusRadius = 5.0;
constexpr double TubeRadius = 2.5;
double TubeDistance(const double x[3])
{
  const double ring = std::sqrt(x[0] * x[0] + x[1] * x[1]) - TorusRadius;
  return std::sqrt(ring * ring + x[2] * x[2]);
}
double AroundATorus(const double x[3])
{
  return TubeDistance(x) - TubeRadius;
}

// The collision field of a volume: its signed Distance, exact within the
// body's radius and a cell of the boundary (as the style asks of it).
physcam::ScalarField WallsOf(vtkImageData* image, double radius, double iso = 0.0)
{
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(image);
  field->SetIsoValue(iso);
  field->SetExactBand(radius + std::sqrt(3.0) * image->GetSpacing()[0]);
  field->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(field->GetOutput());
  physcam::ScalarField walls;
  walls.AllowNegative = true;
  EXPECT_EQ(physcam::FieldFromImage(out, "Distance", walls), "");
  return walls;
}

// A body of radius r under velocity control (m = 1, k = 1: the terminal
// speed is the force), held by walls.
physcam::ModelParameters PushedBody(double timeStep, double r)
{
  physcam::ModelParameters p;
  p.TimeStep = timeStep;
  p.Mass = 1.0;
  p.ViscousFriction = { 1.0, 1.0, 1.0 };
  p.CollisionRadius = r;
  return p;
}

// Pushes in 1000 random directions from random starts inside a cavity: the
// start at speed s (up to 100 m/s) along the direction, and held there by a
// force that keeps s as the terminal speed (F = k·s against the friction
// k = 1), for 0.6 s at one of four step sizes. clearance(x) is the exact
// distance from x to the cavity's wall (positive inside); the body of radius
// r never leaves clearance >= r - tolerance, and its field value stays at
// least r (to float rounding).
void PushAboutInside(const physcam::ScalarField& walls, double r, double tolerance,
  double (*clearance)(const physcam::Vec3&), const physcam::Vec3& centre, double spread)
{
  const double steps[] = { 1.0 / 30.0, 1.0 / 240.0, 1.0 / 1000.0, 0.1 };
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> speedOf(0.1, 100.0);
  double worst = std::numeric_limits<double>::infinity();
  int contacts = 0;
  for (int trial = 0; trial < 1000; ++trial)
  {
    const physcam::ModelParameters p = PushedBody(steps[trial % 4], r);
    physcam::Model m;
    ASSERT_EQ(m.SetParameters(p), "");
    ASSERT_EQ(m.SetCollisionField(&walls), "");
    physcam::Vec3 start;
    do
    {
      start = centre + spread * physcam::Vec3{ unit(random), unit(random), unit(random) };
    } while (clearance(start) < r + 0.2 || walls.Sample(start) < r + 0.1);
    physcam::Vec3 dir;
    do
    {
      dir = { unit(random), unit(random), unit(random) };
    } while (physcam::Norm(dir) < 0.1 || physcam::Norm(dir) > 1.0);
    dir = physcam::Normalized(dir);
    const double speed = speedOf(random);
    m.SetPose(start, physcam::Quat{});
    ASSERT_TRUE(m.SetLinearVelocity(speed * dir));
    ASSERT_TRUE(m.SetDrivingForce(speed * dir));
    bool touched = false;
    const int count = static_cast<int>(std::ceil(0.6 / p.TimeStep));
    for (int step = 0; step < count; ++step)
    {
      m.Step();
      const physcam::Vec3& x = m.GetPosition();
      ASSERT_GE(walls.Sample(x), r - 1e-5) << "trial " << trial << " step " << step;
      ASSERT_GE(clearance(x), r - tolerance) << "trial " << trial << " step " << step;
      worst = std::min(worst, clearance(x) - r);
      touched = touched || m.GetInContact();
    }
    contacts += touched ? 1 : 0;
  }
  // Most pushes reach a wall within 0.6 s (the slowest, 0.1 m/s, do not).
  EXPECT_GT(contacts, 900);
  std::cout << "closest to the wall beyond the radius: " << worst << "\n";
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

// The default falloff (5% of the volume's diagonal) comes from the grid's
// own size: the ball's image turned by its direction matrix and not turned
// gives the same viscosity at the same index, though their boxes in the world
// differ (the turned one's is wider).
TEST(VolumeField, ATurnedVolumeHasTheTurnedViscosity)
{
  Ball turned;
  vtkNew<vtkImageData> straight;
  straight->DeepCopy(turned.Image);
  const double identity[9] = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  straight->SetDirectionMatrix(identity);
  double turnedBounds[6];
  double straightBounds[6];
  turned.Image->GetBounds(turnedBounds);
  straight->GetBounds(straightBounds);
  ASSERT_GT(turnedBounds[1] - turnedBounds[0], straightBounds[1] - straightBounds[0] + 1.0);
  vtkNew<vtkVolumeProximityField> a;
  a->SetInputData(turned.Image);
  a->SetIsoValue(0.0);
  a->Update();
  vtkNew<vtkVolumeProximityField> b;
  b->SetInputData(straight);
  b->SetIsoValue(0.0);
  b->Update();
  vtkDataArray* va = a->GetOutput()->GetPointData()->GetArray("Viscosity");
  vtkDataArray* vb = b->GetOutput()->GetPointData()->GetArray("Viscosity");
  vtkDataArray* da = a->GetOutput()->GetPointData()->GetArray("Distance");
  vtkDataArray* db = b->GetOutput()->GetPointData()->GetArray("Distance");
  ASSERT_TRUE(va && vb && da && db);
  double worst = 0.0;
  int differs = 0;
  for (vtkIdType n = 0; n < va->GetNumberOfTuples(); ++n)
  {
    // The same data in its own frame: the same distances, so the same
    // viscosities where the falloff is the same.
    ASSERT_EQ(da->GetTuple1(n), db->GetTuple1(n)) << "point " << n;
    worst = std::max(worst, std::fabs(va->GetTuple1(n) - vb->GetTuple1(n)));
    differs += va->GetTuple1(n) != 1.0 ? 1 : 0;
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(differs, 1000);
}

// Opaque (0.8) above density 1, clear below -1, a ramp between: half its
// largest opacity, 0.4, at density 0.
namespace
{
vtkSmartPointer<vtkPiecewiseFunction> OpaqueAboveZero()
{
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(-100.0, 0.0);
  opacity->AddPoint(-1.0, 0.0);
  opacity->AddPoint(1.0, 0.8);
  opacity->AddPoint(100.0, 0.8);
  return opacity;
}
} // namespace

// The same ball through an opacity function: opaque above density 0.
TEST(VolumeField, OpacityFunctionOnARotatedBall)
{
  Ball ball;
  vtkSmartPointer<vtkPiecewiseFunction> opacity = OpaqueAboveZero();
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(ball.Image);
  field->SetOpacityFunction(opacity);
  EXPECT_FALSE(field->GetUseIsoValue());
  field->Update();
  // Half the largest opacity, 0.4, is where the ramp from -1 to 1 is at 0:
  // density 0, the same boundary (the opacity is linear there too).
  CheckBall(ball, field->GetOutput());
}

// VisibleBy fixes which of the two decides, whatever order the values are set
// in (an application's properties come in any order): the iso-value 50 would
// make all of the ball (densities 12 minus the distance to its centre)
// invisible and be refused, so the ball's own boundary proves that the
// opacity function decided.
TEST(VolumeField, VisibleByDecidesWhateverTheOrder)
{
  Ball ball;
  vtkSmartPointer<vtkPiecewiseFunction> opacity = OpaqueAboveZero();
  for (bool isoLast : { false, true })
  {
    vtkNew<vtkVolumeProximityField> field;
    field->SetInputData(ball.Image);
    field->SetVisibleBy(vtkVolumeProximityField::VISIBLE_BY_OPACITY_FUNCTION);
    if (isoLast)
    {
      field->SetOpacityFunction(opacity);
      field->SetIsoValue(50.0);
    }
    else
    {
      field->SetIsoValue(50.0);
      field->SetOpacityFunction(opacity);
    }
    EXPECT_FALSE(field->GetUseIsoValue()) << "iso-value set last: " << isoLast;
    field->Update();
    CheckBall(ball, field->GetOutput());
  }
  // And the other way: the iso-value decides although a function came last.
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(ball.Image);
  field->SetVisibleBy(vtkVolumeProximityField::VISIBLE_BY_ISO_VALUE);
  field->SetIsoValue(0.0);
  field->SetOpacityFunction(ConstantOpacity(0.0)); // transparent: refused if it decided
  EXPECT_TRUE(field->GetUseIsoValue());
  field->Update();
  CheckBall(ball, field->GetOutput());
}

// A volume whose field the process cannot hold (here an address space of
// 32 MiB beyond what it maps, for a 128³ volume whose field needs 20 bytes a
// point by its iso-value, 40 MiB): refused before anything is taken, with the size and what
// is available, as the proximity field refuses its grid. It was a bad_alloc
// somewhere inside ("out of memory"), and where memory is overcommitted an
// allocation that cannot be backed ends the process instead.
TEST(VolumeField, AVolumeBeyondTheMemoryIsRefusedWithItsSize)
{
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer's shadow memory does not fit under an address-space limit";
#endif
  vtkNew<vtkImageData> image;
  image->SetDimensions(128, 128, 128);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* values = static_cast<float*>(image->GetScalarPointer());
  for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
  {
    double x[3];
    image->GetPoint(n, x);
    values[n] = static_cast<float>(
      40.0 - std::sqrt((x[0] - 64) * (x[0] - 64) + (x[1] - 64) * (x[1] - 64) + (x[2] - 64) * (x[2] - 64)));
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    const std::uint64_t mapped = physcam::MappedAddressSpaceBytes();
    rlimit limit{ static_cast<rlim_t>(mapped + (32u << 20)), RLIM_INFINITY };
    setrlimit(RLIMIT_AS, &limit);
    vtkNew<vtkVolumeProximityField> field;
    field->SetInputData(image);
    field->SetIsoValue(0.0);
    ErrorCapture errors(field);
    field->Update();
    const bool told = errors.LastContains({ "the field of a volume of 128 x 128 x 128 points needs 40 MiB",
      "available" });
    if (!told)
    {
      std::cerr << errors.Last() << "\n";
    }
    _exit(told && !field->GetOutput()->GetPointData()->GetArray("Distance") ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "not refused with the volume's size (its message is above)";
}

// A NaN iso-value is refused only while it decides what is visible: with
// the opacity function set after it, the field is computed.
TEST(VolumeField, ANaNIsoValueThatDoesNotDecideIsNoRefusal)
{
  Ball ball;
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(ball.Image);
  field->SetIsoValue(std::nan(""));
  vtkNew<vtkPiecewiseFunction> ramp;
  ramp->AddPoint(-1.0, 0.0);
  ramp->AddPoint(1.0, 1.0);
  field->SetOpacityFunction(ramp);
  ASSERT_FALSE(field->GetUseIsoValue());
  ErrorCapture errors(field);
  field->Update();
  EXPECT_EQ(errors.Count(), 0u) << errors.Last();
  EXPECT_NE(field->GetOutput()->GetPointData()->GetArray("Distance"), nullptr);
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
      [](vtkImageData*, vtkVolumeProximityField* f) { f->SetOpacityFunction(ConstantOpacity(0.0)); },
      { "transparent", "nothing is visible" } },
    { "opacity decides, but none",
      [](vtkImageData*, vtkVolumeProximityField* f) {
        f->SetVisibleBy(vtkVolumeProximityField::VISIBLE_BY_OPACITY_FUNCTION);
      },
      { "VisibleBy is the opacity function", "no opacity function is set" } },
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
    // The distances are floats: voxels of 1e-300 gave a field of zeros, of
    // 1e300 an empty one without a word, a negative or zero size +-3.4e38.
    { "negative spacing",
      [](vtkImageData* image, vtkVolumeProximityField*) { image->SetSpacing(-0.9, 1.1, 1.3); },
      { "spacing is (-0.9", "from 1e-30 to 1e25", "not a negative spacing" } },
    { "zero spacing",
      [](vtkImageData* image, vtkVolumeProximityField*) { image->SetSpacing(0.9, 0.0, 1.3); },
      { "spacing is (0.9", "from 1e-30 to 1e25" } },
    { "tiny spacing",
      [](vtkImageData* image, vtkVolumeProximityField*) { image->SetSpacing(1e-300, 1e-300, 1e-300); },
      { "spacing is (1e-300", "floats" } },
    { "huge spacing",
      [](vtkImageData* image, vtkVolumeProximityField*) { image->SetSpacing(0.9, 1.1, 1e300); },
      { "spacing is (0.9", "floats" } },
    { "nan spacing",
      [](vtkImageData* image, vtkVolumeProximityField*) { image->SetSpacing(0.9, std::nan(""), 1.3); },
      { "spacing is (0.9, nan", "from 1e-30" } },
    // VTK's clamping setters pass a NaN through; the iso-value's range check
    // said "everything would be visible".
    { "nan iso-value",
      [](vtkImageData*, vtkVolumeProximityField* f) { f->SetIsoValue(std::nan("")); },
      { "IsoValue is nan", "must be a number" } },
    { "nan falloff",
      [](vtkImageData*, vtkVolumeProximityField* f) { f->SetFalloffDistance(std::nan("")); },
      { "FalloffDistance is nan" } },
    { "nan near value",
      [](vtkImageData*, vtkVolumeProximityField* f) { f->SetNearValue(std::nan("")); },
      { "NearValue is nan" } },
    { "nan band",
      [](vtkImageData*, vtkVolumeProximityField* f) { f->SetExactBand(std::nan("")); },
      { "ExactBand is nan" } },
    { "nan opacity threshold",
      [](vtkImageData*, vtkVolumeProximityField* f) {
        f->SetOpacityFunction(ConstantOpacity(1.0));
        f->SetOpacityThreshold(std::nan(""));
      },
      { "OpacityThreshold is nan" } },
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

// The same ball with its values scaled by 1e-315 (doubles below the
// smallest normal one, whose differences to the iso-value a float flushes
// to 0: every level was 0, and everything visible) and by 1e300 (beyond the
// largest float: levels of infinity). The level is scaled back by a power of
// two, exactly, so the boundary and the field are those of the ball.
TEST(VolumeField, ValuesBeyondFloatsKeepTheirBoundary)
{
  for (double factor : { 1e-315, 1e300 })
  {
    Ball ball;
    vtkDataArray* values = ball.Image->GetPointData()->GetScalars();
    for (vtkIdType n = 0; n < values->GetNumberOfTuples(); ++n)
    {
      values->SetTuple1(n, factor * values->GetTuple1(n));
    }
    vtkNew<vtkVolumeProximityField> field;
    field->SetInputData(ball.Image);
    field->SetIsoValue(0.0);
    ErrorCapture errors(field);
    field->Update();
    ASSERT_EQ(errors.Count(), 0u) << factor << ": " << errors.Last();
    SCOPED_TRACE(factor);
    CheckBall(ball, field->GetOutput());
  }
}

// The volume's values are read as their own type, whatever it is, or through
// GetComponent when VTK's dispatch does not know the array (a bit array):
// the ball's values in tenths (-125 to 120: the boundary is at 0.5 tenth)
// held in each type (offset for the unsigned ones, their iso-value with them)
// give the field of the same values in doubles, to the bit; a value that is not finite in a float array is
// refused with its place.
template <typename Array>
vtkSmartPointer<vtkDataArray> RoundedBall(const Ball& ball, double offset)
{
  vtkDataArray* given = ball.Image->GetPointData()->GetScalars();
  auto values = vtkSmartPointer<Array>::New();
  values->SetName("density");
  values->SetNumberOfValues(given->GetNumberOfTuples());
  for (vtkIdType n = 0; n < given->GetNumberOfTuples(); ++n)
  {
    const double tenths = std::round(10.0 * given->GetTuple1(n));
    values->SetTuple1(n, std::min(120.0, std::max(-125.0, tenths)) + offset);
  }
  return values;
}

vtkSmartPointer<vtkFloatArray> FieldOf(const Ball& ball, vtkDataArray* values, double iso)
{
  vtkNew<vtkImageData> image;
  image->CopyStructure(ball.Image);
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(image);
  field->SetIsoValue(iso);
  ErrorCapture errors(field);
  field->Update();
  EXPECT_EQ(errors.Count(), 0u) << values->GetClassName() << ": " << errors.Last();
  auto distances = vtkSmartPointer<vtkFloatArray>::New();
  vtkDataArray* d = field->GetOutput()->GetPointData()->GetArray("Distance");
  if (d)
  {
    distances->DeepCopy(d);
  }
  return distances;
}

TEST(VolumeField, EveryScalarTypeGivesTheFieldOfItsValues)
{
  Ball ball;
  const auto expected = FieldOf(ball, RoundedBall<vtkDoubleArray>(ball, 0.0), 0.5);
  ASSERT_EQ(expected->GetNumberOfTuples(), ball.Image->GetNumberOfPoints());
  const std::vector<std::pair<vtkSmartPointer<vtkDataArray>, double>> typed = {
    { RoundedBall<vtkFloatArray>(ball, 0.0), 0.5 },
    { RoundedBall<vtkShortArray>(ball, 0.0), 0.5 },
    { RoundedBall<vtkIntArray>(ball, 0.0), 0.5 },
    { RoundedBall<vtkLongLongArray>(ball, 0.0), 0.5 },
    { RoundedBall<vtkUnsignedShortArray>(ball, 1000.0), 1000.5 },
    { RoundedBall<vtkUnsignedCharArray>(ball, 130.0), 130.5 },
  };
  for (const auto& values : typed)
  {
    SCOPED_TRACE(values.first->GetClassName());
    const auto distances = FieldOf(ball, values.first, values.second);
    ASSERT_EQ(distances->GetNumberOfTuples(), expected->GetNumberOfTuples());
    vtkIdType differing = 0;
    for (vtkIdType n = 0; n < expected->GetNumberOfTuples(); ++n)
    {
      differing += distances->GetValue(n) == expected->GetValue(n) ? 0 : 1;
    }
    EXPECT_EQ(differing, 0);
  }
  // A bit array: visible where the ball's value is positive.
  vtkNew<vtkBitArray> bits;
  vtkNew<vtkDoubleArray> same;
  vtkDataArray* given = ball.Image->GetPointData()->GetScalars();
  bits->SetNumberOfValues(given->GetNumberOfTuples());
  same->SetNumberOfValues(given->GetNumberOfTuples());
  for (vtkIdType n = 0; n < given->GetNumberOfTuples(); ++n)
  {
    bits->SetValue(n, given->GetTuple1(n) > 0.0 ? 1 : 0);
    same->SetValue(n, given->GetTuple1(n) > 0.0 ? 1.0 : 0.0);
  }
  const auto fromBits = FieldOf(ball, bits, 0.5);
  const auto fromDoubles = FieldOf(ball, same, 0.5);
  ASSERT_EQ(fromBits->GetNumberOfTuples(), fromDoubles->GetNumberOfTuples());
  ASSERT_EQ(fromBits->GetNumberOfTuples(), ball.Image->GetNumberOfPoints());
  for (vtkIdType n = 0; n < fromBits->GetNumberOfTuples(); ++n)
  {
    ASSERT_EQ(fromBits->GetValue(n), fromDoubles->GetValue(n)) << n;
  }
  // The first value that is not finite, in a float array, is named.
  auto floats = RoundedBall<vtkFloatArray>(ball, 0.0);
  const int dims[3] = { 41, 37, 45 };
  const vtkIdType at = 5 + dims[0] * (7 + dims[1] * 9);
  floats->SetTuple1(at, std::numeric_limits<double>::infinity());
  floats->SetTuple1(at + 100, std::numeric_limits<double>::quiet_NaN());
  // And one in the last plane, which another core reads: the first is still
  // the one named.
  const vtkIdType last = 3 + dims[0] * (4 + dims[1] * (dims[2] - 1));
  floats->SetTuple1(last, std::numeric_limits<double>::quiet_NaN());
  const auto refusalOf = [&ball](vtkDataArray* values)
  {
    vtkNew<vtkImageData> image;
    image->CopyStructure(ball.Image);
    image->GetPointData()->SetScalars(values);
    vtkNew<vtkVolumeProximityField> field;
    field->SetInputData(image);
    field->SetIsoValue(0.5);
    ErrorCapture errors(field);
    field->Update();
    EXPECT_EQ(errors.Count(), 1u);
    return errors.Count() > 0 ? errors.Last() : std::string();
  };
  std::string refusal = refusalOf(floats);
  EXPECT_NE(refusal.find("the volume's value at point (5, 7, 9) is inf"), std::string::npos) << refusal;
  // The last plane's alone is named where it is.
  floats->SetTuple1(at, 0.0);
  floats->SetTuple1(at + 100, 0.0);
  refusal = refusalOf(floats);
  EXPECT_NE(refusal.find("the volume's value at point (3, 4, 44) is nan"), std::string::npos) << refusal;
}

// Inside a hollow sphere. The boundary is the iso-surface of the sampled
// values: its vertices on the cells' edges, where the linear interpolation
// of the convex rho - 6 crosses 0, are nearer the centre than the sphere
// (a chord of a convex function lies above it), and its facets between them
// are chords of the sphere: the whole boundary lies inside the sphere. The
// distance to it is the exact distance inside the band, and inside a convex
// polyhedron it is the least distance to its faces' planes, a concave
// function: the trilinear interpolation of a concave function (a convex
// combination of corner values whose weights give back the point) is below
// it (Jensen). So the sampled field never exceeds the distance to the
// boundary, which never exceeds the distance to the sphere: holding the
// field at r holds the body r inside the sphere, up to the float field's
// rounding (1e-5 of a 20-unit image).
TEST(VolumeField, AHollowSphereHoldsTheBodyInside)
{
  const int n[3] = { 41, 41, 41 };
  vtkSmartPointer<vtkImageData> image = ImageOf(n, 0.5, HollowSphere);
  const double r = 1.0;
  const physcam::ScalarField walls = WallsOf(image, r);
  PushAboutInside(walls, r, 1e-5,
    [](const physcam::Vec3& x) { return ShellInner - physcam::Norm(x); }, {}, 4.0);
}

// Inside a torus's tube. Its boundary is off the true tube by the sag of the
// cells' chords and facets, (edge)²/(8·radius of curvature) each, the
// smallest radius being the tube's, 2.5: 2 · 0.4² / 20 = 0.016. The sampled
// field sags below or above the distance by at most (3/8)·h²·|curvature of
// the level set| = (3/8)·0.16/(2.5 - 0.8) = 0.035 at the body's radius. So
// the body stays within 0.1 of a voxel (0.04), plus its rounding, of r from
// the tube's wall.
TEST(VolumeField, ATorusHoldsTheBodyInItsTube)
{
  const int n[3] = { 46, 46, 46 };
  vtkSmartPointer<vtkImageData> image = ImageOf(n, 0.4, AroundATorus);
  const double r = 0.8;
  const physcam::ScalarField walls = WallsOf(image, r);
  PushAboutInside(walls, r, 0.04 + 1e-5,
    [](const physcam::Vec3& x)
    {
      const double at[3] = { x.x, x.y, x.z };
      return TubeRadius - TubeDistance(at);
    },
    { TorusRadius, 0.0, 0.0 }, 1.5);
}

namespace
{
// The Colin27 T1 image (ch2.nii.gz), read; null when it is not there.
vtkSmartPointer<vtkNIFTIImageReader> ReadColin27()
{
  vtkNew<vtkNIFTIImageReader> reader;
  if (!reader->CanReadFile(PHYSCAM_COLIN27))
  {
    return nullptr;
  }
  reader->SetFileName(PHYSCAM_COLIN27);
  reader->Update();
  return reader.Get();
}
} // namespace

// Inside the left lateral ventricle of the Colin27 T1 image (ch2.nii.gz, 1 mm
// voxels, placed by its sform at (-90, -125, -71) mm). The ventricle is dark
// (cerebrospinal fluid, about 30) inside white matter (about 90): below the
// iso-value 45 it is one connected region of 8 903 voxels, 90 mm long and
// closed (at 45 it does not join the outside). From a point on its body
// (-16, -24, 25) mm, 4 mm from its walls, a body of radius 1.5 mm is pushed
// for 10 s in each of the 26 directions to a cube's faces, edges and
// corners, at up to 30 mm/s (velocity control, k = 1).
//
// The body keeps the field at r, and the field is the distance to the
// iso-surface, exact within the band: every point within r of the centre is
// on the dark side of the surface. The nearest voxel of the centre is within
// half a voxel diagonal (0.87 mm < r) of it, so it is dark: its value is
// below the iso-value (FlyingEdges puts every voxel at or above it on the
// visible side). The motion is continuous and never crosses the surface, so
// that voxel stays in the ventricle's connected region: the camera does not
// leave the region below the iso-value at all, let alone by r.
TEST(VolumeField, TheBodyStaysInAVentricleOfColin27)
{
  const vtkSmartPointer<vtkNIFTIImageReader> reader = ReadColin27();
  ASSERT_NE(reader, nullptr) << PHYSCAM_COLIN27 << " is not there: install Debian's mricron-data";
  vtkNew<vtkImageData> image;
  image->ShallowCopy(reader->GetOutput());
  ASSERT_NE(reader->GetSFormMatrix(), nullptr);
  image->SetOrigin(reader->GetSFormMatrix()->GetElement(0, 3),
    reader->GetSFormMatrix()->GetElement(1, 3), reader->GetSFormMatrix()->GetElement(2, 3));
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 181);
  ASSERT_EQ(dims[1], 217);
  ASSERT_EQ(dims[2], 181);
  const double iso = 45.0;
  const double r = 1.5;
  const physcam::ScalarField walls = WallsOf(image, r, iso);

  // The dark region's connected part that holds the start (6-connected
  // voxels below the iso-value).
  vtkDataArray* values = image->GetPointData()->GetScalars();
  const auto index = [&](int i, int j, int k)
  { return i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k); };
  const physcam::Vec3 start{ -16.0, -24.0, 25.0 };
  const double origin[3] = { -90.0, -125.0, -71.0 };
  std::vector<char> region(static_cast<size_t>(image->GetNumberOfPoints()), 0);
  std::vector<vtkIdType> queue{ index(static_cast<int>(start.x - origin[0]),
    static_cast<int>(start.y - origin[1]), static_cast<int>(start.z - origin[2])) };
  ASSERT_LT(values->GetTuple1(queue[0]), iso);
  region[static_cast<size_t>(queue[0])] = 1;
  for (size_t q = 0; q < queue.size(); ++q)
  {
    const vtkIdType n = queue[q];
    const int at[3] = { static_cast<int>(n % dims[0]), static_cast<int>((n / dims[0]) % dims[1]),
      static_cast<int>(n / (static_cast<vtkIdType>(dims[0]) * dims[1])) };
    for (int a = 0; a < 3; ++a)
    {
      for (int side : { -1, 1 })
      {
        int next[3] = { at[0], at[1], at[2] };
        next[a] += side;
        if (next[a] < 0 || next[a] >= dims[a])
        {
          continue;
        }
        const vtkIdType m = index(next[0], next[1], next[2]);
        if (!region[static_cast<size_t>(m)] && values->GetTuple1(m) < iso)
        {
          region[static_cast<size_t>(m)] = 1;
          queue.push_back(m);
        }
      }
    }
  }
  // A ventricle, not the outside: closed, of about the size measured.
  EXPECT_GT(queue.size(), 8000u);
  EXPECT_LT(queue.size(), 10000u);

  int contacts = 0;
  double travelled = 0.0;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (dx == 0 && dy == 0 && dz == 0)
        {
          continue;
        }
        physcam::Model m;
        ASSERT_EQ(m.SetParameters(PushedBody(1.0 / 240.0, r)), "");
        ASSERT_EQ(m.SetCollisionField(&walls), "");
        m.SetPose(start, physcam::Quat{});
        ASSERT_GE(walls.Sample(start), r);
        const physcam::Vec3 push = 30.0 * physcam::Normalized(physcam::Vec3{ double(dx), double(dy), double(dz) });
        ASSERT_TRUE(m.SetDrivingForce(push));
        bool touched = false;
        physcam::Vec3 last = start;
        for (int step = 0; step < 2400; ++step)
        {
          m.Step();
          const physcam::Vec3& x = m.GetPosition();
          travelled += physcam::Norm(x - last);
          last = x;
          ASSERT_GE(walls.Sample(x), r - 1e-5);
          const int i = static_cast<int>(std::lround(x.x - origin[0]));
          const int j = static_cast<int>(std::lround(x.y - origin[1]));
          const int k = static_cast<int>(std::lround(x.z - origin[2]));
          ASSERT_TRUE(i >= 0 && i < dims[0] && j >= 0 && j < dims[1] && k >= 0 && k < dims[2]);
          ASSERT_TRUE(region[static_cast<size_t>(index(i, j, k))])
            << "push (" << dx << ", " << dy << ", " << dz << ") left the ventricle at step " << step
            << ": (" << x.x << ", " << x.y << ", " << x.z << ")";
          touched = touched || m.GetInContact();
        }
        contacts += touched ? 1 : 0;
      }
    }
  }
  // Every push meets a wall (the ventricle is at most 4 mm from its walls
  // across, 90 mm long) and slides on along it.
  EXPECT_EQ(contacts, 26);
  EXPECT_GT(travelled, 26 * 5.0);
  std::cout << "travelled " << travelled << " mm in 26 pushes\n";
}

// What is visible reaches the image's faces: the boundary closes it half a
// spacing beyond them, where the voxels of the outer points end. An image of
// 20 points a side with spacing (0.8, 1, 1.2), visible where the index
// i >= 5.5 (values i - 5.5): the visible is the box from i = 5.5 to 19.5 and
// from -0.5 to 19.5 in j and k, in index units. Along the box's edges the
// iso-surface cuts the cells' corners (a chamfer of half a voxel), and
// elsewhere its faces are flat: a point whose nearest face is nearer by at
// least a voxel (1.2) than the next has the exact distance to the box
// (negative inside it), up to float rounding; at an image face's points,
// -0.5 spacing. Every other point's distance moves by at most how far the
// chamfers are from the box (a distance moves no more than the surface): an
// edge between half spacings a and b is cut a·b/sqrt(a² + b²) deep, at most
// 0.5·0.6/sqrt(0.25 + 0.36) = 0.384 here, and a corner less.
TEST(VolumeField, TheImagesFacesCloseWhatIsVisibleHalfAVoxelOut)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(20, 20, 20);
  const double h[3] = { 0.8, 1.0, 1.2 };
  image->SetSpacing(h);
  image->SetOrigin(3.0, -2.0, 1.0);
  vtkNew<vtkDoubleArray> values;
  values->SetNumberOfValues(image->GetNumberOfPoints());
  for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
  {
    values->SetValue(n, static_cast<double>(n % 20) - 5.5);
  }
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(image);
  field->SetIsoValue(0.0);
  field->Update();
  vtkDataArray* d = field->GetOutput()->GetPointData()->GetArray("Distance");
  ASSERT_NE(d, nullptr);
  const double lo[3] = { 5.5, -0.5, -0.5 };
  const double hi[3] = { 19.5, 19.5, 19.5 };
  double worst = 0.0;
  int flat = 0;
  for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
  {
    const int index[3] = { static_cast<int>(n % 20), static_cast<int>((n / 20) % 20),
      static_cast<int>(n / 400) };
    double outside = 0.0;
    std::vector<double> faces;
    for (int a = 0; a < 3; ++a)
    {
      const double below = (lo[a] - index[a]) * h[a];
      const double above = (index[a] - hi[a]) * h[a];
      const double out = std::max({ below, above, 0.0 });
      outside += out * out;
      faces.push_back(-below);
      faces.push_back(-above);
    }
    std::sort(faces.begin(), faces.end());
    const bool in = outside == 0.0;
    const double exact = in ? -faces[0] : std::sqrt(outside);
    const double error = std::fabs(d->GetTuple1(n) - exact);
    if (in ? faces[1] - faces[0] >= 1.2 : index[1] >= 2 && index[1] <= 17 && index[2] >= 2 && index[2] <= 17)
    {
      worst = std::max(worst, error);
      ++flat;
    }
    else
    {
      EXPECT_LT(error, 0.385) << "at " << index[0] << " " << index[1] << " " << index[2];
    }
    if (index[0] == 19 && index[1] > 1 && index[1] < 18 && index[2] > 1 && index[2] < 18)
    {
      EXPECT_NEAR(d->GetTuple1(n), -0.5 * h[0], 1e-5);
    }
  }
  EXPECT_LT(worst, 1e-5) << "worst " << worst;
  EXPECT_GT(flat, 4000);
}

// Far from the folded boundary of the Colin27 head (ch2.nii.gz at a quarter of
// its range, 1.9 M triangles, on the grid of its voxels): on the grid's face
// x = 180, 37 to 64 voxels from the head, where a walk over the mesh once
// needed 37 rounds to reach the nearest triangle, the far tier's value (the
// nearest band point's triangle, or a face neighbour's) is never below brute
// force and within 0.1 r above it (r the half voxel diagonal).
namespace
{
// The iso-surface of an image's scalars at level, as a mesh (what
// AppendSurface says of it, "" when it is read).
std::string ContourOf(vtkImageData* image, double level, physcam::TriangleMesh& mesh)
{
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, level);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  return physcam::AppendSurface(contour->GetOutput(), nullptr, mesh);
}
} // namespace

// A contoured boundary that is curved and slanted everywhere: a bumpy ball's
// iso-surface on a grid offset from it. Its triangles bin in their cells, so
// its band comes from the triangles' regions: every point within the band
// gets the exact distance (the brute force's), and the field is the tree's
// to the bit.
TEST(VolumeField, ACurvedBoundaryInTheCellBinsIsExactInTheBand)
{
  const int n = 40;
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  image->SetOrigin(0.31, -0.17, 0.23);
  vtkNew<vtkDoubleArray> values;
  values->SetNumberOfValues(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    const double c[3] = { x[0] - 19.6, x[1] - 20.2, x[2] - 19.9 };
    const double rho = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const double bumps = 2.5 * std::sin(0.45 * c[0]) * std::sin(0.38 * c[1] + 0.4) * std::cos(0.41 * c[2]);
    values->SetValue(p, 13.0 + bumps - rho);
  }
  image->GetPointData()->SetScalars(values);
  physcam::TriangleMesh mesh;
  ASSERT_EQ(ContourOf(image, 0.0, mesh), "");
  ASSERT_GT(mesh.Triangles.size(), 5000u);
  physcam::Grid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.Dimensions[a] = n;
    grid.Origin[a] = image->GetOrigin()[a];
  }
  const double band = physcam::DistanceFieldBand(grid, 0.0);
  ASSERT_TRUE(physcam::fields::TrianglesBinInCells(mesh, grid, 0.5, 2));
  std::vector<float> bins, tree;
  physcam::DistanceFieldOptions options;
  options.Threads = 2;
  ASSERT_TRUE(physcam::ComputeDistanceField(mesh, grid, bins, nullptr, options));
  options.BinTriangles = false;
  ASSERT_TRUE(physcam::ComputeDistanceField(mesh, grid, tree, nullptr, options));
  ASSERT_EQ(bins.size(), tree.size());
  const BruteForceNearBound exactDistance(mesh);
  EXPECT_EQ(DifferingValues(bins, tree), 0u);
  std::size_t inBand = 0;
  for (std::size_t p = 0; p < bins.size(); ++p)
  {
    const physcam::Vec3 x = grid.Point(static_cast<std::int64_t>(p));
    const double exact = exactDistance.Distance(x, std::fabs(bins[p]) + 1.0);
    if (exact <= band)
    {
      ++inBand;
      ASSERT_NEAR(bins[p], exact, 1e-7 * std::max(1.0, exact)) << "point " << p;
    }
  }
  EXPECT_GT(inBand, 10000u);
}

TEST(VolumeField, FarFromColin27TheFarTierIsCloseToBruteForce)
{
  const vtkSmartPointer<vtkNIFTIImageReader> reader = ReadColin27();
  ASSERT_NE(reader, nullptr) << PHYSCAM_COLIN27 << " is not there: install Debian's mricron-data";
  vtkNew<vtkImageData> image;
  image->ShallowCopy(reader->GetOutput());
  image->SetOrigin(0.0, 0.0, 0.0);
  image->SetSpacing(1.0, 1.0, 1.0);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  physcam::TriangleMesh mesh;
  ASSERT_EQ(ContourOf(image, range[0] + 0.25 * (range[1] - range[0]), mesh), "");
  EXPECT_GT(mesh.Triangles.size(), 1800000u); // the boundary measured: 1.9 M
  physcam::Grid grid;
  image->GetDimensions(grid.Dimensions);
  ASSERT_EQ(grid.Dimensions[0], 181);
  std::vector<float> field;
  physcam::DistanceFieldOptions options;
  options.Threads = 2;
  ASSERT_TRUE(physcam::ComputeDistanceField(mesh, grid, field, nullptr, options));
  const double r = 0.5 * std::sqrt(3.0);
  const BruteForceNearBound exactDistance(mesh);
  double worst = -1.0;
  for (int k = 144; k <= 152; ++k)
  {
    for (int j = 12; j <= 25; ++j)
    {
      const std::size_t n =
        180 + 181 * (static_cast<std::size_t>(j) + 217 * static_cast<std::size_t>(k));
      const double exact = exactDistance.Distance(
        { 180.0, static_cast<double>(j), static_cast<double>(k) }, field[n]);
      ASSERT_GT(exact, 30.0) << "the face is far from the head";
      // Beyond the band never below the exact distance (up to the float of
      // the corners relative to the grid's origin: 2⁻²⁴ of 300 voxels), and
      // within 0.1 r above it.
      ASSERT_GE(field[n], exact - 3e-5) << "j " << j << " k " << k;
      worst = std::max(worst, field[n] - exact);
    }
  }
  EXPECT_LE(worst, 0.1 * r);
  std::cout << "worst " << worst / r << " r" << std::endl;
}
