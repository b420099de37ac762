// SPDX-License-Identifier: BSD-3-Clause
// Parameter fields, in one run beside their VTK baselines:
// - one sample of a field (128³ and 512³ float images, random positions)
//   beside a one-point vtkProbeFilter update on the same image;
// - building a 128³ proximity field from 10⁴, 10⁵ and 10⁶ triangles beside
//   vtkImplicitPolyDataDistance evaluated point by point (on a 16³ grid: the
//   cost per point, times 128³, is the baseline's time for the full grid).
#include "PhysCamField.h"
#include "vtkPhysCamImageField.h"
#include "vtkProximityField.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProbeFilter.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>
#include <random>

namespace
{
// A float image of n³ points over [-1, 1]³ with a smooth positive field.
vtkSmartPointer<vtkImageData> MakeImage(int n)
{
  static std::map<int, vtkSmartPointer<vtkImageData>> cache;
  auto& image = cache[n];
  if (!image)
  {
    image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(n, n, n);
    image->SetOrigin(-1.0, -1.0, -1.0);
    const double s = 2.0 / (n - 1);
    image->SetSpacing(s, s, s);
    vtkNew<vtkFloatArray> values;
    values->SetName("Viscosity");
    values->SetNumberOfValues(static_cast<vtkIdType>(n) * n * n);
    float* v = values->GetPointer(0);
    for (vtkIdType k = 0; k < n; ++k)
    {
      for (vtkIdType j = 0; j < n; ++j)
      {
        for (vtkIdType i = 0; i < n; ++i)
        {
          v[(k * n + j) * n + i] =
            static_cast<float>(1.0 + 0.5 * std::sin(0.1 * i + 0.2 * j + 0.3 * k));
        }
      }
    }
    image->GetPointData()->SetScalars(values);
  }
  return image;
}

std::vector<double> RandomPositions()
{
  std::mt19937 random(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> p(3 * 4096);
  for (double& x : p)
  {
    x = u(random);
  }
  return p;
}

// The benchmarks' field of n³ points (false: refused, the benchmark skipped).
bool MakeField(benchmark::State& state, vtkSmartPointer<vtkImageData>& image,
  physcam::ScalarField& field)
{
  image = MakeImage(static_cast<int>(state.range(0)));
  if (!physcam::FieldFromImage(image, "Viscosity", field).empty())
  {
    state.SkipWithError("the field was refused");
    return false;
  }
  return true;
}

void FieldSample(benchmark::State& state)
{
  vtkSmartPointer<vtkImageData> image;
  physcam::ScalarField field;
  if (!MakeField(state, image, field))
  {
    return;
  }
  const std::vector<double> p = RandomPositions();
  size_t n = 0;
  for (auto _ : state)
  {
    const double* x = &p[3 * (n++ & 4095)];
    benchmark::DoNotOptimize(field.Sample({ x[0], x[1], x[2] }));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(FieldSample)->Arg(128)->Arg(512);

// The sample with its gradient, as a contact reads it, beside FieldSample.
void FieldSampleWithGradient(benchmark::State& state)
{
  vtkSmartPointer<vtkImageData> image;
  physcam::ScalarField field;
  if (!MakeField(state, image, field))
  {
    return;
  }
  const std::vector<double> p = RandomPositions();
  size_t n = 0;
  physcam::Vec3 gradient;
  for (auto _ : state)
  {
    const double* x = &p[3 * (n++ & 4095)];
    benchmark::DoNotOptimize(field.SampleWithGradient({ x[0], x[1], x[2] }, gradient));
    benchmark::DoNotOptimize(gradient);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(FieldSampleWithGradient)->Arg(128)->Arg(512);

void ProbeFilterOnePoint(benchmark::State& state)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(static_cast<int>(state.range(0)));
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  vtkNew<vtkPolyData> probePoint;
  probePoint->SetPoints(points);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(probePoint);
  probe->SetSourceData(image);
  probe->Update();
  const std::vector<double> p = RandomPositions();
  size_t n = 0;
  for (auto _ : state)
  {
    const double* x = &p[3 * (n++ & 4095)];
    points->SetPoint(0, x);
    points->Modified();
    probe->Update();
    benchmark::DoNotOptimize(probe->GetOutput()->GetPointData()->GetScalars()->GetComponent(0, 0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(ProbeFilterOnePoint)->Arg(128)->Arg(512);

// A sphere of about the given number of triangles: 2·r·(r - 2) for resolution r.
vtkSmartPointer<vtkPolyData> Sphere(long triangles)
{
  const int r = static_cast<int>(std::ceil(1.0 + std::sqrt(1.0 + triangles / 2.0)));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(r);
  sphere->SetPhiResolution(r);
  sphere->Update();
  return sphere->GetOutput();
}

void ProximityField128(benchmark::State& state)
{
  vtkSmartPointer<vtkPolyData> scene = Sphere(state.range(0));
  for (auto _ : state)
  {
    vtkNew<vtkProximityField> field;
    field->SetInputData(scene);
    field->SetDimensions(128, 128, 128);
    field->Update();
    benchmark::DoNotOptimize(field->GetOutput()->GetPointData()->GetScalars());
    state.counters["triangles"] = static_cast<double>(field->GetNumberOfTriangles());
  }
}
BENCHMARK(ProximityField128)
  ->Arg(10000)
  ->Arg(100000)
  ->Arg(1000000)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// vtkImplicitPolyDataDistance point by point on a 16³ grid over the sphere's
// bounds (its locator built once, outside the timing); the counter gives the
// time the same evaluation takes for the 128³ grid (512 times as many points).
void ImplicitDistance16Scaled(benchmark::State& state)
{
  vtkSmartPointer<vtkPolyData> scene = Sphere(state.range(0));
  vtkNew<vtkImplicitPolyDataDistance> distance;
  distance->SetInput(scene);
  double total = 0.0;
  for (auto _ : state)
  {
    const auto begin = std::chrono::steady_clock::now();
    double sum = 0.0;
    const int n = 16;
    for (int k = 0; k < n; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          double x[3] = { -0.55 + 1.1 * i / (n - 1), -0.55 + 1.1 * j / (n - 1),
            -0.55 + 1.1 * k / (n - 1) };
          sum += distance->EvaluateFunction(x);
        }
      }
    }
    benchmark::DoNotOptimize(sum);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  state.counters["seconds_for_128_cubed"] = total / static_cast<double>(state.iterations()) *
    (128.0 * 128.0 * 128.0) / (16.0 * 16.0 * 16.0);
}
BENCHMARK(ImplicitDistance16Scaled)
  ->Arg(10000)
  ->Arg(100000)
  ->Arg(1000000)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
} // namespace
