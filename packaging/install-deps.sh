#!/usr/bin/env bash
# Installs exactly the Debian 12 packages TVM Studio needs to build and run it; with --tests,
# also what its tests need.
# Idempotent: when everything is installed it only checks (well under a second) and exits.
# Works as root, or through sudo for another user.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config
  # pipeline
  libeigen3-dev libnanoflann-dev libtbb-dev nlohmann-json3-dev libpugixml-dev libcli11-dev
  # the Hungarian method (header-only) that matches two segments' centers when stitching
  libdlib-dev
  # GUI and rendering
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev libvtk9-dev libgl-dev
  # VR: the loader, and Xlib for the OpenGL/GLX graphics binding
  libopenxr-dev libx11-dev
  # the test and benchmark programs the release preset builds, and a virtual X display with
  # Mesa's software renderer for a machine without one
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth libgl1-mesa-dri
)

# --tests: what only running the tests needs (the README's second command).
test_packages=(
  # the style check
  clang-format
  # the package's checks: validators of its files (ctest) and packaging/check-install.sh
  debootstrap lintian appstream desktop-file-utils
  # sanitizer tests and fuzz targets (the asan and fuzz presets): clang, its sanitizer and
  # libFuzzer runtimes, llvm-symbolizer for readable reports
  clang libclang-rt-14-dev llvm
  # VR tests: OpenXR's core validation layer checks every call the presenter makes
  openxr-layer-corevalidation
  # the QA report's test: a real headless browser renders `tvm inspect --report`'s HTML
  chromium
  # the farm's tests run a real one-node Slurm cluster on localhost (tvm farm)
  slurm-wlm munge
)

case "${1:-}" in
  --tests) packages+=("${test_packages[@]}") ;;
  "") ;;
  *)
    echo "usage: packaging/install-deps.sh [--tests]" >&2
    exit 2
    ;;
esac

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
