"""An install prefix for building against Debian's ParaView 5.11 without
python3-paraview installed (it conflicts with python3-vtk9 and would remove
libvtk9-dev): the package's files are unpacked into UNPACKED, and PREFIX is
/usr seen through folders whose entries link to UNPACKED's files first, then
to /usr's, with ParaView's CMake package copied in, so that the prefix its
files compute from their own place is PREFIX.

  /usr/bin/python3 scripts/paraview_prefix.py UNPACKED PREFIX
"""
import os
import shutil
import sys

MULTIARCH = "lib/x86_64-linux-gnu"
PACKAGE = MULTIARCH + "/cmake/paraview-5.11"
# The folders that both python3-paraview and /usr fill, down to where they
# differ; everything else is a link to /usr's.
MERGED = ["bin", "lib", MULTIARCH, MULTIARCH + "/cmake", MULTIARCH + "/vtk",
          MULTIARCH + "/vtk/hierarchy", "lib/python3", "lib/python3/dist-packages", ""]


def merge(unpacked, prefix, rel):
    folder = os.path.join(prefix, rel)
    os.makedirs(folder, exist_ok=True)
    for base in (os.path.join(unpacked, rel), os.path.join("/usr", rel)):
        if not os.path.isdir(base):
            continue
        for name in sorted(os.listdir(base)):
            target = os.path.join(folder, name)
            if not os.path.lexists(target):
                os.symlink(os.path.join(base, name), target)


def main(unpacked, prefix):
    unpacked = os.path.join(os.path.abspath(unpacked), "usr")
    prefix = os.path.abspath(prefix)
    if not os.path.isfile(os.path.join(unpacked, "bin", "pvpython")):
        sys.exit("paraview_prefix: no pvpython in %s: unpack python3-paraview there first" % unpacked)
    if not os.path.isdir(os.path.join("/usr", PACKAGE)):
        sys.exit("paraview_prefix: /usr/%s is missing: install paraview-dev" % PACKAGE)
    staging = prefix + ".staging"
    shutil.rmtree(staging, ignore_errors=True)
    # Deepest first and the prefix itself last, so that a folder is real
    # before its parent links the rest.
    for rel in sorted(MERGED, key=lambda r: (r == "", -r.count("/"))):
        merge(unpacked, staging, rel)
    copied = os.path.join(staging, PACKAGE)
    os.unlink(copied)
    shutil.copytree(os.path.join("/usr", PACKAGE), copied)
    shutil.rmtree(prefix, ignore_errors=True)
    os.rename(staging, prefix)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
