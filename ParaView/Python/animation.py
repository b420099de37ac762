"""A flight of the physical camera as a camera track of ParaView's animation,
from pvpython or the Python shell: keyframes of position, focal point, view up
and view angle at the flight's own times, which the Animation View shows,
plays back and edits, and Save Animation turns into a movie.

    from paraview.simple import GetActiveView, SaveAnimation
    from physcam_paraview.animation import FlightRecorder, camera_track
    recorder = FlightRecorder(GetActiveView())
    ...                                  # after each step of a flight:
    recorder.record(t)                   # the view's camera at time t
    track = camera_track(recorder.path)  # or camera_track("camera-path.vtp")
    SaveAnimation("flight.png", GetActiveView(), FrameRate=30)

The track is the view's camera track (GetCameraTrack), its keyframes
replaced, in the mode "Interpolate Camera" with a spline: at each keyframe's
time the view has that keyframe's pose. The animation scene runs over the
flight's times (its start and end locked to them), as a sequence of 30
frames a second of the flight's time, so that playing it at 30 frames a
second, or saving it with FrameRate=30, keeps the flight's pace.

A path of more poses than a track takes (vtkPhysCamCameraPath.
GetMaximumNumberOfTrackKeyframes(), 1000) is thinned: the first, the last
and every k-th pose between them, k the smallest stride that fits. A path
whose poses are not finite or whose times do not increase is refused by
vtkPhysCamCameraPath when it is read or recorded (ValueError, naming the
pose).
"""
import math

from paraview import simple
from physcam_paraview.vtkPhysCamInteractor import vtkPhysCamCameraPath

MAXIMUM_KEYFRAMES = vtkPhysCamCameraPath.GetMaximumNumberOfTrackKeyframes()
FRAMES_PER_SECOND = 30


def read_path(file_name):
    """The camera path of a file: the walkthrough's camera-path.vtp or
    camera-path.txt (ValueError with the reason when refused)."""
    path = vtkPhysCamCameraPath()
    if not path.ReadFile(str(file_name)):
        raise ValueError(path.GetLastError())
    return path


class FlightRecorder:
    """Records a view's camera, one pose a call, into a vtkPhysCamCameraPath."""

    def __init__(self, view=None):
        self.view = view or simple.GetActiveView()
        if self.view is None:
            raise ValueError("no view to record")
        self.path = vtkPhysCamCameraPath()

    def record(self, time):
        """The view's camera now, at time (seconds, after the last pose's)."""
        if not self.path.Record(float(time), self.view.GetRenderer().GetActiveCamera()):
            raise ValueError(self.path.GetLastError())


def _scene_end(start, end, frames):
    """end, or the next double above it where ParaView's sequence player
    (frame k at start + ((end - start) * k) / (frames - 1), stopping at a
    frame later than the end) would round the last frame past it and drop it
    from a saved movie."""
    while start + ((end - start) * (frames - 1)) / (frames - 1) > end:
        end = math.nextafter(end, math.inf)
    return end


def _pose(path, i):
    p, f, u = [0.0] * 3, [0.0] * 3, [0.0] * 3
    path.GetPosition(i, p)
    path.GetFocalPoint(i, f)
    path.GetViewUp(i, u)
    return p, f, u, path.GetViewAngle(i)


def camera_track(path, view=None, maximum=MAXIMUM_KEYFRAMES, frames_per_second=FRAMES_PER_SECOND):
    """The view's camera track made of path (a vtkPhysCamCameraPath or a file
    name), thinned to at most maximum keyframes; the animation scene set to
    the flight's times. Returns the track (a CameraAnimationCue)."""
    if isinstance(path, (str, bytes)) or hasattr(path, "__fspath__"):
        path = read_path(path)
    count = path.GetNumberOfPoses()
    if count < 2:
        raise ValueError("a camera track needs two poses at least; the path has %d" % count)
    maximum = int(maximum)
    if maximum < 2 or maximum > MAXIMUM_KEYFRAMES:
        raise ValueError("a track takes from 2 to %d keyframes, not %d" % (MAXIMUM_KEYFRAMES, maximum))
    view = view or simple.GetActiveView()
    if view is None:
        raise ValueError("no view for the camera track")
    start = path.GetTime(0)
    frames = max(2, int(round((path.GetTime(count - 1) - start) * frames_per_second)) + 1)
    end = _scene_end(start, path.GetTime(count - 1), frames)
    keyframes = []
    for k in range(path.GetNumberOfThinnedPoses(maximum)):
        i = path.GetThinnedIndex(maximum, k)
        position, focal, up, angle = _pose(path, i)
        keyframe = simple.CameraKeyFrame()
        keyframe.KeyTime = (path.GetTime(i) - start) / (end - start)
        keyframe.Position = position
        keyframe.FocalPoint = focal
        keyframe.ViewUp = up
        keyframe.ViewAngle = angle
        keyframes.append(keyframe)
    track = simple.GetCameraTrack(view)
    track.Mode = "Interpolate Camera"
    track.Interpolation = "Spline"
    track.KeyFrames = keyframes
    scene = simple.GetAnimationScene()
    scene.PlayMode = "Sequence"
    scene.LockStartTime = 1
    scene.LockEndTime = 1
    scene.StartTime = start
    scene.EndTime = end
    scene.NumberOfFrames = frames
    return track


def keyframe_times(track, scene=None):
    """The times of a camera track's keyframes in the scene's time."""
    scene = scene or simple.GetAnimationScene()
    return [scene.StartTime + k.KeyTime * (scene.EndTime - scene.StartTime) for k in track.KeyFrames]
