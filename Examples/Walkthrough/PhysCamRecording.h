// SPDX-License-Identifier: BSD-3-Clause
/**
 * What a flight leaves behind: the log of speed and regimes (a CSV file and a
 * plot of speed against time with the regimes marked, drawn by VTK's charts
 * off screen), and the camera path for animation: keyframes that
 * vtkCameraInterpolator plays back, and a polyline.
 *
 * The keyframe file, a text format:
 *   physcam-camera-path 1
 *   # comments
 *   time px py pz fx fy fz ux uy uz view-angle
 * one keyframe a line (position, focal point, view up, view angle in
 * degrees), times increasing. The keyframes are chosen from the recorded
 * poses so that vtkCameraInterpolator's spline through them passes within a
 * tolerance of every recorded pose (position and view direction).
 */
#ifndef PhysCamRecording_h
#define PhysCamRecording_h

#include "PhysCamCameraPath.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkCamera;
class vtkCameraInterpolator;
class vtkInteractorStylePhysicalCamera;
class vtkRenderWindow;

namespace physcam
{
namespace walkthrough
{

using CameraPose = physcam::CameraPose;

struct FlightSample
{
  double Time = 0.0;
  double Speed = 0.0;       ///< m/s (scene units per second)
  double TurnRate = 0.0;    ///< degrees per second
  int StaticAxes = 0;       ///< how many of the six axes are in the static regime
  bool TranslationHeld = false; ///< the three translation axes static or locked
  bool RotationHeld = false;    ///< the three rotation axes static or locked
  /// All six static (or locked): the camera is held.
  bool Held() const { return this->TranslationHeld && this->RotationHeld; }
  double Viscosity = 1.0;   ///< the field's value at the camera
  bool Contact = false;     ///< the body touched a surface since the last sample
  double FloorDistance = -1.0; ///< the eye's height above the floor (-1: none, or no gravity)
  std::string Metaphor;
};

class FlightRecorder
{
public:
  /// Records the style's state and its camera at time t.
  void Add(double t, vtkInteractorStylePhysicalCamera* style, vtkCamera* camera);
  /// A contact began (the style's ContactEvent): the next sample has it too,
  /// however short it was.
  void MarkContact() { this->ContactSinceSample = true; }
  void Clear();
  const std::vector<FlightSample>& Samples() const { return this->Log; }
  const std::vector<CameraPose>& Poses() const { return this->Path; }

  /// The log as CSV. Returns "" or what went wrong.
  std::string WriteLog(const std::string& path) const;

  /**
   * The plot of speed (left axis) and turn rate (right axis) against time,
   * with the regimes shaded: where static friction (or a lock) holds the
   * translation, and where it holds the rotation, and where the body is in
   * contact with a surface,
   * as a PNG of width x height. Returns "" or what went wrong.
   */
  std::string WritePlot(const std::string& path, int width, int height) const;

  /**
   * The keyframes (see above) within positionTolerance (scene units) and
   * angleTolerance (degrees) of every recorded pose. count gets their number.
   */
  std::string WriteKeyframes(const std::string& path, double positionTolerance,
    double angleTolerance, int* count = nullptr) const;

  /// The path as a polyline (.vtp; one pose: a vertex) with "Time" and "ViewDirection" point data.
  std::string WritePolyline(const std::string& path) const;

private:
  std::vector<FlightSample> Log;
  std::vector<CameraPose> Path;
  bool ContactSinceSample = false;
};

/// The keyframes chosen (indices into poses) for the tolerances.
std::vector<std::size_t> ChooseKeyframes(
  const std::vector<CameraPose>& poses, double positionTolerance, double angleTolerance);

/// The largest keyframe file read, bytes (its latest time:
/// physcam::MaxCameraPathSeconds).
constexpr std::uint64_t MaxCameraPathBytes = 64u << 20;

/**
 * Reads a keyframe file into interpolator (cleared first) and, when given,
 * keyframes. Returns "" or an error naming the line and what is wrong.
 */
std::string ReadKeyframes(const std::string& path, vtkCameraInterpolator* interpolator,
  std::vector<CameraPose>* keyframes = nullptr);

/// Renders window and writes it as a PNG; false when the file was not written.
bool WriteWindowImage(vtkRenderWindow* window, const std::string& path);

/// Sets the camera to pose; fills pose from camera.
void ApplyPose(const CameraPose& pose, vtkCamera* camera);
CameraPose PoseOf(vtkCamera* camera, double time);

/**
 * An output folder written all or nothing: files go to a hidden staging
 * folder inside it and are moved into place by Commit(); Abort() (or the
 * destructor without Commit) removes them. The folder keeps a list of the
 * files the program wrote there (.physcam-walkthrough-files): at Commit,
 * the files of the last run that this run does not write again are removed,
 * and only those. Every other file is the user's and is kept; one with the
 * name of a file of this run makes Commit fail with nothing written.
 */
class OutputFolder
{
public:
  ~OutputFolder();
  /// Creates the folder if needed (its parent must exist). "" or the error.
  std::string Open(const std::string& folder);
  /// Where to write name now.
  std::string Path(const std::string& name) const;
  /// The final path of name, for messages.
  std::string FinalPath(const std::string& name) const;
  std::string Commit();
  void Abort();

private:
  std::string Folder;
  std::string Staging;
};

} // namespace walkthrough
} // namespace physcam

#endif
