// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhysCamEndoscopicView
 * @brief   inside a volume, its walls as a lit surface seen by a headlight at the eye
 *
 * What a camera inside a cavity of a volume shows, as virtual endoscopy does:
 * - the walls: the zero surface of the field's signed distance
 *   (vtkPhysCamBoundarySurface over the "Distance" of a
 *   vtkVolumeProximityField), the walls the camera's body collides with, in
 *   a tissue colour, lit on both sides;
 * - a headlight at the eye: a positional light at the camera that fades with
 *   distance (to half its intensity at LightReach), so that the near wall is
 *   bright, the way ahead dark, and a turn shows as a bright side;
 * - the near plane held at most NearDistance from the eye before every
 *   render (the application's or the style's clipping range otherwise), so
 *   that a wall as near as the body lets it come stays in view.
 *
 * - an endoscope's wide lens: while the walls are shown the camera's view
 *   angle is LensAngle (90 degrees), and it is given back when they are not:
 *   a body that keeps a wall a few millimetres away sees the wall, the way
 *   along it and a turn, where a 30 degree view sees a patch of wall.
 *
 * The mode shows the surface, the volume (SetVolume: the volume rendering it
 * stands beside) or both; the renderer's other lights are switched off
 * while the surface is shown and back on when it is not. SetField builds the
 * surface at once and says what is wrong when it cannot (GetLastError: an
 * image that is not three-dimensional, no distance array, no walls in it).
 */
#ifndef vtkPhysCamEndoscopicView_h
#define vtkPhysCamEndoscopicView_h

#include "vtkObject.h"
#include "vtkPhysCamInteractorModule.h" // For export macro

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkActor;
class vtkImageData;
class vtkLight;
class vtkPolyData;
class vtkProp;
class vtkRenderer;

class VTKPHYSCAMINTERACTOR_EXPORT vtkPhysCamEndoscopicView : public vtkObject
{
public:
  static vtkPhysCamEndoscopicView* New();
  vtkTypeMacro(vtkPhysCamEndoscopicView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    SURFACE = 0, ///< the walls, lit by the headlight
    VOLUME = 1,  ///< the volume rendering alone
    BOTH = 2     ///< the walls in the volume rendering
  };

  /// The renderer shown in (the surface and light are added to it).
  void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer();
  /// The volume rendering that the modes show or hide (may be null).
  void SetVolume(vtkProp* volume);

  /**
   * The field whose walls are shown: its point array arrayName ("Distance"
   * when null), a signed distance, negative in the walls. Builds the
   * surface; false (nothing shown) with GetLastError when it cannot be.
   */
  bool SetField(vtkImageData* field, const char* arrayName = nullptr);
  /// The walls (empty before SetField succeeds).
  vtkPolyData* GetSurface();
  vtkActor* GetActor();
  vtkLight* GetLight();

  ///@{
  /// SURFACE, VOLUME or BOTH (VOLUME until set). Out of range: clamped.
  void SetMode(int mode);
  int GetMode() const;
  /// "surface", "volume", "both".
  static const char* GetModeName(int mode);
  /// The mode of a name, or -1.
  static int GetModeFromName(const char* name);
  ///@}

  ///@{
  /// The near plane is at most this far from the eye, in the scene's units (0: left as it is).
  void SetNearDistance(double distance);
  double GetNearDistance() const;
  ///@}
  ///@{
  /// The distance at which the headlight has half its intensity (> 0).
  void SetLightReach(double distance);
  double GetLightReach() const;
  ///@}

  ///@{
  /// The view angle while the walls are shown, degrees in (0, 180); 0: the
  /// camera's own. 90 by default.
  void SetLensAngle(double degrees);
  double GetLensAngle() const;
  ///@}

  const char* GetLastError() const;

protected:
  vtkPhysCamEndoscopicView();
  ~vtkPhysCamEndoscopicView() override;

private:
  vtkPhysCamEndoscopicView(const vtkPhysCamEndoscopicView&) = delete;
  void operator=(const vtkPhysCamEndoscopicView&) = delete;
  void Show();
  void BeforeRender();

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
