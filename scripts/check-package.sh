#!/usr/bin/env bash
# Builds the Debian package from a configured build tree and checks it as a user would get it: unpacked
# into a scratch root (not installed on this machine), the programs start, an installed example runs
# headless and renders a snapshot, and the desktop files are where launchers look for them.
#   scripts/check-package.sh [BUILD_DIR]   (default: build; needs xvfb-run for the snapshot)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

(cd "$build" && cpack -G DEB -B "$scratch/pkg" > "$scratch/cpack.log") || { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/pkg/*.deb)
echo "package: $(basename "$deb")"
depends=$(dpkg-deb -f "$deb" Depends)
echo "depends: $depends"
[[ -n "$depends" ]] || { echo "error: the package declares no dependencies" >&2; exit 1; }

root="$scratch/root"
dpkg-deb -x "$deb" "$root"
for f in usr/bin/railflex usr/share/applications/railflex.desktop usr/share/metainfo/org.railflex.RailFlex.metainfo.xml \
  usr/share/mime/packages/railflex.xml usr/share/icons/hicolor/256x256/apps/railflex.png \
  usr/share/icons/hicolor/scalable/apps/railflex.svg usr/share/railflex/examples/wheelset-klingel.json \
  usr/share/doc/railflex/README.md; do
  [[ -e "$root/$f" ]] || { echo "error: $f is missing from the package" >&2; exit 1; }
done
if [[ -e "$build/bin/railflex-gui" ]]; then
  [[ -e "$root/usr/bin/railflex-gui" ]] || { echo "error: usr/bin/railflex-gui is missing" >&2; exit 1; }
fi

"$root/usr/bin/railflex" --version
# An installed example, copied out of the read-only share folder as a user would, run headless.
work="$scratch/work"
mkdir -p "$work"
cp "$root/usr/share/railflex/examples/wheelset-klingel.json" "$work/"
(cd "$work" && "$root/usr/bin/railflex" run wheelset-klingel.json --quiet)
[[ -s "$work/results.h5" ]] || { echo "error: the installed example wrote no result" >&2; exit 1; }
if command -v xvfb-run > /dev/null; then
  xvfb-run -a -s "-screen 0 1280x1024x24" "$root/usr/bin/railflex" snapshot "$work/wheelset-klingel.json" \
    --out "$work/snapshot.png" --size 640x360
  [[ -s "$work/snapshot.png" ]] || { echo "error: no snapshot" >&2; exit 1; }
fi
if command -v desktop-file-validate > /dev/null; then desktop-file-validate "$root/usr/share/applications/railflex.desktop"; fi
if command -v appstreamcli > /dev/null; then
  appstreamcli validate --no-net "$root/usr/share/metainfo/org.railflex.RailFlex.metainfo.xml" > /dev/null
fi
echo "package check passed"
