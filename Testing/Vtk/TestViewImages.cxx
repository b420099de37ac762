// SPDX-License-Identifier: BSD-3-Clause
// What a volume shows from inside, rendered (an X display: xvfb-run -a):
// the endoscopic view's lit wall and near plane, and the slices that follow
// the camera (the marker where the camera is, the planes through it, a
// click mapped back to the world, a flat image refused).
#include "ErrorCapture.h"
#include "PhysCamSampledImage.h"
#include "vtkPhysCamEndoscopicView.h"
#include "vtkPhysCamSliceViews.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
// A cavity: the values |x - c| - R on dims points of spacing h (visible,
// the walls, at or above 0), turned by angle about z.
vtkSmartPointer<vtkImageData> Cavity(
  const int dims[3], const double h[3], double angle, double radius, const double c[3])
{
  return physcam::testing::SampledImage(dims, h, angle,
    [radius, c](const double* x)
    {
      return std::sqrt((x[0] - c[0]) * (x[0] - c[0]) + (x[1] - c[1]) * (x[1] - c[1]) +
               (x[2] - c[2]) * (x[2] - c[2])) -
        radius;
    });
}

// The window's pixels, RGB, row 0 at the bottom.
vtkSmartPointer<vtkUnsignedCharArray> Pixels(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  pixels->DeepCopy(grab->GetOutput()->GetPointData()->GetScalars());
  return pixels;
}

// Mean and standard deviation of the grey of a square of side 2·half about (x, y).
void Statistics(
  vtkUnsignedCharArray* pixels, int width, int x, int y, int half, double& mean, double& deviation)
{
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int j = y - half; j < y + half; ++j)
  {
    for (int i = x - half; i < x + half; ++i, ++n)
    {
      const vtkIdType p = static_cast<vtkIdType>(j) * width + i;
      const double grey =
        (pixels->GetValue(3 * p) + pixels->GetValue(3 * p + 1) + pixels->GetValue(3 * p + 2)) / 3.0;
      sum += grey;
      sum2 += grey * grey;
    }
  }
  mean = sum / n;
  deviation = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

// Where a world point (the image's own frame: no direction here) is drawn in
// a slice's renderer, from its parallel camera and viewport alone: the
// viewport's centre plus the point's offsets along the camera's right and up,
// at viewport height / (2 · parallel scale) pixels a unit.
void Expected(vtkRenderer* renderer, vtkRenderWindow* window, const double p[3], double xy[2])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* f = camera->GetFocalPoint();
  const double* up = camera->GetViewUp();
  const double* dop = camera->GetDirectionOfProjection();
  const double right[3] = { dop[1] * up[2] - dop[2] * up[1], dop[2] * up[0] - dop[0] * up[2],
    dop[0] * up[1] - dop[1] * up[0] };
  const double* v = renderer->GetViewport();
  const int* size = window->GetSize();
  const double height = (v[3] - v[1]) * size[1];
  const double scale = height / (2.0 * camera->GetParallelScale());
  double r = 0.0, u = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    r += (p[c] - f[c]) * right[c];
    u += (p[c] - f[c]) * up[c];
  }
  xy[0] = 0.5 * (v[0] + v[2]) * size[0] + r * scale - 0.5;
  xy[1] = 0.5 * (v[1] + v[3]) * size[1] + u * scale - 0.5;
}

// The centroid of the marker's green pixels near (x, y), and their count.
int GreenNear(vtkUnsignedCharArray* pixels, int width, int height, double x, double y, double xy[2])
{
  int n = 0;
  xy[0] = xy[1] = 0.0;
  for (int j = static_cast<int>(y) - 3; j <= static_cast<int>(y) + 4; ++j)
  {
    for (int i = static_cast<int>(x) - 3; i <= static_cast<int>(x) + 4; ++i)
    {
      if (i < 0 || j < 0 || i >= width || j >= height)
      {
        continue;
      }
      const vtkIdType p = static_cast<vtkIdType>(j) * width + i;
      if (pixels->GetValue(3 * p + 1) > 200 && pixels->GetValue(3 * p) < 120 &&
        pixels->GetValue(3 * p + 2) < 140)
      {
        xy[0] += i;
        xy[1] += j;
        ++n;
      }
    }
  }
  if (n > 0)
  {
    xy[0] /= n;
    xy[1] /= n;
  }
  return n;
}
} // namespace

// From the middle of a spherical cavity (R = 9) looking along +x, the wall
// 9 away fills the view: its centre shows the headlight's reflection, lit
// (grey well above the black background) and even (a smooth sphere), while
// the same view without the walls (the volume mode, and no volume given) is
// the background alone. The near plane is held at the near distance asked.
TEST(EndoscopicView, FromInsideACavityTheCentreShowsTheLitWall)
{
  const int dims[3] = { 25, 25, 25 };
  const double h[3] = { 1.0, 1.0, 1.0 };
  const double c[3] = { 0.0, 0.0, 0.0 };
  vtkSmartPointer<vtkImageData> field =
    physcam::testing::VolumeFieldOf(Cavity(dims, h, 0.0, 9.0, c));
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(320, 240);
  window->AddRenderer(renderer);
  vtkNew<vtkPhysCamEndoscopicView> view;
  view->SetRenderer(renderer);
  ASSERT_TRUE(view->SetField(field)) << view->GetLastError();
  view->SetNearDistance(0.5);
  view->SetLightReach(12.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 0.0);
  camera->SetFocalPoint(1.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(60.0);
  renderer->ResetCameraClippingRange();

  view->SetMode(vtkPhysCamEndoscopicView::SURFACE);
  EXPECT_EQ(camera->GetViewAngle(), 90.0) << "the endoscope's lens";
  window->Render();
  double range[2];
  camera->GetClippingRange(range);
  EXPECT_LE(range[0], 0.5);
  double mean = 0.0, deviation = 0.0;
  Statistics(Pixels(window), 320, 160, 120, 20, mean, deviation);
  EXPECT_GT(mean, 60.0) << "the wall, lit";
  EXPECT_LT(deviation, 20.0) << "a smooth wall";

  view->SetMode(vtkPhysCamEndoscopicView::VOLUME);
  EXPECT_EQ(camera->GetViewAngle(), 60.0) << "the camera's own angle, given back";
  window->Render();
  double background = 0.0;
  Statistics(Pixels(window), 320, 160, 120, 20, background, deviation);
  EXPECT_LT(background, 5.0);
  EXPECT_GT(mean - background, 50.0);
}

namespace
{
struct SliceScene
{
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkImageData> Field;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkPhysCamSliceViews> Slices;
  int Size[2] = { 900, 600 };

  explicit SliceScene(double angle)
  {
    const int dims[3] = { 31, 41, 51 };
    const double h[3] = { 1.0, 1.2, 0.8 };
    const double c[3] = { 2.0, -3.0, 1.0 };
    this->Image = Cavity(dims, h, angle, 9.0, c);
    this->Field = physcam::testing::VolumeFieldOf(this->Image);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(this->Size[0], this->Size[1]);
    this->Renderer->SetViewport(0.0, 0.0, 0.7, 1.0);
    this->Window->AddRenderer(this->Renderer);
    this->Slices->SetRenderWindow(this->Window);
    this->Slices->SetViewport(0.7, 0.0, 1.0, 1.0);
    this->Slices->SetCamera(this->Renderer->GetActiveCamera());
  }
  void Place(double x, double y, double z)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(x, y, z);
    camera->SetFocalPoint(x + 1.0, y + 1.0, z);
    camera->SetViewUp(0.0, 0.0, 1.0);
  }
};
} // namespace

// The marker on each slice is drawn where the camera is: its point and the
// green pixels of its dot within one pixel of the camera's place as the
// slice's own camera projects it (Expected), before and after the camera
// moves; the path grows with the move. The image is not turned, so that its
// frame is the world and Expected needs no mapping.
TEST(SliceViews, TheMarkerSitsOnTheCameraOnEachSliceAndMovesWithIt)
{
  SliceScene scene(0.0);
  ASSERT_TRUE(scene.Slices->SetImage(scene.Image)) << scene.Slices->GetLastError();
  ASSERT_TRUE(scene.Slices->SetField(scene.Field));
  const double places[2][3] = { { 2.3, -2.1, 0.7 }, { -1.9, 1.4, 3.3 } };
  for (const auto& p : places)
  {
    scene.Place(p[0], p[1], p[2]);
    scene.Window->Render();
    const vtkSmartPointer<vtkUnsignedCharArray> pixels = Pixels(scene.Window);
    for (int s = 0; s < 3; ++s)
    {
      vtkRenderer* renderer = scene.Slices->GetRenderer(s);
      double expected[2];
      Expected(renderer, scene.Window, p, expected);
      // The marker's own point, as VTK draws it.
      double marker[3];
      scene.Slices->GetMarker(s)->GetPoint(0, marker);
      renderer->SetWorldPoint(marker[0], marker[1], marker[2], 1.0);
      renderer->WorldToDisplay();
      const double* drawn = renderer->GetDisplayPoint();
      EXPECT_NEAR(drawn[0] - 0.5, expected[0], 1.0) << vtkPhysCamSliceViews::GetSliceName(s);
      EXPECT_NEAR(drawn[1] - 0.5, expected[1], 1.0) << vtkPhysCamSliceViews::GetSliceName(s);
      // And on the screen.
      double green[2];
      EXPECT_GT(GreenNear(pixels, scene.Size[0], scene.Size[1], expected[0], expected[1], green), 4)
        << vtkPhysCamSliceViews::GetSliceName(s);
      // The dot's centroid, pulled toward the stroke by at most half a pixel
      // or so: within one pixel and a half.
      EXPECT_NEAR(green[0], expected[0], 1.5) << vtkPhysCamSliceViews::GetSliceName(s);
      EXPECT_NEAR(green[1], expected[1], 1.5) << vtkPhysCamSliceViews::GetSliceName(s);
      // The walls are outlined on the slice through the cavity.
      EXPECT_GT(scene.Slices->GetOutline(s)->GetNumberOfCells(), 10);
    }
  }
  EXPECT_EQ(scene.Slices->GetNumberOfPathPoints(), 2);
}

// In a turned image the slices are its own planes nearest the camera: each
// passes within half a voxel of the camera (along its normal); a click on a
// slice maps back to the world point of that plane under the click (within
// a pixel's width), and a click beside the image or on the 3D view is no
// slice.
TEST(SliceViews, TheSlicesPassThroughTheCameraAndAClickMapsToTheWorld)
{
  SliceScene scene(30.0 * M_PI / 180.0);
  ASSERT_TRUE(scene.Slices->SetImage(scene.Image));
  const double h[3] = { 1.0, 1.2, 0.8 };
  const double p[3] = { 1.37, -2.61, 4.05 };
  scene.Place(p[0], p[1], p[2]);
  scene.Window->Render();
  for (int s = 0; s < 3; ++s)
  {
    double origin[3], normal[3];
    ASSERT_TRUE(scene.Slices->GetSlicePlane(s, origin, normal));
    const double along = (p[0] - origin[0]) * normal[0] + (p[1] - origin[1]) * normal[1] +
      (p[2] - origin[2]) * normal[2];
    // The normal is one of the image's axes: its spacing is the voxel's depth.
    int axis = 0;
    double best = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      double component = 0.0;
      const double* d = scene.Image->GetDirectionMatrix()->GetData();
      for (int k = 0; k < 3; ++k)
      {
        component += d[3 * k + r] * normal[k];
      }
      if (std::fabs(component) > best)
      {
        best = std::fabs(component);
        axis = r;
      }
    }
    EXPECT_LE(std::fabs(along), 0.5 * h[axis] + 1e-9) << vtkPhysCamSliceViews::GetSliceName(s);
  }
  // The axial slice (normal +z): a click at the camera's own place there is
  // the camera's position, to within a pixel (its units: the slice's scale).
  vtkRenderer* axial = scene.Slices->GetRenderer(vtkPhysCamSliceViews::AXIAL);
  double frame[3];
  scene.Slices->WorldToFrame(p, frame);
  double at[2];
  Expected(axial, scene.Window, frame, at);
  double world[3];
  const int x = static_cast<int>(std::lround(at[0])), y = static_cast<int>(std::lround(at[1]));
  ASSERT_EQ(scene.Slices->Pick(x, y, world), vtkPhysCamSliceViews::AXIAL);
  const double pixel = 2.0 * axial->GetActiveCamera()->GetParallelScale() /
    ((axial->GetViewport()[3] - axial->GetViewport()[1]) * scene.Size[1]);
  EXPECT_NEAR(world[0], p[0], 1.5 * pixel);
  EXPECT_NEAR(world[1], p[1], 1.5 * pixel);
  double origin[3], normal[3];
  scene.Slices->GetSlicePlane(vtkPhysCamSliceViews::AXIAL, origin, normal);
  EXPECT_NEAR(world[2], origin[2], 1e-9);
  EXPECT_EQ(scene.Slices->Pick(100, 300, world), -1) << "the 3D view";
  const double* v = axial->GetViewport();
  EXPECT_EQ(scene.Slices->Pick(static_cast<int>(v[0] * scene.Size[0]) + 1,
              static_cast<int>(v[3] * scene.Size[1]) - 2, world),
    -1)
    << "the corner of the slice, beside the image";
  // Hidden: no slice takes a click, none is drawn.
  scene.Slices->SetVisibility(false);
  EXPECT_EQ(scene.Slices->Pick(x, y, world), -1);
  EXPECT_FALSE(axial->GetDraw());
}

TEST(SliceViews, AFlatImageOrOneVoxelHasNoSlicesAndSaysSo)
{
  vtkNew<vtkPhysCamSliceViews> slices;
  ErrorCapture errors(slices);
  vtkNew<vtkImageData> flat;
  flat->SetDimensions(40, 30, 1);
  flat->AllocateScalars(VTK_FLOAT, 1);
  EXPECT_FALSE(slices->SetImage(flat));
  EXPECT_TRUE(errors.LastContains({ "no slices", "40 x 30 x 1", "not a volume" }));
  EXPECT_FALSE(slices->GetVisibility());
  vtkNew<vtkImageData> voxel;
  voxel->SetDimensions(1, 1, 1);
  voxel->AllocateScalars(VTK_FLOAT, 1);
  EXPECT_FALSE(slices->SetImage(voxel));
  EXPECT_TRUE(errors.LastContains({ "1 x 1 x 1" }));
  EXPECT_FALSE(slices->SetImage(nullptr));
  for (int s = 0; s < 3; ++s)
  {
    EXPECT_FALSE(slices->GetRenderer(s)->GetDraw());
  }
  double world[3];
  EXPECT_EQ(slices->Pick(10, 10, world), -1);
}
