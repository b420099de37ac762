// SPDX-License-Identifier: BSD-3-Clause
/**
 * The controller's targets among a ParaView view's own objects, for the
 * plugin's toolbar (physcam_paraview.targets does the same for pvpython):
 *
 * - a light of the Light Inspector in scene coordinates (the view's
 *   AdditionalLights): its LightPosition and FocalPoint; without one, the
 *   light kit's key light (the view's UseLight on): its direction, as
 *   KeyLightElevation and KeyLightAzimuth about the camera (a direction
 *   only: torques turn it, forces do nothing it shows);
 * - a representation: its Position and Orientation, turned about the centre
 *   of its data's bounds (Origin and Scale stay);
 * - an orbit about the view's CenterOfRotation.
 *
 * The controller carries a stand-in on the client (a vtkLight; an actor of
 * the data's bounding box, not shown, in the client's renderer), whose pose
 * is written to the proxy's properties after every Advance (Write), so that
 * it works wherever the proxy's objects are: on a pvserver too. Lights of
 * the Light Inspector in camera coordinates move with the camera: they are
 * refused, with why, when the light kit is off too.
 */
#ifndef PhysCamProxyTargets_h
#define PhysCamProxyTargets_h

#include <vtkSmartPointer.h>

#include <string>

class vtkActor;
class vtkLight;
class vtkPhysicalCameraController;
class vtkRenderer;
class vtkSMProxy;

class PhysCamProxyTargets
{
public:
  PhysCamProxyTargets();
  ~PhysCamProxyTargets();
  PhysCamProxyTargets(const PhysCamProxyTargets&) = delete;
  PhysCamProxyTargets& operator=(const PhysCamProxyTargets&) = delete;

  /// The controller that drives the view's camera, and the view's client renderer and proxy.
  void SetView(vtkPhysicalCameraController* controller, vtkRenderer* renderer, vtkSMProxy* view);

  /// Each returns "" or why the target is refused (then the target is the camera).
  std::string SetTargetToCamera();
  std::string SetTargetToLight();
  std::string SetTargetToRepresentation(vtkSMProxy* representation, const double dataBounds[6]);
  std::string SetTargetToOrbit();

private:
  std::string CarryLight(vtkSMProxy* proxy, const double position[3], const double focal[3],
    bool positional, bool keyLight);

public:

  /// "camera", "light", "representation" or "orbit".
  const char* GetTargetName() const;

  /// The stand-in's pose written to the proxy (after an Advance); true when it changed.
  bool Write();

  /**
   * The target and where it is, for the plugin's report: "target camera",
   * "target light carried at X Y Z aimed at X Y Z", "target representation
   * carried at X Y Z turned X Y Z" (its Position and Orientation), "target
   * orbit about X Y Z", in full precision.
   */
  std::string Describe() const;

private:
  void LetGo();

  vtkPhysicalCameraController* Controller = nullptr;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkSMProxy> View;
  vtkSmartPointer<vtkSMProxy> Proxy;
  vtkSmartPointer<vtkLight> Light;
  vtkSmartPointer<vtkActor> Prop;
  bool KeyLight = false; ///< the light kit's key light, by its direction
  double Written[6] = { 0, 0, 0, 0, 0, 0 };
};

#endif
