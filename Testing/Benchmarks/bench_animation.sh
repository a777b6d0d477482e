#!/usr/bin/env bash
# Frame rates of `illustrate animate`, whole frames written as SVG (not a test): see
# Docs/UserGuide.md, "Performance". Each case is timed as a whole process and set
# against a still `render` of its first frame in the same run, so the ratio says how
# much of a still drawing a frame costs once the scene is read and staged.
#   Testing/Benchmarks/bench_animation.sh [BUILD_DIR] [DATA_DIR] [WORK_DIR]
# Cases: effects-only animation of the foot (26 bones, 4 k triangles); a camera orbit
# around the 1.1 M-triangle bunny (BenchmarkPipeline --write-large); rigid motion of two
# of seven objects of a 486 k-triangle scene (seven copies of the bunny).
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=$(cd "${1:-build}" && pwd)
DATA=${2:-../shared/data}
WORK=${3:-${TMPDIR:-/tmp}/illustrate-bench}
B=$BUILD/bin/illustrate
mkdir -p "$WORK"
now() { date +%s.%N; }
# Time one command (seconds, the best of N runs: the machine is shared and noisy).
best() {
  local n=$1; shift
  local best=""
  for _ in $(seq "$n"); do
    local t0 t1
    t0=$(now)
    "$@" >/dev/null
    t1=$(now)
    best=$(python3 -c "import sys; a=float(sys.argv[1])-float(sys.argv[2]); b=sys.argv[3]; print(a if b=='' or a<float(b) else b)" "$t1" "$t0" "$best")
  done
  echo "$best"
}
report() { # name frames animate_seconds still_seconds
  python3 -c "import sys; n,f,a,s=sys.argv[1],int(sys.argv[2]),float(sys.argv[3]),float(sys.argv[4]); print('%-34s %4d frames %7.3f s  %6.1f frames/s  still render %6.3f s  frame/still %.3f' % (n,f,a,f/a,s,(a-s)/max(f-1,1)/s))" "$@"
}

# 1. Effects only: the plane sweep of Examples/Animation/foot_reveal.json, 25 frames.
FOOT=Examples/Data/foot_bones_26.ply
REVEAL=Examples/Animation/foot_reveal.json
a=$(best 5 "$B" animate "$FOOT" "$REVEAL" -o "$WORK/reveal_%03d.svg" -q)
s=$(best 5 "$B" render "$FOOT" --effects "$REVEAL" -o "$WORK/reveal_still.svg" -q)
report "effects only, foot (4 k)" 25 "$a" "$s"

# 2. Camera orbit around the 1.1 M-triangle bunny: 25 frames over 2 s.
BIG=$WORK/big.ply
[ -f "$BIG" ] || "$BUILD/bin/BenchmarkPipeline" --data "$DATA" --write-large "$BIG" >/dev/null
python3 - "$WORK/orbit.json" <<'EOF'
import json, math, sys
c, r = [-0.0168, 0.110, -0.0015], 0.45
keys = [{"time": 2.0 * k / 8, "value": [c[0] + r * math.sin(2 * math.pi * k / 8 / 4), c[1] + 0.1,
         c[2] + r * math.cos(2 * math.pi * k / 8 / 4)]} for k in range(9)]
json.dump({"version": 1, "camera": {"position": keys[0]["value"], "focal_point": c,
           "view_up": [0, 1, 0], "view_angle": 30},
           "animation": {"fps": 12, "start": 0, "end": 2,
                         "tracks": [{"target": "camera.position", "interpolation": "tcb", "keys": keys}]}},
          open(sys.argv[1], "w"))
EOF
a=$(best 3 "$B" animate "$BIG" "$WORK/orbit.json" -o "$WORK/orbit_%03d.svg" -q)
s=$(best 3 "$B" render "$BIG" --effects "$WORK/orbit.json" -o "$WORK/orbit_still.svg" -q)
report "camera orbit, bunny (1.1 M)" 25 "$a" "$s"

# 3. Rigid motion: seven bunnies side by side (486 k triangles), two of them turning and
# sliding; 25 frames.
python3 - "$DATA/meshes/stanford_bunny.ply" "$WORK" <<'EOF'
import math, struct, sys, os
src, work = sys.argv[1], sys.argv[2]
data = open(src, "rb").read()
head_end = data.index(b"end_header\n") + len(b"end_header\n")
header = data[:head_end].decode("ascii", "replace").splitlines()
assert "format binary_little_endian 1.0" in header, "expects a binary little-endian PLY"
nv = int([l for l in header if l.startswith("element vertex")][0].split()[2])
props = [l.split()[2] for l in header if l.startswith("property float")]
stride = 4 * len(props)
body = data[head_end:]
for k in range(7):
    out = bytearray(body)
    for i in range(nv):
        x, = struct.unpack_from("<f", out, i * stride)
        struct.pack_into("<f", out, i * stride, x + 0.2 * k)
    open(os.path.join(work, "bunny_%d.ply" % k), "wb").write(data[:head_end] + bytes(out))
EOF
python3 - "$WORK/motion.json" <<'EOF'
import json, sys
tracks = []
for k, name in ((1, "bunny_1"), (4, "bunny_4")):
    tracks.append({"target": "objects.%s.translation" % name, "interpolation": "tcb",
                   "keys": [{"time": 0, "value": [0, 0, 0]}, {"time": 2, "value": [0, 0.08, 0.1]}]})
    tracks.append({"target": "objects.%s.rotation" % name, "interpolation": "linear",
                   "keys": [{"time": 0, "value": [0, 0, 0, 1]}, {"time": 2, "value": [0, 0.3827, 0, 0.9239]}]})
json.dump({"version": 1, "animation": {"fps": 12, "start": 0, "end": 2, "tracks": tracks}},
          open(sys.argv[1], "w"))
EOF
BUNNIES=$(for k in 0 1 2 3 4 5 6; do printf '%s ' "$WORK/bunny_$k.ply"; done)
# shellcheck disable=SC2086
a=$(best 3 "$B" animate $BUNNIES "$WORK/motion.json" --view front -o "$WORK/motion_%03d.svg" -q)
# shellcheck disable=SC2086
s=$(best 3 "$B" render $BUNNIES --effects "$WORK/motion.json" --view front -o "$WORK/motion_still.svg" -q)
report "rigid motion, 7 objects (486 k)" 25 "$a" "$s"
