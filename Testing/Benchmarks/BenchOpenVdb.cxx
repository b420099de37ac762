// SPDX-License-Identifier: BSD-3-Clause
// The same sphere as ProximityField128 (BenchFields.cxx), through OpenVDB's
// mesh-to-level-set: the narrow band of the given half width in voxels, with
// the voxel size of vtkProximityField's 128³ grid over the sphere (its bounds
// grown by the same padding). Built only when OpenVDB is found; run side by
// side with ProximityField128 in one run:
//   PhysCamBenchmarks --benchmark_filter='ProximityField128/1000000|OpenVdb'
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace
{
// The sphere of about n triangles, as BenchFields.cxx makes it.
vtkSmartPointer<vtkPolyData> VdbSphere(long triangles)
{
  const int r = static_cast<int>(std::ceil(1.0 + std::sqrt(1.0 + triangles / 2.0)));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(r);
  sphere->SetPhiResolution(r);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputConnection(sphere->GetOutputPort());
  triangulate->Update();
  return triangulate->GetOutput();
}

void OpenVdbMeshToLevelSet(benchmark::State& state)
{
  openvdb::initialize();
  vtkSmartPointer<vtkPolyData> mesh = VdbSphere(1000000);
  std::vector<openvdb::Vec3s> points(static_cast<size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    points[static_cast<size_t>(i)] = openvdb::Vec3s(
      static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  }
  std::vector<openvdb::Vec3I> triangles;
  vtkCellArray* polys = mesh->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    triangles.emplace_back(static_cast<unsigned>(ids->GetId(0)),
      static_cast<unsigned>(ids->GetId(1)), static_cast<unsigned>(ids->GetId(2)));
  }
  // vtkProximityField's grid: the bounds (diagonal 1.732 for the unit-
  // diameter sphere) grown by 5% of the diagonal on every side, 128 points
  // along the longest axis.
  double bounds[6];
  mesh->GetBounds(bounds);
  const double diagonal = std::sqrt(3.0) * (bounds[1] - bounds[0]);
  const double voxel = (bounds[1] - bounds[0] + 2.0 * 0.05 * diagonal) / 127.0;
  const auto transform = openvdb::math::Transform::createLinearTransform(voxel);
  std::vector<openvdb::Vec3s> indexPoints(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    indexPoints[i] = transform->worldToIndex(points[i]);
  }
  const float halfWidth = static_cast<float>(state.range(0));
  for (auto _ : state)
  {
    openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec3I> adapter(
      indexPoints, triangles);
    auto grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
      adapter, *transform, halfWidth, halfWidth);
    benchmark::DoNotOptimize(grid->activeVoxelCount());
    state.counters["voxels"] = static_cast<double>(grid->activeVoxelCount());
  }
  state.counters["triangles"] = static_cast<double>(triangles.size());
  state.counters["voxel"] = voxel;
}
BENCHMARK(OpenVdbMeshToLevelSet)->Arg(1)->Arg(3)->Arg(20)->Arg(57)->Unit(benchmark::kMillisecond)->UseRealTime();
} // namespace
