#!/usr/bin/env bash
# Set-up and build for a fresh Debian 12 machine (run as root, or with sudo).
#
#   ./setup.sh demo   install packages, build, draw the bundled foot bones to build/demo/
#   ./setup.sh test   install packages, build, run the whole test suite (ctest), then
#                     the C++ tests and fuzz corpora again in an ASan + UBSan build, then
#                     the ParaView plug-in's configuration and its tests
#   ./setup.sh paraview  install ParaView, build the plug-in against ParaView's VTK
#                     (build-paraview) and run its tests (pvbatch, serial and MPI)
#   ./setup.sh build  install packages and build only
#   ./setup.sh deps   install packages only
#
# Environment: BUILD_DIR (default build), PARAVIEW_BUILD_DIR (default build-paraview),
# JOBS (default: number of cores).
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}

PACKAGES=(
  build-essential cmake ccache pkg-config git clang-format
  libvtk9-dev python3-vtk9 python3
  libembree-dev libglm-dev libtinygltf-dev nlohmann-json3-dev
  libopenimageio-dev openimageio-tools libcairo2-dev libpng-dev libtiff-dev ffmpeg
  xvfb xauth openmpi-bin
)

# ParaView 5.11 and MPI for the plug-in. paraview and paraview-dev install beside
# libvtk9-dev; python3-paraview conflicts with python3-vtk9 and is unpacked into a
# private root instead (Wrapping/ParaView/make-paraview-root.sh).
PARAVIEW_PACKAGES=(paraview paraview-dev openmpi-bin)

deps() {
  install_packages "${PACKAGES[@]}"
}

install_packages() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    local SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {
  deps
  export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DBUILD_TESTING=ON
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

# The C++ tests and the fuzz targets' corpora under AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan; no Python wrapping, no benchmarks).
sanitize() {
  local flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
  cmake -S "$ROOT" -B "${ASAN_BUILD_DIR:-build-asan}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DBUILD_TESTING=ON \
    -DILLUSTRATION_WRAP_PYTHON=OFF -DILLUSTRATION_BUILD_BENCHMARKS=OFF
  cmake --build "${ASAN_BUILD_DIR:-build-asan}" -j "$JOBS"
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
    LSAN_OPTIONS=suppressions="$ROOT/Testing/Fuzz/lsan.supp" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "${ASAN_BUILD_DIR:-build-asan}" --output-on-failure -j "$JOBS"
}

# The ParaView plug-in: its own configuration against ParaView's VTK 9.2, tested with
# pvbatch (compared with the VTK configuration's illustrate command when it is built).
paraview() {
  install_packages "${PARAVIEW_PACKAGES[@]}"
  local dir=${PARAVIEW_BUILD_DIR:-build-paraview}
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
  "$ROOT/Wrapping/ParaView/make-paraview-root.sh" "$dir/paraview-root"
  local reference=()
  if [ -x "$BUILD_DIR/bin/illustrate" ]; then
    reference=(-DILLUSTRATION_REFERENCE_ILLUSTRATE="$(cd "$BUILD_DIR/bin" && pwd)/illustrate")
  fi
  cmake -S "$ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DILLUSTRATION_PARAVIEW_PLUGIN=ON \
    -DParaView_DIR="$dir/paraview-root/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11" \
    -DBUILD_TESTING=ON "${reference[@]}"
  cmake --build "$dir" -j "$JOBS"
  ctest --test-dir "$dir" --output-on-failure -j "$JOBS"
  echo "setup: plug-in built: $dir/lib/paraview-5.11/plugins/Illustration/Illustration.so"
}

case "${1:-}" in
  deps) deps ;;
  build) build ;;
  demo)
    build
    mkdir -p "$BUILD_DIR/demo"
    "$BUILD_DIR/bin/illustrate" render Examples/Data/foot_bones_26.ply --view iso \
      --hidden dashed --size 1600x1200 -o "$BUILD_DIR/demo/foot_bones.svg" \
      --stats "$BUILD_DIR/demo/foot_bones.json"
    "$BUILD_DIR/bin/illustrate" render Examples/Data/foot_bones_26.ply --view iso \
      --size 1600x1200 -o "$BUILD_DIR/demo/foot_bones.png" --quiet >/dev/null
    echo "setup: drawing written to $ROOT/$BUILD_DIR/demo/foot_bones.svg (and .png)"
    ;;
  test)
    build
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
    sanitize
    paraview
    ;;
  paraview)
    paraview
    ;;
  sanitize)
    deps
    sanitize
    ;;
  *)
    sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
