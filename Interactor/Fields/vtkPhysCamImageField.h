// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to PhysCam::Interactor: a vtkImageData point-data array seen as a
 * physcam::ScalarField, read in place (no copy, no pipeline update), and what
 * the proximity fields share: the arrays they add, a surface's triangles for
 * the distance field, and the gathering of a surface's pieces over processes.
 */
#ifndef vtkPhysCamImageField_h
#define vtkPhysCamImageField_h

#include "PhysCamDistanceField.h"
#include "PhysCamField.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

class vtkCellArray;
class vtkDataArray;
class vtkFloatArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkMultiProcessController;
class vtkPiecewiseFunction;
class vtkPolyData;

namespace physcam
{
/**
 * Fills field from the named point-data array of image: its extent, origin,
 * spacing and direction matrix, and a pointer to its values, which the field
 * keeps alive. Returns "" or what is wrong: no image, no such array, more than
 * one component, not a numeric array, not three-dimensional, an empty extent,
 * zero or negative spacing, negative (unless field.AllowNegative) or
 * non-finite values. The outside policy and AllowNegative of field are kept.
 */
std::string FieldFromImage(vtkImageData* image, const char* arrayName, ScalarField& field);

/// The array the field reads, for change detection (null without one).
vtkDataArray* FieldArray(vtkImageData* image, const char* arrayName);

/// Gives array count values (uninitialized), or throws std::bad_alloc when
/// they cannot be allocated: the fields' filters report that as out of memory.
void AllocateValues(vtkDataArray* array, vtkIdType count);

/**
 * The two arrays of a proximity field, added to output (whose grid is set):
 * distances, named "Distance", the distance (signed or not) of each point,
 * which it holds within the float range, and the value array name, the
 * active scalars: transferFunction(d) when given, else
 * 1 + (nearValue - 1)·exp(-d / falloff), with d the distance outside and 0
 * inside (inside counts as on the surface); NaN gives 1, and values are held
 * within [0, the largest float]. The field data's "ExactBand" (one double)
 * is exactBand: within it of the surface the distance is exact
 * (PhysCamDistanceField.h), which a collision field needs for the body's
 * radius plus two cell diagonals (vtkPhysicalCameraController::SetCollisionField).
 * The values are computed on all the cores, but for a transfer function's.
 */
void AddProximityArrays(vtkImageData* output, vtkFloatArray* distances, const char* name,
  vtkPiecewiseFunction* transferFunction, double nearValue, double falloff, double exactBand);

/// The "ExactBand" of a field that AddProximityArrays made, or NaN.
double ProximityExactBand(vtkImageData* field);

/// Whether a cell of size scene units suits a distance field stored in
/// floats: from the finest a camera's field takes (ScalarField's
/// MinimumSpacing, 1e-30) to 1e25, so that the distances across a grid of up
/// to 2^31 points a side stay below the largest float (3.4e38).
bool IsFloatDistanceCell(double size);

/// The first of a filter's settings (name, value) that is NaN, as "Name is
/// nan", or "" when none is. VTK's clamping setters pass a NaN through.
std::string FirstNaNSetting(std::initializer_list<std::pair<const char*, double>> settings);

/// The first cell of cells (named kind) that names a point outside [0, points),
/// "" when none does.
std::string CheckCells(vtkCellArray* cells, vtkIdType points, const char* kind);

/**
 * Appends the triangles of surface to mesh (polygons fanned, strips split),
 * its points through matrix (null: as they are). Returns "" or the first cell
 * that names a point the surface does not have (nothing is appended then).
 */
std::string AppendSurface(vtkPolyData* surface, vtkMatrix4x4* matrix, TriangleMesh& mesh);

/**
 * A collective of controller's processes: every process gives its piece of a
 * surface and gets in whole all the pieces that have points, appended (an
 * empty surface when none has). False, on every process, when the pieces
 * could not be gathered on one of them.
 */
bool GatherSurfaces(
  vtkMultiProcessController* controller, vtkPolyData* piece, vtkSmartPointer<vtkPolyData>& whole);

/**
 * What a field read from an image depends on, to notice a change behind its
 * back: the image's and the array's modification times, the array's memory
 * and its length.
 */
struct ImageFieldRecord
{
  void Record(vtkImageData* image, const char* arrayName);
  bool Changed(vtkImageData* image, const char* arrayName) const;

private:
  unsigned long long ImageTime = 0;
  unsigned long long ArrayTime = 0;
  const void* Pointer = nullptr;
  long long Tuples = 0;
};
}

#endif
