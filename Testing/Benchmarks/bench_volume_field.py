"""vtkVolumeProximityField beside the tool a scientist would use instead, in
one run: SciPy's Euclidean distance transform of the thresholded mask
(scipy.ndimage.distance_transform_edt, signed from the mask and its
complement, with the image's spacing). SciPy's distances are to voxel
centres of the mask: whole-voxel steps, where vtkVolumeProximityField's is to
the iso-surface interpolated within the cells.

  /usr/bin/python3 Testing/Benchmarks/bench_volume_field.py [ch2.nii.gz] [--synthetic N]
"""
import math
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkNIFTIImageReader

from physcam import vtkVolumeProximityField


def best_of(runs, function):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def compare(name, image, iso, runs):
    dims = image.GetDimensions()
    spacing = image.GetSpacing()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(dims[::-1])
    field = vtkVolumeProximityField()
    field.SetInputData(image)
    field.SetIsoValue(iso)
    ours = best_of(runs, lambda: (field.Modified(), field.Update()))
    line = "%-24s %4d x %4d x %4d  vtkVolumeProximityField %7.2f s" % (name, *dims, ours)
    try:
        from scipy import ndimage
        mask = values >= iso
        sampling = spacing[::-1]

        def scipy_signed():
            outside = ndimage.distance_transform_edt(~mask, sampling=sampling)
            inside = ndimage.distance_transform_edt(mask, sampling=sampling)
            return outside - inside

        theirs = best_of(runs, scipy_signed)
        line += "   SciPy EDT (signed) %7.2f s   ratio %.2fx" % (theirs, theirs / ours)
    except ImportError:
        line += "   (SciPy not installed: apt install python3-scipy)"
    print(line)


def synthetic(n):
    # A sphere of radius n/3 with a smaller sphere hollowed out of it, values
    # that fall linearly through the iso-value 0 at their surfaces.
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetSpacing(1.0, 1.0, 1.0)
    x = np.arange(n, dtype=np.float32) - (n - 1) / 2.0
    z, y, xx = np.meshgrid(x, x, x, indexing="ij")
    r = np.sqrt(xx * xx + y * y + z * z)
    values = np.minimum(n / 3.0 - r, r - n / 6.0).astype(np.float32)
    image.GetPointData().SetScalars(numpy_to_vtk(values.ravel(), deep=True))
    return image


def main():
    args = sys.argv[1:]
    runs = 3
    if "--synthetic" in args:
        at = args.index("--synthetic")
        n = int(args[at + 1])
        del args[at:at + 2]
        compare("synthetic %d^3" % n, synthetic(n), 0.0, 1 if n > 256 else runs)
    for path in args:
        reader = vtkNIFTIImageReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        values = vtk_to_numpy(image.GetPointData().GetScalars())
        # The head's boundary: the middle of the data's range above the background.
        iso = float(values.min() + 0.25 * (values.max() - values.min()))
        compare(path.split("/")[-1], image, iso, runs)


if __name__ == "__main__":
    main()
