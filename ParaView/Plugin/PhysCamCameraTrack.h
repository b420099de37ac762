// SPDX-License-Identifier: BSD-3-Clause
/**
 * A flight as the camera track of ParaView's animation, from the GUI: the
 * same track as physcam_paraview.animation.camera_track makes in pvpython.
 *
 * The view's camera track (its "CameraAnimationCue" in the animation scene,
 * made when it has none) gets one keyframe of position, focal point, view up
 * and view angle for each pose the path keeps (at most
 * vtkPhysCamCameraPath::GetMaximumNumberOfTrackKeyframes(): a longer path
 * is thinned to its first, its last and every k-th pose), in the mode
 * "Interpolate Camera" with a spline, its keyframes' times normalized over
 * the flight. The scene runs over the flight's own times (its start and end
 * locked to them), as a sequence of 30 frames a second of the flight.
 */
#ifndef PhysCamCameraTrack_h
#define PhysCamCameraTrack_h

#include <string>

class vtkPhysCamCameraPath;
class vtkSMProxy;

namespace physcam
{
/// The frames a second of flight time that the scene's sequence plays.
constexpr int CameraTrackFramesPerSecond = 30;

/**
 * The camera track of view made from path. Returns "" and keyframes gets
 * their number, frames the scene's (what Save Animation writes), or what is
 * wrong (a path of fewer than two poses, no animation scene); then the track
 * is as it was.
 */
std::string MakeCameraTrack(
  vtkSMProxy* view, vtkPhysCamCameraPath* path, int& keyframes, int& frames);

/// Keyframe k of view's camera track, read back from ParaView's proxies:
/// its time in the scene's time, position, focal point, view up. False when
/// there is no such keyframe.
bool CameraTrackKeyframe(vtkSMProxy* view, int k, double& time, double pose[9]);
} // namespace physcam

#endif
