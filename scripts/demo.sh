#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job, end to end: installs what it needs (with CGAL's data set),
# builds the command-line tool, fits a multiresolution model to the vertices of
# CGAL's meshes/bunny00.off (a genus-0 scan; or to CLOUD given as argument), writes every level's
# surface to out/, prints the fit report, and renders a PNG strip of the levels
# J..0 (out/levels.png; skipped with a note when no renderer is available).
# Usage: scripts/demo.sh [CLOUD]
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh --demo
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs" --target spherical_wavelet
sw=./build/bin/spherical_wavelet

cloud=${1:-}
if [[ -z "$cloud" ]]; then
  archive=/usr/share/doc/libcgal-dev/data.tar.gz
  mkdir -p build/data
  if [[ ! -f build/data/data/meshes/bunny00.off ]]; then
    tar xzf "$archive" -C build/data data/meshes/bunny00.off
  fi
  cloud=build/data/data/meshes/bunny00.off
fi

mkdir -p out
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
if ((${#levels[@]})); then
  ./scripts/render_levels.sh out/levels.png "${levels[@]}"
fi
