// SPDX-License-Identifier: BSD-3-Clause
// vtkPhysCamCameraPath and the core's rules for camera paths: recording,
// reading and writing both files bit for bit, playback at the poses' own
// times, thinning a long path to a track's keyframes, and every refusal
// named, the path left as it was.
#include "ErrorCapture.h"
#include "PhysCamCameraPath.h"
#include "TestFiles.h"
#include "vtkPhysCamCameraPath.h"

#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace
{
using physcam::testing::ReadText;
using physcam::testing::WriteText;

std::string Temporary(const std::string& name)
{
  return std::string(PHYSCAM_TEST_OUTPUT_DIR) + "/camera-path-" + name;
}

// A flight of n poses 0.1 s apart: forward along -z, turning about y, the
// values irrational enough that a rounding anywhere shows.
void Fly(vtkPhysCamCameraPath* path, int n)
{
  for (int i = 0; i < n; ++i)
  {
    const double t = 0.1 * i + 1.0 / 3.0;
    const double a = 0.05 * i;
    const double p[3] = { std::sin(a) * 7.1, 1.7 + 0.01 * i, -0.37 * i };
    const double f[3] = { p[0] - std::sin(a), p[1], p[2] - std::cos(a) };
    const double up[3] = { 0.0, 1.0, 0.0 };
    ASSERT_TRUE(path->AddPose(t, p, f, up, 30.0 + 0.01 * i)) << path->GetLastError();
  }
}

void ExpectSame(vtkPhysCamCameraPath* a, vtkPhysCamCameraPath* b)
{
  ASSERT_EQ(a->GetNumberOfPoses(), b->GetNumberOfPoses());
  for (vtkIdType i = 0; i < a->GetNumberOfPoses(); ++i)
  {
    double pa[3], pb[3], fa[3], fb[3], ua[3], ub[3];
    a->GetPosition(i, pa);
    b->GetPosition(i, pb);
    a->GetFocalPoint(i, fa);
    b->GetFocalPoint(i, fb);
    a->GetViewUp(i, ua);
    b->GetViewUp(i, ub);
    EXPECT_EQ(a->GetTime(i), b->GetTime(i));
    EXPECT_EQ(a->GetViewAngle(i), b->GetViewAngle(i));
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(pa[c], pb[c]) << "pose " << i;
      EXPECT_EQ(fa[c], fb[c]) << "pose " << i;
      EXPECT_EQ(ua[c], ub[c]) << "pose " << i;
    }
  }
}

// A .vtp of points with the arrays given.
void WritePolyline(const std::string& file, const std::vector<double>& times,
  const std::vector<double>& positions, bool directions = true)
{
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> time, direction;
  time->SetName("Time");
  direction->SetName("ViewDirection");
  direction->SetNumberOfComponents(3);
  for (std::size_t i = 0; i < times.size(); ++i)
  {
    points->InsertNextPoint(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    time->InsertNextValue(times[i]);
    direction->InsertNextTuple3(1.0, 0.0, 0.0);
  }
  data->SetPoints(points);
  data->GetPointData()->AddArray(time);
  if (directions)
  {
    data->GetPointData()->AddArray(direction);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(file.c_str());
  writer->SetDataModeToAscii();
  ASSERT_EQ(writer->Write(), 1);
}
} // namespace

TEST(CameraPath, ARecordedFlightIsWrittenAndReadBackBitForBitInBothFiles)
{
  vtkNew<vtkPhysCamCameraPath> flown;
  Fly(flown, 50);
  EXPECT_NEAR(flown->GetDuration(), 4.9, 1e-12);
  for (const char* name : { "round-trip.vtp", "round-trip.txt" })
  {
    ASSERT_TRUE(flown->WriteFile(Temporary(name).c_str())) << flown->GetLastError();
    vtkNew<vtkPhysCamCameraPath> read;
    ASSERT_TRUE(read->ReadFile(Temporary(name).c_str())) << read->GetLastError();
    ExpectSame(flown, read);
  }
}

TEST(CameraPath, PlaybackIsThePoseAtItsOwnTimeAndTheEndsBeyond)
{
  vtkNew<vtkPhysCamCameraPath> path;
  Fly(path, 20);
  vtkNew<vtkCamera> camera;
  for (vtkIdType i : { vtkIdType(0), vtkIdType(7), vtkIdType(19) })
  {
    ASSERT_TRUE(path->Interpolate(path->GetTime(i), camera));
    double expected[3];
    path->GetPosition(i, expected);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(camera->GetPosition()[c], expected[c]);
    }
  }
  // Between poses 3 and 4 the spline: between their positions along z
  // (the flight is straight and steady along it), not at either.
  ASSERT_TRUE(path->Interpolate(0.5 * (path->GetTime(3) + path->GetTime(4)), camera));
  double p3[3], p4[3];
  path->GetPosition(3, p3);
  path->GetPosition(4, p4);
  EXPECT_NEAR(camera->GetPosition()[2], 0.5 * (p3[2] + p4[2]), 1e-3);
  // Before the first pose, the first; after the last, the last.
  ASSERT_TRUE(path->Interpolate(-100.0, camera));
  path->GetPosition(0, p3);
  EXPECT_EQ(camera->GetPosition()[2], p3[2]);
  ASSERT_TRUE(path->Interpolate(1e5, camera));
  path->GetPosition(19, p4);
  EXPECT_EQ(camera->GetPosition()[2], p4[2]);
}

TEST(CameraPath, BadPosesAreRefusedByNameAndThePathStaysAsItWas)
{
  vtkNew<vtkPhysCamCameraPath> path;
  Fly(path, 3);
  ErrorCapture errors(path);
  const double p[3] = { 0, 0, 0 }, f[3] = { 0, 0, -1 }, up[3] = { 0, 1, 0 };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double bad[3] = { nan, 0, 0 };
  EXPECT_FALSE(path->AddPose(10.0, bad, f, up, 30.0));
  EXPECT_TRUE(errors.LastContains({ "pose 4", "not a finite number" }));
  // A time not after the last pose's (0.533...): refused, saying both.
  EXPECT_FALSE(path->AddPose(0.4, p, f, up, 30.0));
  EXPECT_TRUE(errors.LastContains({ "pose 4", "times must increase", "0.4 s", "0.533333333 s" }));
  EXPECT_FALSE(path->AddPose(10.0, p, p, up, 30.0));
  EXPECT_TRUE(errors.LastContains({ "focal point must differ" }));
  EXPECT_FALSE(path->AddPose(10.0, p, f, f, 30.0));
  EXPECT_TRUE(errors.LastContains({ "view up from the view direction" }));
  EXPECT_FALSE(path->AddPose(10.0, p, f, up, 180.0));
  EXPECT_TRUE(errors.LastContains({ "view angle" }));
  EXPECT_FALSE(path->AddPose(2e6, p, f, up, 30.0));
  EXPECT_TRUE(errors.LastContains({ "beyond 1000000 s" }));
  const double huge[3] = { 1e308, 1e308, 1e308 };
  EXPECT_FALSE(path->AddPose(10.0, p, huge, up, 30.0));
  EXPECT_EQ(path->GetNumberOfPoses(), 3);
}

TEST(CameraPath, FilesWithNanPosesOrTimesOutOfOrderAreRefusedByName)
{
  vtkNew<vtkPhysCamCameraPath> path;
  Fly(path, 4);
  ErrorCapture errors(path);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A polyline whose third point is NaN.
  WritePolyline(Temporary("nan.vtp"), { 0.0, 1.0, 2.0 }, { 0, 0, 0, 1, 0, 0, nan, 0, 0 });
  EXPECT_FALSE(path->ReadFile(Temporary("nan.vtp").c_str()));
  EXPECT_TRUE(errors.LastContains({ "nan.vtp", "pose 3", "not a finite number" }));
  // Times 0, 2, 1.
  WritePolyline(Temporary("order.vtp"), { 0.0, 2.0, 1.0 }, { 0, 0, 0, 1, 0, 0, 2, 0, 0 });
  EXPECT_FALSE(path->ReadFile(Temporary("order.vtp").c_str()));
  EXPECT_TRUE(
    errors.LastContains({ "order.vtp", "pose 3", "times must increase", "pose 2 is at 2 s" }));
  // The same in the text file.
  WriteText(Temporary("order.txt"),
    "physcam-camera-path 1\n0 0 0 0 0 0 -1 0 1 0 30\n2 0 0 1 0 0 -1 0 1 0 30\n"
    "1 0 0 2 0 0 -1 0 1 0 30\n");
  EXPECT_FALSE(path->ReadFile(Temporary("order.txt").c_str()));
  EXPECT_TRUE(errors.LastContains({ "order.txt", "line 4", "times must increase" }));
  WriteText(Temporary("nan.txt"), "physcam-camera-path 1\n0 0 0 0 0 0 -1 0 nan 0 30\n");
  EXPECT_FALSE(path->ReadFile(Temporary("nan.txt").c_str()));
  EXPECT_TRUE(errors.LastContains({ "nan.txt", "line 2", "not a finite number" }));
  // No Time array; no direction at all; arrays of the wrong size.
  WritePolyline(Temporary("no-direction.vtp"), { 0.0, 1.0 }, { 0, 0, 0, 1, 0, 0 }, false);
  EXPECT_FALSE(path->ReadFile(Temporary("no-direction.vtp").c_str()));
  EXPECT_TRUE(errors.LastContains({ "neither a \"ViewDirection\" nor a \"FocalPoint\"" }));
  WriteText(Temporary("junk.vtp"), "<VTKFile type=\"PolyData\"> not really");
  EXPECT_FALSE(path->ReadFile(Temporary("junk.vtp").c_str()));
  EXPECT_TRUE(errors.LastContains({ "junk.vtp", "holds no camera path" }));
  // What is not a regular file: refused at once, by what it is.
  const std::string fifo = Temporary("fifo.vtp");
  unlink(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(path->ReadFile(fifo.c_str()));
  EXPECT_TRUE(errors.LastContains({ "FIFO" }));
  unlink(fifo.c_str());
  EXPECT_FALSE(path->ReadFile("/dev/zero"));
  EXPECT_FALSE(path->ReadFile(Temporary("absent.vtp").c_str()));
  // Through it all the path is the one flown.
  EXPECT_EQ(path->GetNumberOfPoses(), 4);
}

TEST(CameraPath, AWalkthroughPathWithoutViewUpGetsTheWorldsUpSquareToTheView)
{
  // Looking along +x: the view up is +z. Looking straight down +z: +y.
  WritePolyline(Temporary("old.vtp"), { 0.0, 1.0 }, { 0, 0, 0, 1, 0, 0 });
  vtkNew<vtkPhysCamCameraPath> path;
  ASSERT_TRUE(path->ReadFile(Temporary("old.vtp").c_str())) << path->GetLastError();
  double up[3], focal[3];
  path->GetViewUp(1, up);
  path->GetFocalPoint(1, focal);
  EXPECT_EQ(up[0], 0.0);
  EXPECT_EQ(up[2], 1.0);
  EXPECT_EQ(focal[0], 2.0); // a unit along the direction
  EXPECT_EQ(path->GetViewAngle(0), 30.0);
}

TEST(CameraPath, WritingRefusesAReadOnlyFileAndWritesThroughALink)
{
  vtkNew<vtkPhysCamCameraPath> path;
  Fly(path, 5);
  ErrorCapture errors(path);
  const std::string locked = Temporary("read-only.vtp");
  chmod(locked.c_str(), 0600);
  WriteText(locked, "the user's");
  chmod(locked.c_str(), 0400);
  EXPECT_FALSE(path->WriteFile(locked.c_str()));
  EXPECT_EQ(ReadText(locked), "the user's");
  chmod(locked.c_str(), 0600);
  const std::string target = Temporary("target.txt");
  const std::string link = Temporary("link.txt");
  unlink(link.c_str());
  WriteText(target, "old");
  ASSERT_EQ(symlink(target.c_str(), link.c_str()), 0);
  ASSERT_TRUE(path->WriteFile(link.c_str())) << path->GetLastError();
  struct stat info;
  ASSERT_EQ(lstat(link.c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode));
  EXPECT_EQ(ReadText(target).rfind("physcam-camera-path 1\n", 0), 0u);
  EXPECT_FALSE(path->WriteFile(Temporary("path.json").c_str()));
  EXPECT_TRUE(errors.LastContains({ "neither .vtp nor .txt" }));
  vtkNew<vtkPhysCamCameraPath> empty;
  ErrorCapture emptyErrors(empty);
  EXPECT_FALSE(empty->WriteFile(Temporary("empty.vtp").c_str()));
  EXPECT_TRUE(emptyErrors.LastContains({ "no poses" }));
}

TEST(CameraPath, AMillionPosesAreThinnedToATracksThousandFlownPoses)
{
  // The core's rule: first, last, every k-th, k the smallest stride that
  // keeps the count within the maximum: for 10^6 poses and 1000 keyframes,
  // k = ceil(999999 / 999) = 1001 and 999 + 1 keyframes.
  const std::vector<std::size_t> kept = physcam::ThinCameraPath(1000000, 1000);
  ASSERT_EQ(kept.size(), 1000u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept[1], 1001u);
  EXPECT_EQ(kept.back(), 999999u);
  EXPECT_EQ(physcam::ThinCameraPath(1000, 1000).size(), 1000u);
  EXPECT_EQ(physcam::ThinCameraPath(1001, 1000).size(), 501u); // stride 2: 0, 2, ..., 1000
  EXPECT_EQ(physcam::ThinCameraPath(0, 1000).size(), 0u);
  EXPECT_EQ(physcam::ThinCameraPath(5, 0).size(), 2u);

  vtkNew<vtkPhysCamCameraPath> path;
  Fly(path, 3000);
  vtkNew<vtkPhysCamCameraPath> original;
  original->SetPoses(path->GetPoses());
  const vtkIdType maximum = vtkPhysCamCameraPath::GetMaximumNumberOfTrackKeyframes();
  EXPECT_EQ(maximum, 1000);
  const vtkIdType count = path->GetNumberOfThinnedPoses(maximum);
  EXPECT_LE(count, maximum);
  EXPECT_EQ(path->Thin(maximum), count);
  // Each kept pose is a flown one, at its own time.
  for (vtkIdType k = 0; k < count; ++k)
  {
    const vtkIdType from = original->GetThinnedIndex(maximum, k);
    EXPECT_EQ(path->GetTime(k), original->GetTime(from));
  }
  EXPECT_EQ(path->GetTime(count - 1), original->GetTime(2999));
}

TEST(CameraPath, APathOfMoreThanAMillionPosesIsRefused)
{
  std::vector<physcam::CameraPose> poses(physcam::MaxCameraPathPoses + 1);
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    poses[i].Time = 1e-3 * static_cast<double>(i);
  }
  EXPECT_NE(physcam::CheckCameraPath(poses).find("more than the 1000000"), std::string::npos);
  poses.pop_back();
  EXPECT_EQ(physcam::CheckCameraPath(poses), "");
}
