// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the walkthrough shows: the built-in building, or a file the user has.
 *
 * Surfaces: VTK XML (.vtp .vtu .vts .vtr, .pvtp .pvtu), legacy .vtk, STL, PLY,
 * OBJ (with its .mtl materials and textures when they are there); whole
 * scenes through VTK's importers: glTF (.gltf .glb), 3DS, VRML (.wrl).
 * Volumes: .vti (with point scalars), NIfTI (.nii, .nii.gz, oriented by its
 * qform or sform), MetaImage (.mha .mhd), rendered with vtkSmartVolumeMapper
 * and a transfer function made from the volume's histogram.
 */
#ifndef PhysCamScene_h
#define PhysCamScene_h

#include "vtkSmartPointer.h"

#include <string>

class vtkActor;
class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;

namespace physcam
{
namespace walkthrough
{

struct Scene
{
  enum Kinds
  {
    BUILDING, ///< the built-in building
    SURFACE,  ///< a surface file
    IMPORTED, ///< a scene file read by an importer (glTF, 3DS, VRML, OBJ)
    VOLUME    ///< a volume
  };
  int Kind = BUILDING;
  std::string Description; ///< what was loaded, for the status line
  /// The unit of length, for speeds: "m" for the building, "mm" for NIfTI,
  /// "" when the file does not say.
  std::string LengthUnit;
  /// World up of the data: +y for the building and surfaces, +z for volumes
  /// (NIfTI's superior direction).
  double WorldUp[3] = { 0.0, 1.0, 0.0 };
  /// The length the presets are scaled by, when the scene knows it better than
  /// the diagonal of its bounds (the building, whose grounds are far larger);
  /// 0: the style takes the diagonal.
  double CharacteristicLength = 0.0;
  /// The viscosity field that comes with the scene (the building's), or null.
  vtkSmartPointer<vtkImageData> Viscosity;
  /// The distance field the body collides with, made for the scene (the
  /// building's, with its "Distance" array), or null: then a surface or an
  /// imported scene collides with its own actors.
  vtkSmartPointer<vtkImageData> Collision;
  /// The building's sculpture in the atrium (its pedestal and its golden
  /// sphere), an actor of its own that the controller can carry; null for
  /// other scenes.
  vtkSmartPointer<vtkActor> Sculpture;
  /// The volume and its image, for volumes.
  vtkSmartPointer<vtkVolume> Volume;
  vtkSmartPointer<vtkImageData> Image;
};

/**
 * The built-in building, from dataFolder (building.vtp and
 * building-viscosity.vti), into renderer, with the camera at the entrance.
 * Returns "" or what went wrong.
 */
std::string LoadBuilding(const std::string& dataFolder, vtkRenderer* renderer, Scene& scene);

/**
 * A file the user has, into renderer (which must already be in window: the
 * importers add to it), the camera looking at all of it. Returns "" or a
 * message that names the file and what is wrong with it; then nothing has
 * been added to the renderer.
 */
std::string LoadFile(
  const std::string& file, vtkRenderer* renderer, vtkRenderWindow* window, Scene& scene);

/**
 * A volume scene shows what its field's walls are (--iso): the scalars at or
 * above iso, opaque from a little above it, the rest transparent.
 */
void ShowValuesAbove(Scene& scene, double iso);

/// A scene's field's "Distance" at point (the walls' signed distance), or
/// NaN outside the field.
double DistanceAt(vtkImageData* field, const double point[3]);

/// The lower-case extensions LoadFile reads, for messages.
const char* ReadableFormats();

/**
 * Where Data/ is: $PHYSCAM_DATA_DIR, else next to the installed program
 * (../share/physcam/Data), else the source tree's. "" when none has the
 * building.
 */
std::string FindDataFolder(const char* argv0);

} // namespace walkthrough
} // namespace physcam

#endif
