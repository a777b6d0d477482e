#!/usr/bin/env bash
# Re-make the animated pictures of Docs/UserGuide.md ("Animation").
#   Examples/Animation/make_animations.sh [BUILD_DIR] [DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${1:-build}/bin/illustrate
DATA=${2:-../shared/data}
OUT=Docs/images
FOOT=Examples/Data/foot_bones_26.ply
A=Examples/Animation
# A plane sweep reveals the foot from the heel to the toes (paper 000, figure 2), eased.
"$B" animate "$FOOT" $A/foot_reveal.json --size 400x300 -o "$OUT/anim_foot_reveal.gif" --quiet
# A volume of interest (a sphere driving width and saturation) moves over the bones
# (paper 000, figure 4).
"$B" animate "$FOOT" $A/foot_lens.json --size 400x300 -o "$OUT/anim_foot_lens.gif" --quiet
# Gradual simplification by width, one bone kept (paper 001, figure 5).
"$B" animate "$FOOT" --split-parts $A/foot_simplify.json --size 400x300 -o "$OUT/anim_foot_simplify.gif" --quiet
# One bone emphasised by saturation and colour while the others fade (figure 6).
"$B" animate "$FOOT" --split-parts $A/foot_emphasis.json --size 400x300 -o "$OUT/anim_foot_emphasis.gif" --quiet
# Induced unsteadiness on the toes only, rising and settling (figure 7).
"$B" animate "$FOOT" --split-parts $A/foot_unsteady.json --size 400x300 -o "$OUT/anim_foot_unsteady.gif" --quiet
if [ -d "$DATA" ]; then
  # A camera flying around the brain atlas, hidden lines faint.
  "$B" animate "$DATA/anatomy/spl_brain_deep_structures_and_orbits.glb" $A/brain_orbit.json --size 360x360 -o "$OUT/anim_brain_orbit.gif" --quiet
  # A skinned glTF figure walking with its own animation (19 clips played together).
  "$B" animate "$DATA/gltf/RiggedFigure.glb" --size 300x360 -o "$OUT/anim_figure_walk.gif" --quiet
fi
echo "animations written to $OUT"
