// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to PhysCam::Interactor: the scene the camera's body collides with,
 * for vtkInteractorStylePhysicalCamera. Either a distance array of a
 * vtkImageData the application gives (read in place, re-read when it
 * changes), or a distance field computed from the renderer's visible actors
 * with vtkProximityField, computed again when they change (an actor shown,
 * hidden, moved, or its data modified).
 */
#ifndef vtkPhysCamCollisionScene_h
#define vtkPhysCamCollisionScene_h

#include "PhysCamField.h"
#include "vtkPhysCamImageField.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkObject;
class vtkProximityField;
class vtkRenderer;

namespace physcam
{
class CollisionScene
{
public:
  CollisionScene();
  ~CollisionScene();

  /// A given field: "" or what is wrong with it (the previous one kept). Null removes it.
  std::string SetField(vtkImageData* image, const char* arrayName);
  vtkImageData* GetImage() const { return this->Image; }
  const std::string& GetArrayName() const { return this->Array; }

  /// The field from the renderer's visible actors instead (a given field wins).
  void SetFromScene(bool on);
  bool GetFromScene() const { return this->FromScene; }

  /**
   * The field to collide with now: re-reads a given image that changed, or
   * recomputes the scene's field when its actors changed (voxels of
   * voxelSize, or the diagonal / 256 when larger; over the visible bounds
   * and the eye, with a margin), reporting its progress as ProgressEvent of
   * reporter. Null when there is none. error is set when a changed image or
   * the scene cannot be read (the last good field is then kept).
   */
  std::shared_ptr<const ScalarField> Update(vtkRenderer* renderer, const double eye[3],
    double voxelSize, vtkObject* reporter, std::string& error);

  /// How many times the scene's field was computed.
  int GetSceneBuilds() const { return this->Builds; }

private:
  // What the visible actors' surfaces depend on: each actor, its and its
  // mapper's and the mapper's input's modification times.
  static std::vector<std::uintptr_t> SceneSignature(vtkRenderer* renderer);

  vtkSmartPointer<vtkImageData> Image;
  std::string Array;
  ImageFieldRecord Taken;
  std::shared_ptr<ScalarField> Given;

  bool FromScene = false;
  vtkNew<vtkProximityField> Proximity;
  std::vector<std::uintptr_t> Signature;
  double BuiltVoxel = 0.0; // the voxel size asked for when the field was made
  std::shared_ptr<ScalarField> Computed;
  int Builds = 0;
};
}

#endif
