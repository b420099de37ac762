// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVolumeProximityField
 * @brief   a parameter field and a collision field from a volume's own data
 *
 * From a three-dimensional vtkImageData with one-component scalars, the signed
 * distance to the boundary of what is visible, and a viscosity from it:
 *
 * - What is visible: the scalars at or above IsoValue (SetIsoValue), or, with
 *   an opacity transfer function (SetOpacityFunction, the volume's
 *   vtkPiecewiseFunction), where the opacity of the scalar is at least
 *   OpacityThreshold.
 * - The boundary is the iso-surface between visible and not, interpolated
 *   within the cells (vtkFlyingEdges3D on the scalar's level), so the distance
 *   is sub-voxel; it is closed at the image's border, where the outside is
 *   not visible.
 * - "Distance": the exact distance to that surface within ExactBand (at least
 *   3 cells) and beyond it as vtkProximityField computes it
 *   (PhysCamDistanceField.h); negative inside what is visible. It is a
 *   collision field for the camera with a body
 *   (vtkInteractorStylePhysicalCamera::SetCollisionField).
 * - The value array (ArrayName, "Viscosity" by default, the active scalars):
 *   the same falloff or transfer function of the distance as
 *   vtkProximityField, with the inside counted as on the surface: the camera
 *   slows before it enters what is visible and moves slowly inside it.
 *
 * The output has the input's extent, origin, spacing and direction matrix
 * (a rotation; a direction that is not orthonormal is refused, as distances
 * are not kept by it). Refused with an error that names what is wrong: no
 * input or no scalars, scalars of several components, NaN or infinite
 * values, a two-dimensional image, a voxel size that is not from 1e-30 to
 * 1e25 (the distances are floats), an iso-value outside the data's range, a
 * transfer function under which nothing (or everything) is visible, a
 * setting that is NaN, and a field that needs more memory than is available
 * (with its size). In a parallel run (a pvserver under MPI) each process
 * contours its own piece, gathers the boundary from every piece (its seams
 * merged) and keeps its piece of the whole volume's distances, which are
 * then the built-in field's at every point; a refusal on one process is a
 * refusal on all. It reports progress and honours AbortExecute.
 */
#ifndef vtkVolumeProximityField_h
#define vtkVolumeProximityField_h

#include "vtkImageAlgorithm.h"
#include "vtkPhysCamInteractorModule.h" // For export macro

class vtkPiecewiseFunction;

class VTKPHYSCAMINTERACTOR_EXPORT vtkVolumeProximityField : public vtkImageAlgorithm
{
public:
  static vtkVolumeProximityField* New();
  vtkTypeMacro(vtkVolumeProximityField, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The iso-value: the scalars at or above it are visible. Setting it makes
   * the filter use it (rather than an opacity function) unless VisibleBy says
   * otherwise. GetUseIsoValue: whether the iso-value decides now.
   */
  void SetIsoValue(double value);
  vtkGetMacro(IsoValue, double);
  bool GetUseIsoValue();
  ///@}

  /**
   * Which of the two says what is visible: the one set last (the default:
   * SetIsoValue or SetOpacityFunction chooses), or always the iso-value, or
   * always the opacity function (then the setters only set their value,
   * whatever order they come in, as an application's properties do).
   */
  enum VisibleByModes
  {
    VISIBLE_BY_LAST_SET = 0,
    VISIBLE_BY_ISO_VALUE = 1,
    VISIBLE_BY_OPACITY_FUNCTION = 2
  };
  vtkSetClampMacro(VisibleBy, int, VISIBLE_BY_LAST_SET, VISIBLE_BY_OPACITY_FUNCTION);
  vtkGetMacro(VisibleBy, int);

  ///@{
  /**
   * The opacity transfer function (the volume property's scalar opacity):
   * where it gives at least OpacityThreshold (default 0.5 of its largest
   * opacity over the data's range, when 0) is visible. Setting a function
   * makes the filter use it; nullptr goes back to the iso-value.
   */
  void SetOpacityFunction(vtkPiecewiseFunction* function);
  vtkGetObjectMacro(OpacityFunction, vtkPiecewiseFunction);
  vtkSetClampMacro(OpacityThreshold, double, 0.0, 1.0);
  vtkGetMacro(OpacityThreshold, double);
  ///@}

  ///@{
  /**
   * As vtkProximityField: the value on the surface and inside (default 10),
   * the distance over which it falls by e outside (0: 5% of the volume's
   * own diagonal, its extent times its spacing, so that a volume turned by
   * its direction matrix has the turned viscosity), or a vtkPiecewiseFunction
   * of the distance instead; the value array's name; the exact band (scene
   * units; at least 3 cells; a collision field for a body of radius r wants
   * r plus two cell diagonals).
   */
  vtkSetClampMacro(NearValue, double, 0.0, VTK_FLOAT_MAX);
  vtkGetMacro(NearValue, double);
  vtkSetClampMacro(FalloffDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FalloffDistance, double);
  void SetTransferFunction(vtkPiecewiseFunction* function);
  vtkGetObjectMacro(TransferFunction, vtkPiecewiseFunction);
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  vtkSetClampMacro(ExactBand, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ExactBand, double);
  ///@}

  /// The number of triangles of the last boundary found.
  vtkGetMacro(NumberOfTriangles, vtkIdType);

  vtkMTimeType GetMTime() override;

protected:
  vtkVolumeProximityField();
  ~vtkVolumeProximityField() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  friend struct vtkVolumeProximityFieldPasses;
  vtkVolumeProximityField(const vtkVolumeProximityField&) = delete;
  void operator=(const vtkVolumeProximityField&) = delete;
  int ComputeField(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  double IsoValue = 0.0;
  bool UseIsoValue = true; // the one set last
  int VisibleBy = VISIBLE_BY_LAST_SET;
  vtkPiecewiseFunction* OpacityFunction = nullptr;
  double OpacityThreshold = 0.0;
  double NearValue = 10.0;
  double FalloffDistance = 0.0;
  vtkPiecewiseFunction* TransferFunction = nullptr;
  char* ArrayName = nullptr;
  double ExactBand = 0.0;
  vtkIdType NumberOfTriangles = 0;
};

#endif
