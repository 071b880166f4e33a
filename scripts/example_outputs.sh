#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs every example (examples/*.cpp) with no argument, each in a temporary
# directory, and writes its standard output to doc/Spherical_wavelet/output/<name>.txt,
# which the manual shows with \verbinclude. Each file is written atomically (a
# temporary sibling renamed over it); nothing is replaced if an example fails.
# The examples read CGAL's data set from $SW_DATA_DIR, else from BUILD_DIR/data/data,
# where this script unpacks the two meshes they use (bunny00, bull) from Debian's
# libcgal-demo archive when it is installed (scripts/install_deps.sh --demo);
# without them the examples use generated shapes and say so on their first line.
# Usage: scripts/example_outputs.sh [BUILD_DIR]      (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
[ -d "$build" ] || { echo "example_outputs.sh: no build directory '$build'" >&2; exit 2; }
build=$(cd "$build" && pwd)
out=$root/doc/Spherical_wavelet/output
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

archive=/usr/share/doc/libcgal-dev/data.tar.gz
if [ -n "${SW_DATA_DIR:-}" ]; then
  # absolute: the examples run in temporary directories
  SW_DATA_DIR=$(cd "$SW_DATA_DIR" && pwd) || { echo "example_outputs.sh: no directory SW_DATA_DIR='$SW_DATA_DIR'" >&2; exit 1; }
  export SW_DATA_DIR
elif [ -f "$archive" ]; then
  for m in bunny00 bull; do
    [ -f "$build/data/data/meshes/$m.off" ] && continue
    # unpacked aside, then moved: an interrupted run leaves no truncated mesh
    mkdir -p "$build/data/data/meshes"
    part=$(mktemp -d "$build/data/.unpack.XXXXXX")
    tar xzf "$archive" -C "$part" "data/meshes/$m.off"
    mv -f "$part/data/meshes/$m.off" "$build/data/data/meshes/$m.off"
    rm -rf "$part"
  done
fi
# The committed outputs are of CGAL's meshes: without them the examples would
# print their generated shapes' outputs instead, so nothing is replaced.
data=${SW_DATA_DIR:-$build/data/data}
for m in bunny00 bull; do
  if [ ! -f "$data/meshes/$m.off" ]; then
    echo "example_outputs.sh: $data/meshes/$m.off not found: install CGAL's data set (scripts/install_deps.sh --demo) or set SW_DATA_DIR" >&2
    exit 1
  fi
done

names=()
for src in "$root"/examples/*.cpp; do
  name=$(basename "$src" .cpp)
  exe=$build/bin/$name
  [ -x "$exe" ] || exe=$build/examples/$name
  if [ ! -x "$exe" ]; then
    echo "example_outputs.sh: $name is not built (cmake --build $build --target $name)" >&2
    exit 1
  fi
  mkdir "$tmp/$name"
  if ! (cd "$tmp/$name" && "$exe" > "$tmp/$name.txt"); then
    echo "example_outputs.sh: $name failed" >&2
    exit 1
  fi
  names+=("$name")
done
# every example ran: now replace the outputs
for name in "${names[@]}"; do
  cp "$tmp/$name.txt" "$out/.$name.txt.tmp" || { rm -f "$out/.$name.txt.tmp"; exit 1; }
  mv -f "$out/.$name.txt.tmp" "$out/$name.txt"
  echo "example_outputs.sh: wrote doc/Spherical_wavelet/output/$name.txt"
done
