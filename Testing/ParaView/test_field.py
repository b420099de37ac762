"""pvpython with the PhysCamParaView plugin (run by pvpython, not pytest): the
"Physical Camera Field" filter on a sphere, in the built-in session and on a
pvserver (the plugin loaded on both sides, the field computed where the data
is, only the image fetched to the client), also on a pvserver of two MPI
processes, each with a piece of the sphere. The sphere of radius 0.5 is cut
into 64 steps of longitude (2π/64) and 63 of latitude (π/63); each facet lies
inside the sphere, by at most r·(1 - cos ρ) with ρ its angular circumradius,
at most half the diagonal of a step, ½·sqrt((2π/64)² + (π/63)²): 7.58e-4.
Within the exact band the distance at every grid point is | |x| - 0.5 | to
within that sag (plus the float field's rounding)."""
import math
import os
import socket
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import (Connect, Disconnect, GetOpacityTransferFunction, LoadPlugin, Sphere,
                             Wavelet)

PLUGIN = os.environ["PHYSCAM_PARAVIEW_PLUGIN"]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pvservers import listening  # noqa: E402


def check(image, dimensions):
    assert image.GetDimensions() == dimensions, image.GetDimensions()
    distance = image.GetPointData().GetArray("Distance")
    viscosity = image.GetPointData().GetArray("Viscosity")
    assert distance is not None and viscosity is not None
    spacing = image.GetSpacing()
    band = 0.5 * math.sqrt(sum(s * s for s in spacing))
    worst = 0.0
    inside = 0
    for n in range(image.GetNumberOfPoints()):
        x = image.GetPoint(n)
        exact = abs(math.sqrt(sum(c * c for c in x)) - 0.5)
        if exact < band:
            inside += 1
            worst = max(worst, abs(distance.GetValue(n) - exact))
    assert inside > 100, inside
    rho = 0.5 * math.hypot(2.0 * math.pi / 64.0, math.pi / 63.0)
    assert worst < 0.5 * (1.0 - math.cos(rho)) + 1e-6, worst
    return worst


def field_of_a_sphere(dimensions):
    sphere = Sphere(Radius=0.5, ThetaResolution=64, PhiResolution=64)
    # The filter comes with the plugin (LoadPlugin puts it in this namespace).
    field = globals()["PhysicalCameraField"](Input=sphere, Dimensions=list(dimensions))
    start = time.perf_counter()
    field.UpdatePipeline()
    seconds = time.perf_counter() - start
    return servermanager.Fetch(field), seconds


# Built in: the plugin in this process.
LoadPlugin(PLUGIN, remote=False, ns=globals())
image, _ = field_of_a_sphere((32, 32, 32))
print("built-in: worst %.2e within the band" % check(image, (32, 32, 32)))
built_in = image.GetPointData().GetArray("Distance")
built_in = [built_in.GetValue(n) for n in range(built_in.GetNumberOfTuples())]


def same_as_built_in(image, tolerance):
    """The worst difference from the built-in field over every point."""
    distance = image.GetPointData().GetArray("Distance")
    assert distance.GetNumberOfTuples() == len(built_in), distance.GetNumberOfTuples()
    worst = max(abs(distance.GetValue(n) - built_in[n]) for n in range(len(built_in)))
    assert worst <= tolerance, worst
    return worst

# A volume's own field: the wavelet's 21³ image at the iso-value 150, the same
# at every point as the library's (the same boundary, the same exact distances
# in the band and the same far tier beyond: to float rounding), and refusals
# with the library's errors.
wavelet = Wavelet()
volume = globals()["PhysicalCameraVolumeField"](Input=wavelet, IsoValue=150.0)
volume.UpdatePipeline()
mine = servermanager.Fetch(volume).GetPointData().GetArray("Distance")
library = subprocess.run(
    ["/usr/bin/python3", os.path.join(os.path.dirname(os.path.abspath(__file__)), "wavelet_field.py")],
    env=dict(os.environ, PYTHONPATH=os.environ["PHYSCAM_LIBRARY_PYTHONPATH"]),
    capture_output=True, text=True, check=True)

def compare_with_library(distance, tolerance):
    compared = 0
    for line in library.stdout.split("\n"):
        if line:
            n, value = line.split()
            assert abs(distance.GetValue(int(n)) - float.fromhex(value)) <= tolerance, \
                (n, distance.GetValue(int(n)), value)
            compared += 1
    assert compared == 21 ** 3, compared
    return compared


print("volume field: %d points, the library's" % compare_with_library(mine, 1e-6))


def opacity_field(source, **properties):
    """The volume field from the wavelet's own opacity transfer function (the one the color
    map editor shows): 0 at the value 0 rising linearly to 1 at 300, and the threshold 0.5.
    Its level, opacity - 0.5 = (v - 150) / 300, is the iso-value's v - 150 scaled: the same
    boundary, where the cells' edges are cut at l0 / (l0 - l1), the same fraction, to the
    rounding of the level to float (1e-7 relative; the band's distances, below a cell's half
    diagonal, within 1e-5 of the library's)."""
    function = GetOpacityTransferFunction("RTData")
    function.Points = [0.0, 0.0, 0.5, 0.0, 300.0, 1.0, 0.5, 0.0]
    field = globals()["PhysicalCameraVolumeField"](
        Input=source, VisibleBy="Opacity function", OpacityFunction=function,
        OpacityThreshold=0.5, **properties)
    field.UpdatePipeline()
    return field


# An iso-value set beside the function (1e6: nothing would be visible, and refused) does not
# decide: VisibleBy does, in whatever order ParaView pushes the properties.
by_opacity = opacity_field(wavelet, IsoValue=1e6)
print("volume field from the opacity function: %d points, the library's"
      % compare_with_library(servermanager.Fetch(by_opacity).GetPointData().GetArray("Distance"), 1e-5))
no_function = globals()["PhysicalCameraVolumeField"](Input=wavelet, VisibleBy="Opacity function")
no_function.UpdatePipeline()
assert no_function.GetDataInformation().GetNumberOfPoints() == 0, "refused: no opacity function"
outside = globals()["PhysicalCameraVolumeField"](Input=wavelet, IsoValue=1e6)
outside.UpdatePipeline()
assert outside.GetDataInformation().GetNumberOfPoints() == 0, "refused: nothing is visible"

# Client-server: a pvserver on a free port, the plugin on both sides.
with socket.socket() as s:
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
server = subprocess.Popen(["pvserver", "--server-port=%d" % port],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
try:
    listening(server, "pvserver")
    Disconnect()
    Connect("localhost", port)
    LoadPlugin(PLUGIN, remote=True, ns=globals())
    LoadPlugin(PLUGIN, remote=False, ns=globals())
    image, _ = field_of_a_sphere((32, 32, 32))
    print("on the server: worst %.2e within the band" % check(image, (32, 32, 32)))
    # The opacity function goes to the server with the filter that uses it.
    remote = opacity_field(Wavelet())
    print("on the server, from the opacity function: %d points, the library's"
          % compare_with_library(servermanager.Fetch(remote).GetPointData().GetArray("Distance"), 1e-5))
    # The largest field this test computes there: 256³ points (64 MiB a float array).
    sphere = Sphere(Radius=0.5, ThetaResolution=64, PhiResolution=64)
    big = globals()["PhysicalCameraField"](Input=sphere, Dimensions=[256, 256, 256])
    start = time.perf_counter()
    big.UpdatePipeline()
    print("256³ on the server: %.2f s" % (time.perf_counter() - start))
    info = big.GetDataInformation()
    assert info.GetNumberOfPoints() == 256 ** 3, info.GetNumberOfPoints()
    Disconnect()
finally:
    server.terminate()
    server.wait(timeout=30)


# A pvserver on two processes (MPI): the sphere is made in two pieces, one a
# process, and the field of a piece alone would be wrong (0.07 off within the
# band, measured); every process gathers the pieces' surfaces and the field is
# the whole sphere's, within the same sag as above. A volume's field: each
# process gathers every piece's share of the boundary.
def mpi_pvserver(port):
    # Open MPI's own variables of this process (pvpython may have started MPI
    # as a singleton) would confuse the new job.
    clean = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}
    return subprocess.Popen(["mpiexec", "--allow-run-as-root", "--oversubscribe", "-np", "2",
                             "pvserver", "--server-port=%d" % port],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=clean)


with socket.socket() as s:
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
server = mpi_pvserver(port)
try:
    listening(server, "the MPI pvserver")
    Connect("localhost", port)
    assert servermanager.ActiveConnection.GetNumberOfDataPartitions() == 2
    LoadPlugin(PLUGIN, remote=True, ns=globals())
    LoadPlugin(PLUGIN, remote=False, ns=globals())
    image, _ = field_of_a_sphere((32, 32, 32))
    print("on a pvserver of 2 processes: worst %.2e within the band" % check(image, (32, 32, 32)))
    # The pieces' surfaces gathered, their seam merged: the field is the
    # built-in one at every point, inside the sphere too.
    print("on a pvserver of 2 processes: %.2e from the built-in field at worst, over every point"
          % same_as_built_in(image, 1e-6))
    # The wavelet in two pieces (their shared plane in both): each process's
    # share of the boundary is gathered by both, its seam merged, and the
    # field, fetched whole, is the library's at every point, to float rounding.
    split = globals()["PhysicalCameraVolumeField"](Input=Wavelet(), IsoValue=150.0)
    split.UpdatePipeline()
    # Not refused: the two pieces of 21 x 21 x 11 points, their shared plane in both.
    assert split.GetDataInformation().GetNumberOfPoints() == 2 * 21 * 21 * 11, \
        split.GetDataInformation().GetNumberOfPoints()
    # Each process's piece, fetched from it, its points by their index in the
    # whole 21³ image (the wavelet's extent is [-10, 10] on each axis).
    values = {}
    extents = []
    for rank in range(2):
        part = servermanager.Fetch(split, rank)
        extent = part.GetExtent()
        extents.append(extent)
        distance = part.GetPointData().GetArray("Distance")
        n = 0
        for k in range(extent[4], extent[5] + 1):
            for j in range(extent[2], extent[3] + 1):
                for i in range(extent[0], extent[1] + 1):
                    values[(i + 10) + 21 * ((j + 10) + 21 * (k + 10))] = distance.GetValue(n)
                    n += 1
    assert len(values) == 21 ** 3 and extents[0] != extents[1], extents

    class Whole:
        def GetValue(self, n):
            return values[n]

    # The same boundary, computed by each piece in the whole image's frame:
    # FlyingEdges stores its points in float, and a piece sums a point's
    # coordinates from its own first point, so a coordinate (below 32 here)
    # can round to the next float, 2^-19 away: a point moves by at most
    # sqrt(3)·2^-19 = 3.3e-6, and so does a distance to the boundary.
    print("volume field on 2 processes (pieces %s): %d points, the library's"
          % (extents, compare_with_library(Whole(), 3.5e-6)))
    # A refusal on every process alike, whichever piece is wrong: the iso-value
    # is checked against the whole volume's range.
    outside = globals()["PhysicalCameraVolumeField"](Input=Wavelet(), IsoValue=1e6)
    outside.UpdatePipeline()
    assert outside.GetDataInformation().GetNumberOfPoints() == 0, "refused: nothing is visible"
    # A value that is not finite in one piece only (1e300 times the value,
    # stored in float, where z < 0: the lower piece): that process names the
    # point, the other says another's piece is refused, and neither is left
    # waiting in a collective.
    from paraview.simple import Calculator
    halved = Calculator(Input=Wavelet(), Function="RTData * (coordsZ < 0 ? 1e300 : 1)",
                        ResultArrayName="Halved", ResultArrayType="Float")
    infinite = globals()["PhysicalCameraVolumeField"](Input=halved, IsoValue=150.0)
    infinite.UpdatePipeline()
    assert infinite.GetDataInformation().GetNumberOfPoints() == 0, "refused: one piece is not finite"
    Disconnect()
finally:
    server.terminate()
    server.wait(timeout=30)
# The refusal's words come from the server's processes (their output, read to its end).
said = server.stdout.read()
assert said.count("IsoValue = 1000000 is outside the data's range") == 2, said[-2000:]
assert said.count(": values must be finite") == 1, said[-2000:]
assert said.count("the piece of the volume on another process is refused") == 1, said[-2000:]
print("PhysCamParaView's field: built in, on a pvserver, and on a pvserver of 2 processes")
