// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkProximityField
 * @brief   a parameter field from a scene: high near surfaces, 1 far away
 *
 * Samples the distance to the nearest surface of a scene on a regular grid and
 * maps it to a parameter value, for vtkInteractorStylePhysicalCamera's
 * SetViscosityField (or any parameter field): the camera slows near objects,
 * as in the physical camera paper.
 *
 * The scene: the input (a vtkPolyData or any vtkDataSet: its surface is
 * used), or, without an input, the visible actors of SetRenderer (with their
 * transforms). The grid: the scene's bounds grown by Padding (a fraction of
 * their diagonal) on every side, with SetDimensions points, or with points
 * VoxelSize apart when that is > 0.
 *
 * The value: TransferFunction(distance) when a vtkPiecewiseFunction is set;
 * otherwise the falloff 1 + (NearValue - 1)·exp(-distance / FalloffDistance)
 * (FalloffDistance 0: 5% of the scene's diagonal), NearValue on the surfaces,
 * falling to 1 far from them. The output has the value array (ArrayName,
 * "Viscosity" by default, the active scalars) and the distance ("Distance").
 *
 * The distance is exact (to float precision) within ExactBand of the
 * surfaces (at least 3 cells), and beyond it the distance to a triangle of
 * the scene, never below the exact one and less than a half cell diagonal
 * above it on every surface tested: see PhysCamDistanceField.h. The field
 * data's "ExactBand" records the band (a collision field needs the body's
 * radius and two cell diagonals: SetCollisionField warns when it is less). It runs on all
 * cores, reports progress and honours AbortExecute. In a parallel run (the
 * global vtkMultiProcessController has several processes, as a pvserver
 * under MPI), each process's piece of the input is gathered by all, and each
 * computes the field of the whole surface on the whole scene's grid. Input whose cells name
 * points it does not have, a triangle with a corner that is not finite, a
 * setting that is NaN, a grid whose cells are not from 1e-30 to 1e25 scene
 * units (the distances are floats) and grids beyond the machine's memory are
 * refused with an error that says which.
 */
#ifndef vtkProximityField_h
#define vtkProximityField_h

#include "vtkImageAlgorithm.h"
#include "vtkPhysCamInteractorModule.h" // For export macro
#include "vtkWeakPointer.h"             // For the renderer

#include <string> // For CheckConnectivity

class vtkDataSet;
class vtkPiecewiseFunction;
class vtkRenderer;

class VTKPHYSCAMINTERACTOR_EXPORT vtkProximityField : public vtkImageAlgorithm
{
public:
  static vtkProximityField* New();
  vtkTypeMacro(vtkProximityField, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Without an input: the visible actors of this renderer are the scene. The
   * renderer is held weakly: once it is deleted, Update() reports that there
   * is no scene.
   */
  void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer();
  ///@}

  /// The most grid points along an axis.
  static constexpr int MaximumDimension = 2048;

  ///@{
  /**
   * Grid points along x, y, z, each in [2, 2048]. Default 64 x 64 x 64. A grid
   * that needs more memory than the machine has available is refused with
   * its size in the error (2048³ needs 288 GiB).
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Distance between grid points, scene units; > 0 overrides Dimensions (a
   * size that gives more than 2048 points along an axis, or that is not from
   * 1e-30 to 1e25, is refused). Default 0.
   */
  vtkSetClampMacro(VoxelSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /**
   * Margin around the scene's bounds, as a fraction of their diagonal, in
   * [0, 10]. Default 0.05.
   */
  vtkSetClampMacro(Padding, double, 0.0, 10.0);
  vtkGetMacro(Padding, double);
  ///@}

  ///@{
  /**
   * Maps the distance to the value; null (default) uses the falloff.
   */
  void SetTransferFunction(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetTransferFunction();
  ///@}

  ///@{
  /**
   * The falloff: the value on the surfaces (in [0, VTK_FLOAT_MAX]: the
   * output is float; default 10) and the distance over which it falls by e
   * (scene units, >= 0; 0, the default, means 5% of the scene's diagonal).
   */
  vtkSetClampMacro(NearValue, double, 0.0, VTK_FLOAT_MAX);
  vtkGetMacro(NearValue, double);
  vtkSetClampMacro(FalloffDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FalloffDistance, double);
  ///@}

  ///@{
  /**
   * A signed distance (off by default): negative inside the scene's surface,
   * which must then be closed and consistently oriented (points at the same
   * place are joined first, so boxes whose faces repeat their corners count);
   * an open surface is refused with how many edges are open. The value array
   * takes the inside as the surface (NearValue).
   */
  vtkSetMacro(Signed, bool);
  vtkGetMacro(Signed, bool);
  vtkBooleanMacro(Signed, bool);
  ///@}

  ///@{
  /**
   * The box the grid covers (xmin, xmax, ymin, ymax, zmin, zmax), grown by
   * Padding, instead of the scene's bounds: a part of a large scene (the
   * inside of a building on a wide site). Surfaces outside the grid are not
   * seen. Unset (min > max, the default): the scene's bounds.
   */
  vtkSetVector6Macro(ModelBounds, double);
  vtkGetVector6Macro(ModelBounds, double);
  ///@}

  ///@{
  /**
   * The band, in scene units, within which every grid point gets the exact
   * distance to the nearest triangle (to float precision). At least 3 cells
   * (3 times the largest spacing) are always exact, whatever is asked (0, the
   * default). A collision field for a body of radius r wants r plus two cell
   * diagonals.
   */
  vtkSetClampMacro(ExactBand, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ExactBand, double);
  ///@}

  ///@{
  /**
   * Name of the value array. Default "Viscosity".
   */
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  /**
   * Number of triangles of the last scene sampled.
   */
  vtkGetMacro(NumberOfTriangles, vtkIdType);

  /**
   * "" when every cell of data names points that data has; else the first
   * cell that does not, and the point. Such data crashes VTK's filters, so it
   * is refused before any of them sees it (vtkPolyData and
   * vtkUnstructuredGrid; other data sets name their points implicitly).
   */
  static std::string CheckConnectivity(vtkDataSet* data);

protected:
  vtkProximityField();
  ~vtkProximityField() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  vtkMTimeType GetMTime() override;

private:
  vtkProximityField(const vtkProximityField&) = delete;
  void operator=(const vtkProximityField&) = delete;

  int ComputeField(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  bool SceneBounds(vtkDataSet* input, double bounds[6]);
  // "" or why the grid over bounds is refused (too many points, too much memory).
  std::string ComputeGrid(const double bounds[6], int extent[6], double origin[3],
    double spacing[3], double& diagonal);

  int Dimensions[3] = { 64, 64, 64 };
  double VoxelSize = 0.0;
  double Padding = 0.05;
  double ExactBand = 0.0;
  bool Signed = false;
  double ModelBounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  double NearValue = 10.0;
  double FalloffDistance = 0.0;
  char* ArrayName = nullptr;
  vtkIdType NumberOfTriangles = 0;
  vtkWeakPointer<vtkRenderer> Renderer;
  bool RendererWasSet = false;
  vtkPiecewiseFunction* TransferFunction = nullptr;
};

#endif
