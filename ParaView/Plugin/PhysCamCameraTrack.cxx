// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamCameraTrack.h"

#include "vtkPhysCamCameraPath.h"

#include <vtkNew.h>
#include <vtkSMParaViewPipelineController.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkSMSession.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace physcam
{
namespace
{
// The animation scene of view's session.
vtkSMProxy* SceneOf(vtkSMProxy* view)
{
  vtkNew<vtkSMParaViewPipelineController> controller;
  return view ? controller->GetAnimationScene(view->GetSession()) : nullptr;
}

// The scene's end for a flight from start to end in frames frames: end, or
// the next double above it where ParaView's sequence player, which stops at
// a frame later than the scene's end and puts frame k at start + ((end -
// start) * k) / (frames - 1), would round the last frame past it and drop it
// from a saved movie.
double SceneEnd(double start, double end, int frames)
{
  while (start + ((end - start) * (frames - 1)) / (frames - 1) > end)
  {
    end = std::nextafter(end, std::numeric_limits<double>::infinity());
  }
  return end;
}

// View's camera track in scene, or null.
vtkSMProxy* TrackOf(vtkSMProxy* scene, vtkSMProxy* view)
{
  vtkSMPropertyHelper cues(scene, "Cues");
  for (unsigned int i = 0; i < cues.GetNumberOfElements(); ++i)
  {
    vtkSMProxy* cue = cues.GetAsProxy(i);
    if (cue && std::strcmp(cue->GetXMLName(), "CameraAnimationCue") == 0 &&
      vtkSMPropertyHelper(cue, "AnimatedProxy").GetAsProxy() == view)
    {
      return cue;
    }
  }
  return nullptr;
}
} // namespace

std::string MakeCameraTrack(
  vtkSMProxy* view, vtkPhysCamCameraPath* path, int& keyframes, int& frames)
{
  keyframes = 0;
  frames = 0;
  const vtkIdType count = path ? path->GetNumberOfPoses() : 0;
  if (count < 2)
  {
    return "a camera track needs two poses at least; the flight has " + std::to_string(count);
  }
  vtkSMProxy* scene = SceneOf(view);
  if (!scene)
  {
    return "the view's session has no animation scene";
  }
  vtkSMSessionProxyManager* proxies = view->GetSessionProxyManager();
  vtkNew<vtkSMParaViewPipelineController> controller;
  vtkSmartPointer<vtkSMProxy> track = TrackOf(scene, view);
  if (!track)
  {
    track.TakeReference(proxies->NewProxy("animation", "CameraAnimationCue"));
    if (!track)
    {
      return "ParaView made no camera track";
    }
    vtkSMPropertyHelper(track, "AnimatedProxy").Set(view);
    controller->InitializeProxy(track);
    controller->RegisterAnimationProxy(track);
    vtkSMPropertyHelper(scene, "Cues").Add(track);
    scene->UpdateVTKObjects();
  }
  const vtkIdType maximum = vtkPhysCamCameraPath::GetMaximumNumberOfTrackKeyframes();
  const vtkIdType kept = path->GetNumberOfThinnedPoses(maximum);
  const double start = path->GetTime(0);
  const int sceneFrames = std::max(2,
    static_cast<int>(std::lround((path->GetTime(count - 1) - start) * CameraTrackFramesPerSecond)) +
      1);
  const double end = SceneEnd(start, path->GetTime(count - 1), sceneFrames);
  vtkSMPropertyHelper keys(track, "KeyFrames");
  keys.RemoveAllValues();
  for (vtkIdType k = 0; k < kept; ++k)
  {
    const vtkIdType i = path->GetThinnedIndex(maximum, k);
    vtkSmartPointer<vtkSMProxy> key;
    key.TakeReference(proxies->NewProxy("animation_keyframes", "CameraKeyFrame"));
    double position[3], focal[3], up[3];
    path->GetPosition(i, position);
    path->GetFocalPoint(i, focal);
    path->GetViewUp(i, up);
    vtkSMPropertyHelper(key, "KeyTime").Set((path->GetTime(i) - start) / (end - start));
    vtkSMPropertyHelper(key, "Position").Set(position, 3);
    vtkSMPropertyHelper(key, "FocalPoint").Set(focal, 3);
    vtkSMPropertyHelper(key, "ViewUp").Set(up, 3);
    vtkSMPropertyHelper(key, "ViewAngle").Set(path->GetViewAngle(i));
    key->UpdateVTKObjects();
    keys.Add(key);
  }
  vtkSMPropertyHelper(track, "Mode").Set(0);          // Interpolate Camera
  vtkSMPropertyHelper(track, "Interpolation").Set(1); // Spline
  track->UpdateVTKObjects();
  vtkSMPropertyHelper(scene, "PlayMode").Set(0); // Sequence
  vtkSMPropertyHelper(scene, "LockStartTime").Set(1);
  vtkSMPropertyHelper(scene, "LockEndTime").Set(1);
  vtkSMPropertyHelper(scene, "StartTime").Set(start);
  vtkSMPropertyHelper(scene, "EndTime").Set(end);
  frames = sceneFrames;
  vtkSMPropertyHelper(scene, "NumberOfFrames").Set(frames);
  scene->UpdateVTKObjects();
  keyframes = static_cast<int>(kept);
  return "";
}

bool CameraTrackKeyframe(vtkSMProxy* view, int k, double& time, double pose[9])
{
  vtkSMProxy* scene = SceneOf(view);
  vtkSMProxy* track = scene ? TrackOf(scene, view) : nullptr;
  if (!track)
  {
    return false;
  }
  vtkSMPropertyHelper keys(track, "KeyFrames");
  if (k < 0 || static_cast<unsigned int>(k) >= keys.GetNumberOfElements())
  {
    return false;
  }
  vtkSMProxy* key = keys.GetAsProxy(static_cast<unsigned int>(k));
  const double start = vtkSMPropertyHelper(scene, "StartTime").GetAsDouble();
  const double end = vtkSMPropertyHelper(scene, "EndTime").GetAsDouble();
  time = start + vtkSMPropertyHelper(key, "KeyTime").GetAsDouble() * (end - start);
  vtkSMPropertyHelper(key, "Position").Get(pose, 3);
  vtkSMPropertyHelper(key, "FocalPoint").Get(pose + 3, 3);
  vtkSMPropertyHelper(key, "ViewUp").Get(pose + 6, 3);
  return true;
}
} // namespace physcam
