#!/usr/bin/env bash
# The speed figures of issue #14 in one command, each beside the machine's load average and a STREAM
# triad measured in the same period (a shared machine's speed varies: a figure alone means little).
#   1. bench_fluid: the fluid step on the thesis grid (400 x 300) at 1 thread, 2 threads and auto.
#   2. Paired runs (A B A B, the ratio per pair) of ibmfem_run on the default scene: auto against
#      1 thread and 2 threads against 1 thread, as the machine is.
#   3. The same with two competing busy processes (a loaded 2-core machine).
#   4. With --clones: the hot kernels' runtime dispatch (AVX2/AVX-512 clones) against the baseline
#      build of the same sources, paired bench_fluid at 1 thread.
#   5. With --rviz: ibmfem_node on the default scene (roslaunch airfoil.launch, as fast as it goes) beside
#      rviz drawing its topics (under Xvfb: software rendering, as on a machine without a GPU), scene
#      solver.threads auto against 1, paired; the node's own "after X s wall".
#   6. With --openfoam: the peers' cylinder at Re 100 to t = 150 (bench/peers/cylinder_re100), OpenFOAM's
#      pimpleFoam on its medium mesh (the accuracy of ibmfem's 20 cells/D) against cylinder_re100.yaml,
#      1 rank against 1 thread and 2 ranks against 2 threads, each pair run one after the other on the
#      machine as found (about 12 minutes a pair), Cd and St of both from the window [100, 150].
# Writes $OUT/results.md (a markdown table) and, with --readme, puts it into README.md between the
# "bench:begin" and "bench:end" markers (the performance table is generated, not typed in).
#
# usage: scripts/bench.sh [--readme] [--clones] [--rviz] [--openfoam] [--quick]
#   env: IBMFEM_WS (the built workspace), IBMFEM_BENCH_OUT (default $IBMFEM_WS/bench),
#        IBMFEM_BENCH_END (simulated seconds per run, default 1.5), IBMFEM_BENCH_PAIRS (default 2)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
readme=0; clones=0; quick=0; with_rviz=0; openfoam=0
for a in "$@"; do
  case "$a" in
    --readme) readme=1 ;; --clones) clones=1 ;; --rviz) with_rviz=1 ;; --openfoam) openfoam=1 ;; --quick) quick=1 ;;
    *) echo "usage: scripts/bench.sh [--readme] [--clones] [--rviz] [--openfoam] [--quick]" >&2; exit 2 ;;
  esac
done
bin="$IBMFEM_WS/devel/lib/ibmfem"
for exe in bench_fluid ibmfem_run; do
  [[ -x "$bin/$exe" ]] || { echo "bench.sh: $bin/$exe missing: bash scripts/build.sh ibmfem_run bench_fluid" >&2; exit 2; }
done
out="${IBMFEM_BENCH_OUT:-$IBMFEM_WS/bench}"
mkdir -p "$out"
end="${IBMFEM_BENCH_END:-1.5}"
pairs="${IBMFEM_BENCH_PAIRS:-2}"
steps=200
if (( quick )); then end=0.3; pairs=1; steps=50; fi
scene="$IBMFEM_SRC/config/scenes/default.yaml"
export IBMFEM_FFTW_PLANNER=estimate  # the same plans in every run: A and B differ only in what is compared
rows="$out/rows.md"; : > "$rows"
busy_pids=()
cleanup() { for p in "${busy_pids[@]}"; do kill "$p" 2>/dev/null || true; done; }  # busy loops, and rviz's helpers
trap cleanup EXIT

load() { cut -d' ' -f1 /proc/loadavg; }
triad() { "$bin/bench_fluid" --triad | sed -n 's/^BENCH triad gbs1=\([^ ]*\) gbs2=\([^ ]*\).*/\1 \/ \2/p'; }
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$2"; }
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { printf "%.2f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
row() { echo "| $1 | \`$2\` | $3 | $4 | $5 |" >> "$rows"; }

# Wall seconds of one ibmfem_run of the default scene with these thread options.
run_wall() {
  local t0 t1
  t0=$(date +%s.%N)
  "$bin/ibmfem_run" "$scene" --end "$end" --out "$out/run" --quiet "$@" > /dev/null
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }'
}

# Paired runs: label, then the options of B (A is --threads 1). One table row with every pair's ratio.
paired() {
  local label="$1"; shift
  local ratios="" walls="" loads="" triads=""
  for ((k = 0; k < pairs; ++k)); do
    triads+="$(triad); "
    loads+="$(load) "
    local a b
    a=$(run_wall --threads 1)
    b=$(run_wall "$@")
    walls+="${a} s / ${b} s; "
    ratios+="$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f", b / a }') "
    loads+="$(load); "
  done
  row "$label" "ibmfem_run default.yaml --end $end: --threads 1 (A) vs $* (B), A B A B" \
      "B/A median **$(median $ratios)**, per pair ${ratios% } (A / B wall: ${walls%; })" "${loads%; }" "${triads%; }"
}

echo "bench.sh: results in $out (load now $(load))"
# 1. The fluid step on the thesis grid.
"$bin/bench_fluid" "$steps" --threads 1,2,auto --no-poisson > "$out/bench_fluid.txt"
bytes=$(field counted "$(grep '^BENCH bytes' "$out/bench_fluid.txt")")
while read -r line; do
  mode=$(field threads "$line")
  row "fluid step 400 × 300, threads $mode" "bench_fluid $steps --threads $mode" \
      "$(field ns_cell_step "$line") ns/cell-step, $(field ms_step "$line") ms/step (predict $(field predict_ms "$line") ms, Poisson $(field poisson_ms "$line") ms), real-time factor $(field rtf "$line"); $(field ceiling_share "$line") of the triad ceiling for $bytes B/cell-step (counted); in-cache throughput of its threads $(field core_scaling "$line")× one (2: two whole cores); row sharing $(field row_sharing "$line") (host-state probe, bench_fluid.cpp: 0.24–0.27 where 2 threads ran the step 1.1× one, 0.75 where 1.8×)" \
      "$(field load0 "$line") → $(field load1 "$line")" "$(field triad_gbs "$line") ($mode)"
done < <(grep '^BENCH fluid' "$out/bench_fluid.txt")

# 2. Whole runs as the machine is.
paired "default scene, auto vs 1 thread (machine as found)" --threads auto
IBMFEM_BENCH_END_SAVED="$end"; end=$(awk -v e="$end" 'BEGIN { printf "%g", e / 5 }')  # 2 threads can be 10x slower
paired "default scene, 2 threads vs 1 thread (machine as found)" --threads 2
end="$IBMFEM_BENCH_END_SAVED"

# 3. Two competing busy processes on the cores.
for _ in 1 2; do (while :; do :; done) & busy_pids+=($!); done
sleep 2
paired "default scene, auto vs 1 thread, 2 busy processes beside it" --threads auto
cleanup; busy_pids=()

# 4. Runtime dispatch of the hot kernels against the baseline build of the same sources.
if (( clones )); then
  nc="$out/noclones"; mkdir -p "$nc"
  b="$IBMFEM_WS/build/ibmfem"
  flags=$(sed -n 's/^CXX_FLAGS = //p' "$b/CMakeFiles/ibmfem_core.dir/flags.make")
  incs=$(sed -n 's/^CXX_INCLUDES = //p' "$b/CMakeFiles/ibmfem_core.dir/flags.make")
  link=$(sed 's/.*-o [^ ]* //' "$b/CMakeFiles/ibmfem_core.dir/link.txt")
  objs=""; libs=""
  for w in $link; do
    case "$w" in
      *fluid/fluid.cpp.o|*poisson_fft_lines.cpp.o) ;;
      *.o) objs+=" $b/$w" ;;
      *) libs+=" $w" ;;
    esac
  done
  # The files with IBMFEM_HOT_KERNEL functions, rebuilt without the clones.
  for f in fluid poisson_fft_lines; do c++ $flags -DIBMFEM_TARGET_CLONES=0 $incs -c "$IBMFEM_SRC/src/core/fluid/$f.cpp" -o "$nc/$f.o"; done
  c++ -shared -fPIC -Wl,-soname,libibmfem_core.so -o "$nc/libibmfem_core.so" $objs "$nc/fluid.o" "$nc/poisson_fft_lines.o" $libs
  ratios=""; loads=""; triads=""
  for ((k = 0; k < 2 * pairs; ++k)); do
    loads+="$(load) "; triads+="$(triad); "
    a=$(LD_LIBRARY_PATH="$nc" "$bin/bench_fluid" "$steps" --threads 1 --no-poisson | grep '^BENCH fluid')
    c=$("$bin/bench_fluid" "$steps" --threads 1 --no-poisson | grep '^BENCH fluid')
    ratios+="$(awk -v a="$(field ns_cell_step "$a")" -v b="$(field ns_cell_step "$c")" -v pa="$(field predict_ms "$a")" -v pb="$(field predict_ms "$c")" \
               'BEGIN { printf "%.2f (predict %.2f)", b / a, pb / pa }'), "
    loads+="$(load); "
  done
  row "runtime dispatch (target_clones) vs baseline SSE2 build, 1 thread" "scripts/bench.sh --clones" \
      "clones/baseline ns per cell-step per pair: **${ratios%, }**" "${loads%; }" "${triads%; }"
fi

# 5. Beside rviz drawing the node's topics.
if (( with_rviz )); then
  for exe in Xvfb rviz roscore roslaunch; do command -v "$exe" > /dev/null || { echo "bench.sh --rviz: $exe missing (scripts/install_deps.sh)" >&2; exit 2; }; done
  [[ -f "$IBMFEM_WS/devel/setup.bash" && -x "$bin/ibmfem_node" ]] || { echo "bench.sh --rviz: build ibmfem_node first" >&2; exit 2; }
  set +u; source "$IBMFEM_WS/devel/setup.bash"; set -u
  export ROS_MASTER_URI=http://localhost:11399 ROS_HOME="$out/ros_home"
  Xvfb :97 -screen 0 1280x1024x24 -nolisten tcp > "$out/xvfb.log" 2>&1 & busy_pids+=($!)
  roscore -p 11399 > "$out/roscore.log" 2>&1 & busy_pids+=($!)
  sleep 4
  DISPLAY=:97 rviz -d "$IBMFEM_SRC/config/airfoil.rviz" > "$out/rviz.log" 2>&1 & busy_pids+=($!)
  sleep 8
  sed 's/^solver: {threads: auto}.*/solver: {threads: 1}/' "$scene" > "$out/default_threads1.yaml"
  grep -q '^solver: {threads: 1}' "$out/default_threads1.yaml" || { echo "bench.sh --rviz: no solver line in $scene" >&2; exit 2; }
  node_wall() {  # the node's own wall seconds for the run to $end with scene $1
    roslaunch ibmfem airfoil.launch rviz:=false record:=false exit_on_finish:=true realtime_factor:=0 \
      end_time:="$end" scene:="$1" 2>&1 | sed -n 's/.*run over at .* after \([0-9.]*\) s wall.*/\1/p' | tail -1
  }
  ratios=""; walls=""; loads=""
  for ((k = 0; k < pairs; ++k)); do
    loads+="$(load) "
    a=$(node_wall "$out/default_threads1.yaml"); b=$(node_wall "$scene")
    [[ -n "$a" && -n "$b" ]] || { echo "bench.sh --rviz: a node run gave no wall time (see roslaunch output)" >&2; exit 3; }
    walls+="${a} s / ${b} s; "
    ratios+="$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f", b / a }') "
    loads+="$(load); "
  done
  rviz_cpu=$(ps -o %cpu= -C rviz | head -1 | tr -d ' ')
  row "default scene in ibmfem_node beside rviz (Xvfb) drawing its topics, threads auto vs 1" \
      "roslaunch ibmfem airfoil.launch rviz:=false realtime_factor:=0 end_time:=$end, rviz -d config/airfoil.rviz beside it" \
      "B/A median **$(median $ratios)**, per pair ${ratios% } (A / B node wall: ${walls%; }); rviz at ${rviz_cpu:-?} % CPU" "${loads%; }" "$(triad)"
  cleanup; busy_pids=()
fi

# 6. Against OpenFOAM on the peers' cylinder (Re 100, t = 150), at equal accuracy.
if (( openfoam )); then
  [[ -f /usr/share/openfoam/etc/bashrc ]] || { echo "bench.sh --openfoam: Debian's openfoam is not installed (apt-get install openfoam)" >&2; exit 2; }
  peers="$IBMFEM_SRC/bench/peers/cylinder_re100"
  for np in 1 2; do
    l0=$(load); tr=$(triad)
    OF_RUNS="$out/openfoam" bash "$peers/openfoam/run.sh" medium "$np" 150 > "$out/openfoam_np$np.log" 2>&1 \
      || { echo "bench.sh --openfoam: OpenFOAM failed (see $out/openfoam_np$np.log)" >&2; exit 3; }
    of_run="$out/openfoam/medium-np$np"
    of_wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0; for (i = 1; i <= n; ++i) s = 60 * s + t[i]; printf "%.1f", s }' "$of_run/time.txt")
    of=$(/usr/bin/python3 "$peers/measure.py" "$of_run" 100 150 | awk '$1 == "cd_mean" { cd = $2 } $1 == "st" { st = $2 } END { print cd, st }')
    l1=$(load)
    ib_wall=$(IBMFEM_FFTW_PLANNER=estimate; t0=$(date +%s.%N); "$bin/ibmfem_run" "$IBMFEM_SRC/config/scenes/cylinder_re100.yaml" --threads "$np" \
                --out "$out/cylinder_np$np" --quiet > /dev/null; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
    ib=$(/usr/bin/python3 "$IBMFEM_SRC/scripts/forces.py" stats "$out/cylinder_np$np" --body cylinder --window 100 150 | sed -n 's/^Cd mean \([0-9.]*\).*St \([0-9.]*\).*/\1 \2/p')
    row "cylinder Re 100 to t = 150: OpenFOAM-medium, $np rank(s), vs ibmfem 20 cells/D, $np thread(s)" \
        "bench.sh --openfoam (bench/peers/cylinder_re100)" \
        "OpenFOAM / ibmfem wall **$(awk -v a="$of_wall" -v b="$ib_wall" 'BEGIN { printf "%.1f", a / b }')×** ($of_wall s / $ib_wall s); Cd, St: OpenFOAM ${of% *}, ${of#* }; ibmfem ${ib% *}, ${ib#* } (OpenFOAM-fine 1.3914, 0.1687)" \
        "$l0 → $l1 → $(load)" "$tr"
  done
fi

{
  echo "Generated by \`scripts/bench.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) processors ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')). Load: the 1-minute load average before → after; triad: STREAM triad GB/s with 1 / 2 threads, measured just before (paired rows: before each pair). A shared machine: compare ratios within a row, not figures across rows."
  echo
  echo "| what | command | figure | load | triad GB/s |"
  echo "|---|---|---|---|---|"
  cat "$rows"
} > "$out/results.md"
cat "$out/results.md"
if (( readme )); then
  /usr/bin/python3 - "$IBMFEM_SRC/README.md" "$out/results.md" <<'EOF'
import sys
readme, table = sys.argv[1], open(sys.argv[2]).read()
s = open(readme).read()
b, e = "<!-- bench:begin (scripts/bench.sh --readme writes this block) -->", "<!-- bench:end -->"
if b not in s or e not in s:
    sys.exit("bench.sh: README.md has no bench:begin/bench:end markers")
s = s[: s.index(b) + len(b)] + "\n" + table + s[s.index(e):]
open(readme, "w").write(s)
EOF
  echo "bench.sh: README.md performance table updated"
fi
