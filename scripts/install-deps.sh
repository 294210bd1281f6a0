#!/usr/bin/env bash
# Installs the Debian packages RailFlex needs to build, test and benchmark.
# Idempotent: when every package is already installed it does nothing (no apt-get update either).
set -euo pipefail

packages=(
  # toolchain and build
  build-essential cmake ninja-build ccache pkg-config git python3
  # GUI and rendering
  qt6-base-dev libqt6opengl6-dev libvtk9-dev
  # numerics
  libeigen3-dev libsuitesparse-dev libsundials-dev libspectra-dev libarpack2-dev libfftw3-dev libtbb-dev
  # meshing, FE cross-checks, visual meshes
  libgmsh-dev calculix-ccx libassimp-dev
  # files, CLI, formatting
  libhdf5-dev hdf5-tools nlohmann-json3-dev libcli11-dev libfmt-dev
  # plain HDF5 readers of result files in tests (h5dump above, h5py for /usr/bin/python3)
  python3-h5py
  # tests and benchmarks
  libgtest-dev googletest libbenchmark-dev
  # headless rendering for tests and snapshots
  xvfb xauth libgl1-mesa-dri mesa-utils x11-apps x11-utils imagemagick
  # code quality
  clang-format clang-tidy
  # fuzzing and sanitizer builds (scripts/fuzz.sh, scripts/sanitize.sh): clang, its sanitizer and libFuzzer
  # runtimes, and its OpenMP (SUNDIALS' CMake package asks for OpenMP of the compiler in use)
  clang-14 libclang-rt-14-dev libomp-14-dev
  # the Debian package and its check (dpkg-shlibdeps; metainfo validation)
  dpkg-dev appstream
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# 'update-alternatives: error: no alternatives for petsc' from the SUNDIALS/PETSc chain is harmless.
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
