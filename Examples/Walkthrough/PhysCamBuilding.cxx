// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamBuilding.h"

#include "PhysCamFiles.h"

#include "vtkProximityField.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstdio>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace physcam
{
namespace walkthrough
{
namespace
{
struct Rgb
{
  unsigned char R, G, B;
};

// The palette of the building.
constexpr Rgb Plaster{ 226, 219, 203 };
constexpr Rgb OuterWall{ 196, 178, 150 };
constexpr Rgb AtriumWall{ 176, 196, 206 };
constexpr Rgb Ceiling{ 240, 240, 236 };
constexpr Rgb Stone{ 150, 146, 140 };
constexpr Rgb StoneDark{ 118, 114, 110 };
constexpr Rgb Oak{ 176, 128, 78 };
constexpr Rgb Walnut{ 110, 72, 44 };
constexpr Rgb Carpet{ 84, 104, 136 };
constexpr Rgb Steel{ 90, 94, 100 };
constexpr Rgb Fabric{ 168, 58, 50 };
constexpr Rgb Teal{ 40, 130, 130 };
constexpr Rgb Leaf{ 60, 140, 64 };
constexpr Rgb Terracotta{ 170, 92, 60 };
constexpr Rgb Light{ 255, 250, 215 };
constexpr Rgb Glass{ 150, 190, 215 };
constexpr Rgb Grass{ 96, 140, 72 };
constexpr Rgb Books[4] = { { 150, 40, 40 }, { 40, 80, 150 }, { 200, 160, 50 }, { 60, 120, 70 } };

// A building site: pieces appended into one polydata with cell colours.
class Site
{
public:
  void Box(double x0, double x1, double y0, double y1, double z0, double z1, Rgb c)
  {
    if (x1 - x0 <= 0.0 || y1 - y0 <= 0.0 || z1 - z0 <= 0.0)
    {
      return;
    }
    vtkNew<vtkCubeSource> cube;
    cube->SetBounds(x0, x1, y0, y1, z0, z1);
    cube->Update();
    this->Add(cube->GetOutput(), c);
  }

  // A vertical cylinder standing on y0.
  void Cylinder(double x, double z, double radius, double y0, double y1, Rgb c)
  {
    vtkNew<vtkCylinderSource> cylinder;
    cylinder->SetCenter(x, 0.5 * (y0 + y1), z);
    cylinder->SetRadius(radius);
    cylinder->SetHeight(y1 - y0);
    cylinder->SetResolution(24);
    cylinder->Update();
    this->Add(cylinder->GetOutput(), c);
  }

  void Sphere(double x, double y, double z, double radius, Rgb c)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(x, y, z);
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    sphere->Update();
    this->Add(sphere->GetOutput(), c);
  }

  /**
   * A wall along x (alongX) or along z, at the given other coordinate, from a
   * to b, with openings {from, to, bottom, top} along it: doors (bottom 0)
   * and windows. Windows get a pane of glass in the middle of the wall.
   */
  struct Opening
  {
    double From, To, Bottom, Top;
  };
  void Wall(bool alongX, double at, double a, double b, double height, double thickness, Rgb c,
    std::vector<Opening> openings = {})
  {
    const double h = 0.5 * thickness;
    auto piece = [&](double s0, double s1, double y0, double y1, Rgb color, double half)
    {
      if (alongX)
      {
        this->Box(s0, s1, y0, y1, at - half, at + half, color);
      }
      else
      {
        this->Box(at - half, at + half, y0, y1, s0, s1, color);
      }
    };
    double s = a;
    for (const Opening& o : openings)
    {
      piece(s, o.From, 0.0, height, c, h);
      piece(o.From, o.To, 0.0, o.Bottom, c, h);
      piece(o.From, o.To, o.Top, height, c, h);
      if (o.Bottom > 0.0)
      {
        piece(o.From, o.To, o.Bottom, o.Top, Glass, 0.01);
      }
      s = o.To;
    }
    piece(s, b, 0.0, height, c, h);
  }

  void Add(vtkPolyData* piece, Rgb c)
  {
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(piece);
    copy->GetPointData()->Initialize(); // normals are made once, for the whole building
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("Colors");
    colors->SetNumberOfComponents(3);
    colors->SetNumberOfTuples(copy->GetNumberOfCells());
    for (vtkIdType i = 0; i < copy->GetNumberOfCells(); ++i)
    {
      colors->SetTuple3(i, c.R, c.G, c.B);
    }
    copy->GetCellData()->Initialize();
    copy->GetCellData()->SetScalars(colors);
    this->Append->AddInputData(copy);
  }

  vtkSmartPointer<vtkPolyData> Finish()
  {
    this->Append->Update();
    // Smooth on the round pieces, sharp on the boxes' edges.
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(this->Append->GetOutputPort());
    normals->SetFeatureAngle(40.0);
    normals->SplittingOn();
    normals->ConsistencyOn();
    normals->Update();
    return normals->GetOutput();
  }

private:
  vtkNew<vtkAppendPolyData> Append;
};

// Furniture, each placed by its centre on the floor at height y0.
void Desk(Site& s, double x, double z, double y0, bool alongX)
{
  const double w = alongX ? 0.8 : 0.4, d = alongX ? 0.4 : 0.8;
  s.Box(x - w, x + w, y0 + 0.72, y0 + 0.76, z - d, z + d, Oak);
  for (int i : { -1, 1 })
  {
    for (int j : { -1, 1 })
    {
      const double lx = x + i * (w - 0.05), lz = z + j * (d - 0.05);
      s.Box(lx - 0.025, lx + 0.025, y0, y0 + 0.72, lz - 0.025, lz + 0.025, Steel);
    }
  }
}

// A chair facing direction (dx, dz) (one of the four axes).
void Chair(Site& s, double x, double z, double y0, int dx, int dz, Rgb seat)
{
  s.Box(x - 0.22, x + 0.22, y0 + 0.42, y0 + 0.47, z - 0.22, z + 0.22, seat);
  for (int i : { -1, 1 })
  {
    for (int j : { -1, 1 })
    {
      const double lx = x + i * 0.19, lz = z + j * 0.19;
      s.Box(lx - 0.02, lx + 0.02, y0, y0 + 0.42, lz - 0.02, lz + 0.02, Steel);
    }
  }
  // The back, behind the sitter.
  const double bx = x - dx * 0.2, bz = z - dz * 0.2;
  if (dx != 0)
  {
    s.Box(bx - 0.02, bx + 0.02, y0 + 0.47, y0 + 0.95, z - 0.22, z + 0.22, seat);
  }
  else
  {
    s.Box(x - 0.22, x + 0.22, y0 + 0.47, y0 + 0.95, bz - 0.02, bz + 0.02, seat);
  }
}

// A bookshelf against a wall along z (its back at x = wallX, facing +x or -x).
void Shelf(Site& s, double wallX, int facing, double z0, double z1)
{
  const double x0 = facing > 0 ? wallX : wallX - 0.35, x1 = x0 + 0.35;
  s.Box(x0, x1, 0.0, 2.0, z0, z0 + 0.03, Walnut);
  s.Box(x0, x1, 0.0, 2.0, z1 - 0.03, z1, Walnut);
  for (int k = 0; k < 5; ++k)
  {
    const double y = 0.05 + 0.45 * k;
    s.Box(x0, x1, y, y + 0.03, z0, z1, Walnut);
    if (k < 4)
    {
      // A row of books, in a few colours and heights.
      double z = z0 + 0.05;
      int n = k * 3;
      while (z + 0.06 < z1 - 0.05)
      {
        const double width = 0.04 + 0.02 * ((n * 7) % 3);
        const double height = 0.26 + 0.04 * ((n * 5) % 3);
        s.Box(x0 + 0.04, x1 - 0.04, y + 0.03, y + 0.03 + height, z, z + width, Books[n % 4]);
        z += width + 0.005;
        ++n;
      }
    }
  }
}

void Plant(Site& s, double x, double z, double y0, double size)
{
  s.Cylinder(x, z, 0.18 * size, y0, y0 + 0.4 * size, Terracotta);
  s.Cylinder(x, z, 0.02 * size, y0 + 0.4 * size, y0 + 0.9 * size, Walnut);
  s.Sphere(x, y0 + 1.05 * size, z, 0.35 * size, Leaf);
}

// A sofa along x or z, its back on the side of -facing.
void Sofa(Site& s, double x, double z, double length, bool alongX, int facing, Rgb c)
{
  const double hl = 0.5 * length;
  if (alongX)
  {
    s.Box(x - hl, x + hl, 0.0, 0.42, z - 0.45, z + 0.45, c);
    const double bz = z - facing * 0.35;
    s.Box(x - hl, x + hl, 0.42, 0.85, bz - 0.1, bz + 0.1, c);
    s.Box(x - hl, x - hl + 0.18, 0.42, 0.62, z - 0.45, z + 0.45, c);
    s.Box(x + hl - 0.18, x + hl, 0.42, 0.62, z - 0.45, z + 0.45, c);
  }
  else
  {
    s.Box(x - 0.45, x + 0.45, 0.0, 0.42, z - hl, z + hl, c);
    const double bx = x - facing * 0.35;
    s.Box(bx - 0.1, bx + 0.1, 0.42, 0.85, z - hl, z + hl, c);
    s.Box(x - 0.45, x + 0.45, 0.42, 0.62, z - hl, z - hl + 0.18, c);
    s.Box(x - 0.45, x + 0.45, 0.42, 0.62, z + hl - 0.18, z + hl, c);
  }
}

void CeilingLight(Site& s, double x, double z, double y)
{
  s.Box(x - 0.6, x + 0.6, y - 0.04, y, z - 0.15, z + 0.15, Light);
}

// Dimensions of the building.
constexpr double Wall = 0.2;      // interior wall thickness
constexpr double Outer = 0.3;     // outer wall thickness
constexpr double Storey = 3.0;    // height of the ground floor
constexpr double Roof = 6.0;      // height of the atrium
constexpr double HalfWidth = 10.0; // x from -10 to 10
constexpr double Depth = 20.0;    // z from 0 to -20
constexpr double Corridor = 1.3;  // half width of the corridor
} // namespace

vtkSmartPointer<vtkPolyData> MakeBuilding()
{
  Site s;
  const double W = HalfWidth, D = Depth, c = Corridor;

  // Ground outside, then the floors: stone in the corridor and the atrium,
  // oak in the office and the lounge, carpet in the meeting room.
  s.Box(-40.0, 40.0, -0.12, -0.1, -60.0, 20.0, Grass);
  for (int i = 0; i < 10; ++i)
  {
    s.Box(-c, c, -0.1, 0.0, -2.0 * (i + 1), -2.0 * i, (i % 2) ? Stone : StoneDark);
  }
  s.Box(-W, -c, -0.1, 0.0, -8.0, 0.0, Oak);
  s.Box(-W, -c, -0.1, 0.0, -D, -8.0, Carpet);
  s.Box(c, W, -0.1, 0.0, -6.0, 0.0, Oak);
  for (int i = 0; i < 7; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      s.Box(c + (W - c) * j / 4.0, c + (W - c) * (j + 1) / 4.0, -0.1, 0.0, -6.0 - 2.0 * (i + 1),
        -6.0 - 2.0 * i, ((i + j) % 2) ? Stone : StoneDark);
    }
  }

  // Outer walls, with the front door and windows.
  const double o = 0.5 * Outer;
  s.Wall(true, o, -W - Outer, W + Outer, Roof, Outer, OuterWall,
    { { -6.5, -3.5, 0.9, 2.4 }, { -1.0, 1.0, 0.0, 2.4 }, { 4.0, 7.0, 0.9, 2.4 } });
  s.Wall(true, -D - o, -W - Outer, W + Outer, Roof, Outer, OuterWall,
    { { -7.0, -4.0, 0.9, 2.4 }, { 3.0, 8.0, 3.9, 5.4 } });
  s.Wall(false, -W - o, -D, 0.0, Roof, Outer, OuterWall,
    { { -6.0, -2.0, 0.9, 2.4 }, { -17.0, -11.0, 0.9, 2.4 } });
  s.Wall(false, W + o, -D, 0.0, Roof, Outer, OuterWall,
    { { -4.5, -1.5, 0.9, 2.4 }, { -15.0, -9.0, 3.6, 5.4 } });

  // The corridor's walls: doorways into the office (z -4), the meeting room
  // (z -12), the lounge (z -3), and the atrium's wide opening (z -14.5 to -10).
  s.Wall(false, -c - 0.5 * Wall, -D, 0.0, Storey, Wall, Plaster,
    { { -13.0, -11.8, 0.0, 2.2 }, { -4.6, -3.4, 0.0, 2.2 } });
  s.Wall(false, c + 0.5 * Wall, -D, -6.0, Roof, Wall, AtriumWall, { { -14.5, -10.0, 0.0, 2.6 } });
  s.Wall(false, c + 0.5 * Wall, -6.0, 0.0, Storey, Wall, Plaster, { { -3.6, -2.4, 0.0, 2.2 } });
  // Between the office and the meeting room, and the lounge and the atrium
  // (a doorway between those two as well).
  s.Wall(true, -8.0, -W, -c - Wall, Storey, Wall, Plaster, { { -6.0, -5.0, 0.0, 2.2 } });
  s.Wall(true, -6.0, c + Wall, W, Roof, Wall, AtriumWall, { { 5.0, 6.2, 0.0, 2.2 } });

  // Ceilings: the ground floor's slab everywhere but over the atrium, whose
  // roof is at 6 m; the mezzanine at the back of the atrium.
  s.Box(-W, c + Wall, Storey, Storey + 0.2, -D, 0.0, Ceiling);
  s.Box(c + Wall, W, Storey, Storey + 0.2, -6.0, 0.0, Ceiling);
  s.Box(c + Wall, W, Roof, Roof + 0.2, -D, -6.0, Ceiling);
  s.Box(c + Wall, W, Storey - 0.25, Storey, -D, -16.0, Stone);
  // Its railing, open where the stairs arrive.
  for (double x = c + 0.4; x < 8.0; x += 0.8)
  {
    s.Box(x - 0.03, x + 0.03, Storey, Storey + 1.0, -16.06, -16.0, Steel);
  }
  s.Box(c + Wall, 8.1, Storey + 0.95, Storey + 1.02, -16.08, -15.98, Walnut);
  // The staircase along the east wall: 16 steps of 0.1875 m up to the mezzanine.
  for (int i = 0; i < 16; ++i)
  {
    const double z1 = -8.0 - 0.5 * i, z0 = z1 - 0.5;
    s.Box(8.2, W, 0.0, 0.1875 * (i + 1), z0, z1, (i % 2) ? Oak : Walnut);
  }
  s.Box(8.12, 8.2, 0.0, 4.0, -16.0, -8.0, Steel); // its balustrade panel

  // Ceiling lights.
  for (int i = 0; i < 5; ++i)
  {
    CeilingLight(s, 0.0, -2.0 - 4.0 * i, Storey);
  }
  CeilingLight(s, -5.5, -4.0, Storey);
  CeilingLight(s, -5.5, -14.0, Storey);
  CeilingLight(s, 5.5, -3.0, Storey);
  CeilingLight(s, 5.0, -11.0, Roof);
  CeilingLight(s, 5.0, -18.0, Storey - 0.25);

  // The office: two desks with chairs, bookshelves, a plant.
  Desk(s, -6.0, -2.2, 0.0, true);
  Chair(s, -6.0, -1.4, 0.0, 0, -1, Teal);
  Desk(s, -6.0, -5.6, 0.0, true);
  Chair(s, -6.0, -6.4, 0.0, 0, 1, Teal);
  Shelf(s, -W, 1, -7.6, -6.4);
  Shelf(s, -W, 1, -1.6, -0.4);
  Plant(s, -2.2, -0.8, 0.0, 1.0);
  Plant(s, -2.2, -7.2, 0.0, 0.8);

  // The meeting room: a long table with eight chairs, a screen, a plant.
  s.Box(-7.6, -3.6, 0.72, 0.78, -14.6, -13.4, Walnut);
  s.Box(-7.2, -7.0, 0.0, 0.72, -14.2, -13.8, Steel);
  s.Box(-4.2, -4.0, 0.0, 0.72, -14.2, -13.8, Steel);
  for (int k = 0; k < 4; ++k)
  {
    const double x = -7.0 + 1.0 * k;
    Chair(s, x, -12.9, 0.0, 0, -1, Fabric);
    Chair(s, x, -15.1, 0.0, 0, 1, Fabric);
  }
  s.Box(-W, -W + 0.06, 1.0, 2.4, -15.2, -12.8, { 20, 22, 28 }); // the screen
  Plant(s, -2.2, -19.2, 0.0, 1.2);

  // The lounge: a sofa, two armchairs, a low table, a plant.
  Sofa(s, 6.0, -5.2, 2.4, true, 1, Teal);
  Sofa(s, 8.9, -3.0, 1.0, false, -1, Fabric);
  Sofa(s, 3.2, -3.0, 1.0, false, 1, Fabric);
  s.Box(5.0, 7.0, 0.35, 0.4, -3.6, -2.4, Walnut);
  s.Box(5.9, 6.1, 0.0, 0.35, -3.1, -2.9, Steel);
  Plant(s, 9.2, -0.8, 0.0, 1.0);

  // The atrium: benches, a sculpture, tall plants; a desk on the mezzanine.
  Sofa(s, 4.5, -9.0, 2.0, true, -1, Carpet);
  Sofa(s, 4.5, -13.0, 2.0, true, 1, Carpet);
  s.Cylinder(5.5, -11.0, 0.45, 0.0, 0.9, Stone);
  s.Sphere(5.5, 1.45, -11.0, 0.55, { 200, 170, 60 });
  Plant(s, 2.3, -7.0, 0.0, 1.6);
  Plant(s, 7.2, -15.2, 0.0, 1.6);
  Desk(s, 5.0, -18.5, Storey, true);
  Chair(s, 5.0, -19.3, Storey, 0, 1, Teal);
  Plant(s, 2.2, -19.2, Storey, 1.0);

  // The corridor: a bench and plants against its walls, out of the way.
  s.Box(-c, -c + 0.45, 0.0, 0.45, -9.0, -7.0, Walnut);
  Plant(s, c - 0.35, -8.0, 0.0, 0.9);
  Plant(s, -c + 0.35, -17.0, 0.0, 0.9);
  return s.Finish();
}

void BuildingEntrance(double position[3], double focalPoint[3], double viewUp[3])
{
  position[0] = 0.0;
  position[1] = 1.7;
  position[2] = -0.8;
  focalPoint[0] = 0.0;
  focalPoint[1] = 1.7;
  focalPoint[2] = -5.8;
  viewUp[0] = 0.0;
  viewUp[1] = 1.0;
  viewUp[2] = 0.0;
}

vtkSmartPointer<vtkImageData> MakeBuildingViscosity(vtkPolyData* building)
{
  vtkNew<vtkProximityField> field;
  field->SetInputData(building);
  field->SetVoxelSize(0.2);
  field->SetPadding(0.0);
  field->SetNearValue(8.0);
  field->SetFalloffDistance(0.35);
  field->SetArrayName("Viscosity");
  field->Update();
  vtkSmartPointer<vtkImageData> image = field->GetOutput();
  // Only the viscosity is shipped; the distance stays with the generator.
  image->GetPointData()->RemoveArray("Distance");
  return image;
}

vtkSmartPointer<vtkImageData> MakeBuildingCollision(vtkPolyData* building)
{
  vtkNew<vtkProximityField> field;
  field->SetInputData(building);
  field->SetModelBounds(-HalfWidth - 1.0, HalfWidth + 1.0, -0.5, Roof + 0.5, -Depth - 1.0, 4.0);
  field->SetPadding(0.0);
  field->SetVoxelSize(0.1);
  // Exact where the walker's body (0.25 m) reads it: its radius and two cell
  // diagonals (vtkPhysicalCameraController::SetCollisionField).
  field->SetExactBand(0.6);
  field->Update();
  return field->GetOutput();
}

vtkSmartPointer<vtkImageData> MakePhantomVolume()
{
  // The ellipsoids of the 3D Shepp-Logan phantom (the "modified" contrasts):
  // density added, semi-axes (a, b, c), centre, rotation about z in degrees.
  struct Ellipsoid
  {
    double Density, A, B, C, X, Y, Z, Angle;
  };
  const Ellipsoid ellipsoids[] = {
    { 1.0, 0.69, 0.92, 0.81, 0.0, 0.0, 0.0, 0.0 },
    { -0.8, 0.6624, 0.874, 0.78, 0.0, -0.0184, 0.0, 0.0 },
    { -0.2, 0.11, 0.31, 0.22, 0.22, 0.0, 0.0, -18.0 },
    { -0.2, 0.16, 0.41, 0.28, -0.22, 0.0, 0.0, 18.0 },
    { 0.1, 0.21, 0.25, 0.41, 0.0, 0.35, -0.15, 0.0 },
    { 0.1, 0.046, 0.046, 0.05, 0.0, 0.1, 0.25, 0.0 },
    { 0.1, 0.046, 0.046, 0.05, 0.0, -0.1, 0.25, 0.0 },
    { 0.1, 0.046, 0.023, 0.05, -0.08, -0.605, 0.0, 0.0 },
    { 0.1, 0.023, 0.023, 0.02, 0.0, -0.606, 0.0, 0.0 },
    { 0.1, 0.023, 0.046, 0.02, 0.06, -0.605, 0.0, 0.0 },
  };
  const int n = 96;
  const double spacing = 2.0; // mm
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(-0.5 * spacing * (n - 1), -0.5 * spacing * (n - 1), -0.5 * spacing * (n - 1));
  vtkNew<vtkUnsignedCharArray> density;
  density->SetName("Density");
  density->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  auto sample = [&](double x, double y, double z)
  {
    double value = 0.0;
    for (const Ellipsoid& e : ellipsoids)
    {
      const double a = e.Angle * M_PI / 180.0;
      const double dx = x - e.X, dy = y - e.Y, dz = z - e.Z;
      const double u = std::cos(a) * dx + std::sin(a) * dy;
      const double v = -std::sin(a) * dx + std::cos(a) * dy;
      if ((u * u) / (e.A * e.A) + (v * v) / (e.B * e.B) + (dz * dz) / (e.C * e.C) <= 1.0)
      {
        value += e.Density;
      }
    }
    return value;
  };
  vtkIdType index = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        // The mean of 2 x 2 x 2 samples inside the voxel, in [-1, 1] units.
        double sum = 0.0;
        for (int s = 0; s < 8; ++s)
        {
          const double x = (i + 0.25 + 0.5 * (s & 1) - 0.5 * n) / (0.5 * n);
          const double y = (j + 0.25 + 0.5 * ((s >> 1) & 1) - 0.5 * n) / (0.5 * n);
          const double z = (k + 0.25 + 0.5 * ((s >> 2) & 1) - 0.5 * n) / (0.5 * n);
          sum += sample(x, y, z);
        }
        const double value = std::min(1.0, std::max(0.0, sum / 8.0));
        density->SetValue(index++, static_cast<unsigned char>(std::lround(255.0 * value)));
      }
    }
  }
  // A scanner's blur: [1 2 1] / 4 along each axis, twice.
  std::vector<double> values(density->GetNumberOfTuples());
  for (vtkIdType i = 0; i < density->GetNumberOfTuples(); ++i)
  {
    values[i] = density->GetValue(i);
  }
  std::vector<double> next(values.size());
  const vtkIdType strides[3] = { 1, n, static_cast<vtkIdType>(n) * n };
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const vtkIdType stride = strides[axis];
      for (vtkIdType i = 0; i < static_cast<vtkIdType>(values.size()); ++i)
      {
        const int c = static_cast<int>((i / stride) % n);
        const double before = c > 0 ? values[i - stride] : values[i];
        const double after = c < n - 1 ? values[i + stride] : values[i];
        next[i] = 0.25 * before + 0.5 * values[i] + 0.25 * after;
      }
      values.swap(next);
    }
  }
  for (vtkIdType i = 0; i < density->GetNumberOfTuples(); ++i)
  {
    density->SetValue(i, static_cast<unsigned char>(std::lround(values[i])));
  }
  image->GetPointData()->SetScalars(density);
  return image;
}

namespace
{
// Stages data for path in files (a temporary file of a unique name beside
// it, every write checked). "" or the error.
template <typename Writer, typename Data>
std::string Stage(files::FileSet& files, Data* data, const std::string& path)
{
  std::string temporary;
  const std::string error = files.Add(path, temporary);
  if (!error.empty())
  {
    return error;
  }
  vtkNew<Writer> writer;
  writer->SetInputData(data);
  writer->SetFileName(temporary.c_str());
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1 || writer->GetErrorCode() != vtkErrorCode::NoError)
  {
    return "cannot write '" + path + "'" +
      (writer->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError ? ": the disk is full" : "");
  }
  return "";
}
} // namespace

std::string WriteBuiltInData(const std::string& folder)
{
  struct stat info;
  if (stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode) ||
    access(folder.c_str(), W_OK) != 0)
  {
    return "'" + folder + "' is not a folder that can be written";
  }
  // The three files together or none: a full disk leaves the previous ones.
  files::FileSet files;
  vtkSmartPointer<vtkPolyData> building = MakeBuilding();
  std::string error = Stage<vtkXMLPolyDataWriter>(files, building.Get(), folder + "/building.vtp");
  if (error.empty())
  {
    error = Stage<vtkXMLImageDataWriter>(
      files, MakeBuildingViscosity(building).Get(), folder + "/building-viscosity.vti");
  }
  if (error.empty())
  {
    error = Stage<vtkXMLImageDataWriter>(files, MakePhantomVolume().Get(), folder + "/phantom.vti");
  }
  return error.empty() ? files.Commit() : error;
}

} // namespace walkthrough
} // namespace physcam
