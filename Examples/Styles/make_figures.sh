#!/usr/bin/env bash
# Re-make the style pictures of Docs/UserGuide.md (after paper 001's figures 1, 5-8).
#   Examples/Styles/make_figures.sh [BUILD_DIR] [DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
B=$BUILD/bin/illustrate
DATA=${2:-../shared/data}
OUT=Docs/images
FOOT=Examples/Data/foot_bones_26.ply
ST=Examples/Styles
T=$(mktemp -d)
# Figure 1: one path, the five styles of the library.
for s in clean sketchy pen calligraphic dashed; do
  "$B" render "$DATA/meshes/cad_joint.ply" --size 400x400 --style $s -o "$T/lib_$s.png" --quiet >/dev/null
done
oiiotool "$T"/lib_clean.png "$T"/lib_sketchy.png "$T"/lib_pen.png "$T"/lib_calligraphic.png \
  "$T"/lib_dashed.png --mosaic 5x1 -o "$OUT/styles_library.png"
# The hand-drawn styles close up: the corner of the CAD part's box in sketchy, pen and
# calligraphic, the same in every frame (frames 0 and 1 of sketchy are identical).
for s in sketchy pen calligraphic; do
  "$B" render "$DATA/meshes/cad_joint.ply" --size 1200x1200 --style $s -o "$T/hand_$s.png" --quiet >/dev/null
  oiiotool "$T/hand_$s.png" --cut 520x520+260+660 -o "$T/hand_${s}_cut.png"
done
oiiotool "$T"/hand_sketchy_cut.png "$T"/hand_pen_cut.png "$T"/hand_calligraphic_cut.png --mosaic 3x1 \
  -o "$OUT/styles_hand.png"
# Figure 5: gradual simplification of the foot by width; one bone keeps its width.
for k in 1 2 3; do
  "$B" render "$FOOT" --split-parts --size 500x380 --effects "$ST/foot_simplify_$k.json" -o "$T/simplify_$k.png" --quiet >/dev/null
done
oiiotool "$T"/simplify_1.png "$T"/simplify_2.png "$T"/simplify_3.png --mosaic 3x1 -o "$OUT/styles_simplification.png"
# Figure 6: one bone emphasised by saturation (and colour).
"$B" render "$FOOT" --split-parts --size 800x600 --effects "$ST/foot_emphasis.json" -o "$OUT/styles_emphasis.png" --quiet >/dev/null
# Figure 7: induced unsteadiness on the toes only: frames 0 and 1.
for f in 0 1; do
  "$B" render "$FOOT" --split-parts --size 600x450 --effects "$ST/foot_unsteady.json" --frame $f -o "$T/unsteady_$f.png" --quiet >/dev/null
done
oiiotool "$T"/unsteady_0.png "$T"/unsteady_1.png --mosaic 2x1 -o "$OUT/styles_unsteadiness.png"
# Figure 8: style morphing on a CAD part (Python, through the wrapped classes).
PYTHONPATH=$BUILD/lib/python3/dist-packages /usr/bin/python3 "$ST/style_morph.py" "$DATA/meshes/cad_joint.ply" "$T/morph" >/dev/null
oiiotool "$T"/morph_0.png "$T"/morph_0.5.png "$T"/morph_1.png --mosaic 3x1 -o "$OUT/styles_morph.png"
rm -rf "$T"
echo "pictures written to $OUT"
