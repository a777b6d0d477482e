#!/usr/bin/env bash
# How the whole process grows with the mesh (not a test): the bunny Loop-subdivided 2, 3
# and 4 times (1.1 M, 4.4 M and 17.8 M triangles; binary PLY, made by BenchmarkPipeline
# once and kept in WORK_DIR), each drawn to SVG by `illustrate render` RUNS times (iso
# view, parallel projection, 1024 x 1024). Prints, per mesh: the wall seconds (min / median /
# max); each stage's median (from --stats); the peak memory (the largest of the runs) and
# that per million triangles; the median wall seconds per million triangles (flat columns
# mean the cost grows with the mesh and no faster); the reading floor (the file's bytes at
# 10 GB/s); the mesh. Then each stage's min / median / max. See Docs/UserGuide.md,
# "Performance". The bunny is made from ILLUSTRATION_DATA_DIR/meshes/stanford_bunny.ply
# (default: the folder the build was configured with).
#   [ILLUSTRATION_DATA_DIR=DIR] Testing/Benchmarks/bench_scale.sh [BUILD_DIR] [RUNS] [WORK_DIR] [LEVELS...]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=$(cd "${1:-build}" && pwd)
RUNS=${2:-3}
WORK=${3:-${TMPDIR:-/tmp}/illustrate-bench}
shift $(($# < 3 ? $# : 3))
LEVELS=("$@")
[ ${#LEVELS[@]} -gt 0 ] || LEVELS=(2 3 4)
# The shared data (its meshes/stanford_bunny.ply makes the bunnies): ILLUSTRATION_DATA_DIR,
# else the folder the build was configured with, else ../shared/data beside the project.
DATA=${ILLUSTRATION_DATA_DIR:-$(sed -n 's/^ILLUSTRATION_DATA_DIR:PATH=//p' "$BUILD/CMakeCache.txt" 2>/dev/null || true)}
DATA=${DATA:-$(pwd)/../shared/data}
mkdir -p "$WORK"
meshes=()
for level in "${LEVELS[@]}"; do
  mesh="$WORK/bunny_loop$level.ply"
  if [ ! -s "$mesh" ]; then
    if [ ! -s "$DATA/meshes/stanford_bunny.ply" ]; then
      echo "bench_scale.sh: cannot make $mesh: no $DATA/meshes/stanford_bunny.ply (set" \
        "ILLUSTRATION_DATA_DIR to the shared data folder)" >&2
      exit 1
    fi
    # (vtkPLYWriter names a file without the .ply extension NAME.ply)
    "$BUILD/bin/BenchmarkPipeline" --data "$DATA" --levels "$level" --write-large "$mesh.part.ply" >/dev/null
    mv "$mesh.part.ply" "$mesh"
  fi
  meshes+=("$mesh")
done
python3 - "$BUILD/bin/illustrate" "$RUNS" "$WORK" "${meshes[@]}" <<'PY'
import json, os, statistics, subprocess, sys, time
exe, runs, work, meshes = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4:]
stages = ("read", "extract", "visibility", "style", "write")
print("%10s %6s %6s %6s | %s | %7s %6s | %8s %8s | %s" % (
    "triangles", "min s", "med s", "max s", " ".join("%7s" % s[:7] for s in stages), "peakMiB",
    "MiB/Mt", "s/Mtri", "readflr", "mesh"))
per_stage = []  # (triangles, {stage: seconds of every run})
for mesh in meshes:
    walls, peaks, times, triangles = [], [], {}, 0
    out, stats = os.path.join(work, "scale.svg"), os.path.join(work, "scale.json")
    for _ in range(runs):
        t0 = time.perf_counter()
        p = subprocess.Popen([exe, "render", mesh, "--view", "iso", "--parallel", "--size", "1024x1024",
                              "-o", out, "--stats", stats, "-q"], stdout=subprocess.DEVNULL)
        _, status, usage = os.wait4(p.pid, 0)
        walls.append(time.perf_counter() - t0)
        if status != 0:
            sys.exit("illustrate failed on " + mesh)
        peaks.append(usage.ru_maxrss / 1024.0)
        s = json.load(open(stats))
        triangles = s.get("triangles", 0)
        for k, v in s["time"].items():
            times.setdefault(k, []).append(v)
    mt = triangles / 1e6
    med = statistics.median(walls)
    floor = os.path.getsize(mesh) / 10e9
    print("%10d %6.3f %6.3f %6.3f | %s | %7.0f %6.0f | %8.3f %8.4f | %s" % (
        triangles, min(walls), med, max(walls),
        " ".join("%7.3f" % statistics.median(times.get(k, [0])) for k in stages),
        max(peaks), max(peaks) / mt, med / mt, floor, os.path.basename(mesh)))
    per_stage.append((triangles, times))
print("\nper stage, min / median / max s:")
print("%10s | %s" % ("triangles", " | ".join("%-20s" % s for s in stages)))
for triangles, times in per_stage:
    print("%10d | %s" % (triangles, " | ".join(
        "%6.3f %6.3f %6.3f" % (min(v), statistics.median(v), max(v))
        for v in (times.get(k, [0]) for k in stages))))
PY
