#!/usr/bin/env bash
# Re-make the effect pictures of Docs/UserGuide.md (after paper 000's figures 2-6).
#   Examples/Effects/make_figures.sh [BUILD_DIR] [DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${1:-build}/bin/illustrate
DATA=${2:-../shared/data}
OUT=Docs/images
FOOT=Examples/Data/foot_bones_26.ply
FX=Examples/Effects
# Figure 2: a plane sweep reveals the bunny from bottom to top (four stills).
stills=()
for s in 0.25 0.5 0.75 1.0; do
  "$B" render "$DATA/meshes/stanford_bunny.ply" --view front --size 500x500 \
    --effects "$FX/bunny_sweep_$s.json" -o "/tmp/sweep_$s.png" --quiet >/dev/null
  stills+=("/tmp/sweep_$s.png")
done
oiiotool "${stills[@]}" --mosaic 4x1 --resize 1200x300 -o "$OUT/effect_plane_sweep.png"
# Figure 3: a sphere volume of interest on width, then on saturation.
"$B" render "$FOOT" --size 800x600 --effects "$FX/foot_sphere_width.json" -o "$OUT/effect_sphere_width.png" --quiet >/dev/null
"$B" render "$FOOT" --size 800x600 --effects "$FX/foot_sphere_saturation.json" -o "$OUT/effect_sphere_saturation.png" --quiet >/dev/null
# Figure 4: emphasis of the joints (one sphere per joint, blended by max).
"$B" render "$FOOT" --size 800x600 --effects "$FX/foot_joints.json" -o "$OUT/effect_joints.png" --quiet >/dev/null
# Figure 5: what a second camera, looking at the toes, sees.
"$B" render "$FOOT" --size 800x600 --effects "$FX/foot_camera.json" -o "$OUT/effect_camera.png" --quiet >/dev/null
# Figure 6: the foot lit from the top left.
"$B" render "$FOOT" --size 800x600 --effects "$FX/foot_lit_volume.json" -o "$OUT/effect_lit_volume.png" --quiet >/dev/null
echo "pictures written to $OUT"
