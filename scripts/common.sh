# Shared by scripts/walkthrough and scripts/test: what PhysCam needs from
# Debian 12, the build, and a display for rendering.
set -euo pipefail

PHYSCAM_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PHYSCAM_BUILD=${PHYSCAM_BUILD_DIR:-$PHYSCAM_ROOT/build}

# Debian 12 packages: the toolchain, VTK 9.1 with its Python, the test and
# benchmark libraries, the device libraries, clang for libFuzzer, and an X
# server with Mesa for rendering without a screen, xdotool for the tests
# that type into the real window, vedo (a viewer the tests fly with the
# camera), and mricron-data for the Colin27 T1 image (ch2.nii.gz) that the
# volume tests and sessions fly into.
PHYSCAM_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libvtk9-dev python3-vtk9 python3-pytest
  libgtest-dev libbenchmark-dev
  libhidapi-dev libusb-1.0-0-dev libspnav-dev
  clang libclang-rt-14-dev
  libx11-dev libxcb1-dev xvfb xauth libgl1-mesa-dri xdotool
  python3-vedo mricron-data
)

# physcam_install_missing [PACKAGE...]: those (PHYSCAM_PACKAGES by default)
# that are not installed yet.
physcam_install_missing() {
  local missing=() p wanted=("$@")
  if ((${#wanted[@]} == 0)); then
    wanted=("${PHYSCAM_PACKAGES[@]}")
  fi
  for p in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]} == 0)); then
    return 0
  fi
  echo "physcam: installing ${missing[*]}"
  physcam_apt update -qq
  physcam_apt install -y -qq --no-install-recommends "${missing[@]}"
}

# apt-get, with sudo when not root.
physcam_apt() {
  if [ "$(id -u)" -ne 0 ]; then
    sudo DEBIAN_FRONTEND=noninteractive apt-get "$@"
  else
    DEBIAN_FRONTEND=noninteractive apt-get "$@"
  fi
}

# Two parallel jobs: the build stays light on a 2-core machine.
physcam_build() {
  cmake -S "$PHYSCAM_ROOT" -B "$PHYSCAM_BUILD" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 "$@"
  cmake --build "$PHYSCAM_BUILD" --parallel 2
}

# Runs a command with a display: the user's, or a virtual one (Debian's VTK
# renders through X only).
physcam_with_display() {
  if [ -n "${DISPLAY:-}" ]; then
    "$@"
  else
    # -noreset: the server keeps running when its last client leaves, so
    # that a program connecting just then (tests run two at a time) is not
    # turned away while it resets.
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"
  fi
}

# ParaView's plugin (ParaView/): Debian's ParaView 5.11 and what its CMake
# package needs. Its python3-paraview conflicts with python3-vtk9 (installing
# it removes libvtk9-dev): it is never installed, only unpacked into the
# build tree, and seen through an overlay prefix (scripts/paraview_prefix.py).
# Qt's xmlpatterns makes the documentation of the plugin's filters; Open MPI's
# mpiexec runs the test's pvserver on two processes.
PHYSCAM_PARAVIEW_PACKAGES=(
  paraview paraview-dev openmpi-bin
  qtbase5-dev libqt5svg5-dev qttools5-dev libqt5opengl5-dev libqt5x11extras5-dev
  qtxmlpatterns5-dev-tools
  python3-pil
)
PHYSCAM_PARAVIEW=$PHYSCAM_BUILD/paraview

physcam_paraview_build() {
  physcam_install_missing "${PHYSCAM_PARAVIEW_PACKAGES[@]}"
  local unpacked=$PHYSCAM_PARAVIEW/python3-paraview
  if [ ! -x "$unpacked/usr/bin/pvpython" ]; then
    local download
    download=$(mktemp -d)
    # The package lists may be older than the archive: read them again once.
    (cd "$download" && { apt-get download python3-paraview >/dev/null 2>&1 ||
      { physcam_apt update -qq && apt-get download python3-paraview; }; })
    rm -rf "$unpacked"
    mkdir -p "$unpacked"
    dpkg -x "$download"/python3-paraview_*.deb "$unpacked"
    rm -rf "$download"
  fi
  /usr/bin/python3 "$PHYSCAM_ROOT/scripts/paraview_prefix.py" "$unpacked" "$PHYSCAM_PARAVIEW/prefix"
  cmake -S "$PHYSCAM_ROOT/ParaView" -B "$PHYSCAM_PARAVIEW/build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
    -DParaView_DIR="$PHYSCAM_PARAVIEW/prefix/lib/x86_64-linux-gnu/cmake/paraview-5.11"
  cmake --build "$PHYSCAM_PARAVIEW/build" --parallel 2
}

# physcam.web (Web/): trame and what it serves with, from PyPI into a venv
# over Debian's /usr/bin/python3 (so that python3-vtk9 stays importable), at
# the versions it was checked with; for the tests also playwright, the
# notebook's kernel and runner, and Debian's Chromium (playwright cannot
# download its own browser here: the tests launch /usr/bin/chromium).
PHYSCAM_WEB_VENV=$PHYSCAM_BUILD/web-venv
PHYSCAM_WEB_PIP=(trame==4.0.0 trame-client==4.1.5 trame-server==4.2.0 wslink==2.7.0)
PHYSCAM_WEB_TEST_PIP=(playwright==1.66.1 nbclient==0.11.0 nbformat==5.11.1 ipykernel==7.4.0)

# physcam_web_venv [test]: the venv with what the web view needs (and its tests).
physcam_web_venv() {
  local wanted=("${PHYSCAM_WEB_PIP[@]}") imports="trame wslink"
  physcam_install_missing python3-venv
  if [ "${1:-}" = "test" ]; then
    physcam_install_missing chromium
    wanted+=("${PHYSCAM_WEB_TEST_PIP[@]}")
    imports="$imports playwright nbclient nbformat ipykernel"
  fi
  if [ ! -x "$PHYSCAM_WEB_VENV/bin/python" ]; then
    /usr/bin/python3 -m venv --system-site-packages "$PHYSCAM_WEB_VENV"
  fi
  local m missing=0
  for m in $imports; do
    "$PHYSCAM_WEB_VENV/bin/python" -c "import $m" 2> /dev/null || missing=1
  done
  if ((missing)); then
    echo "physcam: installing ${wanted[*]} into $PHYSCAM_WEB_VENV"
    "$PHYSCAM_WEB_VENV/bin/pip" install -q --disable-pip-version-check "${wanted[@]}"
  fi
}

# Where the build puts the physcam Python package (for PYTHONPATH).
physcam_python_path() {
  /usr/bin/python3 -c "import sys; print('$PHYSCAM_BUILD/lib/python%d.%d/site-packages' % sys.version_info[:2])"
}
