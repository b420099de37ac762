// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhysCamBoundarySurface
 * @brief   the walls of a field as a lit surface: the zero set of its signed distance, in the world
 *
 * From a three-dimensional vtkImageData with a signed distance (by default
 * the "Distance" of vtkVolumeProximityField or vtkProximityField: negative in
 * what is visible, positive in the free space), the surface where the
 * distance is Value (0: the walls the camera's body collides with), as
 * triangles with normals:
 * - the iso-surface of the distance, vtkFlyingEdges3D's, linear within each
 *   cell: on a smooth boundary its points lie within a small fraction of a
 *   cell of the exact walls;
 * - closed where the walls meet the image's faces, the outside of the image
 *   counting as free (half a cell beyond the last points, as the volume
 *   field closes them), so that a cavity that reaches the border is still
 *   a cavity;
 * - in the world: the image's origin, spacing and direction matrix place it,
 *   whatever the VTK version's contour filter does with a direction;
 * - its normals point into the free space, toward a camera inside a cavity,
 *   so that a headlight lights the wall facing it.
 *
 * Refused with an error that names what is wrong: no input, an image that is
 * not three-dimensional (a 2D image, one voxel), no such array or one of
 * several components, a Value that is not finite.
 */
#ifndef vtkPhysCamBoundarySurface_h
#define vtkPhysCamBoundarySurface_h

#include "vtkPhysCamInteractorModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKPHYSCAMINTERACTOR_EXPORT vtkPhysCamBoundarySurface : public vtkPolyDataAlgorithm
{
public:
  static vtkPhysCamBoundarySurface* New();
  vtkTypeMacro(vtkPhysCamBoundarySurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The point array of the signed distance ("Distance").
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}
  ///@{
  /// The distance of the surface (0: the walls).
  vtkSetMacro(Value, double);
  vtkGetMacro(Value, double);
  ///@}

protected:
  vtkPhysCamBoundarySurface();
  ~vtkPhysCamBoundarySurface() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // The work of RequestData, which is its boundary: an allocation that fails
  // (or any exception of a dependency) is this filter's error, never a crash.
  int MakeWalls(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

private:
  vtkPhysCamBoundarySurface(const vtkPhysCamBoundarySurface&) = delete;
  void operator=(const vtkPhysCamBoundarySurface&) = delete;

  char* ArrayName = nullptr;
  double Value = 0.0;
};

#endif
