#!/usr/bin/env bash
# Quick start, step 1: installs every dependency from Debian's archive, builds the package in a
# catkin workspace (~/ibmfem_ws, or $IBMFEM_WS), and runs the default scene headless with no ROS master.
# Idempotent: a second run reuses the installed packages and the build.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
SCENE="${1:-$IBMFEM_SRC/config/scenes/default.yaml}"
OUT="${2:-$IBMFEM_SRC/out/default}"
bash "$IBMFEM_SRC/scripts/install_deps.sh"
bash "$IBMFEM_SRC/scripts/build.sh"
echo "[ibmfem] running $(basename "$SCENE") -> $OUT"
"$IBMFEM_WS/devel/lib/ibmfem/ibmfem_run" "$SCENE" --out "$OUT"
/usr/bin/python3 "$IBMFEM_SRC/scripts/plot_run.py" "$OUT"
