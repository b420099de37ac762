// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhysCamCameraPath
 * @brief   a flight's camera poses at their times: recorded, read, written, played back
 *
 * A path holds poses (position, focal point, view up, view angle) at strictly
 * increasing times, each a pose a camera can take. It is what a flight leaves
 * for animation:
 * - Record(t, camera) after each step of a flight adds the camera's pose;
 * - ApplyPose and Interpolate put a camera back on it (Interpolate: the
 *   spline of vtkCameraInterpolator through every pose, the ends held);
 * - ReadFile and WriteFile keep it in the walkthrough's two files:
 *   - camera-path.vtp, a polyline whose points are the positions, with the
 *     point arrays "Time" and "ViewDirection" (both needed), and "FocalPoint",
 *     "ViewUp" and "ViewAngle" (each optional: without them the focal point
 *     is a unit along the view direction, the view up the world's +z made
 *     square to it (+y when the view is within 10 degrees of +z), the view
 *     angle 30 degrees);
 *   - camera-path.txt, the keyframe text ("physcam-camera-path 1", a line of
 *     11 numbers a pose);
 * - ThinnedIndices gives the poses that a camera track of at most a number
 *   of keyframes keeps (ParaView's camera track takes at most
 *   GetMaximumNumberOfTrackKeyframes(), 1000): the first, the last and every
 *   k-th between them, each a flown pose at its own time.
 *
 * Refused, with an error that names what is wrong (GetLastError) and the
 * path left as it was: a pose that is not finite (NaN, infinity), a focal
 * point at the position, a view up along the view direction, a view angle
 * outside (0, 180) degrees, a time beyond 1e6 s, a time not after the last
 * pose's ("pose 7 (t = 3.2 s): times must increase"), more than 10^6 poses,
 * a file that is not a regular file, larger than 64 MiB, unreadable, or
 * without the arrays it needs, whose arrays have the wrong number of
 * components or values.
 */
#ifndef vtkPhysCamCameraPath_h
#define vtkPhysCamCameraPath_h

#include "vtkObject.h"
#include "vtkPhysCamInteractorModule.h" // For export macro

#include <memory> // For std::unique_ptr
#include <string> // For std::string

#ifndef __VTK_WRAP__
#include <vector> // For std::vector
namespace physcam
{
struct CameraPose;
}
#endif

class vtkCamera;
class vtkPolyData;

class VTKPHYSCAMINTERACTOR_EXPORT vtkPhysCamCameraPath : public vtkObject
{
public:
  static vtkPhysCamCameraPath* New();
  vtkTypeMacro(vtkPhysCamCameraPath, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// No poses.
  void Initialize();

  /**
   * Adds a pose at time, after the last one. Returns false (and the path is
   * as it was) when it is refused (see above).
   */
  bool AddPose(double time, const double position[3], const double focalPoint[3],
    const double viewUp[3], double viewAngle);
  /// Adds camera's pose at time (see AddPose).
  bool Record(double time, vtkCamera* camera);

  vtkIdType GetNumberOfPoses() const;
  ///@{
  /// Pose i (0 to GetNumberOfPoses() - 1; out of range: zeros and an error).
  double GetTime(vtkIdType i);
  void GetPosition(vtkIdType i, double position[3]);
  void GetFocalPoint(vtkIdType i, double focalPoint[3]);
  void GetViewUp(vtkIdType i, double viewUp[3]);
  double GetViewAngle(vtkIdType i);
  ///@}
  /// The time from the first pose to the last, s (0 with fewer than two).
  double GetDuration() const;

  /// Sets camera to pose i. False when i is out of range.
  bool ApplyPose(vtkIdType i, vtkCamera* camera);
  /**
   * Sets camera to the path at time: the spline of vtkCameraInterpolator
   * through every pose; before the first pose, the first; after the last,
   * the last. At a pose's own time, that pose. False without poses.
   */
  bool Interpolate(double time, vtkCamera* camera);

  ///@{
  /**
   * Reads a path (.vtp or .txt, see above) in place of this one, or writes
   * this one (.vtp binary, or .txt with every value to the last bit; written
   * all or nothing, through links, never over a read-only file). False, with
   * GetLastError, when refused; a refused read leaves the path as it was.
   */
  bool ReadFile(const char* fileName);
  bool WriteFile(const char* fileName);
  ///@}
  /// What the last refusal said ("" after a success).
  const char* GetLastError() const;

  /// The path as a polyline with the arrays of a .vtp (see above) into polyline.
  void GetPolyData(vtkPolyData* polyline);

  /**
   * Keeps only the poses that ThinnedIndices(maximum) names. Returns the
   * number of poses kept.
   */
  vtkIdType Thin(vtkIdType maximum);
  /// The number of poses a track of at most maximum keyframes keeps (see above).
  vtkIdType GetNumberOfThinnedPoses(vtkIdType maximum) const;
  /// The index of the k-th of them.
  vtkIdType GetThinnedIndex(vtkIdType maximum, vtkIdType k) const;

  /// The most poses a path holds (10^6).
  static vtkIdType GetMaximumNumberOfPoses();
  /// The most keyframes a camera track is given (1000).
  static vtkIdType GetMaximumNumberOfTrackKeyframes();

#ifndef __VTK_WRAP__
  /// The poses (C++ only).
  const std::vector<physcam::CameraPose>& GetPoses() const;
  /// Sets the poses, when they pass the checks (C++ only); false otherwise.
  bool SetPoses(const std::vector<physcam::CameraPose>& poses);
#endif

protected:
  vtkPhysCamCameraPath();
  ~vtkPhysCamCameraPath() override;

private:
  vtkPhysCamCameraPath(const vtkPhysCamCameraPath&) = delete;
  void operator=(const vtkPhysCamCameraPath&) = delete;
  bool Refuse(const std::string& why);
  bool ReadPolyline(const std::string& fileName);

  struct Internals;
  std::unique_ptr<Internals> Impl;
  std::string LastError;
};

#endif
