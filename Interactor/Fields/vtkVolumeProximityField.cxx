// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVolumeProximityField.h"
#include "vtkPhysCamImageField.h"

#include "PhysCamDistanceField.h"
#include "PhysCamParallel.h"
#include "PhysCamMemory.h"
#include "PhysCamParameters.h"

#include "vtkArrayDispatch.h"
#include "vtkCommunicator.h"
#include "vtkDataArrayRange.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkVolumeProximityField);
vtkCxxSetObjectMacro(vtkVolumeProximityField, TransferFunction, vtkPiecewiseFunction);

vtkVolumeProximityField::vtkVolumeProximityField()
{
  this->SetArrayName("Viscosity");
}

vtkVolumeProximityField::~vtkVolumeProximityField()
{
  this->SetArrayName(nullptr);
  this->SetOpacityFunction(nullptr);
  this->SetTransferFunction(nullptr);
}

void vtkVolumeProximityField::SetIsoValue(double value)
{
  if (this->IsoValue != value || !this->UseIsoValue)
  {
    this->IsoValue = value;
    this->UseIsoValue = true;
    this->Modified();
  }
}

void vtkVolumeProximityField::SetOpacityFunction(vtkPiecewiseFunction* function)
{
  if (this->OpacityFunction == function)
  {
    return;
  }
  if (this->OpacityFunction)
  {
    this->OpacityFunction->UnRegister(this);
  }
  this->OpacityFunction = function;
  if (function)
  {
    function->Register(this);
  }
  this->UseIsoValue = function == nullptr;
  this->Modified();
}

bool vtkVolumeProximityField::GetUseIsoValue()
{
  return this->VisibleBy == VISIBLE_BY_LAST_SET ? this->UseIsoValue
                                                : this->VisibleBy == VISIBLE_BY_ISO_VALUE;
}

vtkMTimeType vtkVolumeProximityField::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkPiecewiseFunction* f : { this->OpacityFunction, this->TransferFunction })
  {
    if (f)
    {
      t = std::max(t, f->GetMTime());
    }
  }
  return t;
}

int vtkVolumeProximityField::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkVolumeProximityField::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The output is the input's grid.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (in)
  {
    int extent[6];
    in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  }
  vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_FLOAT, 1);
  return 1;
}

int vtkVolumeProximityField::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The boundary of the filter: a failed allocation or an exception of a
  // dependency is an error of this filter, never a crash of the program.
  try
  {
    return this->ComputeField(request, inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "out of memory while computing the volume's field");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "the volume's field was not computed: " << e.what());
  }
  return 0;
}

// The passes of ComputeField, each a function of its own: the refusals, the
// level, the boundary, the distances; the values are AddProximityArrays'.
struct vtkVolumeProximityFieldPasses
{
  // Calls visit(t, n, value) on the first count values of the one-component
  // scalars, shared out over threads in shares of consecutive values (t the
  // share's thread, in [0, threads)), in order within each share while it
  // returns true: read as their own type where VTK's dispatch knows the
  // array, else through GetComponent, by one thread.
  template <typename Visit>
  static void VisitShares(vtkDataArray* scalars, vtkIdType count, int threads, Visit&& visit)
  {
    const auto typed = [count, threads, &visit](auto* array)
    {
      physcam::fields::Parallel(threads, count,
        [array, &visit](int t, std::int64_t begin, std::int64_t end)
        {
          vtkIdType n = begin;
          for (const auto value : vtk::DataArrayValueRange<1>(array, begin, end))
          {
            if (!visit(t, n++, static_cast<double>(value)))
            {
              return;
            }
          }
        });
    };
    if (!vtkArrayDispatch::Dispatch::Execute(scalars, typed))
    {
      for (vtkIdType n = 0; n < count && visit(0, n, scalars->GetComponent(n, 0)); ++n)
      {
      }
    }
  }

  // visit(n, value) on the first count values, in order, while it returns
  // true, on the calling thread.
  template <typename Visit>
  static void VisitValues(vtkDataArray* scalars, vtkIdType count, Visit&& visit)
  {
    VisitShares(scalars, count, 1, [&visit](int, vtkIdType n, double v) { return visit(n, v); });
  }

  // x·2^-e as std::ldexp(x, -e) gives it: a product by the power of two
  // when that is a normal double (one rounding either way), else ldexp.
  struct Scaling
  {
    explicit Scaling(int e)
      : E(e)
      , Product(e > -1000 && e < 1000)
      , Factor(std::ldexp(1.0, -e))
    {
    }
    double Of(double x) const { return this->Product ? x * this->Factor : std::ldexp(x, -this->E); }
    int E;
    bool Product;
    double Factor;
  };

  // One ComputeField's piece of the volume, the whole volume, the processes.
  struct Run
  {
    vtkImageData* Input = nullptr;
    vtkMultiProcessController* Controller = nullptr;
    bool Parallel = false;
    int Piece[6] = { 0, -1, 0, -1, 0, -1 };
    int Whole[6] = { 0, -1, 0, -1, 0, -1 };
    int Dims[3] = { 0, 0, 0 };
    int WholeDims[3] = { 0, 0, 0 };
    vtkIdType Count = 0;
    vtkDataArray* Scalars = nullptr;
    double Spacing[3] = { 1.0, 1.0, 1.0 };
    // The level's rule (Levels sets it): the scalar, or its opacity, less
    // Less, both scaled by 2^-E.
    vtkPiecewiseFunction* Opacity = nullptr;
    double Less = 0.0;
    int E = 0;

    float LevelAt(vtkIdType n) const
    {
      double value = this->Scalars->GetComponent(n, 0);
      if (this->Opacity)
      {
        const double o = this->Opacity->GetValue(value);
        value = std::isfinite(o) ? o : 0.0;
      }
      const Scaling scaling(this->E);
      return static_cast<float>(scaling.Of(value) - scaling.Of(this->Less));
    }

    // Whether here is true on any process (MAX_OP) and the value reduced
    // over them: collectives, which every process reaches in the same order.
    bool Anywhere(bool here, int operation) const
    {
      if (!this->Parallel)
      {
        return here;
      }
      const int mine = here ? 1 : 0;
      int all = mine;
      this->Controller->AllReduce(&mine, &all, 1, operation);
      return all != 0;
    }
    double Reduce(double value, int operation) const
    {
      double all = value;
      if (this->Parallel)
      {
        this->Controller->AllReduce(&value, &all, 1, operation);
      }
      return all;
    }
  };

  // What is wrong with this process's piece, "" when nothing; the range of
  // its values in low and high.
  static std::string Refusal(vtkVolumeProximityField& f, const Run& run, double& low, double& high)
  {
    vtkImageData* input = run.Input;
    const int* piece = run.Piece;
    const int* dims = run.Dims;
    const int* wholeDims = run.WholeDims;
    const vtkIdType count = run.Count;
    vtkDataArray* scalars = run.Scalars;
    // What is wrong with this process's piece, "" when nothing.
    std::string bad;
    const std::string nan = physcam::FirstNaNSetting(
      { { "NearValue", f.NearValue }, { "FalloffDistance", f.FalloffDistance },
        { "ExactBand", f.ExactBand }, { "OpacityThreshold", f.OpacityThreshold },
        { "IsoValue", f.GetUseIsoValue() ? f.IsoValue : 0.0 } });
    if (!input || static_cast<vtkIdType>(wholeDims[0]) * wholeDims[1] * wholeDims[2] == 0)
    {
      bad = "no volume: the input is empty";
    }
    else if (!nan.empty())
    {
      bad = "refused: " + nan + "; every setting must be a number";
    }
    else if (!f.GetUseIsoValue() && !f.OpacityFunction)
    {
      bad = "VisibleBy is the opacity function, but no opacity function is set "
            "(SetOpacityFunction)";
    }
    else if (wholeDims[0] < 2 || wholeDims[1] < 2 || wholeDims[2] < 2)
    {
      bad = "the image is " + std::to_string(wholeDims[0]) + " x " + std::to_string(wholeDims[1]) +
        " x " + std::to_string(wholeDims[2]) +
        " points: a volume field needs a three-dimensional image (at least 2 points on each axis)";
    }
    else if (count > 0 && !scalars)
    {
      bad = "the volume has no scalars (no active point scalars)";
    }
    else if (count > 0 && scalars->GetNumberOfComponents() != 1)
    {
      bad = std::string("the volume's scalars '") + (scalars->GetName() ? scalars->GetName() : "") +
        "' have " + std::to_string(scalars->GetNumberOfComponents()) +
        " components; a volume field needs one";
    }
    else
    {
      // A rotation keeps distances; anything else would not.
      const double* m = input->GetDirectionMatrix()->GetData();
      for (int i = 0; i < 3 && bad.empty(); ++i)
      {
        for (int j = 0; j < 3 && bad.empty(); ++j)
        {
          double dot = 0.0;
          for (int k = 0; k < 3; ++k)
          {
            dot += m[3 * k + i] * m[3 * k + j];
          }
          if (!(std::fabs(dot - (i == j ? 1.0 : 0.0)) <= 1e-6))
          {
            bad = "the volume's direction matrix is not a rotation (its columns are not "
                  "orthonormal), so it does not keep distances";
          }
        }
      }
      // The distances are floats (normal from 1.2e-38 to 3.4e38): a thousandth
      // of a voxel and the volume's diagonal (up to 2^31 voxels along an axis)
      // must fit. A voxel of 1e-300 gave a field of zeros, one of 1e300 none,
      // and a negative or zero size a field of +-3.4e38 or a flattened one.
      const double* given = input->GetSpacing();
      for (int a = 0; a < 3 && bad.empty(); ++a)
      {
        if (!physcam::IsFloatDistanceCell(given[a]))
        {
          char sizes[96];
          std::snprintf(sizes, sizeof(sizes), "(%.6g, %.6g, %.6g)", given[0], given[1], given[2]);
          bad = std::string("the volume's spacing is ") + sizes +
            ": each voxel's size must be from 1e-30 to 1e25 (the field's distances are floats)" +
            (given[a] < 0.0 ? "; a direction matrix, not a negative spacing, turns an axis" : "");
        }
      }
      if (bad.empty())
      {
        // What the field of this piece holds, a point at a time: the distance
        // field's work over the whole volume (see below; its distances are the
        // output's "Distance" when the piece is the whole, else a copy), the
        // level and its bordered copy (two floats), the opacities (a double)
        // when they decide, and the output's value array (and its "Distance"
        // for a piece). Refused before any of it is taken, with its size: an
        // allocation the machine cannot back may not fail, but end the process.
        physcam::Grid wholeGrid;
        for (int a = 0; a < 3; ++a)
        {
          wholeGrid.Dimensions[a] = wholeDims[a];
        }
        const std::uint64_t points = static_cast<std::uint64_t>(count);
        bad = physcam::CheckMemory(physcam::DistanceFieldBytes(wholeGrid) +
            (8 + (f.GetUseIsoValue() ? 0 : 8) +
              (count == static_cast<vtkIdType>(wholeDims[0]) * wholeDims[1] * wholeDims[2] ? 4
                                                                                           : 8)) *
              points,
          "the field of a volume of " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
            " x " + std::to_string(dims[2]) + " points");
      }
    }
    low = std::numeric_limits<double>::infinity();
    high = -std::numeric_limits<double>::infinity();
    if (bad.empty() && count > 0)
    {
      bad = Range(run, low, high);
    }
    return bad;
  }

  // The range of the piece's values in low and high (on all the cores), or
  // the first value that is not finite, named by its place in the whole
  // volume: each share's range and its first such value, the piece's first
  // the first of the shares'.
  static std::string Range(const Run& run, double& low, double& high)
  {
    const int* piece = run.Piece;
    const int* dims = run.Dims;
    struct Share
    {
      double Low = std::numeric_limits<double>::infinity();
      double High = -std::numeric_limits<double>::infinity();
      vtkIdType Bad = -1;
      double Value = 0.0;
    };
    const int threads = physcam::fields::PassThreads(0);
    std::vector<Share> shares(static_cast<std::size_t>(threads));
    VisitShares(run.Scalars, run.Count, threads,
      [&shares](int t, vtkIdType n, double v)
      {
        Share& share = shares[static_cast<std::size_t>(t)];
        if (std::isfinite(v))
        {
          share.Low = std::min(share.Low, v);
          share.High = std::max(share.High, v);
          return true;
        }
        share.Bad = n;
        share.Value = v;
        return false;
      });
    const Share* first = nullptr;
    for (const Share& share : shares)
    {
      low = std::min(low, share.Low);
      high = std::max(high, share.High);
      if (share.Bad >= 0 && (!first || share.Bad < first->Bad))
      {
        first = &share;
      }
    }
    if (!first)
    {
      return "";
    }
    const vtkIdType n = first->Bad;
    const vtkIdType i = n % dims[0] + piece[0];
    const vtkIdType j = (n / dims[0]) % dims[1] + piece[2];
    const vtkIdType k = n / (static_cast<vtkIdType>(dims[0]) * dims[1]) + piece[4];
    return "the volume's value at point (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
      std::to_string(k) + ") is " + physcam::FormatExact(first->Value) + ": values must be finite";
  }

  // The level (see below), or what refuses the volume (the same on every
  // process: its tests are on the whole volume's reductions).
  static std::string Levels(
    vtkVolumeProximityField& f, Run& run, double low, double high, std::vector<float>& level)
  {
    const vtkIdType count = run.Count;
    vtkDataArray* scalars = run.Scalars;
    const std::string range =
      "[" + physcam::FormatExact(low) + ", " + physcam::FormatExact(high) + "]";
    // The level whose zero set is the boundary: >= 0 where visible. It is a
    // float, of the data's values less the iso-value (or the opacities less
    // the threshold), each scaled by one power of two, 2^-e, with 2^e the
    // largest of their magnitudes: exact, and the boundary is where it was
    // (a crossing's place is a ratio of two levels), but values of 1e-310 are
    // no longer lost in the float (their levels were all 0, and everything
    // visible) nor values of 1e300 made infinite.
    level.assign(static_cast<size_t>(count), 0.0f);
    if (f.GetUseIsoValue())
    {
      if (!(f.IsoValue > low && f.IsoValue <= high))
      {
        std::ostringstream message;
        message << "IsoValue = " << physcam::FormatExact(f.IsoValue)
                << " is outside the data's range " << range << ": "
                << (f.IsoValue > high ? "nothing" : "everything")
                << " would be visible, and there is no boundary";
        return message.str();
      }
      const int e =
        std::ilogb(std::max({ std::fabs(low), std::fabs(high), std::fabs(f.IsoValue) }));
      run.Opacity = nullptr;
      run.Less = f.IsoValue;
      run.E = e;
      const Scaling scaling(e);
      const double less = scaling.Of(f.IsoValue);
      VisitShares(scalars, count, physcam::fields::PassThreads(0),
        [&](int, vtkIdType n, double v)
        {
          level[static_cast<size_t>(n)] = static_cast<float>(scaling.Of(v) - less);
          return true;
        });
    }
    else
    {
      double largest = 0.0;
      std::vector<double> opacity(static_cast<size_t>(count));
      VisitValues(scalars, count,
        [&](vtkIdType n, double v)
        {
          const double o = f.OpacityFunction->GetValue(v);
          opacity[static_cast<size_t>(n)] = std::isfinite(o) ? o : 0.0;
          largest = std::max(largest, opacity[static_cast<size_t>(n)]);
          return true;
        });
      largest = run.Reduce(largest, vtkCommunicator::MAX_OP);
      if (!(largest > 0.0))
      {
        std::ostringstream message;
        message << "the opacity function is transparent over the data's range " << range
                << ": nothing is visible";
        return message.str();
      }
      const double threshold = f.OpacityThreshold > 0.0 ? f.OpacityThreshold : 0.5 * largest;
      const int e = std::ilogb(std::max(largest, threshold));
      run.Opacity = f.OpacityFunction;
      run.Less = threshold;
      run.E = e;
      const Scaling scaling(e);
      const double less = scaling.Of(threshold);
      bool any = false, all = true;
      for (vtkIdType n = 0; n < count; ++n)
      {
        const double l = opacity[static_cast<size_t>(n)] - threshold;
        level[static_cast<size_t>(n)] =
          static_cast<float>(scaling.Of(opacity[static_cast<size_t>(n)]) - less);
        any = any || l >= 0.0;
        all = all && l >= 0.0;
      }
      any = run.Anywhere(any, vtkCommunicator::MAX_OP);
      all = !run.Anywhere(!all, vtkCommunicator::MAX_OP);
      if (!any || all)
      {
        std::ostringstream message;
        message << "with the opacity threshold " << physcam::FormatExact(threshold)
                << (any ? " everything" : " nothing") << " is visible over the data's range "
                << range << ", so there is no boundary";
        return message.str();
      }
    }
    return "";
  }

  // The boundary (see below) in mesh (the level's floats are let go once
  // the contour has them), or why there is none.
  static std::string Boundary(
    const Run& run, std::vector<float>& level, physcam::TriangleMesh& mesh)
  {
    const int* piece = run.Piece;
    const int* whole = run.Whole;
    const int* dims = run.Dims;
    const vtkIdType count = run.Count;
    const double* spacing = run.Spacing;
    // The boundary: the level's zero iso-surface, in the frame of the grid's
    // index axes scaled by the spacing (the whole volume's first point at 0).
    // A border of "not visible" around the volume closes it where the visible
    // reaches the volume's faces: each border point takes minus the level of
    // the point next to it, so that the closing surface passes half a spacing
    // out, where that point's voxel ends. Every point of it is then within half
    // a cell diagonal of a point of the image, as inside, and has a seed within
    // the band. A piece's side inside the volume gets no border: the next piece
    // holds the cells beyond it.
    int before[3], after[3];
    double corner[3]; // the piece's first point in that frame
    for (int a = 0; a < 3; ++a)
    {
      before[a] = piece[2 * a] == whole[2 * a] ? 1 : 0;
      after[a] = piece[2 * a + 1] == whole[2 * a + 1] ? 1 : 0;
      corner[a] = (piece[2 * a] - whole[2 * a]) * spacing[a];
    }
    vtkNew<vtkPolyData> share;
    if (count > 0 && dims[0] >= 2 && dims[1] >= 2 && dims[2] >= 2)
    {
      vtkNew<vtkImageData> padded;
      padded->SetDimensions(dims[0] + before[0] + after[0], dims[1] + before[1] + after[1],
        dims[2] + before[2] + after[2]);
      padded->SetSpacing(spacing);
      padded->SetOrigin(corner[0] - before[0] * spacing[0], corner[1] - before[1] * spacing[1],
        corner[2] - before[2] * spacing[2]);
      vtkNew<vtkFloatArray> levels;
      levels->SetName("level");
      physcam::AllocateValues(levels, padded->GetNumberOfPoints());
      float* out = levels->GetPointer(0);
      // The bordered copy, a plane at a time on the cores.
      const auto copyPlane = [&](int k, vtkIdType to)
      {
        const int kk = std::min(std::max(k, 0), dims[2] - 1);
        for (int j = -before[1]; j < dims[1] + after[1]; ++j)
        {
          const int jj = std::min(std::max(j, 0), dims[1] - 1);
          for (int i = -before[0]; i < dims[0] + after[0]; ++i, ++to)
          {
            const int ii = std::min(std::max(i, 0), dims[0] - 1);
            const vtkIdType from =
              ii + static_cast<vtkIdType>(dims[0]) * (jj + static_cast<vtkIdType>(dims[1]) * kk);
            // A level exactly 0 is visible: nudged up, so that the surface
            // passes beside the point rather than through it, on its outer side.
            float l = level[static_cast<size_t>(from)];
            l = l == 0.0f ? std::numeric_limits<float>::min() : l;
            const bool border = i != ii || j != jj || k != kk;
            out[to] = border ? -std::fabs(l) : l;
          }
        }
      };
      const int planes = dims[2] + before[2] + after[2];
      const vtkIdType planeLength = static_cast<vtkIdType>(dims[0] + before[0] + after[0]) *
        (dims[1] + before[1] + after[1]);
      physcam::fields::Parallel(physcam::fields::PassThreads(0), planes,
        [&](int, std::int64_t firstPlane, std::int64_t endPlane)
        {
          for (std::int64_t plane = firstPlane; plane < endPlane; ++plane)
          {
            copyPlane(static_cast<int>(plane) - before[2], plane * planeLength);
          }
        });
      padded->GetPointData()->SetScalars(levels);
      std::vector<float>().swap(level);
      vtkNew<vtkFlyingEdges3D> contour;
      contour->SetInputData(padded);
      contour->SetValue(0, 0.0);
      contour->ComputeNormalsOff();
      contour->ComputeGradientsOff();
      contour->ComputeScalarsOff();
      contour->Update();
      share->ShallowCopy(contour->GetOutput());
    }
    std::vector<float>().swap(level);
    vtkSmartPointer<vtkPolyData> surface = share.GetPointer();
    if (run.Parallel && !physcam::GatherSurfaces(run.Controller, share, surface))
    {
      std::ostringstream message;
      message << "the volume's boundary could not be gathered from the "
              << run.Controller->GetNumberOfProcesses() << " processes";
      return message.str();
    }
    const std::string unreadable = physcam::AppendSurface(surface, nullptr, mesh);
    if (!unreadable.empty())
    {
      std::ostringstream message;
      message << "the volume's boundary is unreadable: " << unreadable;
      return message.str();
    }
    // The mesh has the surface's places: the polygons go.
    surface = nullptr;
    share->Initialize();
    return "";
  }

  // The signed distances of this piece's points in distances, or false when
  // aborted.
  static bool Distances(vtkVolumeProximityField& f, const Run& run, physcam::TriangleMesh& mesh,
    vtkFloatArray* distances)
  {
    const int* piece = run.Piece;
    const int* whole = run.Whole;
    const int* dims = run.Dims;
    const int* wholeDims = run.WholeDims;
    const vtkIdType count = run.Count;
    const double* spacing = run.Spacing;
    // The distances over the whole volume's grid, in its frame (its first
    // point at 0), to the whole boundary, of which this piece keeps its own
    // points: the far tier's nearest band point may lie in another piece, and
    // a piece's field is then the whole field's, to the point.
    physcam::Grid grid;
    for (int i = 0; i < 3; ++i)
    {
      grid.Dimensions[i] = wholeDims[i];
      grid.Spacing[i] = spacing[i];
      grid.Origin[i] = 0.0;
    }
    // Straight into the output's "Distance" when the piece is the whole: the
    // field then holds no copy of it.
    const bool all = dims[0] == wholeDims[0] && dims[1] == wholeDims[1] && dims[2] == wholeDims[2];
    distances->SetName("Distance");
    physcam::AllocateValues(distances, count);
    std::vector<float> wholeDistance;
    if (!all)
    {
      wholeDistance.resize(static_cast<size_t>(wholeDims[0]) * wholeDims[1] * wholeDims[2]);
    }
    float* computed = all ? distances->GetPointer(0) : wholeDistance.data();
    physcam::DistanceFieldOptions options;
    options.ExactBand = f.ExactBand;
    const bool done = physcam::ComputeDistanceField(
      mesh, grid, computed,
      [&f](double fraction)
      {
        f.UpdateProgress(0.2 + 0.75 * fraction);
        return !f.GetAbortExecute();
      },
      options);
    mesh = physcam::TriangleMesh();
    if (!done)
    {
      return false; // aborted
    }
    float* distance = distances->GetPointer(0);
    if (!all)
    {
      vtkIdType to = 0;
      for (int k = 0; k < dims[2]; ++k)
      {
        for (int j = 0; j < dims[1]; ++j)
        {
          const std::size_t from = static_cast<std::size_t>(piece[0] - whole[0]) +
            static_cast<std::size_t>(wholeDims[0]) *
              (static_cast<std::size_t>(j + piece[2] - whole[2]) +
                static_cast<std::size_t>(wholeDims[1]) *
                  static_cast<std::size_t>(k + piece[4] - whole[4]));
          std::copy(computed + from, computed + from + dims[0], distance + to);
          to += dims[0];
        }
      }
      std::vector<float>().swap(wholeDistance);
    }
    // Negative where visible: the level again, from the data (no copy of it
    // is kept while the distances are computed).
    for (vtkIdType n = 0; n < count; ++n)
    {
      if (run.LevelAt(n) >= 0.0f)
      {
        distance[n] = -distance[n];
      }
    }
    return true;
  }
};

int vtkVolumeProximityField::ComputeField(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Passes = vtkVolumeProximityFieldPasses;
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  // A parallel run (a pvserver on several MPI processes) gives each process
  // a piece of the volume: pieces of the grid that share their boundary
  // planes, so that every cell is in one piece. Each process checks its
  // piece, and all refuse when one does (a collective left by one process
  // would leave the others waiting); the data's range, the largest opacity
  // and where something is visible are the whole volume's; each piece's
  // share of the boundary is gathered by every process, which computes its
  // own piece's field to the whole boundary.
  Passes::Run run;
  run.Controller = vtkMultiProcessController::GetGlobalController();
  run.Parallel = run.Controller && run.Controller->GetNumberOfProcesses() > 1;
  run.Input = input;
  if (input)
  {
    input->GetExtent(run.Piece);
    std::copy(run.Piece, run.Piece + 6, run.Whole);
    // On one process the image given is the volume, closed at its own faces
    // (also a part of a larger image that a pipeline asked for).
    vtkInformation* in = inputVector[0]->GetInformationObject(0);
    if (run.Parallel && in && in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), run.Whole);
    }
    input->GetSpacing(run.Spacing);
  }
  for (int a = 0; a < 3; ++a)
  {
    run.Dims[a] = std::max(0, run.Piece[2 * a + 1] - run.Piece[2 * a] + 1);
    run.WholeDims[a] = std::max(0, run.Whole[2 * a + 1] - run.Whole[2 * a] + 1);
  }
  run.Count = input ? input->GetNumberOfPoints() : 0;
  run.Scalars = input ? input->GetPointData()->GetScalars() : nullptr;

  double low = 0.0;
  double high = 0.0;
  const std::string bad = Passes::Refusal(*this, run, low, high);
  if (run.Anywhere(!bad.empty(), vtkCommunicator::MAX_OP))
  {
    vtkErrorMacro(<< (bad.empty()
                      ? std::string("the piece of the volume on another process is refused")
                      : bad));
    return 0;
  }
  low = run.Reduce(low, vtkCommunicator::MIN_OP);
  high = run.Reduce(high, vtkCommunicator::MAX_OP);
  std::vector<float> level;
  std::string refused = Passes::Levels(*this, run, low, high, level);
  if (!refused.empty())
  {
    vtkErrorMacro(<< refused);
    return 0;
  }
  this->UpdateProgress(0.05);
  physcam::TriangleMesh mesh;
  refused = Passes::Boundary(run, level, mesh);
  if (!refused.empty())
  {
    vtkErrorMacro(<< refused);
    return 0;
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(mesh.Triangles.size());
  if (mesh.Triangles.empty())
  {
    vtkErrorMacro(<< "the volume has no boundary between visible and not at its points");
    return 0;
  }
  this->UpdateProgress(0.2);

  // The default falloff: 5% of the diagonal of the whole volume. It comes
  // from the grid's own size (its whole extent times its spacing), not from
  // its box in the world: a turned volume's viscosity is then the turned
  // viscosity.
  double diagonal2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double side = std::max(0, run.WholeDims[a] - 1) * run.Spacing[a];
    diagonal2 += side * side;
  }
  const double diagonal = std::sqrt(diagonal2);

  output->CopyStructure(input);
  if (run.Count == 0)
  {
    this->UpdateProgress(1.0);
    return 1; // an empty piece: nothing of the field is here
  }
  vtkNew<vtkFloatArray> distances;
  if (!Passes::Distances(*this, run, mesh, distances))
  {
    output->Initialize();
    return 1; // aborted: an empty output
  }
  physcam::Grid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.Spacing[a] = run.Spacing[a];
  }
  const double falloff = this->FalloffDistance > 0.0 ? this->FalloffDistance : 0.05 * diagonal;
  physcam::AddProximityArrays(output, distances,
    this->ArrayName && *this->ArrayName ? this->ArrayName : "Viscosity", this->TransferFunction,
    this->NearValue, falloff, physcam::DistanceFieldBand(grid, this->ExactBand));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkVolumeProximityField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VisibleBy: " << this->VisibleBy << "\n";
  os << indent << "UseIsoValue: " << this->GetUseIsoValue() << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "OpacityFunction: " << this->OpacityFunction << "\n";
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "NearValue: " << this->NearValue << "\n";
  os << indent << "FalloffDistance: " << this->FalloffDistance << "\n";
  os << indent << "TransferFunction: " << this->TransferFunction << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
  os << indent << "ExactBand: " << this->ExactBand << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
}
