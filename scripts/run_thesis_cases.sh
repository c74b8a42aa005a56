#!/usr/bin/env bash
# Runs the thesis's eight airfoil cases (ch. 4) to t = 60 s, one after the other, into out/thesis/,
# then regenerates Tables 4.3/4.4 and the figures (scripts/thesis_tables.py).
# usage: scripts/run_thesis_cases.sh [END_TIME]   (default 60)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
END="${1:-60}"
RUN="$IBMFEM_WS/devel/lib/ibmfem/ibmfem_run"
[[ -x "$RUN" ]] || bash "$IBMFEM_SRC/scripts/build.sh"
for scene in "$IBMFEM_SRC"/config/scenes/thesis/airfoil_m*.yaml; do
  name=$(basename "$scene" .yaml)
  echo "== $name (t = $END s)"
  "$RUN" "$scene" --out "$IBMFEM_SRC/out/thesis/$name" --end "$END" || echo "   ($name stopped early, see its summary.yaml)"
done
/usr/bin/python3 "$IBMFEM_SRC/scripts/thesis_tables.py" "$IBMFEM_SRC/out/thesis" --out "$IBMFEM_SRC/docs/thesis_cases"
