// SPDX-License-Identifier: BSD-3-Clause
/**
 * The walkthrough's built-in data, made by code so that it can be checked and
 * remade: a building to walk through, the viscosity field that slows the
 * camera near its walls and furniture, and a small scientific volume.
 *
 * The building (metres, y up, the entrance at z = 0, the building towards -z):
 * a corridor down the middle; on its left an office and a meeting room; on its
 * right a lounge and a double-height atrium with a staircase up to a mezzanine.
 * Doorways join the rooms to the corridor, windows look out. Furniture: desks,
 * chairs, shelves, a meeting table, sofas, plants, ceiling lights. One
 * vtkPolyData with RGB cell colours ("Colors") and normals.
 *
 * physcam-make-data writes these into Data/ (Documentation/WALKTHROUGH.md, "The built-in data"); the walkthrough
 * reads them from there.
 */
#ifndef PhysCamBuilding_h
#define PhysCamBuilding_h

#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;
class vtkPolyData;

namespace physcam
{
namespace walkthrough
{

/// The length the presets are scaled by in the building, m: walking is 6% of
/// it per second (1.5 m/s), the eye 1.7 m above the floor.
constexpr double BuildingCharacteristicLength = 25.0;

/// The building, as described above.
vtkSmartPointer<vtkPolyData> MakeBuilding();

/// The box that holds the atrium's sculpture (its pedestal and its sphere)
/// and nothing else of the building: xmin, xmax, ymin, ymax, zmin, zmax (m).
constexpr double SculptureBox[6] = { 4.9, 6.1, -0.01, 2.1, -11.7, -10.3 };

/// Where a visitor stands on entering: eye height 1.7 m inside the front door,
/// looking down the corridor.
void BuildingEntrance(double position[3], double focalPoint[3], double viewUp[3]);

/// The viscosity multiplier of the building: 1 in open space, rising to
/// NearValue (8) on surfaces with a falloff of 0.35 m, on a 0.2 m grid
/// (vtkProximityField). The array is "Viscosity".
vtkSmartPointer<vtkImageData> MakeBuildingViscosity(vtkPolyData* building);

/**
 * The building's collision field: the distance to its surfaces ("Distance")
 * every 0.1 m over the building and the street before its door (not the
 * whole site), exact within half a metre of them.
 */
vtkSmartPointer<vtkImageData> MakeBuildingCollision(vtkPolyData* building);

/**
 * A CT-like scientific volume: the three-dimensional Shepp-Logan head phantom
 * (ellipsoids of different densities), 96 x 96 x 96 unsigned char voxels of
 * 2 mm, each the mean of 2 x 2 x 2 samples, then blurred a little as a
 * scanner would, so that edges are smooth. The
 * array is "Density" (0-255, air 0, skull 255).
 */
vtkSmartPointer<vtkImageData> MakePhantomVolume();

/**
 * Writes the three into folder (building.vtp, building-viscosity.vti,
 * phantom.vti), all three or none (physcam::files::FileSet). Returns ""
 * or what went wrong.
 */
std::string WriteBuiltInData(const std::string& folder);

} // namespace walkthrough
} // namespace physcam

#endif
