// SPDX-License-Identifier: BSD-3-Clause
/**
 * A small built-in scene: a corridor 3 m wide, 3 m high and 30 m long along
 * -z, with a floor of alternating tiles, walls, coloured pillars every 4 m and
 * a far wall, as one vtkPolyData with RGB cell colours ("Colors"). World up is
 * +y, the floor is at y = 0 and the corridor starts at z = 0.
 *
 * A test fixture, header-only: the image tests and the benchmarks fly it.
 */
#ifndef PhysCamCorridorScene_h
#define PhysCamCorridorScene_h

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

namespace physcam
{

inline vtkSmartPointer<vtkPolyData> MakeCorridorScene()
{
  vtkNew<vtkAppendPolyData> append;
  auto box = [&](double x0, double x1, double y0, double y1, double z0, double z1, unsigned char r,
               unsigned char g, unsigned char b)
  {
    vtkNew<vtkCubeSource> cube;
    cube->SetBounds(x0, x1, y0, y1, z0, z1);
    cube->Update();
    vtkSmartPointer<vtkPolyData> piece = cube->GetOutput();
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("Colors");
    colors->SetNumberOfComponents(3);
    for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
    {
      colors->InsertNextTuple3(r, g, b);
    }
    piece->GetPointData()->RemoveArray("Normals");
    piece->GetPointData()->RemoveArray("TCoords");
    piece->GetCellData()->SetScalars(colors);
    append->AddInputData(piece);
  };
  const double length = 30.0;
  // Floor tiles, 1.5 m, in two greys.
  for (int i = 0; i < 20; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      const unsigned char shade = ((i + j) % 2) ? 170 : 110;
      box(-1.5 + 1.5 * j, 1.5 * j, -0.05, 0.0, -1.5 * (i + 1), -1.5 * i, shade, shade, shade);
    }
  }
  box(-1.7, -1.5, 0.0, 3.0, -length, 0.0, 200, 190, 160);        // left wall
  box(1.5, 1.7, 0.0, 3.0, -length, 0.0, 160, 180, 200);          // right wall
  box(-1.7, 1.7, 3.0, 3.1, -length, 0.0, 235, 235, 235);         // ceiling
  box(-1.7, 1.7, 0.0, 3.0, -length - 0.2, -length, 90, 60, 140); // far wall
  const unsigned char palette[6][3] = { { 220, 60, 50 }, { 240, 170, 40 }, { 70, 170, 80 },
    { 50, 120, 210 }, { 150, 70, 180 }, { 30, 180, 180 } };
  for (int k = 0; k < 7; ++k)
  {
    const double z = -4.0 * (k + 1);
    const unsigned char* c = palette[k % 6];
    box(-1.5, -1.2, 0.0, 2.2, z - 0.3, z, c[0], c[1], c[2]);     // pillars on the left
    box(1.2, 1.5, 0.0, 2.2, z - 2.3, z - 2.0, c[2], c[1], c[0]); // and on the right
  }
  box(-0.4, 0.4, 0.0, 0.8, -14.4, -13.6, 120, 80, 40); // a crate in the middle
  append->Update();
  vtkSmartPointer<vtkPolyData> scene = append->GetOutput();
  return scene;
}

/// The corridor as an actor, with enough ambient light that walls seen at a
/// grazing angle under the headlight keep their colour.
inline vtkSmartPointer<vtkActor> MakeCorridorActor()
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(MakeCorridorScene());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.45);
  actor->GetProperty()->SetDiffuse(0.65);
  return actor;
}

} // namespace physcam

#endif
