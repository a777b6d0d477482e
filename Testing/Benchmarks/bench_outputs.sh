#!/usr/bin/env bash
# Whole-process cost of each output format (not a test): `illustrate render` of the
# bundled foot bones (26 bones, 4 k triangles, 1024 x 1024) to SVG, PDF, EPS, PNG and
# TIFF, N runs each, with min / median / max wall seconds and peak memory, and each
# format's median set against SVG's from the same run (the ratio is what the format
# adds to a drawing). See Docs/UserGuide.md, "Performance".
#   Testing/Benchmarks/bench_outputs.sh [BUILD_DIR] [RUNS] [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=$(cd "${1:-build}" && pwd)
RUNS=${2:-7}
WORK=${3:-${TMPDIR:-/tmp}/illustrate-bench}
mkdir -p "$WORK"
python3 - "$BUILD/bin/illustrate" Examples/Data/foot_bones_26.ply "$RUNS" "$WORK" <<'PY'
import os, resource, statistics, subprocess, sys, time
exe, mesh, runs, work = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
rows = {}
# Interleaved runs, so a slow moment of the shared machine touches every format alike.
for _ in range(runs):
    for ext in ("svg", "pdf", "eps", "png", "tif"):
        t0 = time.perf_counter()
        p = subprocess.Popen([exe, "render", mesh, "-o", os.path.join(work, "outputs." + ext), "-q"],
                             stdout=subprocess.DEVNULL)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        if status != 0:
            sys.exit("illustrate failed writing ." + ext)
        rows.setdefault(ext, []).append((wall, usage.ru_maxrss / 1024.0))
base = statistics.median(w for w, _ in rows["svg"])
print("%-5s %8s %8s %8s %10s %9s" % ("", "min s", "median s", "max s", "peak MiB", "vs SVG"))
for ext, r in rows.items():
    w = [x for x, _ in r]
    print("%-5s %8.3f %8.3f %8.3f %10.1f %9.2f" % (ext, min(w), statistics.median(w), max(w),
                                                  max(m for _, m in r), statistics.median(w) / base))
PY
