// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamCameraPath.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace physcam
{
namespace
{
double Length(const double v[3])
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

std::string Seconds(double t)
{
  char text[48];
  std::snprintf(text, sizeof(text), "%.9g s", t);
  return text;
}
std::string ParseLines(
  const std::string& text, const std::string& name, std::vector<CameraPose>& poses)
{
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "physcam-camera-path 1")
  {
    return "'" + name +
      "' line 1: not a camera path (it must start with \"physcam-camera-path 1\")";
  }
  int number = 1;
  while (std::getline(in, line))
  {
    ++number;
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    std::istringstream fields(line);
    CameraPose p;
    double* values[11] = { &p.Time, &p.Position[0], &p.Position[1], &p.Position[2],
      &p.FocalPoint[0], &p.FocalPoint[1], &p.FocalPoint[2], &p.ViewUp[0], &p.ViewUp[1],
      &p.ViewUp[2], &p.ViewAngle };
    for (double* v : values)
    {
      std::string word;
      char* end = nullptr;
      if (!(fields >> word) || (*v = std::strtod(word.c_str(), &end), *end != '\0'))
      {
        return "'" + name + "' line " + std::to_string(number) +
          ": a keyframe is 11 numbers (time, position, focal point, view up, view angle)";
      }
    }
    std::string extra;
    if (fields >> extra)
    {
      return "'" + name + "' line " + std::to_string(number) + ": more than 11 numbers";
    }
    const std::string bad = CheckCameraPose(p);
    if (!bad.empty())
    {
      return "'" + name + "' line " + std::to_string(number) + ": " + bad;
    }
    if (!poses.empty() && p.Time <= poses.back().Time)
    {
      return "'" + name + "' line " + std::to_string(number) + ": times must increase";
    }
    poses.push_back(p);
    if (poses.size() > MaxCameraPathPoses)
    {
      poses.clear();
      return "'" + name + "' holds more than the " + std::to_string(MaxCameraPathPoses) +
        " poses a path may have";
    }
  }
  if (poses.empty())
  {
    return "'" + name + "' has no keyframes";
  }
  return "";
}
} // namespace

void ViewDirection(const CameraPose& pose, double direction[3])
{
  for (int i = 0; i < 3; ++i)
  {
    direction[i] = pose.FocalPoint[i] - pose.Position[i];
  }
}

double AngleBetween(const double a[3], const double b[3])
{
  const double na = Length(a);
  const double nb = Length(b);
  if (!(na > 0.0) || !(nb > 0.0))
  {
    return 0.0;
  }
  const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (na * nb);
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / 3.14159265358979323846;
}

std::string CheckCameraPose(const CameraPose& p)
{
  const double values[11] = { p.Time, p.Position[0], p.Position[1], p.Position[2], p.FocalPoint[0],
    p.FocalPoint[1], p.FocalPoint[2], p.ViewUp[0], p.ViewUp[1], p.ViewUp[2], p.ViewAngle };
  if (!std::all_of(values, values + 11, [](double v) { return std::isfinite(v); }))
  {
    return "a value is not a finite number";
  }
  double d[3];
  ViewDirection(p, d);
  // Lengths that overflow (components near the largest double) are no
  // direction either.
  const double angle = AngleBetween(d, p.ViewUp);
  if (!(Length(d) > 0.0) || !std::isfinite(Length(d)) || !(Length(p.ViewUp) > 0.0) ||
    !std::isfinite(Length(p.ViewUp)) || angle < 1e-3 || angle > 180.0 - 1e-3)
  {
    return "the focal point must differ from the position and the view up from the view direction";
  }
  if (std::fabs(p.Time) > MaxCameraPathSeconds)
  {
    return "the time is beyond " + std::to_string(static_cast<long long>(MaxCameraPathSeconds)) +
      " s";
  }
  if (!(p.ViewAngle > 0.0 && p.ViewAngle < 180.0))
  {
    return "the view angle must be within (0, 180) degrees";
  }
  return "";
}

std::string CheckCameraPath(const std::vector<CameraPose>& poses)
{
  if (poses.size() > MaxCameraPathPoses)
  {
    return "a path of " + std::to_string(poses.size()) + " poses is more than the " +
      std::to_string(MaxCameraPathPoses) + " a path holds";
  }
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    const std::string bad = CheckCameraPose(poses[i]);
    const std::string name = "pose " + std::to_string(i + 1);
    if (!bad.empty())
    {
      return name + ": " + bad;
    }
    if (i > 0 && !(poses[i].Time > poses[i - 1].Time))
    {
      return name + " (t = " + Seconds(poses[i].Time) + "): times must increase (pose " +
        std::to_string(i) + " is at " + Seconds(poses[i - 1].Time) + ")";
    }
  }
  return "";
}

std::string ParseCameraPathText(
  const std::string& text, const std::string& name, std::vector<CameraPose>& poses)
{
  poses.clear();
  const std::string bad = ParseLines(text, name, poses);
  if (!bad.empty())
  {
    poses.clear();
  }
  return bad;
}

std::string FormatCameraPathText(const std::vector<CameraPose>& poses)
{
  std::string text = "physcam-camera-path 1\n# time px py pz fx fy fz ux uy uz view-angle\n";
  char line[512];
  for (const CameraPose& p : poses)
  {
    std::snprintf(line, sizeof(line),
      "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", p.Time, p.Position[0],
      p.Position[1], p.Position[2], p.FocalPoint[0], p.FocalPoint[1], p.FocalPoint[2], p.ViewUp[0],
      p.ViewUp[1], p.ViewUp[2], p.ViewAngle);
    text += line;
  }
  return text;
}

namespace
{
// The stride between the poses kept: 1 when all are, else the smallest k for
// which the first, every k-th and the last, ceil((count - 1) / k) + 1 poses,
// are at most maximum.
std::size_t Stride(std::size_t count, std::size_t& maximum)
{
  maximum = std::max<std::size_t>(maximum, 2);
  return count <= maximum ? 1 : (count - 1 + maximum - 2) / (maximum - 1);
}
} // namespace

std::size_t ThinnedCount(std::size_t count, std::size_t maximum)
{
  const std::size_t stride = Stride(count, maximum);
  return count <= maximum ? count : (count - 1 + stride - 1) / stride + 1;
}

std::size_t ThinnedIndex(std::size_t count, std::size_t maximum, std::size_t k)
{
  const std::size_t stride = Stride(count, maximum);
  return k + 1 == ThinnedCount(count, maximum) ? count - 1 : k * stride;
}

std::vector<std::size_t> ThinCameraPath(std::size_t count, std::size_t maximum)
{
  std::vector<std::size_t> kept(ThinnedCount(count, maximum));
  for (std::size_t k = 0; k < kept.size(); ++k)
  {
    kept[k] = ThinnedIndex(count, maximum, k);
  }
  return kept;
}

} // namespace physcam
