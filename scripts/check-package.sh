#!/usr/bin/env bash
# Builds the Debian package from a configured build tree and checks it as a user would get it: unpacked
# into a scratch root (not installed on this machine), the programs start, an installed example runs
# headless and renders a snapshot, the desktop files are where launchers look for them, and a file manager
# takes a scenario file for RailFlex's and opens it with the installed desktop entry.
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

# Installable on a clean Debian 12: apt resolves the package against the archive as if nothing were installed
# (an empty dpkg status), and every package it would bring is a Debian one.
if command -v apt-get > /dev/null && compgen -G "/var/lib/apt/lists/*Packages*" > /dev/null; then
  : > "$scratch/empty-status"
  apt-get install -s -o Dir::State::status="$scratch/empty-status" "$deb" > "$scratch/apt.log" 2>&1 ||
    { cat "$scratch/apt.log" >&2; echo "error: apt cannot install the package on a clean system" >&2; exit 1; }
  foreign=$(grep '^Inst ' "$scratch/apt.log" | grep -v ' Debian[:-]' | grep -v '^Inst railflex ' || true)
  [[ -z "$foreign" ]] || { echo "error: not from Debian: $foreign" >&2; exit 1; }
  echo "clean Debian: $(grep -c '^Inst ' "$scratch/apt.log") packages to install, all from the archive"
fi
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
# What a file manager asks (freedesktop shared-mime-info and desktop entries, through GLib): a scenario file
# is of the package's type by its content, and the installed desktop entry is the application for it.
if command -v gio > /dev/null && command -v update-mime-database > /dev/null; then
  # The caches Debian's triggers (shared-mime-info, desktop-file-utils) build on installation.
  update-mime-database "$root/usr/share/mime" > /dev/null 2>&1
  { echo "[MIME Cache]"
    for t in $(sed -n 's/^MimeType=//p' "$root/usr/share/applications/railflex.desktop" | tr ';' ' '); do
      echo "$t=railflex.desktop;"
    done; } > "$root/usr/share/applications/mimeinfo.cache"
  # GLib lists a desktop entry only when its program is on the PATH, as the installed one is.
  export PATH="$root/usr/bin:$PATH" XDG_DATA_DIRS="$root/usr/share:${XDG_DATA_DIRS:-/usr/share}" \
    XDG_DATA_HOME="$scratch/home-data"
  type=$(gio info -a standard::content-type "$work/wheelset-klingel.json" | sed -n 's/.*standard::content-type: //p')
  [[ "$type" == application/x-railflex-scenario ]] ||
    { echo "error: a scenario file is of type '$type', not application/x-railflex-scenario" >&2; exit 1; }
  # Asked twice: in two loaded ctest runs `gio mime` named no default once, and every rerun passed (cause not
  # found); a package whose entry is wrong fails both, and the failure shows what gio answered.
  default_app() { gio mime application/x-railflex-scenario 2>&1 | tee "$scratch/gio-mime.log" | grep -q "Default application.*railflex.desktop"; }
  default_app || { sleep 1; default_app; } ||
    { cat "$scratch/gio-mime.log" >&2; echo "error: railflex.desktop is not registered for scenario files" >&2; exit 1; }
  echo "file manager: $(basename "$work/wheelset-klingel.json") is $type, opened by railflex.desktop"
fi
echo "package check passed"
