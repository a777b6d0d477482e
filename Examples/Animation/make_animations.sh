#!/usr/bin/env bash
# Re-make the animated pictures of Docs/UserGuide.md ("Animation").
#   Examples/Animation/make_animations.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${1:-build}/bin/illustrate
OUT=Docs/images
FOOT=Examples/Data/foot_bones_26.ply
# A plane sweep reveals the foot from the heel to the toes (paper 000, figure 2), eased.
"$B" animate "$FOOT" Examples/Animation/foot_reveal.json --size 400x300 -o "$OUT/anim_foot_reveal.gif" --quiet
echo "animations written to $OUT"
