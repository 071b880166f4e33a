#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job, end to end: installs what it needs (with CGAL's data set),
# builds the command-line tool, fits a multiresolution model to the vertices of
# CGAL's meshes/bunny00.off (a genus-0 scan; or to CLOUD given as argument), writes every level's
# surface to out/, prints the fit report, and renders a PNG strip of the levels
# J..0 (out/levels.png; skipped with a note when no renderer is available).
# out/ is the repository's; the surfaces and the picture of an earlier run are
# removed first, so that out/ and the picture show this run's levels only.
# Usage: scripts/demo.sh [CLOUD]
#   SPHERICAL_WAVELET_TOOL=path/to/spherical_wavelet uses that tool binary
#   instead of installing the dependencies and building build/bin/spherical_wavelet.
set -euo pipefail

cloud=${1:-}
if [[ -n "$cloud" ]]; then
  # Resolved before the cd below, so that a path relative to the caller works.
  if [[ ! -f "$cloud" ]]; then
    echo "demo.sh: no such file: $cloud" >&2
    exit 2
  fi
  cloud=$(realpath -- "$cloud")
fi
sw=${SPHERICAL_WAVELET_TOOL:-}
if [[ -n "$sw" ]]; then
  sw=$(realpath -- "$sw")
fi

cd "$(dirname "$0")/.."
if [[ -z "$sw" ]]; then
  ./scripts/install_deps.sh --demo
  jobs=$(nproc 2>/dev/null || echo 2)
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j"$jobs" --target spherical_wavelet
  sw=./build/bin/spherical_wavelet
fi

if [[ -z "$cloud" ]]; then
  archive=/usr/share/doc/libcgal-dev/data.tar.gz
  if [[ ! -f "$archive" ]]; then
    echo "demo.sh: $archive missing (Debian's libcgal-demo): give a CLOUD" >&2
    exit 1
  fi
  mkdir -p build/data
  if [[ ! -f build/data/data/meshes/bunny00.off ]]; then
    tar xzf "$archive" -C build/data data/meshes/bunny00.off
  fi
  cloud=build/data/data/meshes/bunny00.off
fi

mkdir -p out
# Only what this script writes: an earlier run's levels (maybe more of them)
# and picture.
rm -f out/level_*.off out/levels.png
name=$(basename "${cloud%.*}")
echo "== fit: $cloud"
"$sw" fit "$cloud" -o "out/$name.swm"
echo
echo "== surfaces of every level -> out/"
"$sw" surface "out/$name.swm" --all-levels out
echo
"$sw" info "out/$name.swm"

# picture: finest level first, as in the paper's figures
levels=()
for f in $(ls out/level_*.off 2>/dev/null | sort -t_ -k2 -n -r); do levels+=("$f"); done
echo
if ((${#levels[@]})); then
  ./scripts/render_levels.sh out/levels.png "${levels[@]}"
fi
if [[ -f out/levels.png ]]; then
  echo "== picture: out/levels.png"
else
  echo "== no picture (no renderer: see the note above)"
fi
