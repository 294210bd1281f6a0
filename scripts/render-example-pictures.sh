#!/usr/bin/env bash
# Regenerates the welcome page's pictures of the examples, resources/examples/<example>.png (320 x 200),
# with `railflex snapshot` (the 3D view's scene at the start of the run, displacements x10) rendered at
# 960 x 600 and scaled down, so its captions stay small. Needs a built tree (default: build/) and an X
# display or xvfb-run. Usage: scripts/render-example-pictures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
railflex="$build/bin/railflex"
[ -x "$railflex" ] || { echo "no $railflex: build the railflex target first" >&2; exit 1; }
run=()
[ -n "${DISPLAY:-}" ] || run=(xvfb-run -a -s "-screen 0 1280x1024x24")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p resources/examples
for scenario in examples/*.json; do
  grep -q '"format": *"railflex-scenario"' "$scenario" || continue  # wheelset geometry files are no scenarios
  name=$(basename "$scenario" .json)
  "${run[@]}" "$railflex" snapshot "$scenario" --out "$tmp/$name.png" --size 960x600 --scale 10 > /dev/null
  convert "$tmp/$name.png" -resize 320x200 -strip "resources/examples/$name.png"
  echo "resources/examples/$name.png"
done
