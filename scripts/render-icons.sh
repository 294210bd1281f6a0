#!/usr/bin/env bash
# Regenerates the application icon's PNG sizes in resources/icons/ (see scripts/render_icon.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
g++ -std=c++20 -fPIC scripts/render_icon.cpp -o "$tmp/render_icon" $(pkg-config --cflags --libs Qt6Gui)
QT_QPA_PLATFORM=offscreen "$tmp/render_icon" resources/icons
