#!/usr/bin/env bash
# Builds the package (Release) in a catkin workspace at $IBMFEM_WS (default: ~/ibmfem_ws).
# The workspace's src/ibmfem is a link to this checkout; a second run reuses the build.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
mkdir -p "$IBMFEM_WS/src"
link="$IBMFEM_WS/src/ibmfem"
if [[ "$(readlink "$link" 2>/dev/null)" != "$IBMFEM_SRC" ]]; then
  rm -rf "$link"; ln -s "$IBMFEM_SRC" "$link"
fi
jobs="${IBMFEM_JOBS:-$(nproc)}"
catkin_make -C "$IBMFEM_WS" -DCMAKE_BUILD_TYPE=Release -j"$jobs" "$@"
