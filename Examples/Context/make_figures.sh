#!/usr/bin/env bash
# Re-make the context-object pictures of Docs/UserGuide.md ("Drawing scanner data").
#   Examples/Context/make_figures.sh [BUILD_DIR] [DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${1:-build}/bin/illustrate
DATA=${2:-../shared/data}
OUT=Docs/images
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
# The foot bones inside a faint enclosing surface (a smoothed hull standing in for skin).
/usr/bin/python3 Examples/Context/make_skin.py Examples/Data/foot_bones_26.ply "$T/foot_skin.vtp"
"$B" render Examples/Data/foot_bones_26.ply "$T/foot_skin.vtp" --context foot_skin \
  --hidden dashed --size 900x700 -o "$OUT/context_foot.png" --quiet >/dev/null
# The same, lines seen through the skin lighter than those outside it, hidden ones fainter.
"$B" render Examples/Data/foot_bones_26.ply "$T/foot_skin.vtp" --context foot_skin \
  --hidden dashed --size 900x700 -o "$T/foot_as_visible.png" --quiet >/dev/null
"$B" render Examples/Data/foot_bones_26.ply "$T/foot_skin.vtp" --context foot_skin \
  --hidden dashed_faint --through-context 0.6 --size 900x700 -o "$T/foot_through.png" --quiet >/dev/null
oiiotool "$T/foot_as_visible.png" "$T/foot_through.png" --mosaic 2x1 -o "$OUT/context_foot_through.png"
# The brain atlas's deep grey matter in its material colours, inside faint ventricles,
# white matter, brainstem, cerebellum, optic pathways and orbits.
ctx=()
for p in '*ventricle*' '*horn*' '*aqueduct*' '*corpus_callosum*' '*fornix*' '*commissure*' \
  '*cerebell*' '*pons*' '*midbrain*' '*medulla*' '*optic*' '*eyeball*' '*rectus*' '*oblique*' \
  '*levator*'; do
  ctx+=(--context "$p")
done
"$B" render "$DATA/anatomy/spl_brain_deep_structures_and_orbits.glb" "${ctx[@]}" --material-colors \
  --hidden dashed --size 900x700 -o "$OUT/context_brain.png" --quiet >/dev/null
# The same from two anatomical views (the atlas is in RAS axes): anterior and left.
for v in anterior left; do
  "$B" render "$DATA/anatomy/spl_brain_deep_structures_and_orbits.glb" "${ctx[@]}" --material-colors \
    --orientation RAS --view "$v" --hidden faint --size 600x600 -o "$T/brain_$v.png" --quiet >/dev/null
done
oiiotool "$T/brain_anterior.png" "$T/brain_left.png" --mosaic 2x1 -o "$OUT/context_brain_views.png"
echo "pictures written to $OUT"
