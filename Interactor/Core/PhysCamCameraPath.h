// SPDX-License-Identifier: BSD-3-Clause
/**
 * A camera path: the poses of a flight at their times, the checks a pose and
 * a path must pass, and how a long path is thinned to keyframes.
 *
 * Plain C++ with no VTK include: the walkthrough's keyframe files, the
 * vtkPhysCamCameraPath class (its .vtp files, recording and playback) and
 * ParaView's camera tracks share these rules.
 */
#ifndef PhysCamCameraPath_h
#define PhysCamCameraPath_h

#include <cstddef>
#include <string>
#include <vector>

namespace physcam
{

/// A camera's pose at a time: position, focal point, view up, view angle.
struct CameraPose
{
  double Time = 0.0;
  double Position[3] = { 0, 0, 0 };
  double FocalPoint[3] = { 0, 0, -1 };
  double ViewUp[3] = { 0, 1, 0 };
  double ViewAngle = 30.0; ///< degrees
};

/// The latest time a path may hold, seconds (and minus it, the earliest).
constexpr double MaxCameraPathSeconds = 1e6;

/// The most poses a path holds: about a day of a flight at 10 poses a second.
constexpr std::size_t MaxCameraPathPoses = 1000000;

/// The most keyframes a camera track is given (see ThinCameraPath).
constexpr std::size_t MaxCameraTrackKeyframes = 1000;

/**
 * "" when pose can be a camera's, else what is wrong with it: a value that is
 * not finite, a focal point at the position, a view up along the view
 * direction (within 1e-3 degree), a view angle outside (0, 180) degrees, a
 * time beyond MaxCameraPathSeconds.
 */
std::string CheckCameraPose(const CameraPose& pose);

/**
 * "" when every pose passes CheckCameraPose and the times increase strictly,
 * else what is wrong, naming the pose ("pose 12 (t = 3.4 s): ...", counted
 * from 1). A path of more than MaxCameraPathPoses poses is refused.
 */
std::string CheckCameraPath(const std::vector<CameraPose>& poses);

/**
 * The indices of the poses that a track of at most maximum keyframes keeps
 * (maximum at least 2): all of them when there are no more, else the first,
 * the last and between them every k-th pose, k the smallest stride that keeps
 * the count within maximum. Each kept keyframe is then a flown pose at its own
 * time; the spline between them passes near the poses left out.
 */
std::vector<std::size_t> ThinCameraPath(std::size_t count, std::size_t maximum);
/// How many poses ThinCameraPath keeps, and the index of the k-th of them
/// (k below that count), without making the list.
std::size_t ThinnedCount(std::size_t count, std::size_t maximum);
std::size_t ThinnedIndex(std::size_t count, std::size_t maximum, std::size_t k);

/**
 * The poses of a keyframe file's text, the walkthrough's format:
 *   physcam-camera-path 1
 *   # comments
 *   time px py pz fx fy fz ux uy uz view-angle
 * one pose a line, times increasing, each passing CheckCameraPose. Returns ""
 * or an error naming name (the file, for messages), the line and what is
 * wrong; poses is then empty.
 */
std::string ParseCameraPathText(
  const std::string& text, const std::string& name, std::vector<CameraPose>& poses);

/// The text of a keyframe file holding poses (see ParseCameraPathText),
/// every value to the last bit.
std::string FormatCameraPathText(const std::vector<CameraPose>& poses);

/// The view direction (focal point minus position) of a pose, not normalized.
void ViewDirection(const CameraPose& pose, double direction[3]);

/// The angle between two directions, degrees (0 when either is zero).
double AngleBetween(const double a[3], const double b[3]);

} // namespace physcam

#endif
