#!/usr/bin/env bash
# What each MPI rank holds and sends, at 1 and 2 ranks (not a test): pvbatch runs
# bench_distributed.py on MESH (default: the bunny Loop-subdivided twice, 1.1 M
# triangles, made by bench_scale.sh, or the Stanford bunny), with ParaView from PVROOT
# (default PARAVIEW_BUILD_DIR/paraview-root). See Docs/UserGuide.md, "In ParaView".
#   Testing/Benchmarks/bench_distributed.sh [PARAVIEW_BUILD_DIR] [MESH]
set -euo pipefail
cd "$(dirname "$0")/../.."
PV=$(cd "${1:-build-paraview}" && pwd)
MESH=${2:-${TMPDIR:-/tmp}/illustrate-bench/bunny_loop2.ply}
[ -s "$MESH" ] || MESH=$(pwd)/../shared/data/meshes/stanford_bunny.ply
PVROOT=${PVROOT:-$PV/paraview-root} # Wrapping/ParaView/make-paraview-root.sh
[ -x "$PVROOT/usr/bin/pvbatch" ] || { echo "no $PVROOT/usr/bin/pvbatch (./setup.sh paraview)" >&2; exit 1; }
export PYTHONPATH="$PVROOT/usr/lib/python3/dist-packages"
PLUGIN="$PV/lib/paraview-5.11/plugins/Illustration/Illustration.so"
ROOT_FLAG=()
[ "$(id -u)" -eq 0 ] && ROOT_FLAG=(--allow-run-as-root)
for n in 1 2; do
  out=$(mpiexec -np "$n" --oversubscribe "${ROOT_FLAG[@]}" "$PVROOT/usr/bin/pvbatch" \
    Testing/Benchmarks/bench_distributed.py "$PLUGIN" "$MESH" "${TMPDIR:-/tmp}" 2>&1) ||
    { echo "$out" >&2; exit 1; }
  echo "$out" | grep -E "^(ranks|  )"
done
