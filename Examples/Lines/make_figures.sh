#!/usr/bin/env bash
# Re-make the line-type pictures of Docs/UserGuide.md (intersection lines, suggestive
# contours, labels).
#   Examples/Lines/make_figures.sh [BUILD_DIR] [DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${1:-build}/bin/illustrate
DATA=${2:-../shared/data}
OUT=Docs/images
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
# The teapot's spout and handle pass through its body: without and with --self-intersections
# (they are parts of one object); the gears' shaft through their hubs (--intersections
# between the parts).
"$B" render "$DATA/meshes/utah_teapot.ply" --split-parts --size 600x480 -o "$T/teapot_without.png" --quiet >/dev/null
"$B" render "$DATA/meshes/utah_teapot.ply" --split-parts --self-intersections --size 600x480 \
  -o "$T/teapot_with.png" --quiet >/dev/null
"$B" render "$DATA/meshes/qt_gears_scene.ply" --split-parts --intersections --size 600x480 \
  -o "$T/gears_with.png" --quiet >/dev/null
oiiotool "$T/teapot_without.png" "$T/teapot_with.png" "$T/gears_with.png" --mosaic 3x1 \
  -o "$OUT/intersections.png"
# Suggestive contours (DeCarlo et al. 2003): the bunny, the femur and the brain atlas's
# caudate nuclei, each without (top row) and with them (bottom row).
sc_models=(
  "stanford_bunny:$DATA/meshes/stanford_bunny.ply:--view front"
  "femur:$DATA/anatomy/femur_proximal.ply:--view left"
  "caudate:$DATA/anatomy/spl_brain_deep_structures_and_orbits.glb:--only *audate* --orientation RAS --view left"
)
without=() with=()
set -f # the patterns in the options are not file names
for m in "${sc_models[@]}"; do
  IFS=: read -r name file args <<<"$m"
  # shellcheck disable=SC2086 # the view options are words
  "$B" render "$file" $args --size 500x480 -o "$T/${name}_without.png" --quiet >/dev/null
  # shellcheck disable=SC2086
  "$B" render "$file" $args --suggestive-contours --size 500x480 -o "$T/${name}_with.png" \
    --quiet >/dev/null
  without+=("$T/${name}_without.png")
  with+=("$T/${name}_with.png")
done
set +f
oiiotool "${without[@]}" "${with[@]}" --mosaic 3x2 -o "$OUT/suggestive_contours.png"
# A labelled plate: the brain atlas's deep grey matter in its colours, the ventricles
# faint context, each structure named by a label with a leader line.
lab=()
for p in '*caudate*' '*putamen*' '*pallidus*' '*hippocampus*' '*amygdala*'; do
  lab+=(--labels "$p" --only "$p")
done
"$B" render "$DATA/anatomy/spl_brain_deep_structures_and_orbits.glb" "${lab[@]}" \
  --only '*lateral_ventricle*' --context '*lateral_ventricle*' --material-colors \
  --orientation RAS --view left --size 1100x700 -o "$OUT/labels_brain.png" --quiet >/dev/null
echo "pictures written to $OUT"
