#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian packages Spherical_wavelet needs, only when missing.
# Idempotent: a second run with everything present does nothing.
# Usage: scripts/install_deps.sh [--demo] [--bench] [--study] [--doc]
#   --demo  adds CGAL's data set and a renderer (f3d under xvfb)
#   --bench adds CGAL's data set and Open3D, the peer of benchmark/bench_fit_suite
#   --study adds CGAL's data set and gnuplot, for scripts/weighting_study.sh
#   --doc   adds doxygen, graphviz and python3 (the manual's input filter), for scripts/doc.sh
set -euo pipefail

# clang, llvm (llvm-symbolizer) and libclang-rt-dev (libFuzzer and clang's
# sanitizer runtimes) serve scripts/fuzz.sh.
pkgs=(build-essential cmake ccache libcgal-dev libeigen3-dev libboost-dev libgmp-dev
      libmpfr-dev libgtest-dev libbenchmark-dev libtbb-dev clang llvm libclang-rt-dev)
for arg in "$@"; do
  case "$arg" in
    --demo|--bench|--study|--doc) ;;
    *) echo "install_deps.sh: unknown option '$arg' (expected --demo, --bench, --study or --doc)" >&2; exit 2 ;;
  esac
done
if [[ " $* " == *" --bench "* ]]; then
  pkgs+=(libcgal-demo libopen3d-dev)
fi
if [[ " $* " == *" --study "* ]]; then
  pkgs+=(libcgal-demo gnuplot-nox)
fi
if [[ " $* " == *" --doc "* ]]; then
  pkgs+=(doxygen graphviz python3)
fi
if [[ " $* " == *" --demo "* ]]; then
  pkgs+=(libcgal-demo)
  # optional renderer for the README pictures; failure to install is not fatal
  opt_pkgs=(f3d xvfb xauth)
fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

as_root() {
  if [[ $(id -u) -eq 0 ]]; then "$@";
  elif command -v sudo >/dev/null; then sudo "$@";
  else echo "install_deps.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; fi
}

updated=0
if ((${#missing[@]})); then
  echo "install_deps.sh: installing ${missing[*]}" >&2
  as_root apt-get update -qq
  updated=1
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [[ -n "${opt_pkgs+x}" ]]; then
  opt_missing=()
  for p in "${opt_pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || opt_missing+=("$p")
  done
  if ((${#opt_missing[@]})); then
    ((updated)) || as_root apt-get update -qq || true
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${opt_missing[@]}" \
      || echo "install_deps.sh: optional renderer packages (${opt_missing[*]}) unavailable; pictures will be skipped" >&2
  fi
fi
