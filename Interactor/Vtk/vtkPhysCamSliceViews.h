// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhysCamSliceViews
 * @brief   three slices of a volume that follow a camera: where it is, where it looks, where it
 * went
 *
 * Beside the 3D view, three orthogonal slices of a volume (axial, coronal,
 * sagittal), each in a renderer of its own, stacked in a column of the
 * window (SetViewport). Before every render of the window each slice is
 * moved to the voxel plane nearest the followed camera's position (so it
 * passes within half a voxel of it), and shows:
 * - the image, in grey between the window's low and high values (the
 *   image's range unless SetWindow);
 * - the camera as a marker: a dot at its position on the slice and a stroke
 *   along its view direction, as that direction lies in the slice's plane;
 * - the path flown so far (every move of more than a quarter of a voxel),
 *   flattened onto the slice;
 * - the walls: where the field's signed distance (SetField) is zero on the
 *   slice, outlined.
 *
 * The slices are the image's own axes nearest the world's z (axial, seen
 * from above, +y up), y (coronal, seen from behind, +z up) and x (sagittal,
 * seen from +x, +z up): for a NIfTI head in its scanner's frame (RAS), the
 * patient's right is on the right of the axial and coronal slices, the
 * front on the right of the sagittal one. The image's direction matrix is
 * honoured: everything is drawn in the image's own frame, and Pick maps back
 * to the world.
 *
 * SetImage refuses an image that is not a volume (a 2D image, one voxel,
 * no scalars), with a message (GetLastError), and then no slice is shown.
 */
#ifndef vtkPhysCamSliceViews_h
#define vtkPhysCamSliceViews_h

#include "vtkObject.h"
#include "vtkPhysCamInteractorModule.h" // For export macro

#include <memory> // For std::unique_ptr

class vtkActor;
class vtkCamera;
class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

class VTKPHYSCAMINTERACTOR_EXPORT vtkPhysCamSliceViews : public vtkObject
{
public:
  static vtkPhysCamSliceViews* New();
  vtkTypeMacro(vtkPhysCamSliceViews, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Slices
  {
    AXIAL = 0,
    CORONAL = 1,
    SAGITTAL = 2
  };
  /// "axial", "coronal", "sagittal".
  static const char* GetSliceName(int slice);

  /**
   * The volume sliced, placed as the scene shows it (origin, spacing,
   * direction). False, with GetLastError and no slices shown, for an image
   * that is not a volume.
   */
  bool SetImage(vtkImageData* image);
  /**
   * The field whose walls are outlined: a signed distance (arrayName,
   * "Distance" when null) on the image's grid. Null: no outline. False, with
   * GetLastError, when it has no such array or another grid.
   */
  bool SetField(vtkImageData* field, const char* arrayName = nullptr);
  /// The low and high values shown black and white (low >= high: the image's range).
  void SetWindow(double low, double high);

  /// The window the three renderers are added to (null: removed from it).
  void SetRenderWindow(vtkRenderWindow* window);
  /// The part of the window the three share, stacked (axial on top); (0.7, 0, 1, 1) by default.
  void SetViewport(double xmin, double ymin, double xmax, double ymax);
  /// The camera the slices follow (the 3D view's).
  void SetCamera(vtkCamera* camera);

  ///@{
  /// Shown or hidden (shown by default, when the image is a volume).
  void SetVisibility(bool visible);
  bool GetVisibility() const;
  ///@}

  /// Moves the slices to the camera and draws its marker and path; done
  /// before each render of the window.
  void Update();
  /// Forgets the path flown.
  void ClearPath();
  vtkIdType GetNumberOfPathPoints() const;

  /**
   * The slice under the display position (x, y), pixels from the window's
   * lower left, and in world the point of the slice's plane there. -1 when
   * (x, y) is on no slice shown, or beside the image.
   */
  int Pick(int x, int y, double world[3]);

  ///@{
  /// For checks: a slice's renderer, its marker (point 0: the camera on the
  /// slice, in the image's own frame), its outline of the walls.
  vtkRenderer* GetRenderer(int slice);
  vtkPolyData* GetMarker(int slice);
  vtkPolyData* GetOutline(int slice);
  ///@}
  /// In world, a point of a slice's plane and its unit normal.
  bool GetSlicePlane(int slice, double origin[3], double normal[3]);
  /// World to the image's own frame, in which the slices are drawn.
  void WorldToFrame(const double world[3], double frame[3]);

  const char* GetLastError() const;

protected:
  vtkPhysCamSliceViews();
  ~vtkPhysCamSliceViews() override;

private:
  vtkPhysCamSliceViews(const vtkPhysCamSliceViews&) = delete;
  void operator=(const vtkPhysCamSliceViews&) = delete;
  void Layout();
  void FrameSliceCamera(int slice);
  void MoveSlice(int slice, const double frame[3]);
  void DrawMarker(int slice, const double frame[3], const double direction[3]);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
