#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the reference and user manual (Doxygen) into build/doc/html; fails on
# any Doxygen warning. Installs doxygen and graphviz when missing and
# configures build/ when it has not been configured yet.
# Usage: scripts/doc.sh
set -euo pipefail
cd "$(dirname "$0")/.."
for arg in "$@"; do
  case "$arg" in
    -h|--help) sed -n '3,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "doc.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done
build=build
./scripts/install_deps.sh --doc
# Reconfigure when build/ is new or was configured before doxygen was installed.
if [[ ! -f "$build/CMakeCache.txt" ]] || ! grep -q '^DOXYGEN_EXECUTABLE:.*doxygen$' "$build/CMakeCache.txt" \
   || [[ ! -f "$build/doc/Doxyfile" ]]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" --target doc
echo "doc.sh: $build/doc/html/index.html"
