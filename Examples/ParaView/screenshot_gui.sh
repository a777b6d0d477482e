#!/usr/bin/env bash
# Re-make Docs/images/paraview_gui.png: ParaView's window under Xvfb with the plug-in's
# pipeline (gui_pipeline.py). Needs the plug-in (./setup.sh paraview) and, for the
# screenshot itself, xwd and convert (packages x11-apps and imagemagick; not installed by
# setup.sh, which needs neither).
#   Examples/ParaView/screenshot_gui.sh [PARAVIEW_BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
PV=$(cd "${1:-build-paraview}" && pwd)
PVROOT=${PVROOT:-$PV/paraview-root} # Wrapping/ParaView/make-paraview-root.sh
export PYTHONPATH="$PVROOT/usr/lib/python3/dist-packages"
export ILLUSTRATION_PLUGIN="$PV/lib/paraview-5.11/plugins/Illustration/Illustration.so"
OUT=Docs/images/paraview_gui.png
tmp=$(mktemp -d)
xvfb-run -a -s "-screen 0 1400x900x24" sh -c "
  paraview --script=Examples/ParaView/gui_pipeline.py > '$tmp/paraview.log' 2>&1 &
  sleep 40; xwd -root -silent > '$tmp/screen.xwd'; kill \$! 2>/dev/null || true"
convert "$tmp/screen.xwd" -crop 1152x762+0+0 +repage "$OUT"
rm -rf "$tmp"
echo "wrote $OUT"
