// SPDX-License-Identifier: BSD-3-Clause
// vtkVolumeProximityField beside ITK's signed Maurer distance map (Debian's
// libinsighttoolkit5-dev, built when ITK is found), in one run, on the
// volumes of Testing/Benchmarks/bench_volume_field.py: Colin27 (ch2.nii.gz)
// at a quarter of its range, and a hollow sphere of n³ points (256³; 512³
// too with PHYSCAM_BENCH_LARGE=1 in the environment). ITK's distance is to
// the voxels of the thresholded mask, in whole-voxel steps; ours is to the
// iso-surface interpolated within the cells. The mask is made outside the
// timing, as SciPy's is in the script.
//   PhysCamBenchmarks --benchmark_filter='VolumeField|ItkSignedMaurer'
#include "vtkVolumeProximityField.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <itkImage.h>
#include <itkSignedMaurerDistanceMapImageFilter.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
struct Volume
{
  vtkSmartPointer<vtkImageData> Image;
  double Iso = 0.0;
};

// Colin27 at a quarter of its range above its least value (the head).
Volume Colin27()
{
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(PHYSCAM_COLIN27);
  reader->Update();
  Volume v;
  v.Image = vtkSmartPointer<vtkImageData>::New();
  v.Image->ShallowCopy(reader->GetOutput());
  double range[2] = { 0.0, 0.0 };
  if (vtkDataArray* s = v.Image->GetPointData()->GetScalars())
  {
    s->GetRange(range, 0);
  }
  v.Iso = range[0] + 0.25 * (range[1] - range[0]);
  return v;
}

// A ball of radius n/3 about the middle with a ball of n/6 hollowed out of
// it: min(n/3 - r, r - n/6), through 0 at both spheres.
Volume HollowSphere(int n)
{
  Volume v;
  v.Image = vtkSmartPointer<vtkImageData>::New();
  v.Image->SetDimensions(n, n, n);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfValues(static_cast<vtkIdType>(n) * n * n);
  const double c = 0.5 * (n - 1);
  vtkIdType p = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i, ++p)
      {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        values->SetValue(p, static_cast<float>(std::min(n / 3.0 - r, r - n / 6.0)));
      }
    }
  }
  v.Image->GetPointData()->SetScalars(values);
  return v;
}

Volume VolumeOf(int which)
{
  return which == 0 ? Colin27() : HollowSphere(which);
}

void VolumeField(benchmark::State& state)
{
  const Volume v = VolumeOf(static_cast<int>(state.range(0)));
  vtkNew<vtkVolumeProximityField> field;
  field->SetInputData(v.Image);
  field->SetIsoValue(v.Iso);
  for (auto _ : state)
  {
    field->Modified();
    field->Update();
    benchmark::DoNotOptimize(field->GetOutput()->GetPointData()->GetArray("Distance"));
  }
  state.counters["triangles"] = static_cast<double>(field->GetNumberOfTriangles());
  state.counters["points"] = static_cast<double>(v.Image->GetNumberOfPoints());
}

void ItkSignedMaurer(benchmark::State& state)
{
  const Volume v = VolumeOf(static_cast<int>(state.range(0)));
  using Mask = itk::Image<unsigned char, 3>;
  using Distance = itk::Image<float, 3>;
  int dims[3];
  v.Image->GetDimensions(dims);
  double spacing[3];
  v.Image->GetSpacing(spacing);
  auto mask = Mask::New();
  Mask::RegionType region;
  Mask::SizeType size;
  for (int a = 0; a < 3; ++a)
  {
    size[a] = static_cast<itk::SizeValueType>(dims[a]);
  }
  region.SetSize(size);
  mask->SetRegions(region);
  mask->SetSpacing(spacing);
  mask->Allocate();
  vtkDataArray* scalars = v.Image->GetPointData()->GetScalars();
  unsigned char* out = mask->GetBufferPointer();
  for (vtkIdType p = 0; p < v.Image->GetNumberOfPoints(); ++p)
  {
    out[p] = scalars->GetComponent(p, 0) >= v.Iso ? 1 : 0;
  }
  for (auto _ : state)
  {
    auto maurer = itk::SignedMaurerDistanceMapImageFilter<Mask, Distance>::New();
    maurer->SetInput(mask);
    maurer->SetBackgroundValue(0);
    maurer->SetUseImageSpacing(true);
    maurer->SetSquaredDistance(false);
    maurer->SetInsideIsPositive(false);
    maurer->Update();
    benchmark::DoNotOptimize(maurer->GetOutput()->GetBufferPointer());
  }
  state.counters["points"] = static_cast<double>(v.Image->GetNumberOfPoints());
}

// 0: Colin27; n: the hollow sphere of n³ points.
void Volumes(benchmark::internal::Benchmark* b)
{
  b->Arg(0)->Arg(256);
  const char* large = std::getenv("PHYSCAM_BENCH_LARGE");
  if (large && std::string(large) == "1")
  {
    b->Arg(512);
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
}
} // namespace

BENCHMARK(VolumeField)->Apply(Volumes);
BENCHMARK(ItkSignedMaurer)->Apply(Volumes);
