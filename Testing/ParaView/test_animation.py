"""pvpython with the PhysCamParaView plugin (run by pvpython, not pytest): a
flight of the physical camera, recorded pose by pose, becomes the view's
camera track; its keyframes are the flown poses at their times, playing the
animation puts the view back on them, Save Animation writes its frames; the
walkthrough's camera-path.vtp makes the same kind of track; bad paths are
refused by name and a path of a million poses is thinned to the track's
thousand keyframes."""
import math
import os
import sys
import tempfile
import time

from paraview.simple import (GetActiveView, GetAnimationScene, LoadPlugin, Render, SaveAnimation,
                             Show, Wavelet)

LoadPlugin(os.environ["PHYSCAM_PARAVIEW_PLUGIN"], remote=False, ns=globals())
from physcam_paraview import vtkInteractorStylePhysicalCamera  # noqa: E402
from physcam_paraview.animation import FlightRecorder, camera_track, keyframe_times, read_path  # noqa: E402
from physcam_paraview.vtkPhysCamInteractor import vtkPhysCamCameraPath  # noqa: E402

folder = tempfile.mkdtemp(prefix="physcam-animation-")
source = Wavelet()
Show(source)
view = GetActiveView()
view.ViewSize = [240, 180]
Render()

# The flight: 3 s of flying-vehicle, forward and turning, then coasting;
# a pose every step of 1/30 s, at the flight's own times from 0.
style = vtkInteractorStylePhysicalCamera()
style.SetDefaultRenderer(view.GetRenderer())
camera = view.GetRenderer().GetActiveCamera()
camera.SetPosition(1.0, 2.0, 60.0)
camera.SetFocalPoint(0.5, 0.0, 0.0)
camera.SetViewUp(0.0, 1.0, 0.0)
style.GetParameters().SetCharacteristicLength(20.0)
assert style.GetParameters().ApplyPreset("flying-vehicle")
assert style.Advance(0.0)
recorder = FlightRecorder(view)
recorder.record(0.0)
step = 1.0 / 30.0
for n in range(1, 91):
    style.SetDrivingForce(0.3, -0.2, -1.0) if n <= 60 else style.SetDrivingForce(0.0, 0.0, 0.0)
    style.SetDrivingTorque(0.1, 0.4, 0.0) if n <= 60 else style.SetDrivingTorque(0.0, 0.0, 0.0)
    assert style.Advance(step)
    recorder.record(n * step)
path = recorder.path
assert path.GetNumberOfPoses() == 91, path.GetNumberOfPoses()


def pose(i):
    p, f, u = [0.0] * 3, [0.0] * 3, [0.0] * 3
    path.GetPosition(i, p)
    path.GetFocalPoint(i, f)
    path.GetViewUp(i, u)
    return p + f + u


def close(a, b, relative=1e-9):
    scale = max(1.0, max(abs(v) for v in b))
    return all(abs(x - y) <= relative * scale for x, y in zip(a, b))


# The track: one keyframe a flown pose (91 < 1000), at the pose's time to
# 1e-9 relative (a normalized key time times the scene's span: rounding
# only), with the pose's own values.
track = camera_track(path, view)
scene = GetAnimationScene()
assert len(track.KeyFrames) == 91, len(track.KeyFrames)
times = keyframe_times(track)
for i, keyframe in enumerate(track.KeyFrames):
    assert abs(times[i] - path.GetTime(i)) <= 1e-9 * max(1.0, abs(path.GetTime(i))), (i, times[i])
    values = list(keyframe.Position) + list(keyframe.FocalPoint) + list(keyframe.ViewUp)
    assert close(values, pose(i)), (i, values, pose(i))
    assert keyframe.ViewAngle == path.GetViewAngle(i)
assert scene.StartTime == 0.0 and abs(scene.EndTime - 3.0) < 1e-12, (scene.StartTime, scene.EndTime)
assert scene.NumberOfFrames == 91, scene.NumberOfFrames

# Played back: at each keyframe's time the view is on the flown pose
# (ParaView's spline passes through its keyframes), to 1e-9 relative.
camera.SetPosition(0.0, 0.0, 1.0)  # somewhere else first
for i in (0, 17, 45, 60, 90):
    scene.AnimationTime = times[i]
    now = list(camera.GetPosition()) + list(camera.GetFocalPoint()) + list(camera.GetViewUp())
    assert close(now, pose(i)), (i, now, pose(i))
# Between two keyframes: between their positions (the flight is smooth).
scene.AnimationTime = 0.5 * (times[30] + times[31])
between = camera.GetPosition()
assert min(pose(30)[2], pose(31)[2]) - 1e-9 <= between[2] <= max(pose(30)[2], pose(31)[2]) + 1e-9

# Save Animation: its first ten frames, written and different (the camera
# moves between them).
frames = os.path.join(folder, "flight.png")
SaveAnimation(frames, view, ImageResolution=[240, 180], FrameRate=30, FrameWindow=[0, 9])
written = sorted(f for f in os.listdir(folder) if f.startswith("flight") and f.endswith(".png"))
assert len(written) == 10, written
# And the whole track: every frame of the scene, the last one too (ParaView's
# player would drop it were the scene's end one rounding short of it).
whole = os.path.join(folder, "whole.png")
SaveAnimation(whole, view, ImageResolution=[120, 90], FrameRate=30)
saved = [f for f in os.listdir(folder) if f.startswith("whole") and f.endswith(".png")]
assert len(saved) == scene.NumberOfFrames, (len(saved), scene.NumberOfFrames)
with open(os.path.join(folder, written[0]), "rb") as a, open(os.path.join(folder, written[-1]), "rb") as b:
    assert a.read() != b.read(), "the frames show the flight"

# The walkthrough's camera path (its tour's camera-path.vtp, without view
# up: the world's up square to each view) makes a track of its own poses.
tour = os.environ.get("PHYSCAM_WALKTHROUGH_PATH")
if tour:
    walked = read_path(tour)
    track = camera_track(tour, view)
    kept = walked.GetNumberOfThinnedPoses(vtkPhysCamCameraPath.GetMaximumNumberOfTrackKeyframes())
    assert len(track.KeyFrames) == kept, (len(track.KeyFrames), kept)
    assert abs(scene.EndTime - walked.GetTime(walked.GetNumberOfPoses() - 1)) < 1e-9
    print("the walkthrough's tour: %d poses, %d keyframes over %.1f s"
          % (walked.GetNumberOfPoses(), kept, walked.GetDuration()))

# Bad paths: refused by name, the track as it was.
before = len(track.KeyFrames)
bad = os.path.join(folder, "bad.txt")
for text, words in (("0 0 0 5 0 0 0 0 1 0 30\n1 nan 0 5 0 0 0 0 1 0 30\n", ("line 3", "not a finite")),
                    ("0 0 0 5 0 0 0 0 1 0 30\n2 0 0 4 0 0 0 0 1 0 30\n1 0 0 3 0 0 0 0 1 0 30\n",
                     ("line 4", "times must increase"))):
    with open(bad, "w") as f:
        f.write("physcam-camera-path 1\n" + text)
    try:
        camera_track(bad, view)
    except ValueError as refused:
        assert all(w in str(refused) for w in words), (str(refused), words)
    else:
        raise AssertionError("accepted " + text)
    assert len(track.KeyFrames) == before
for one in (vtkPhysCamCameraPath(),):
    try:
        camera_track(one, view)
    except ValueError as refused:
        assert "two poses" in str(refused), refused
    else:
        raise AssertionError("a track of no poses")

# A million poses recorded: thinned to the track's 1000 keyframes, the first
# and last among them, in a few seconds (no GUI to hang here; the plugin's
# toolbar thins the same way).
million = vtkPhysCamCameraPath()
origin, focal, up = [0.0, 0.0, 10.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]
for n in range(1000000):
    origin[0] = 1e-5 * n
    million.AddPose(1e-3 * n, origin, focal, up, 30.0)
assert million.GetNumberOfPoses() == 1000000
started = time.monotonic()
track = camera_track(million, view)
took = time.monotonic() - started
assert len(track.KeyFrames) == 1000, len(track.KeyFrames)
assert keyframe_times(track)[-1] == million.GetTime(999999)
print("10^6 poses: a track of %d keyframes in %.1f s" % (len(track.KeyFrames), took))
print("PhysCamParaView animation: a 91-pose flight as a camera track, played back to 1e-9, 10 frames saved")
