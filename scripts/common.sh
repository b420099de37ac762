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
  libx11-dev xvfb xauth libgl1-mesa-dri xdotool
  python3-vedo mricron-data
)

physcam_install_missing() {
  local missing=() p
  for p in "${PHYSCAM_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]} == 0)); then
    return 0
  fi
  echo "physcam: installing ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    sudo=sudo
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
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
    xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
  fi
}
