// SPDX-License-Identifier: BSD-3-Clause
// vtkPhysCamBoundarySurface: the walls that the endoscopic view shows, made
// from a volume field's Distance, against the analytic boundary of a sphere
// and a torus, in a turned image; closed at the image's faces; what it
// refuses.
#include "ErrorCapture.h"
#include "PhysCamMemory.h"
#include "PhysCamSampledImage.h"
#include "vtkPhysCamBoundarySurface.h"
#include "vtkPhysCamEndoscopicView.h"
#include "vtkPhysCamSliceViews.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkExecutive.h"
#include "vtkFeatureEdges.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <cstdint>
#include <iostream>
#include <limits>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
// An image whose scalars are f(world point), on dims points of spacing h,
// its index axes turned by angle about z.
vtkSmartPointer<vtkImageData> Sampled(
  const int dims[3], double h, double angle, const std::function<double(const double*)>& f)
{
  const double spacing[3] = { h, h, h };
  return physcam::testing::SampledImage(dims, spacing, angle, f);
}

// The volume's field (visible at or above iso 0), then its walls.
vtkSmartPointer<vtkPolyData> Walls(vtkImageData* image)
{
  vtkNew<vtkPhysCamBoundarySurface> walls;
  walls->SetInputData(physcam::testing::VolumeFieldOf(image));
  walls->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(walls->GetOutput());
  return out;
}

// How the walls of image's field fit the analytic boundary (level(x) = 0
// there; the level grows into the walls, where it is the visible values):
// the largest distance of a point from it, whether every normal points where
// the level falls (into the free space), how many triangles face the other
// way (their corners' order against their normals: a renderer that lights
// both sides lights a back with the normal reversed, so a wall seen from its
// back is dark). Points on the image's closing faces (beyond its last points,
// in its turned frame: the outside counts as free there) are counted in
// Closing, not checked.
struct Fit
{
  vtkIdType Triangles = 0;
  double Worst = 0.0;
  bool Outward = true;
  int Closing = 0;
  int Backwards = 0;
};

Fit Against(vtkImageData* image, const std::function<double(const double*)>& level)
{
  Fit fit;
  vtkSmartPointer<vtkPolyData> surface = Walls(image);
  fit.Triangles = surface->GetNumberOfCells();
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  if (!normals)
  {
    fit.Outward = false;
    return fit;
  }
  int dims[3];
  image->GetDimensions(dims);
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double x[3], n[3], index[3];
    surface->GetPoint(i, x);
    image->TransformPhysicalPointToContinuousIndex(x, index);
    bool beyond = false;
    for (int a = 0; a < 3; ++a)
    {
      beyond = beyond || index[a] > dims[a] - 1 + 1e-6 || index[a] < -1e-6;
    }
    if (beyond)
    {
      ++fit.Closing;
      continue;
    }
    normals->GetTuple(i, n);
    fit.Worst = std::max(fit.Worst, std::fabs(level(x)));
    const double e = 1e-3;
    const double ahead[3] = { x[0] + e * n[0], x[1] + e * n[1], x[2] + e * n[2] };
    fit.Outward = fit.Outward && level(ahead) < level(x);
  }
  vtkNew<vtkIdList> corners;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, corners);
    double a[3], b[3], d[3], n[3];
    surface->GetPoint(corners->GetId(0), a);
    surface->GetPoint(corners->GetId(1), b);
    surface->GetPoint(corners->GetId(2), d);
    normals->GetTuple(corners->GetId(0), n);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    const double front[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    fit.Backwards += front[0] * n[0] + front[1] * n[1] + front[2] * n[2] < 0.0 ? 1 : 0;
  }
  return fit;
}
} // namespace

// The sphere's cavity: visible (the walls) where |x| >= R = 9, on a grid of
// h = 1, turned 25°. The level is |x| - R, whose zero set the field's
// boundary interpolates linearly along each cell edge: its points are off
// by at most the chord's sag, h²/(8R) = 0.014, and its facets by as much
// again. The field's Distance is exact to that boundary near it; the walls
// interpolate the Distance linearly along the edges once more: a signed
// distance to a sphere, |x| - R, is off by the same sag again. So every point
// is within 3 · 0.014 = 0.042 of the sphere: within 0.1 voxel.
TEST(BoundarySurface, TheWallsOfASphericalCavityLieWithinATenthOfAVoxelOfTheSphere)
{
  const int dims[3] = { 25, 25, 25 };
  const auto sphere = [](const double* x)
  { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 9.0; };
  const Fit fit = Against(Sampled(dims, 1.0, 25.0 * M_PI / 180.0, sphere), sphere);
  EXPECT_GT(fit.Triangles, 1000);
  EXPECT_LT(fit.Worst, 0.1);
  EXPECT_GT(fit.Closing, 0) << "the walls reach the image's faces, where they close";
  EXPECT_TRUE(fit.Outward) << "the normals point into the cavity, toward a camera inside it";
  EXPECT_EQ(fit.Backwards, 0);
}

// The torus's cavity, R = 8, r = 3.5 (the walls where its tube's distance is
// at least r), h = 0.8, turned 40°: the tube's curvature 1/r is the larger,
// so the sag is h²/(8r) = 0.023 each time, 0.069 in all, under 0.08 (a tenth
// of the voxel).
TEST(BoundarySurface, TheWallsOfATorusCavityLieWithinATenthOfAVoxelOfTheTorus)
{
  const int dims[3] = { 36, 36, 16 };
  const auto torus = [](const double* x)
  {
    const double ring = std::sqrt(x[0] * x[0] + x[1] * x[1]) - 8.0;
    return std::sqrt(ring * ring + x[2] * x[2]) - 3.5;
  };
  const Fit fit = Against(Sampled(dims, 0.8, 40.0 * M_PI / 180.0, torus), torus);
  EXPECT_GT(fit.Triangles, 1000);
  EXPECT_LT(fit.Worst, 0.08);
  EXPECT_TRUE(fit.Outward);
  EXPECT_EQ(fit.Backwards, 0);
}

// A cavity cut by the image's faces (a ball of radius 9 in an image of
// half-width 6): the walls close half a cell beyond the last points, so the
// surface has no open edge.
TEST(BoundarySurface, ACavityThatReachesTheImagesFacesIsClosed)
{
  const int dims[3] = { 13, 13, 13 };
  const auto sphere = [](const double* x)
  { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 9.0; };
  vtkSmartPointer<vtkPolyData> walls = Walls(Sampled(dims, 1.0, 0.0, sphere));
  vtkNew<vtkFeatureEdges> open;
  open->SetInputData(walls);
  open->BoundaryEdgesOn();
  open->FeatureEdgesOff();
  open->NonManifoldEdgesOff();
  open->ManifoldEdgesOff();
  open->Update();
  EXPECT_GT(walls->GetNumberOfCells(), 100);
  EXPECT_EQ(open->GetOutput()->GetNumberOfCells(), 0);
  double bounds[6];
  walls->GetBounds(bounds);
  // At most half a cell beyond the last point, where a visible border
  // point's voxel ends (closer when the sphere's walls are nearer than that).
  EXPECT_LE(bounds[1], 6.5 + 1e-5);
  EXPECT_GT(bounds[1], 6.0);
}

TEST(BoundarySurface, AFlatImageOrOneWithoutADistanceIsRefusedByName)
{
  vtkNew<vtkPhysCamBoundarySurface> walls;
  ErrorCapture errors(walls);
  ErrorCapture pipeline(walls->GetExecutive());
  const int flat[3] = { 10, 10, 1 };
  vtkSmartPointer<vtkImageData> image =
    Sampled(flat, 1.0, 0.0, [](const double* x) { return x[0]; });
  image->GetPointData()->GetScalars()->SetName("Distance");
  walls->SetInputData(image);
  walls->Update();
  EXPECT_TRUE(errors.LastContains({ "10 x 10 x 1", "needs a volume" }));
  const int one[3] = { 1, 1, 1 };
  walls->SetInputData(Sampled(one, 1.0, 0.0, [](const double*) { return 1.0; }));
  walls->Update();
  EXPECT_TRUE(errors.LastContains({ "1 x 1 x 1" }));
  const int cube[3] = { 4, 4, 4 };
  walls->SetInputData(Sampled(cube, 1.0, 0.0, [](const double* x) { return x[0]; }));
  walls->Update();
  EXPECT_TRUE(errors.LastContains({ "no one-component point array \"Distance\"" }));
  EXPECT_EQ(walls->GetOutput()->GetNumberOfPoints(), 0);

  // The endoscopic view says the same and shows nothing.
  vtkNew<vtkPhysCamEndoscopicView> view;
  ErrorCapture viewErrors(view);
  image->GetPointData()->GetScalars()->SetName("Distance");
  EXPECT_FALSE(view->SetField(image));
  EXPECT_NE(std::string(view->GetLastError()).find("10 x 10 x 1"), std::string::npos);
  view->SetMode(vtkPhysCamEndoscopicView::SURFACE);
  EXPECT_FALSE(view->GetActor()->GetVisibility());
  EXPECT_FALSE(view->SetField(nullptr));
  EXPECT_NE(std::string(view->GetLastError()).find("no field"), std::string::npos);
}

// Walls that the process cannot hold (an address space of 4 MiB beyond
// what it maps, where the field's bordered copy alone needs 8.8 MiB): an
// error that says so, no walls, and the process goes on; with the memory
// back, the same filter makes them. The field is a sphere's own signed
// distance, so that no memory its computation gave back is there to take.
TEST(BoundarySurface, WallsBeyondTheMemoryAreAnErrorAndNoCrash)
{
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer's shadow memory does not fit under an address-space limit";
#endif
  const int dims[3] = { 128, 128, 128 };
  vtkSmartPointer<vtkImageData> field = Sampled(dims, 1.0, 0.0,
    [](const double* x)
    {
      const double r[3] = { x[0] - 64.0, x[1] - 64.0, x[2] - 64.0 };
      return 40.0 - std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    });
  field->GetPointData()->GetScalars()->SetName("Distance");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    vtkNew<vtkPhysCamBoundarySurface> walls;
    walls->SetInputData(field);
    ErrorCapture errors(walls);
    rlimit saved{};
    getrlimit(RLIMIT_AS, &saved);
    const std::uint64_t mapped = physcam::MappedAddressSpaceBytes();
    rlimit limit{ static_cast<rlim_t>(mapped + (4u << 20)), saved.rlim_max };
    setrlimit(RLIMIT_AS, &limit);
    walls->Update();
    const bool told = errors.LastContains({ "out of memory", "walls" });
    const bool none = walls->GetOutput()->GetNumberOfPoints() == 0;
    setrlimit(RLIMIT_AS, &saved);
    if (!told || !none)
    {
      std::cerr << "told: " << errors.Last() << "; points: " << walls->GetOutput()->GetNumberOfPoints()
                << "\n";
      _exit(1);
    }
    walls->Modified();
    walls->Update();
    const vtkIdType made = walls->GetOutput()->GetNumberOfPoints();
    std::cerr << "with the memory back, " << made << " points\n";
    _exit(made > 1000 ? 0 : 2);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the walls beyond the memory ended the process";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "no error, walls left, or none made after (above)";
}

// The views' settings refuse what is no distance, angle or part of the
// window (NaN, infinity, 1e308 where it overflows, a denormal where it is no
// size), keeping what they had; a camera at NaN moves no slice.
TEST(BoundarySurface, TheViewsRefuseSettingsThatAreNotOnesAndKeepTheirs)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  vtkNew<vtkPhysCamEndoscopicView> view;
  ErrorCapture errors(view);
  view->SetLightReach(12.0);
  for (double bad : { nan, inf, -1.0, 0.0 })
  {
    view->SetLightReach(bad);
    EXPECT_TRUE(errors.LastContains({ "SetLightReach: refused" }));
  }
  EXPECT_EQ(view->GetLightReach(), 12.0);
  view->SetLensAngle(70.0);
  for (double bad : { nan, 180.0, 1e308, -5.0 })
  {
    view->SetLensAngle(bad);
    EXPECT_TRUE(errors.LastContains({ "SetLensAngle: refused" }));
  }
  EXPECT_EQ(view->GetLensAngle(), 70.0);
  // A near distance that is none leaves the near plane as it is.
  view->SetNearDistance(nan);
  EXPECT_EQ(view->GetNearDistance(), 0.0);
  view->SetNearDistance(std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(view->GetNearDistance(), std::numeric_limits<double>::denorm_min());
  view->SetMode(99);
  EXPECT_EQ(view->GetMode(), vtkPhysCamEndoscopicView::BOTH);
  EXPECT_EQ(vtkPhysCamEndoscopicView::GetModeFromName("sideways"), -1);
  EXPECT_EQ(vtkPhysCamEndoscopicView::GetModeFromName(nullptr), -1);

  vtkNew<vtkPhysCamSliceViews> slices;
  ErrorCapture sliceErrors(slices);
  const int dims[3] = { 9, 9, 9 };
  ASSERT_TRUE(slices->SetImage(Sampled(dims, 1.0, 0.0, [](const double* x) { return x[0]; })));
  slices->SetViewport(nan, 0.0, 1.0, 1.0);
  EXPECT_TRUE(sliceErrors.LastContains({ "SetViewport: refused" }));
  slices->SetViewport(0.5, 0.0, 0.5, 1.0);
  EXPECT_TRUE(sliceErrors.LastContains({ "SetViewport: refused" }));
  EXPECT_DOUBLE_EQ(slices->GetRenderer(0)->GetViewport()[0], 0.7); // the default kept
  vtkNew<vtkCamera> camera;
  camera->SetPosition(nan, 0.0, 0.0);
  slices->SetCamera(camera);
  slices->Update();
  double origin[3], normal[3];
  EXPECT_FALSE(slices->GetSlicePlane(0, origin, normal)) << "no slice moved to a NaN camera";
  EXPECT_EQ(slices->GetNumberOfPathPoints(), 0);
  camera->SetPosition(1e308, 0.0, 0.0);
  slices->Update();
  ASSERT_TRUE(slices->GetSlicePlane(2, origin, normal));
  EXPECT_EQ(origin[0], 4.0) << "far off the image: its last plane";
}
