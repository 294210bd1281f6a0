#!/usr/bin/env bash
# Regenerates the PNGs of the application icon in resources/icons/ (scripts/render_icon.cpp) and the SVGs
# and PNGs of the toolbar icons in resources/icons/actions/ (scripts/render_action_icons.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for program in render_icon render_action_icons; do
  g++ -std=c++20 -fPIC scripts/$program.cpp -o "$tmp/$program" $(pkg-config --cflags --libs Qt6Gui)
done
QT_QPA_PLATFORM=offscreen "$tmp/render_icon" resources/icons
mkdir -p resources/icons/actions
QT_QPA_PLATFORM=offscreen "$tmp/render_action_icons" resources/icons/actions
