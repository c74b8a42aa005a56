#!/usr/bin/env bash
# Runs the immersed-boundary validation cases of docs/validation.md one after the other (single thread)
# and reduces them with scripts/forces.py. Usage: run_validation.sh OUT_DIR [CASE...]
# Cases: re40_10 re40_20 re40_30 (y in +-20 D), re100_10 re100_20 re100_30 (the peers' +-10 D domain),
#        wide100_10 wide100_20 (Re 100 on y in +-20 D), bf40_20 bf100_20 (ib.scheme body_force, +-20 D),
#        margin (Re 40 coarse, small-domain margins)
#        naca_fsi (the §4.1 domain: 0 deg and -5 deg, global / small / no correction)
#        naca_val (the §3.1.1 domain, the same six variants)
#        windowed (the default windowed correction against the global one: Re 40 and Re 100 at
#        20 cells/D on +-20 D, NACA 0012 at -5 deg in the §4.1 domain, Δt 0.003 and 0.0015)
#        naca_dt (NACA 0012 at -5 deg in the §4.1 domain at Δt 0.006, 0.003, 0.0015, 0.00075)
# The cylinder resolutions are made from the shipped 20-cells-per-D scenes by changing grid.cells.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:?usage: run_validation.sh OUT_DIR [CASE...]}"; shift
run="${IBMFEM_RUN:-${IBMFEM_WS:-$HOME/ibmfem_ws}/devel/lib/ibmfem/ibmfem_run}"
scenes="$here/config/scenes"
mkdir -p "$out/scenes"
# one SCENE_FILE NAME [END]: runs it into $out/NAME, wall time into $out/NAME/wall.txt
one() {
  local scene="$1" name="$2" end="${3:-}"
  local t0; t0=$(date +%s.%N)
  "$run" "$scene" --out "$out/$name" --threads 1 --quiet ${end:+--end "$end"} > "$out/$name.log" 2>&1 || true
  echo "$(date +%s.%N) - $t0" | bc > "$out/$name.wall" && cp "$out/$name.wall" "$out/$name/wall.txt"
  tail -3 "$out/$name.log"
}
# cyl RE CELLS_PER_D END [IB] [TAG] [SCENE]: a 20-cells-per-D cylinder scene (default cylinder_reRE) at
# another resolution (grid.cells scaled by CELLS_PER_D / 20), optionally with another ib map
cyl() {
  local re="$1" n="$2" end="$3" ib="${4:-}" tag="${5:-}" base="${6:-cylinder_re$1}"
  local name="${base/cylinder/cyl}_${n}${tag}" f="$out/scenes/${base/cylinder/cyl}_${n}${tag}.yaml"
  local ny0; ny0=$(sed -n 's/^grid: {cells: \[600, \([0-9]*\)\]}/\1/p' "$scenes/$base.yaml")
  sed -e "s/cells: \[600, $ny0\]/cells: [$((30 * n)), $((ny0 * n / 20))]/" -e "s/^name: .*/name: $name/" \
    "$scenes/$base.yaml" > "$f"
  [[ -n "$ib" ]] && echo "ib: $ib" >> "$f"
  one "$f" "$name" "$end"
}
cases=("$@"); [[ ${#cases[@]} -eq 0 ]] && cases=(re40_10 re40_20 re100_10 re100_20 wide100_10 wide100_20 bf40_20 bf100_20 naca_fsi naca_val re40_30 re100_30 wide100_30 margin)
for c in "${cases[@]}"; do
  case "$c" in
    re40_*) cyl 40 "${c#re40_}" 60 ;;
    re100_30) cyl 100 30 100 ;;
    wide100_30) cyl 100 30 100 "" "" cylinder_re100_wide ;;
    wide100_*) cyl 100 "${c#wide100_}" 150 "" "" cylinder_re100_wide ;;
    bf40_*) cyl 40 "${c#bf40_}" 60 "{scheme: body_force}" _bf ;;
    bf100_*) cyl 100 "${c#bf100_}" 150 "{scheme: body_force}" _bf cylinder_re100_wide ;;
    re100_*) cyl 100 "${c#re100_}" 150 ;;
    margin)
      cyl 40 10 30 "{correction: false}" _nocorr
      cyl 40 10 30 "{correction: true, domain: global}" _global
      for m in 6 20 40 80; do cyl 40 10 30 "{correction: true, domain: small, margin: $m}" "_small$m"; done ;;
    naca_fsi)
      for s in naca0012_re500_a0 naca0012_re500_m5_rigid naca0012_re500_m5_rigid_small naca0012_re500_m5_rigid_nocorr; do
        one "$scenes/$s.yaml" "$s" 30; done
      for v in small nocorr; do
        ib="{correction: true, domain: small, margin: 6}"; [[ $v == nocorr ]] && ib="{correction: false}"
        sed -e "s/^name: .*/name: naca0012_re500_a0_$v/" -e "s/^ib: .*/ib: $ib/" "$scenes/naca0012_re500_a0.yaml" \
          > "$out/scenes/naca0012_re500_a0_$v.yaml"
        one "$out/scenes/naca0012_re500_a0_$v.yaml" "naca0012_re500_a0_$v" 30
      done ;;
    windowed)
      cyl 40 20 60 "{domain: global}" _global
      cyl 100 20 150 "{domain: global}" _global cylinder_re100_wide
      for d in global windowed; do for dt in 0.003 0.0015; do
        sed -e "s/^name: .*/name: naca_m5_${d}_$dt/" -e "s/domain: windowed/domain: $d/" -e "s/dt: 0.003/dt: $dt/" \
          "$scenes/naca0012_re500_m5_rigid.yaml" > "$out/scenes/naca_m5_${d}_$dt.yaml"
        one "$out/scenes/naca_m5_${d}_$dt.yaml" "naca_m5_${d}_$dt" 30
      done; done ;;
    naca_dt)
      for dt in 0.006 0.003 0.0015 0.00075; do
        sed -e "s/^name: .*/name: naca_m5_dt_$dt/" -e "s/dt: 0.003/dt: $dt/" \
          "$scenes/naca0012_re500_m5_rigid.yaml" > "$out/scenes/naca_m5_dt_$dt.yaml"
        one "$out/scenes/naca_m5_dt_$dt.yaml" "naca_m5_dt_$dt" 30
      done ;;
    naca_val)
      for a in 0 m5; do for v in "" _small _nocorr; do
        one "$scenes/naca0012_validation_$a$v.yaml" "naca0012_validation_$a$v" 20; done; done ;;
    *) echo "unknown case $c" >&2; exit 2 ;;
  esac
done
