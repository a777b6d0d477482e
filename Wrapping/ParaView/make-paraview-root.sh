#!/usr/bin/env bash
# Lay out Debian's ParaView 5.11 under one private root, ROOT, beside Debian's VTK 9.1:
#
#   Wrapping/ParaView/make-paraview-root.sh ROOT
#
# Debian's python3-paraview (pvpython and ParaView's Python modules, with ParaView's own
# VTK 9.2 as `vtkmodules`) conflicts with python3-vtk9, which the VTK configuration
# needs, and ParaView's CMake package refuses to load without those Python files. So the
# packages paraview and paraview-dev are installed as usual (they do not conflict), and
# ROOT/usr gets: a copy of ParaView's CMake package (which then finds everything under
# ROOT/usr), links to the other files of those two packages, and python3-paraview's
# files, unpacked from its .deb (downloaded with apt-get download) instead of installed.
# Use: cmake -DParaView_DIR=ROOT/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11, and
# PYTHONPATH=ROOT/usr/lib/python3/dist-packages for pvbatch and ROOT/usr/bin/pvpython.
set -euo pipefail
ROOT=${1:?usage: make-paraview-root.sh ROOT}
CMAKE_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11
if [ -f "$ROOT/.complete" ]; then
  exit 0
fi
for p in paraview paraview-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    { echo "make-paraview-root: package $p is not installed" >&2; exit 1; }
done
rm -rf "$ROOT"
mkdir -p "$ROOT"
ROOT=$(cd "$ROOT" && pwd)

# The two packages' files: the CMake package copied, the headers as one link, the rest
# linked file by file.
mkdir -p "$ROOT/usr/include"
ln -s /usr/include/paraview-5.11 "$ROOT/usr/include/paraview-5.11"
dpkg -L paraview paraview-dev | while IFS= read -r f; do
  case "$f" in
    /usr/include/paraview-5.11 | /usr/include/paraview-5.11/*) continue ;;
  esac
  [ -f "$f" ] || [ -L "$f" ] || continue
  mkdir -p "$ROOT$(dirname "$f")"
  case "$f" in
    "$CMAKE_DIR"/*) cp -P "$f" "$ROOT$f" ;;
    *) ln -sf "$f" "$ROOT$f" ;;
  esac
done

# python3-paraview, unpacked.
DEB_DIR="$ROOT/.debs"
mkdir -p "$DEB_DIR"
(cd "$DEB_DIR" && apt-get download python3-paraview >/dev/null 2>&1) ||
  { echo "make-paraview-root: cannot download python3-paraview (apt-get download)" >&2; exit 1; }
dpkg-deb -x "$DEB_DIR"/python3-paraview_*.deb "$ROOT"
rm -rf "$DEB_DIR"
touch "$ROOT/.complete"
echo "make-paraview-root: ParaView 5.11 laid out under $ROOT"
