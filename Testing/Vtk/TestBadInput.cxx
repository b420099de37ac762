// SPDX-License-Identifier: BSD-3-Clause
// Bad input at the VTK classes, as an adversary gives it: meshes that crash
// filters, renderers that go away, grids beyond the machine, parameter files
// that are special, huge or nested without end, saves on a full disk,
// through links, over read-only files, and degenerate cameras.
#include "ErrorCapture.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkProximityField.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace
{
std::string Temp(const std::string& name)
{
  return std::string(PHYSCAM_TEST_OUTPUT_DIR) + "/bad-input-" + name;
}

const auto& Read = physcam::testing::ReadText;
const auto& Write = physcam::testing::WriteText;

vtkSmartPointer<vtkPolyData> OneTriangle(vtkIdType third = 2)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[3] = { 0, 1, third };
  cells->InsertNextCell(3, ids);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(cells);
  return mesh;
}

int Dimension(vtkImageData* image, int axis)
{
  return image->GetDimensions()[axis];
}
} // namespace

//------------------------------------------------------------------------------
// A mesh of a single triangle (it crashed: the per-thread buffers of an
// empty share were read), exact against the point-triangle distance.
TEST(ProximityFieldBadInput, OneTriangle)
{
  vtkNew<vtkProximityField> field;
  field->SetInputData(OneTriangle());
  field->SetDimensions(9, 9, 9);
  ErrorCapture errors(field);
  field->Update();
  vtkImageData* out = field->GetOutput();
  ASSERT_EQ(errors.Count(), 0u) << errors.Last();
  ASSERT_EQ(Dimension(out, 0), 9);
  vtkDataArray* d = out->GetPointData()->GetArray("Distance");
  ASSERT_NE(d, nullptr);
  // The grid point nearest the triangle's centroid (1/3, 1/3, 0) lies within
  // half a cell diagonal of the triangle, where the distance is exact: its z
  // offset from the triangle's plane.
  double x[3] = { 1.0 / 3.0, 1.0 / 3.0, 0.0 };
  const vtkIdType id = out->FindPoint(x);
  double p[3];
  out->GetPoint(id, p);
  EXPECT_NEAR(d->GetComponent(id, 0), std::fabs(p[2]), 1e-6);
}

// Cells that name a point beyond the mesh: refused, naming the cell and the
// point, for polygons, strips, lines, and cells of an unstructured grid.
TEST(ProximityFieldBadInput, CellsNamingMissingPointsAreRefused)
{
  vtkNew<vtkProximityField> field;
  field->SetInputData(OneTriangle(7));
  ErrorCapture errors(field);
  field->Update();
  EXPECT_TRUE(errors.LastContains({ "polygon 0 names point 7", "has 3 points" }))
    << errors.Last();
  EXPECT_EQ(field->GetOutput()->GetPointData()->GetScalars(), nullptr);

  auto negative = OneTriangle(-3);
  EXPECT_NE(vtkProximityField::CheckConnectivity(negative).find("names point -3"),
    std::string::npos);
  auto strips = OneTriangle();
  vtkNew<vtkCellArray> strip;
  const vtkIdType ids[4] = { 0, 1, 2, 99 };
  strip->InsertNextCell(4, ids);
  strips->SetStrips(strip);
  EXPECT_NE(vtkProximityField::CheckConnectivity(strips).find("triangle strip 0 names point 99"),
    std::string::npos);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(OneTriangle()->GetPoints());
  const vtkIdType tet[4] = { 0, 1, 2, 3 };
  grid->InsertNextCell(VTK_TETRA, 4, tet);
  EXPECT_NE(vtkProximityField::CheckConnectivity(grid).find("cell 0 names point 3"),
    std::string::npos);
  vtkNew<vtkProximityField> fromGrid;
  fromGrid->SetInputData(grid);
  ErrorCapture gridErrors(fromGrid);
  fromGrid->Update(); // refused before vtkDataSetSurfaceFilter sees it
  EXPECT_TRUE(gridErrors.LastContains({ "cell 0 names point 3" })) << gridErrors.Last();
  EXPECT_EQ(vtkProximityField::CheckConnectivity(OneTriangle()), "");
}

// A corner at NaN: VTK's bounds pass over it, so the grid is made; the
// triangle's distances would all be NaN and the field would say that nothing
// is near. Refused, naming the corner; from an input and from a renderer's
// actor alike. A NaN point that no triangle uses is not in the way.
TEST(ProximityFieldBadInput, CornersThatAreNotFiniteAreRefused)
{
  auto mesh = OneTriangle();
  mesh->GetPoints()->SetPoint(1, std::nan(""), 0.0, 0.0);
  double bounds[6];
  mesh->GetBounds(bounds);
  EXPECT_TRUE(std::isfinite(bounds[0]) && std::isfinite(bounds[1])) << "VTK skips the NaN";
  vtkNew<vtkProximityField> field;
  field->SetInputData(mesh);
  ErrorCapture errors(field);
  field->Update();
  EXPECT_TRUE(errors.LastContains({ "refused", "triangle 0 has a corner, point 1, at nan 0 0",
    "not a finite place" }))
    << errors.Last();
  EXPECT_EQ(field->GetOutput()->GetPointData()->GetScalars(), nullptr);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkProximityField> fromScene;
  fromScene->SetRenderer(renderer);
  ErrorCapture sceneErrors(fromScene);
  fromScene->Update();
  EXPECT_TRUE(sceneErrors.LastContains({ "point 1, at nan 0 0", "not a finite place" }))
    << sceneErrors.Last();

  auto unused = OneTriangle();
  unused->GetPoints()->InsertNextPoint(std::nan(""), 0.0, 0.0);
  vtkNew<vtkProximityField> fine;
  fine->SetInputData(unused);
  fine->SetDimensions(9, 9, 9);
  ErrorCapture fineErrors(fine);
  fine->Update();
  EXPECT_EQ(fineErrors.Count(), 0u) << fineErrors.Last();
  EXPECT_NE(fine->GetOutput()->GetPointData()->GetArray("Distance"), nullptr);
}

// A NaN passes VTK's clamping setters: each setting that is NaN is refused
// by name (each gave a field, without a word).
TEST(ProximityFieldBadInput, SettingsThatAreNaNAreRefusedByName)
{
  const double nan = std::nan("");
  const std::vector<std::pair<const char*, std::function<void(vtkProximityField*)>>> settings = {
    { "VoxelSize", [nan](vtkProximityField* f) { f->SetVoxelSize(nan); } },
    { "Padding", [nan](vtkProximityField* f) { f->SetPadding(nan); } },
    { "NearValue", [nan](vtkProximityField* f) { f->SetNearValue(nan); } },
    { "FalloffDistance", [nan](vtkProximityField* f) { f->SetFalloffDistance(nan); } },
    { "ExactBand", [nan](vtkProximityField* f) { f->SetExactBand(nan); } },
  };
  for (const auto& setting : settings)
  {
    vtkNew<vtkProximityField> field;
    field->SetInputData(OneTriangle());
    field->SetDimensions(9, 9, 9);
    setting.second(field);
    ErrorCapture errors(field);
    field->Update();
    const std::string named = std::string(setting.first) + " is nan";
    EXPECT_TRUE(errors.LastContains({ "refused", named.c_str(), "every setting must be a number" }))
      << setting.first << ": " << errors.Last();
    EXPECT_EQ(field->GetOutput()->GetPointData()->GetArray("Distance"), nullptr) << setting.first;
  }
}

// The renderer is held weakly: deleted, it is no scene, and no dangling use.
TEST(ProximityFieldBadInput, DeletedRendererIsNoScene)
{
  vtkNew<vtkProximityField> field;
  {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkCubeSource> cube;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(cube->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    field->SetRenderer(renderer);
    field->SetDimensions(8, 8, 8);
    field->Update();
    EXPECT_EQ(field->GetNumberOfTriangles(), 12);
  }
  EXPECT_EQ(field->GetRenderer(), nullptr);
  field->Modified();
  ErrorCapture errors(field);
  field->Update();
  EXPECT_TRUE(errors.LastContains({ "the renderer was deleted" })) << errors.Last();
}

// Grids whose memory is beyond the machine, and voxel sizes that would give
// more points than an axis may have, are refused with their size; nothing
// is allocated.
TEST(ProximityFieldBadInput, GridsBeyondTheMachineAreRefusedWithTheirSize)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkProximityField> field;
  field->SetInputConnection(sphere->GetOutputPort());
  field->SetDimensions(2048, 2048, 2048);
  ErrorCapture errors(field);
  const auto start = std::chrono::steady_clock::now();
  field->Update();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  // 2048³ = 2³³ points of 24 bytes (DistanceFieldBytes' distance, nearest
  // triangle and 64-bit nearest seed, and the output's two float arrays),
  // and a bit a point for the band's blocks (1/64 byte): 2³³ · 24.016 B =
  // 192.1 GiB (a grid of fewer than 2³¹ points needs no 64-bit seeds: 8
  // bytes less).
  EXPECT_TRUE(errors.LastContains({ "2048 x 2048 x 2048 points needs 192 GiB", "available" }))
    << errors.Last();
  for (double voxel : { 1e-300, 1e-9, std::numeric_limits<double>::denorm_min() })
  {
    vtkNew<vtkProximityField> tiny;
    tiny->SetInputConnection(sphere->GetOutputPort());
    tiny->SetVoxelSize(voxel);
    ErrorCapture tinyErrors(tiny);
    tiny->Update();
    EXPECT_TRUE(tinyErrors.LastContains({ "VoxelSize", "more than 2048" }))
      << voxel << ": " << tinyErrors.Last();
  }
}

// A cell beyond what the float distances and a camera's field take: a
// VoxelSize of 1e40 (it gave a grid of 2 points a side, all distances but one the
// largest float) and a scene 1e-40 across at 64 points a side.
TEST(ProximityFieldBadInput, CellsBeyondFloatsAreRefusedWithTheirSize)
{
  vtkNew<vtkProximityField> coarse;
  coarse->SetInputData(OneTriangle());
  coarse->SetVoxelSize(1e40);
  ErrorCapture coarseErrors(coarse);
  coarse->Update();
  EXPECT_TRUE(coarseErrors.LastContains({ "a cell of 1e+40 along x (the VoxelSize)",
    "from 1e-30 to 1e25" }))
    << coarseErrors.Last();
  EXPECT_EQ(coarse->GetOutput()->GetPointData()->GetArray("Distance"), nullptr);

  auto tiny = OneTriangle();
  for (vtkIdType p = 0; p < 3; ++p)
  {
    double x[3];
    tiny->GetPoints()->GetPoint(p, x);
    tiny->GetPoints()->SetPoint(p, 1e-40 * x[0], 1e-40 * x[1], 1e-40 * x[2]);
  }
  vtkNew<vtkProximityField> fine;
  fine->SetInputData(tiny);
  fine->SetDimensions(64, 64, 64);
  ErrorCapture fineErrors(fine);
  fine->Update();
  EXPECT_TRUE(fineErrors.LastContains({ "along x (the scene's size over the Dimensions)",
    "from 1e-30 to 1e25" }))
    << fineErrors.Last();

  // At the edges: a VoxelSize of 1e25 is a field.
  vtkNew<vtkProximityField> edge;
  edge->SetInputData(OneTriangle());
  edge->SetVoxelSize(1e25);
  ErrorCapture edgeErrors(edge);
  edge->Update();
  EXPECT_EQ(edgeErrors.Count(), 0u) << edgeErrors.Last();
  EXPECT_NE(edge->GetOutput()->GetPointData()->GetArray("Distance"), nullptr);
}

// SetVoxelSize through a pipeline: the first Update gives the grid it asks
// for (the input's bounds are known only once the input has run).
TEST(ProximityFieldBadInput, VoxelSizeHoldsOnTheFirstUpdate)
{
  vtkNew<vtkSphereSource> sphere; // radius 0.5: bounds about [-0.5, 0.5]
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkProximityField> field;
  field->SetInputConnection(sphere->GetOutputPort());
  field->SetPadding(0.0);
  field->SetVoxelSize(0.05);
  field->Update();
  vtkImageData* out = field->GetOutput();
  sphere->Update();
  double bounds[6];
  sphere->GetOutput()->GetBounds(bounds);
  for (int i = 0; i < 3; ++i)
  {
    // n = ceil(length / voxel) + 1 points, voxel apart.
    const int expected = static_cast<int>(std::ceil((bounds[2 * i + 1] - bounds[2 * i]) / 0.05)) + 1;
    EXPECT_EQ(Dimension(out, i), expected) << i;
    EXPECT_DOUBLE_EQ(out->GetSpacing()[i], 0.05);
  }
  EXPECT_EQ(out->GetPointData()->GetScalars()->GetNumberOfTuples(),
    static_cast<vtkIdType>(Dimension(out, 0)) * Dimension(out, 1) * Dimension(out, 2));
}

// Values beyond float range are never written as infinity.
TEST(ProximityFieldBadInput, ValuesStayWithinFloats)
{
  vtkNew<vtkProximityField> field;
  field->SetInputData(OneTriangle());
  field->SetDimensions(6, 6, 6);
  field->SetNearValue(1e300);
  EXPECT_EQ(field->GetNearValue(), static_cast<double>(VTK_FLOAT_MAX));
  field->Update();
  vtkDataArray* v = field->GetOutput()->GetPointData()->GetScalars();
  ASSERT_NE(v, nullptr);
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
  {
    ASSERT_TRUE(std::isfinite(v->GetComponent(i, 0))) << i;
  }
  vtkNew<vtkPiecewiseFunction> huge;
  huge->AddPoint(0.0, 1e300);
  huge->AddPoint(10.0, 1e300);
  field->SetTransferFunction(huge);
  field->Update();
  v = field->GetOutput()->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
  {
    ASSERT_TRUE(std::isfinite(v->GetComponent(i, 0))) << i;
  }
}

//------------------------------------------------------------------------------
// Parameter files that are special, empty, huge or nested without end: a
// refusal that names what is wrong, at once, and nothing changes.
TEST(ParameterFileBadInput, SpecialHugeAndDeepFilesAreRefused)
{
  const std::string fifo = Temp("fifo.json");
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string huge = Temp("huge.json");
  Write(huge, "{");
  ASSERT_EQ(truncate(huge.c_str(), (16 << 20) + 1), 0);
  const std::string deep = Temp("deep.json");
  Write(deep, std::string(1001, '[') + std::string(1001, ']'));
  const std::string deeper = Temp("deeper.json");
  Write(deeper, std::string(100000, '[') + std::string(100000, ']'));
  const std::string folder = Temp("folder.json");
  mkdir(folder.c_str(), 0755);
  const std::string empty = Temp("empty.json");
  Write(empty, "");
  const std::pair<std::string, std::vector<const char*>> cases[] = {
    { fifo, { "FIFO", "not a regular file" } },
    { "/dev/zero", { "character device" } },
    { "/dev/urandom", { "character device" } },
    { folder, { "is a folder, not a regular file" } },
    { huge, { "more than 16 MiB", "the limit for a parameter file" } },
    { deep, { "nests deeper than 64 levels" } },
    { deeper, { "nests deeper than 64 levels" } },
    { empty, { "is empty" } },
  };
  for (const auto& c : cases)
  {
    vtkNew<vtkPhysicalCameraParameters> p;
    p->ApplyPreset("explore");
    p->SetMass(7.0);
    const vtkMTimeType before = p->GetMTime();
    ErrorCapture errors(p);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_FALSE(p->Load(c.first.c_str())) << c.first;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    for (const char* word : c.second)
    {
      EXPECT_NE(errors.Last().find(word), std::string::npos) << c.first << ": " << errors.Last();
    }
    EXPECT_EQ(p->GetMass(), 7.0);
    EXPECT_EQ(p->GetMTime(), before);
  }
  // A field file named by the parameter file that is a device or a FIFO.
  vtkNew<vtkPhysicalCameraParameters> withField;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(3, 3, 3);
  vtkNew<vtkFloatArray> values;
  values->SetName("V");
  values->SetNumberOfValues(27);
  values->Fill(2.0f);
  image->GetPointData()->AddArray(values);
  ASSERT_TRUE(withField->SetViscosityField(image, "V"));
  const std::string saved = Temp("names-a-fifo.json");
  ASSERT_TRUE(withField->Save(saved.c_str()));
  std::string text = Read(saved);
  const std::string field = "bad-input-names-a-fifo.ViscousFriction.vti";
  text.replace(text.find(field), field.size(), fifo);
  Write(saved, text);
  vtkNew<vtkPhysicalCameraParameters> q;
  ErrorCapture errors(q);
  EXPECT_FALSE(q->Load(saved.c_str()));
  EXPECT_TRUE(errors.LastContains({ "fields[0].file", "FIFO" })) << errors.Last();
}

namespace
{
vtkSmartPointer<vtkPhysicalCameraParameters> WithField(float value)
{
  auto p = vtkSmartPointer<vtkPhysicalCameraParameters>::New();
  p->ApplyPreset("walk");
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(40, 40, 40); // 256 KB of floats that do not compress: beyond the limit below
  vtkNew<vtkFloatArray> values;
  values->SetName("V");
  values->SetNumberOfValues(64000);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> noise(0.0f, 1e-3f);
  for (vtkIdType i = 0; i < 64000; ++i)
  {
    values->SetValue(i, value + noise(random));
  }
  image->GetPointData()->AddArray(values);
  p->SetViscosityField(image, "V");
  return p;
}
} // namespace

// A save on a full disk (the process's file-size limit fails the field's
// write as a full disk would): false, and the previous save still loads.
TEST(ParameterFileBadInput, AFullDiskKeepsThePreviousSave)
{
  const std::string path = Temp("full-disk.json");
  ASSERT_TRUE(WithField(2.0f)->Save(path.c_str()));
  const std::string json = Read(path);
  const std::string field = Read(Temp("full-disk.ViscousFriction.vti"));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{ 65536, 65536 };
    setrlimit(RLIMIT_FSIZE, &limit);
    auto p = WithField(5.0f);
    p->SetMass(3.0);
    ErrorCapture errors(p);
    const bool saved = p->Save(path.c_str());
    _exit(!saved && errors.LastContains({ "nothing was written" }) ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "Save returned true, or did not say nothing was written";
  EXPECT_EQ(Read(path), json);
  EXPECT_EQ(Read(Temp("full-disk.ViscousFriction.vti")), field);
  vtkNew<vtkPhysicalCameraParameters> q;
  ErrorCapture errors(q);
  ASSERT_TRUE(q->Load(path.c_str())) << errors.Last();
  EXPECT_NEAR(q->GetParameterField(vtkPhysicalCameraParameters::VISCOUS_FRICTION)
              ->GetPointData()
              ->GetArray("V")
              ->GetComponent(5, 0),
    2.0, 1e-3);
}

// Saving honours the user's file: a read-only one is refused and kept, a
// symbolic link is written through (the field beside its target), a user's
// NAME.tmp is never touched.
TEST(ParameterFileBadInput, SavingHonoursTheUsersFile)
{
  const std::string locked = Temp("locked.json");
  chmod(locked.c_str(), 0644);
  Write(locked, "the user's");
  ASSERT_EQ(chmod(locked.c_str(), 0444), 0);
  vtkNew<vtkPhysicalCameraParameters> p;
  ErrorCapture errors(p);
  EXPECT_FALSE(p->Save(locked.c_str()));
  EXPECT_TRUE(errors.LastContains({ "read-only" })) << errors.Last();
  EXPECT_EQ(Read(locked), "the user's");
  struct stat info;
  ASSERT_EQ(stat(locked.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0444u);

  const std::string folder = Temp("real");
  mkdir(folder.c_str(), 0755);
  const std::string real = folder + "/target.json";
  const std::string link = Temp("link.json");
  std::remove(link.c_str());
  ASSERT_EQ(symlink(real.c_str(), link.c_str()), 0);
  ASSERT_TRUE(WithField(4.0f)->Save(link.c_str()));
  ASSERT_EQ(lstat(link.c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode));
  EXPECT_EQ(stat((folder + "/target.ViscousFriction.vti").c_str(), &info), 0);
  vtkNew<vtkPhysicalCameraParameters> q;
  ASSERT_TRUE(q->Load(link.c_str()));
  EXPECT_NE(q->GetParameterField(vtkPhysicalCameraParameters::VISCOUS_FRICTION), nullptr);

  const std::string mine = Temp("mine.json");
  Write(mine + ".tmp", "the user's own");
  ASSERT_TRUE(p->Save(mine.c_str()));
  EXPECT_EQ(Read(mine + ".tmp"), "the user's own");
}

//------------------------------------------------------------------------------
// A camera frame that is degenerate at any angle (a view up along an oblique
// view direction, a coordinate that is not finite) is refused, and the camera
// is left as it is. (A zero view up never reaches the style: vtkCamera keeps
// its previous one.)
TEST(StyleBadInput, DegenerateCameraFramesAreRefused)
{
  const double oblique[3] = { 1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0) };
  struct Frame
  {
    double Focal[3];
    double Up[3];
  } frames[] = {
    { { oblique[0], oblique[1], oblique[2] }, { oblique[0], oblique[1], oblique[2] } },
    { { 0.3, -0.7, 0.2 }, { -0.6, 1.4, -0.4 } },
    { { 0.0, 0.0, -1.0 }, { 0.0, std::nan(""), 0.0 } },
  };
  for (const Frame& f : frames)
  {
    vtkNew<vtkRenderer> renderer;
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 0);
    camera->SetFocalPoint(f.Focal);
    camera->SetViewUp(f.Up);
    double up[3];
    camera->GetViewUp(up);
    vtkNew<vtkInteractorStylePhysicalCamera> style;
    style->SetDefaultRenderer(renderer);
    ErrorCapture errors(style);
    style->SetDrivingTorque(0.0, 1.0, 0.0);
    EXPECT_FALSE(style->Advance(0.5));
    EXPECT_TRUE(errors.LastContains({ "degenerate pose" })) << errors.Last();
    double after[3];
    camera->GetViewUp(after);
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_TRUE(after[i] == up[i] || (std::isnan(after[i]) && std::isnan(up[i])));
    }
  }
}

// A camera that stays degenerate is reported once, not on every tick (an
// application at 60 Hz would log 60 errors a second); a new degenerate pose
// that the application sets is reported again, and a mended one is driven.
TEST(StyleBadInput, ADegenerateCameraIsReportedOncePerPose)
{
  vtkNew<vtkRenderer> renderer;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1.0, 1.0, 1.0);
  camera->SetFocalPoint(1.0, 1.0, 1.0);
  vtkNew<vtkInteractorStylePhysicalCamera> style;
  style->SetDefaultRenderer(renderer);
  ErrorCapture errors(style);
  style->SetDrivingForce(0.0, 0.0, -1.0);
  for (int tick = 0; tick < 10; ++tick)
  {
    EXPECT_FALSE(style->Advance(0.1));
  }
  EXPECT_EQ(errors.Count(), 1u);
  EXPECT_TRUE(errors.LastContains({ "degenerate pose" })) << errors.Last();
  camera->SetPosition(2.0, 2.0, 2.0);
  camera->SetFocalPoint(2.0, 2.0, 2.0);
  EXPECT_FALSE(style->Advance(0.1));
  EXPECT_FALSE(style->Advance(0.1));
  EXPECT_EQ(errors.Count(), 2u);
  camera->SetFocalPoint(2.0, 2.0, 1.0);
  EXPECT_TRUE(style->Advance(0.1));
  double position[3];
  camera->GetPosition(position);
  EXPECT_LT(position[2], 2.0) << "driven forward, along -z";
  EXPECT_EQ(errors.Count(), 2u);
  // Degenerate again after it was driven: reported again.
  camera->SetFocalPoint(camera->GetPosition());
  EXPECT_FALSE(style->Advance(0.1));
  EXPECT_EQ(errors.Count(), 3u);
}

// Forces beyond the bound are refused by the style; the largest ones and
// their sums with the keys stay bounded, and the camera finite.
TEST(StyleBadInput, OverflowingForcesAreRefusedOrBounded)
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkInteractorStylePhysicalCamera> style;
  style->SetDefaultRenderer(renderer);
  ErrorCapture errors(style);
  style->SetDrivingForce(1e308, 0, 0);
  EXPECT_TRUE(errors.LastContains({ "SetDrivingForce", "refused" })) << errors.Last();
  style->SetDrivingTorque(0, -1e31, 0);
  EXPECT_TRUE(errors.LastContains({ "SetDrivingTorque", "refused" })) << errors.Last();
  double force[3];
  style->GetDrivingForce(force);
  EXPECT_EQ(force[0], 0.0);
  style->GetParameters()->SetMass(1e-9);
  style->SetDrivingForce(1e30, 1e30, -1e30);
  ASSERT_TRUE(style->Advance(10.0));
  double p[3];
  renderer->GetActiveCamera()->GetPosition(p);
  for (double x : p)
  {
    EXPECT_TRUE(std::isfinite(x));
  }
}
