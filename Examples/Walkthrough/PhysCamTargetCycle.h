// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the walkthrough's controller moves besides the camera, in the order
 * the T key and the device's third button walk them: the camera, a
 * flashlight, the building's sculpture, an orbit about the point under the
 * cursor, and the camera again.
 *
 * - The flashlight: a warm spot light, off until it is first taken; then it
 *   is in the hand, a little right of and below the eye, lighting ahead, and
 *   W/A/S/D (or the device) carry it while the camera watches.
 * - The sculpture (the building's only): the atrium's pedestal and its
 *   sphere, moved and turned about its centre.
 * - The orbit: about the point of the scene under the mouse pointer (the
 *   centre of the view without one, or when nothing is there: the focal
 *   point), with the orbit preset (a turntable without a body: the walk's
 *   legs and walls would fight the orbit); the parameters it replaced come
 *   back when the orbit is left, unless a preset was chosen meanwhile.
 *   Torques turn the scene about the pivot.
 *
 * The HUD names the target; each switch is told on standard output
 * ("physcam-walkthrough: target flashlight"), for scripts and tests.
 */
#ifndef PhysCamTargetCycle_h
#define PhysCamTargetCycle_h

#include "vtkCallbackCommand.h" // For vtkSmartPointer<vtkCallbackCommand>
#include "vtkLight.h"           // For vtkSmartPointer<vtkLight>
#include "vtkPhysicalCameraParameters.h" // For vtkSmartPointer<vtkPhysicalCameraParameters>
#include "vtkSmartPointer.h"

#include <functional>
#include <string>

class vtkInteractorStylePhysicalCamera;
class vtkProp3D;
class vtkRenderer;

namespace physcam
{
namespace walkthrough
{
class Hud;

class TargetCycle
{
public:
  TargetCycle();
  ~TargetCycle();
  TargetCycle(const TargetCycle&) = delete;
  TargetCycle& operator=(const TargetCycle&) = delete;

  /**
   * Sets the cycle up on the style's controller: the flashlight when
   * flashlight is true (scenes of surfaces; a volume is not lit by it), the
   * sculpture when one is given. The device's button 2 (the third) walks the
   * cycle too. tell reports each switch; hud (optional) names the target.
   */
  void Attach(vtkRenderer* renderer, vtkInteractorStylePhysicalCamera* style, bool flashlight,
    vtkProp3D* sculpture, Hud* hud, std::function<void(const std::string&)> tell);

  /// "camera", "flashlight", "sculpture" or "orbit".
  const std::string& GetTargetName() const { return this->Name; }
  /**
   * Where the target is, in full precision, for the program's output at
   * rest: "flashlight: position x y z focal x y z", "sculpture: position x y
   * z orientation x y z", "orbit: pivot x y z"; "" for the camera.
   */
  std::string Describe() const;
  vtkLight* GetFlashlight() const { return this->Flashlight; }

private:
  void OnTargetChanged();
  void TakeFlashlight();
  void PivotUnderCursor();

  vtkRenderer* Renderer = nullptr;
  vtkInteractorStylePhysicalCamera* Style = nullptr;
  Hud* Display = nullptr;
  std::function<void(const std::string&)> Tell;
  vtkSmartPointer<vtkLight> Flashlight;
  vtkProp3D* Sculpture = nullptr;
  // The parameters the orbit preset replaced, while orbiting.
  vtkSmartPointer<vtkPhysicalCameraParameters> BeforeOrbit;
  bool FlashlightTaken = false;
  vtkSmartPointer<vtkCallbackCommand> Observer;
  std::string Name = "camera";
};
} // namespace walkthrough
} // namespace physcam

#endif
