// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the walkthrough shows of a volume besides its rendering: the walls of
 * its field as a lit surface with a headlight at the eye (the endoscopic
 * view), and three slices that follow the camera in a column on the right
 * (its place, where it looks, the path flown, the walls outlined).
 *
 * I cycles the view (surface, volume, both); L shows and hides the slices;
 * a click on a slice sets the camera there when that place is free space,
 * with room for the body, and is refused, saying why, otherwise.
 */
#ifndef PhysCamVolumeViews_h
#define PhysCamVolumeViews_h

#include "vtkNew.h"
#include "vtkPhysCamEndoscopicView.h"
#include "vtkPhysCamSliceViews.h"

#include <string>

class vtkInteractorStylePhysicalCamera;
class vtkRenderWindow;
class vtkRenderer;

namespace physcam
{
namespace walkthrough
{

struct Scene;

class VolumeViews
{
public:
  /**
   * For a volume scene: the endoscopic view in renderer (mode: "surface",
   * "volume", "both", or "" for the default: the surface when the camera
   * starts inside, else the volume) and the slices beside it (when slices;
   * else L shows them). Returns "" or a refused mode; what cannot be shown
   * (no field: no surface; a flat image: no slices) is told through tell.
   */
  std::string Attach(const Scene& scene, vtkRenderer* renderer, vtkRenderWindow* window,
    vtkInteractorStylePhysicalCamera* style, const std::string& mode, bool slices, bool inside,
    void (*tell)(void*, const std::string&), void* client);
  bool Attached() const { return this->Renderer != nullptr; }

  /// The near plane and the light's reach for the body's radius now.
  void FitToBody();
  /// I: the next view; what is shown now, for the status line.
  std::string NextMode();
  /// L: the slices shown or hidden; what happened.
  std::string ToggleSlices();
  /// A click at display (x, y): "" when it is on no slice, else what it did.
  std::string Click(int x, int y);
  /**
   * Where each slice shows the camera, for scripts that click on them:
   * "slices axial X Y S coronal X Y S sagittal X Y S", X and Y the marker's
   * pixel from the window's top left, S the slice's pixels per unit of
   * length; "" when no slices are shown.
   */
  std::string DescribeSlices();
  /// The window's size changed: the 3D view's and the HUD's widths follow.
  /// Returns the HUD's width.
  int Resize(int width, int height);

  vtkPhysCamEndoscopicView* GetEndoscopy() { return this->Endoscopy; }
  vtkPhysCamSliceViews* GetSlices() { return this->Slices; }

private:
  void Layout();
  vtkNew<vtkPhysCamEndoscopicView> Endoscopy;
  vtkNew<vtkPhysCamSliceViews> Slices;
  vtkRenderer* Renderer = nullptr;
  vtkRenderWindow* Window = nullptr;
  vtkInteractorStylePhysicalCamera* Style = nullptr;
  const Scene* Shown = nullptr;
  bool HasSurface = false;
  bool HasSlices = false;
};

} // namespace walkthrough
} // namespace physcam

#endif
