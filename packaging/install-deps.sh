#!/usr/bin/env bash
# Installs exactly the Debian 12 packages TVM Studio needs to build, run and test.
# Idempotent: when everything is installed it only checks (well under a second) and exits.
# Works as root, or through sudo for another user.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config
  # pipeline
  libeigen3-dev libnanoflann-dev libtbb-dev nlohmann-json3-dev libpugixml-dev libcli11-dev
  # GUI and rendering
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev libvtk9-dev libgl-dev
  # VR: the loader, and Xlib for the OpenGL/GLX graphics binding
  libopenxr-dev libx11-dev
  # tests and benchmarks, rendering under a virtual X display with Mesa's software renderer
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth libgl1-mesa-dri clang-format
  # VR tests: OpenXR's core validation layer checks every call the presenter makes
  openxr-layer-corevalidation
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$package")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: missing packages (${missing[*]}) and neither root nor sudo" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
