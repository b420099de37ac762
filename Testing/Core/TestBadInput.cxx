// SPDX-License-Identifier: BSD-3-Clause
// Bad input at the core, as an adversary gives it: special and huge files,
// full disks, read-only files and symbolic links, two processes at once;
// parameters at the edges of their ranges (denormals included), inputs that
// would overflow the state, splits of time, degenerate directions; meshes
// that name points they do not have.
#include "BruteForceDistance.h"
#include "PhysCamDistanceField.h"
#include "PhysCamFiles.h"
#include "PhysCamMemory.h"
#include "PhysCamModel.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace physcam;
namespace files = physcam::files;

namespace
{
// A fresh folder of this test's own under the system's temporary folder.
std::string Folder(const std::string& name)
{
  const std::string folder = "/tmp/physcam-core-" + std::to_string(getpid()) + "-" + name;
  const std::string command = "rm -rf '" + folder + "'";
  EXPECT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(mkdir(folder.c_str(), 0755), 0);
  return folder;
}

const auto& Read = physcam::testing::ReadText;
const auto& Write = physcam::testing::WriteText;

// Every name in folder, hidden ones too (not . and ..).
std::vector<std::string> Names(const std::string& folder)
{
  std::vector<std::string> names;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (dirent* e = readdir(dir))
    {
      const std::string n = e->d_name;
      if (n != "." && n != "..")
      {
        names.push_back(n);
      }
    }
    closedir(dir);
  }
  std::sort(names.begin(), names.end());
  return names;
}

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string Save(const std::vector<std::pair<std::string, std::string>>& set)
{
  files::FileSet files;
  for (const auto& f : set)
  {
    const std::string error = files.AddContents(f.first, f.second);
    if (!error.empty())
    {
      return error;
    }
  }
  return files.Commit();
}
} // namespace

//------------------------------------------------------------------------------
// Only regular files are read, at once and within a limit.
TEST(Files, SpecialAndHugeFilesAreRefusedAtOnce)
{
  const std::string folder = Folder("special");
  const std::string fifo = folder + "/fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string huge = folder + "/huge";
  Write(huge, "x");
  ASSERT_EQ(truncate(huge.c_str(), (16 << 20) + 1), 0); // sparse
  const std::pair<std::string, std::string> cases[] = {
    { fifo, "is a FIFO (named pipe), not a regular file" },
    { "/dev/zero", "is a character device, not a regular file" },
    { "/dev/urandom", "is a character device, not a regular file" },
    { folder, "is a folder, not a regular file" },
    { huge,
      "is 16 MiB (16777217 bytes), more than 16 MiB (16777216 bytes), the limit for a test file" },
    { folder + "/missing", "no such file or directory" },
  };
  for (const auto& c : cases)
  {
    std::string text = "previous";
    const auto start = std::chrono::steady_clock::now();
    const std::string error = files::ReadRegularFile(c.first, 16 << 20, "a test file", text);
    EXPECT_LT(SecondsSince(start), 1.0) << c.first;
    EXPECT_NE(error.find(c.second), std::string::npos) << error;
    EXPECT_NE(error.find(c.first), std::string::npos) << error;
    EXPECT_TRUE(text.empty());
    EXPECT_NE(files::CheckRegularFile(c.first, 16 << 20, "a test file").find(c.second),
      std::string::npos)
      << c.first;
  }
  // Through a symbolic link, a regular file reads as itself; a loop of links is named.
  Write(folder + "/real", "contents");
  ASSERT_EQ(symlink("real", (folder + "/link").c_str()), 0);
  std::string text;
  EXPECT_EQ(files::ReadRegularFile(folder + "/link", 100, "a test file", text), "");
  EXPECT_EQ(text, "contents");
  ASSERT_EQ(symlink("loop-b", (folder + "/loop-a").c_str()), 0);
  ASSERT_EQ(symlink("loop-a", (folder + "/loop-b").c_str()), 0);
  std::string error;
  EXPECT_EQ(files::ResolveLinks(folder + "/loop-a", error), "");
  EXPECT_NE(error.find("loop of symbolic links"), std::string::npos) << error;
}

// A full disk (here: the file-size limit of the process, which fails writes
// as a full disk does) leaves every file of the set as it was.
TEST(Files, AFullDiskLeavesThePreviousSet)
{
  const std::string folder = Folder("full");
  const std::string a = folder + "/set.json";
  const std::string b = folder + "/set.field.vti";
  ASSERT_EQ(Save({ { a, "previous a" }, { b, "previous b" } }), "");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{ 4096, 4096 };
    setrlimit(RLIMIT_FSIZE, &limit);
    const std::string error = Save({ { a, "new a" }, { b, std::string(100000, 'b') } });
    _exit(error.find("cannot write '" + b + "'") != std::string::npos ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the failed save did not name the file it could not write";
  EXPECT_EQ(Read(a), "previous a");
  EXPECT_EQ(Read(b), "previous b");
  EXPECT_EQ(Names(folder), (std::vector<std::string>{ "set.field.vti", "set.json" }))
    << "no temporary file is left behind";
}

// The temporary files have unique hidden names: a user's NAME.tmp (or any
// other file) is never touched, and none is left after a save.
TEST(Files, UsersFilesBesideOursAreNeverTouched)
{
  const std::string folder = Folder("beside");
  const std::string target = folder + "/p.json";
  for (const char* name : { "p.json.tmp", ".p.json.tmp", "p.json~", ".p.json.partial-XXXXXX" })
  {
    Write(folder + "/" + name, std::string("the user's ") + name);
  }
  ASSERT_EQ(Save({ { target, "ours" } }), "");
  ASSERT_EQ(Save({ { target, "ours again" } }), "");
  EXPECT_EQ(Read(target), "ours again");
  for (const char* name : { "p.json.tmp", ".p.json.tmp", "p.json~", ".p.json.partial-XXXXXX" })
  {
    EXPECT_EQ(Read(folder + "/" + name), std::string("the user's ") + name);
  }
  EXPECT_EQ(Names(folder).size(), 5u) << "no temporary file is left behind";
}

// A read-only file is refused and stays as it is; a replaced file keeps its
// mode; a symbolic link is written through and stays a link; a folder or a
// FIFO in the target's place is refused.
TEST(Files, ReadOnlyFilesModesAndLinksAreHonoured)
{
  const std::string folder = Folder("modes");
  const std::string locked = folder + "/locked.json";
  Write(locked, "keep me");
  ASSERT_EQ(chmod(locked.c_str(), 0444), 0);
  const std::string error = Save({ { locked, "replaced" } });
  EXPECT_NE(error.find("is read-only"), std::string::npos) << error;
  EXPECT_EQ(Read(locked), "keep me");
  struct stat info;
  ASSERT_EQ(stat(locked.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0444u);

  const std::string shared = folder + "/shared.json";
  Write(shared, "old");
  ASSERT_EQ(chmod(shared.c_str(), 0640), 0);
  ASSERT_EQ(Save({ { shared, "new" } }), "");
  ASSERT_EQ(stat(shared.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0640u);
  EXPECT_EQ(Read(shared), "new");

  ASSERT_EQ(mkdir((folder + "/elsewhere").c_str(), 0755), 0);
  const std::string real = folder + "/elsewhere/real.json";
  Write(real, "old");
  const std::string link = folder + "/link.json";
  ASSERT_EQ(symlink("elsewhere/real.json", link.c_str()), 0);
  ASSERT_EQ(Save({ { link, "through the link" } }), "");
  ASSERT_EQ(lstat(link.c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode)) << "the link was replaced by a file";
  EXPECT_EQ(Read(real), "through the link");
  // A dangling link: its target is created.
  const std::string dangling = folder + "/dangling.json";
  ASSERT_EQ(symlink("elsewhere/new.json", dangling.c_str()), 0);
  ASSERT_EQ(Save({ { dangling, "created" } }), "");
  EXPECT_EQ(Read(folder + "/elsewhere/new.json"), "created");

  const std::string fifo = folder + "/fifo.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& target : { fifo, folder + "/elsewhere" })
  {
    const std::string refused = Save({ { target, "x" } });
    EXPECT_NE(refused.find("not a regular file"), std::string::npos) << refused;
  }
  EXPECT_NE(Save({ { folder + "/no-such-folder/p.json", "x" } }).find("cannot write"),
    std::string::npos);
}

// Two processes save the same set again and again while a third reads it
// under the shared lock: every read sees one whole save, never half of two.
TEST(Files, TwoProcessesAtOnceNeverTearTheSet)
{
  const std::string folder = Folder("concurrent");
  const std::string a = folder + "/pair.json";
  const std::string b = folder + "/pair.field.vti";
  ASSERT_EQ(Save({ { a, "start" }, { b, "start" } }), "");
  pid_t writers[2];
  for (int w = 0; w < 2; ++w)
  {
    writers[w] = fork();
    ASSERT_GE(writers[w], 0);
    if (writers[w] == 0)
    {
      int failures = 0;
      for (int i = 0; i < 150; ++i)
      {
        const std::string text = "writer " + std::to_string(w) + " save " + std::to_string(i);
        failures += Save({ { a, text }, { b, text } }).empty() ? 0 : 1;
      }
      _exit(failures);
    }
  }
  int torn = 0;
  int reads = 0;
  for (bool running = true; running;)
  {
    files::FolderLock lock;
    ASSERT_EQ(lock.Acquire(folder, false), "");
    const std::string first = Read(a);
    const std::string second = Read(b);
    lock.Release();
    torn += first == second ? 0 : 1;
    ++reads;
    running = false;
    for (pid_t w : writers)
    {
      running = running || waitpid(w, nullptr, WNOHANG) == 0;
    }
  }
  for (pid_t w : writers)
  {
    int status = 0;
    waitpid(w, &status, 0);
    EXPECT_TRUE(!WIFEXITED(status) || WEXITSTATUS(status) == 0)
      << "a save failed while another process saved";
  }
  EXPECT_EQ(torn, 0) << "of " << reads << " reads";
  EXPECT_EQ(Read(a), Read(b));
  EXPECT_EQ(Names(folder).size(), 2u) << "no temporary file is left behind";
}

TEST(Memory, AGridBeyondTheMachineIsRefusedWithItsSize)
{
  EXPECT_GT(AvailableMemoryBytes(), 1u << 20);
  EXPECT_EQ(CheckMemory(1 << 20, "a small grid"), "");
  const std::string refused = CheckMemory(std::uint64_t(206158430208), "a grid of 2048³ points");
  EXPECT_NE(refused.find("a grid of 2048³ points needs 192 GiB, more than the"), std::string::npos)
    << refused;
}

//------------------------------------------------------------------------------
// Every parameter at the edges of its accepted range, denormals included:
// the closed forms hold (the state stays finite, and a negligible spring acts
// as none), whatever the force.
namespace
{
ModelParameters Moderate()
{
  ModelParameters p;
  p.Mass = 2.0;
  p.ViscousFriction = { 1.0, 1.0, 1.0 };
  p.AngularViscousFriction = { 1.0, 1.0, 1.0 };
  p.ThresholdForce = { 0.1, 0.1, 0.1 };
  p.ThresholdVelocity = { 0.01, 0.01, 0.01 };
  p.StaticStiffness = { 5.0, 5.0, 5.0 };
  p.StaticDamping = { 1.0, 1.0, 1.0 };
  p.ThresholdTorque = { 0.1, 0.1, 0.1 };
  p.ThresholdAngularVelocity = { 0.01, 0.01, 0.01 };
  p.AngularStaticStiffness = { 5.0, 5.0, 5.0 };
  p.AngularStaticDamping = { 1.0, 1.0, 1.0 };
  return p;
}

bool StateIsFinite(const Model& m)
{
  const Quat& q = m.GetOrientation();
  return IsFinite(m.GetPosition()) && IsFinite(m.GetLinearVelocity()) &&
    IsFinite(m.GetAngularVelocity()) && std::isfinite(q.w) && std::isfinite(q.x) &&
    std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(m.GetKineticEnergy()) &&
    std::isfinite(m.GetPotentialEnergy());
}
} // namespace

TEST(EdgeValues, EveryParameterAtItsRangeEdgesKeepsTheStateFinite)
{
  using L = ParameterLimits;
  const double tiny[] = { 0.0, std::numeric_limits<double>::denorm_min(), 1e-310, DBL_MIN, 1e-300,
    1e-12 };
  struct Axis
  {
    const char* Name;
    Vec3 ModelParameters::*Member;
    double Max;
  };
  const Axis axes[] = {
    { "ViscousFriction", &ModelParameters::ViscousFriction, L::MaxCoefficient },
    { "ThresholdForce", &ModelParameters::ThresholdForce, L::MaxThreshold },
    { "ThresholdVelocity", &ModelParameters::ThresholdVelocity, L::MaxThreshold },
    { "StaticDamping", &ModelParameters::StaticDamping, L::MaxCoefficient },
    { "StaticStiffness", &ModelParameters::StaticStiffness, L::MaxCoefficient },
    { "AngularViscousFriction", &ModelParameters::AngularViscousFriction, L::MaxCoefficient },
    { "ThresholdTorque", &ModelParameters::ThresholdTorque, L::MaxThreshold },
    { "ThresholdAngularVelocity", &ModelParameters::ThresholdAngularVelocity, L::MaxThreshold },
    { "AngularStaticDamping", &ModelParameters::AngularStaticDamping, L::MaxCoefficient },
    { "AngularStaticStiffness", &ModelParameters::AngularStaticStiffness, L::MaxCoefficient },
  };
  // Forces below and above the thresholds, and the largest accepted.
  const double forces[] = { 0.0, 0.05, 3.0, L::MaxInput };
  for (const Axis& a : axes)
  {
    std::vector<double> values(std::begin(tiny), std::end(tiny));
    values.push_back(a.Max);
    values.push_back(std::nextafter(a.Max, 0.0));
    for (double v : values)
    {
      for (double mass : { L::MinMass, 1.0, L::MaxMass })
      {
        for (double h : { L::MinTimeStep, 1.0 / 240.0, L::MaxTimeStep })
        {
          ModelParameters p = Moderate();
          p.Mass = mass;
          p.Inertia = Mat3::Diagonal({ mass, mass, mass });
          p.TimeStep = h;
          (p.*(a.Member)) = { v, v, v };
          Model m;
          ASSERT_EQ(m.SetParameters(p), "") << a.Name << " = " << v;
          for (double f : forces)
          {
            ASSERT_TRUE(m.SetDrivingForce({ f, -0.5 * f, 0.25 * f }));
            ASSERT_TRUE(m.SetDrivingTorque({ 0.25 * f, f, -0.5 * f }));
            for (int i = 0; i < 40; ++i)
            {
              m.Step();
            }
            ASSERT_TRUE(StateIsFinite(m))
              << a.Name << " = " << v << ", mass " << mass << ", h " << h << ", force " << f;
          }
          // Released: back to rest without leaving the range.
          m.SetDrivingForce({});
          m.SetDrivingTorque({});
          for (int i = 0; i < 40; ++i)
          {
            m.Step();
          }
          ASSERT_TRUE(StateIsFinite(m)) << a.Name << " = " << v;
          EXPECT_EQ(m.GetOverflowCount(), 0) << a.Name << " = " << v;
        }
      }
    }
  }
}

// The spring step against a reference integrated in long double with
// classical Runge-Kutta on 20 000 substeps (error ~ (h/20000)^4, far below
// 1e-12): every branch of SpringAxisStep (under-, over- and critically
// damped, a spring too weak to act within a step, denormal stiffness, strong
// damping) agrees to 1e-9 of the motion's scale.
TEST(EdgeValues, SpringStepHoldsOnItsWholeRange)
{
  const double h = 1.0 / 240.0;
  const double m = 1.3;
  struct Case
  {
    double Damping;
    double Stiffness;
  } cases[] = { { 0.0, 5.0 }, { 1.0, 5.0 }, { 2.0 * std::sqrt(5.0 * m), 5.0 }, { 50.0, 5.0 },
    { 0.0, 1e-310 }, { 1.0, 1e-310 }, { 0.0, 1e-12 }, { 1e-3, 1e-9 }, { 1e6, 1e-6 },
    { 1e6, 1e6 }, { 1e-310, 1e-310 }, { 0.0, 1e6 }, { 3.0, 1e-2 }, { 400.0, 0.3 } };
  for (const Case& c : cases)
  {
    for (const auto& start : { std::array<double, 3>{ 0.0, 0.0, 1.0 },
           std::array<double, 3>{ 0.2, -0.3, 0.0 }, std::array<double, 3>{ 1e-3, 2.0, -4.0 } })
    {
      const double s0 = start[0], v0 = start[1], f = start[2];
      const AxisStep r = SpringAxisStep(s0, v0, f, m, c.Damping, c.Stiffness, h);
      // Reference: d/dt (s, v) = (v, (F - c·v - k·s)/m).
      long double s = s0, v = v0;
      const int n = 20000;
      const long double dt = static_cast<long double>(h) / n;
      auto acc = [&](long double ss, long double vv)
      { return (static_cast<long double>(f) - c.Damping * vv - c.Stiffness * ss) / m; };
      for (int i = 0; i < n; ++i)
      {
        const long double k1s = v, k1v = acc(s, v);
        const long double k2s = v + 0.5L * dt * k1v, k2v = acc(s + 0.5L * dt * k1s, v + 0.5L * dt * k1v);
        const long double k3s = v + 0.5L * dt * k2v, k3v = acc(s + 0.5L * dt * k2s, v + 0.5L * dt * k2v);
        const long double k4s = v + dt * k3v, k4v = acc(s + dt * k3s, v + dt * k3v);
        s += dt / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      }
      const double scale = std::fabs(v0) + std::fabs(f) / m * h + std::fabs(s0) / h + 1e-300;
      EXPECT_NEAR(r.Velocity, static_cast<double>(v), 1e-9 * scale)
        << "c " << c.Damping << " k " << c.Stiffness << " s0 " << s0;
      EXPECT_NEAR(r.Displacement, static_cast<double>(s - s0), 1e-9 * scale * h)
        << "c " << c.Damping << " k " << c.Stiffness << " s0 " << s0;
    }
  }
}

// A force or torque that would overflow the state is refused, the largest
// accepted one keeps it finite for the longest Advance, and velocities set
// beyond the bound are refused.
TEST(EdgeValues, OverflowingInputsAreRefusedOrBounded)
{
  using L = ParameterLimits;
  Model m;
  ModelParameters p;
  p.Mass = L::MinMass;
  p.Inertia = Mat3::Diagonal({ L::MinMass, L::MinMass, L::MinMass });
  ASSERT_EQ(m.SetParameters(p), "");
  EXPECT_FALSE(m.SetDrivingForce({ 1e308, 0, 0 }));
  EXPECT_FALSE(m.SetDrivingTorque({ 0, -1e31, 0 }));
  EXPECT_FALSE(m.SetLinearVelocity({ 0, 0, 1e300 }));
  EXPECT_FALSE(m.SetAngularVelocity({ 1e31, 0, 0 }));
  EXPECT_EQ(m.GetDrivingForce().x, 0.0);
  ASSERT_TRUE(m.SetDrivingForce({ L::MaxInput, -L::MaxInput, L::MaxInput }));
  ASSERT_TRUE(m.SetDrivingTorque({ L::MaxInput, L::MaxInput, -L::MaxInput }));
  ASSERT_TRUE(m.SetLinearVelocity({ L::MaxInput, 0, 0 }));
  ASSERT_GT(m.Advance(L::MaxAdvanceSeconds), 0);
  EXPECT_TRUE(StateIsFinite(m));
  // x ≈ a·t²/2 = (1e30 / 1e-9)·3600² / 2 ≈ 6.5e45 m: far inside the doubles.
  EXPECT_GT(std::fabs(m.GetPosition().x), 1e45);
  EXPECT_EQ(m.GetOverflowCount(), 0);
}

// Any split of the same total time takes the same steps, bit for bit:
// 600 s in one call, in 600 calls of 1 s, in 36 000 frames of 1/60 s and in
// 86 400 frames of 1/144 s.
TEST(EdgeValues, AnySplitOfTheSameTimeTakesTheSameSteps)
{
  auto run = [](double frame, int frames)
  {
    Model m;
    ModelParameters p = Moderate();
    m.SetParameters(p);
    m.SetDrivingForce({ 0.3, 0.0, -1.0 });
    m.SetDrivingTorque({ 0.0, 0.2, 0.0 });
    long long steps = 0;
    for (int i = 0; i < frames; ++i)
    {
      steps += m.Advance(frame);
    }
    return std::make_pair(steps, m);
  };
  const auto whole = run(600.0, 1);
  EXPECT_EQ(whole.first, 144000);
  for (const auto& split : { run(1.0, 600), run(1.0 / 60.0, 36000), run(1.0 / 144.0, 86400) })
  {
    EXPECT_EQ(split.first, 144000);
    const Vec3 a = whole.second.GetPosition();
    const Vec3 b = split.second.GetPosition();
    EXPECT_EQ(std::memcmp(&a, &b, sizeof(Vec3)), 0);
    const Quat qa = whole.second.GetOrientation();
    const Quat qb = split.second.GetOrientation();
    EXPECT_EQ(std::memcmp(&qa, &qb, sizeof(Quat)), 0);
  }
  EXPECT_EQ(Model::StepTicks(1.0 / 240.0), 2940000);
  EXPECT_EQ(Model::SecondsToTicks(1.0 / 144.0), 4900000);
}

// World up: any finite direction, however tiny or huge; the zero vector and
// a component that is not finite are refused, each by name.
TEST(EdgeValues, WorldUpAnyFiniteDirection)
{
  for (const Vec3& up : { Vec3{ 0.0, 1e-300, 0.0 }, Vec3{ 0.0, 0.0, 5e-324 },
         Vec3{ 1e300, 1e300, 0.0 }, Vec3{ -1e-310, 0.0, 1e-310 } })
  {
    ModelParameters p;
    p.WorldUp = up;
    Model m;
    ASSERT_EQ(m.SetParameters(p), "") << up.x << " " << up.y << " " << up.z;
    EXPECT_NEAR(Norm(m.GetParameters().WorldUp), 1.0, 1e-15);
  }
  ModelParameters p;
  p.WorldUp = { 0.0, 0.0, 0.0 };
  EXPECT_NE(ValidateParameters(p).find("is the zero vector"), std::string::npos)
    << ValidateParameters(p);
  p.WorldUp = { 0.0, std::nan(""), 1.0 };
  EXPECT_NE(ValidateParameters(p).find("not finite"), std::string::npos);
}

//------------------------------------------------------------------------------
namespace
{

// Checks field against brute force: exact (to float rounding) where the
// distance is within r = half a cell diagonal, within r elsewhere.
void ExpectTheBound(const TriangleMesh& mesh, const Grid& grid, const std::vector<float>& field)
{
  const double r = 0.5 * Norm(grid.Spacing);
  for (int k = 0; k < grid.Dimensions[2]; ++k)
  {
    for (int j = 0; j < grid.Dimensions[1]; ++j)
    {
      for (int i = 0; i < grid.Dimensions[0]; ++i)
      {
        const Vec3 p{ grid.Origin.x + i * grid.Spacing.x, grid.Origin.y + j * grid.Spacing.y,
          grid.Origin.z + k * grid.Spacing.z };
        const double exact = BruteForceDistance(mesh, p);
        const double d = field[(static_cast<size_t>(k) * grid.Dimensions[1] + j) * grid.Dimensions[0] + i];
        if (exact <= r)
        {
          ASSERT_NEAR(d, exact, 1e-6 * (1.0 + exact)) << i << " " << j << " " << k;
        }
        else
        {
          ASSERT_LE(std::fabs(d - exact), r * (1.0 + 1e-6)) << i << " " << j << " " << k;
        }
      }
    }
  }
}
} // namespace

// One triangle (the mesh that crashed), slivers across the grid's axes (cut
// into pieces), and a triangle that names a point the mesh does not have.
TEST(DistanceField, OneTriangleSliversAndBadIds)
{
  Grid grid;
  grid.Dimensions[0] = 17;
  grid.Dimensions[1] = 13;
  grid.Dimensions[2] = 11;
  grid.Origin = { -1.1, -1.2, -0.7 };
  grid.Spacing = { 0.15, 0.2, 0.13 };
  TriangleMesh one;
  one.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0.2 } };
  one.Triangles = { { 0, 1, 2 } };
  for (int threads : { 1, 2, 5 })
  {
    std::vector<float> field;
    ASSERT_TRUE(ComputeDistanceField(one, grid, field, nullptr, threads));
    ExpectTheBound(one, grid, field);
  }
  // A fan of long slivers from the centre to a wavy rim.
  TriangleMesh fan;
  fan.Points.push_back({ 0.1, 0.05, 0.0 });
  const int rim = 300;
  for (int n = 0; n < rim; ++n)
  {
    const double a = 2.0 * 3.14159265358979 * n / rim;
    fan.Points.push_back({ std::cos(a), std::sin(a), 0.4 * std::sin(5 * a) });
  }
  for (int n = 0; n < rim; ++n)
  {
    fan.Triangles.push_back({ 0, 1 + n, 1 + (n + 1) % rim });
  }
  std::vector<float> field;
  ASSERT_TRUE(ComputeDistanceField(fan, grid, field, nullptr, 2));
  ExpectTheBound(fan, grid, field);

  TriangleMesh bad = one;
  bad.Triangles.push_back({ 0, 2, 7 });
  EXPECT_EQ(ValidateMesh(bad), "triangle 1 names point 7, but the mesh has 3 points");
  bad.Triangles.back() = { -1, 0, 1 };
  EXPECT_NE(ValidateMesh(bad).find("names point -1"), std::string::npos);
  EXPECT_FALSE(ComputeDistanceField(bad, grid, field));
  EXPECT_TRUE(field.empty());

  // A corner at NaN or infinity: every distance to its triangle would be NaN,
  // which no comparison takes, and the field would say nothing is near.
  for (double wrong : { std::nan(""), std::numeric_limits<double>::infinity() })
  {
    TriangleMesh corner = one;
    corner.Points.push_back({ 0.5, wrong, 0.5 });
    corner.Triangles.push_back({ 0, 1, 3 });
    EXPECT_NE(ValidateMesh(corner).find("triangle 1 has a corner, point 3, at 0.5 "),
      std::string::npos)
      << ValidateMesh(corner);
    EXPECT_NE(ValidateMesh(corner).find("not a finite place"), std::string::npos);
    EXPECT_FALSE(ComputeDistanceField(corner, grid, field));
    EXPECT_TRUE(field.empty());
  }
  // A point that no triangle uses may be anything.
  TriangleMesh unused = one;
  unused.Points.push_back({ std::nan(""), 0.0, 0.0 });
  EXPECT_EQ(ValidateMesh(unused), "");
}
