#!/usr/bin/env bash
# Makes docs/images/viewer-gltf-textured.png: the humanoid built-in converted to .glb (its
# own cloth texture goes into the file as PNG) and opened in the viewer under Xvfb. Not a
# test: run it by hand and look at the picture before committing it.
#   tests/io/textured_screenshot.sh build/bin/marionette docs/images
set -euo pipefail
M=$(realpath "$1")
OUT=$(realpath "$2")
if [ -z "${UNDER_XVFB:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1000x650x24" env UNDER_XVFB=1 bash "$0" "$M" "$OUT"
fi
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
"$M" convert humanoid "$tmp/humanoid.glb"
probe=$tmp/probe
MARIONETTE_VIEWER_PROBE=$probe "$M" view "$tmp/humanoid.glb" --size 1000x650 &
for _ in $(seq 1 300); do grep -Eq '^state view mesh' "$probe" 2>/dev/null && break; sleep 0.1; done
xdotool mousemove 600 350
sleep 2
import -window root "$OUT/viewer-gltf-textured.png"
echo "wrote $OUT/viewer-gltf-textured.png"
