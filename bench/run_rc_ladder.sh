#!/usr/bin/env bash
# RC ladder benchmark (bench/README.md): causeway against a hand-written
# IDA+KLU program and ngspice on the same circuit, N = 1e3, 1e4, 1e5.
#
# Usage: bash bench/run_rc_ladder.sh [--runs K] [--sizes "N1 N2 ..."]
#                                    [--ngspice-max N]
#   --runs K         best of K runs per tool and size (default 3)
#   --sizes LIST     ladder sizes (default "1000 10000 100000")
#   --ngspice-max N  skip ngspice above N cells (ngspice needs ~11 s at 1e5)
# Environment: CAUSEWAY=path of the CLI (default build/causeway).
#
# Prints a markdown report and writes it to bench/results/rc_ladder-DATE-HHMM.md.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build-bench
causeway=${CAUSEWAY:-$root/build/causeway}
netlist=$root/bench/rc_ladder/ladder.yaml
runs=3
sizes="1000 10000 100000"
ngspice_max=0  # 0: no limit
# v_1(10 ms) from bench/rc_ladder/reference_v1.py (RK4, independent of IDA).
reference_v1=0.822713465932

while [[ $# -gt 0 ]]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --ngspice-max) ngspice_max=$2; shift 2 ;;
    *) echo "usage: run_rc_ladder.sh [--runs K] [--sizes LIST] [--ngspice-max N]" >&2
       exit 2 ;;
  esac
done

scratch=$(mktemp -d /tmp/causeway-bench.XXXXXX)
trap 'rm -rf "$scratch"' EXIT

# --- build the baseline ------------------------------------------------------
# The top-level project is preferred; while other folders are mid-edit it may
# not configure, and bench/ then builds on its own (it needs only SUNDIALS).
build_log=$scratch/build.log
if cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCAUSEWAY_BENCH=ON -DCAUSEWAY_TESTS=OFF >"$build_log" 2>&1 &&
   cmake --build "$build" --target handwritten_ida >>"$build_log" 2>&1; then
  handwritten=$build/bench/handwritten_ida
else
  echo "note: top-level configure failed; building bench/ standalone" >&2
  cmake -S "$root/bench" -B "$build/standalone" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release >>"$build_log" 2>&1 &&
  cmake --build "$build/standalone" --target handwritten_ida >>"$build_log" 2>&1 ||
    { cat "$build_log" >&2; exit 1; }
  handwritten=$build/standalone/handwritten_ida
fi

# --- helpers -----------------------------------------------------------------
now() { date +%s.%N; }

# value FILE KEY: the number after "KEY =" (the format of all three tools).
value() {
  awk -F' *= *' -v key="$2" '{ sub(/^ +/, "", $1) } $1 == key { printf "%.12g", $2; exit }' "$1"
}

declare -A best  # "tool,N,metric" -> best value over the runs

keep_min() {  # keep_min KEY VALUE
  local key=$1 val=$2
  [[ -z $val ]] && return
  if [[ -z ${best[$key]:-} ]] ||
     awk -v a="$val" -v b="${best[$key]}" 'BEGIN { exit !(a < b) }'; then
    best[$key]=$val
  fi
}

keep() { [[ -n $2 ]] && best[$1]=$2; return 0; }  # deterministic values

get() { echo "${best[$1]:-}"; }

# timed LOG CMD...: runs CMD with output to LOG, prints its wall seconds.
timed() {
  local log=$1; shift
  local start end
  start=$(now)
  "$@" >"$log" 2>&1 || return $?
  end=$(now)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.6f", b - a }'
}

ratio() {  # ratio A B -> "A/B×", or "–" if either is missing
  if [[ -z $1 || -z $2 ]]; then echo "–"; return; fi
  awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f×", a / b }'
}

seconds() { if [[ -z $1 ]]; then echo "${2:-–}"; else printf "%.4f" "$1"; fi; }

# --- runs ----------------------------------------------------------------------
causeway_status=ok
if [[ ! -x $causeway ]]; then
  echo "causeway: not built ($causeway)" >&2
  causeway_status=pending
fi

for n in $sizes; do
  echo "N = $n: hand-written IDA" >&2
  for ((run = 1; run <= runs; ++run)); do
    log=$scratch/ida-$n.log
    wall=$(timed "$log" "$handwritten" "$n" "$scratch/ida-$n.csv")
    keep_min "ida,$n,wall" "$wall"
    keep_min "ida,$n,integrate" "$(value "$log" integrate_seconds)"
    keep "ida,$n,steps" "$(value "$log" steps)"
    keep "ida,$n,v1" "$(value "$log" v_first_10ms)"
  done

  if [[ $ngspice_max -eq 0 || $n -le $ngspice_max ]]; then
    echo "N = $n: ngspice" >&2
    bash "$root/bench/rc_ladder/make_spice.sh" "$n" >"$scratch/ladder-$n.cir"
    for ((run = 1; run <= runs; ++run)); do
      log=$scratch/ngspice-$n.log
      wall=$(timed "$log" ngspice -b "$scratch/ladder-$n.cir")
      keep_min "spice,$n,wall" "$wall"
      keep_min "spice,$n,analysis" "$(value "$log" 'Total analysis time (seconds)')"
      keep "spice,$n,steps" "$(value "$log" 'Accepted timepoints')"
      keep "spice,$n,v1" "$(value "$log" v_first_10ms)"
    done
  else
    echo "N = $n: ngspice skipped (--ngspice-max $ngspice_max)" >&2
  fi

  if [[ $causeway_status == ok ]]; then
    echo "N = $n: causeway" >&2
    for ((run = 1; run <= runs; ++run)); do
      log=$scratch/causeway-$n.log
      csv=$scratch/causeway-$n.csv
      if ! wall=$(timed "$log" "$causeway" simulate "$netlist" --set "N=$n" \
                    --outputs "cell[1].C1.v,cell[$n].C1.v" -o "$csv" --stats); then
        echo "causeway: failed at N = $n; its output:" >&2
        tail -20 "$log" >&2
        best["cw,$n,failed"]=1
        break
      fi
      keep_min "cw,$n,wall" "$wall"
      for metric in build init integrate total; do
        keep_min "cw,$n,$metric" "$(value "$log" "${metric}_seconds")"
      done
      keep "cw,$n,steps" "$(value "$log" steps)"
      keep "cw,$n,v1" "$(tail -1 "$csv" | cut -d, -f2)"
      rows=$(($(wc -l <"$csv") - 1))
      [[ $rows -eq 101 ]] || echo "causeway: $rows result rows, expected 101" >&2
    done
  fi
done

# --- report --------------------------------------------------------------------
cw_missing() {  # why causeway has no figure at size $1
  if [[ $causeway_status == pending ]]; then echo pending
  elif [[ -n $(get "cw,$1,failed") ]]; then echo failed
  else echo "–"; fi
}

cw_cell() {  # a causeway time in seconds, or why there is none
  local v; v=$(get "cw,$1,$2")
  if [[ -n $v ]]; then seconds "$v"; else cw_missing "$1"; fi
}

report() {
  local cpu
  cpu=$(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo)
  echo "# RC ladder benchmark, $(date '+%F %H:%M')"
  echo
  echo "Machine: $cpu, $(nproc) cores (shared). Commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)."
  echo "$(ngspice -v 2>/dev/null | grep -o 'ngspice-[0-9]*' | head -1), SUNDIALS 6.4.1 (Debian). Best of $runs runs; all figures from this one run."
  echo
  echo "## Seconds"
  echo
  echo "| N | IDA integrate | IDA wall | causeway integrate | causeway total | causeway wall | ngspice analysis | ngspice wall |"
  echo "|---|---|---|---|---|---|---|---|"
  for n in $sizes; do
    echo "| $n | $(seconds "$(get "ida,$n,integrate")") | $(seconds "$(get "ida,$n,wall")") | $(cw_cell "$n" integrate) | $(cw_cell "$n" total) | $(cw_cell "$n" wall) | $(seconds "$(get "spice,$n,analysis")" skipped) | $(seconds "$(get "spice,$n,wall")" skipped) |"
  done
  echo
  echo "## Ratios against the hand-written IDA run (target: causeway integrate ≤ 1.5×)"
  echo
  echo "| N | causeway integrate / IDA integrate | causeway wall / IDA wall | ngspice analysis / IDA integrate | ngspice wall / IDA wall |"
  echo "|---|---|---|---|---|"
  for n in $sizes; do
    echo "| $n | $(ratio "$(get "cw,$n,integrate")" "$(get "ida,$n,integrate")") | $(ratio "$(get "cw,$n,wall")" "$(get "ida,$n,wall")") | $(ratio "$(get "spice,$n,analysis")" "$(get "ida,$n,integrate")") | $(ratio "$(get "spice,$n,wall")" "$(get "ida,$n,wall")") |"
  done
  echo
  echo "## causeway model build, parse to compiled residual (target: < 1 s at 1e5, about linear)"
  echo
  echo "| N | build s | init s | build µs per cell | build growth vs previous N |"
  echo "|---|---|---|---|---|"
  local previous=""
  for n in $sizes; do
    local build_s; build_s=$(get "cw,$n,build")
    local per_cell="–"
    [[ -n $build_s ]] && per_cell=$(awk -v b="$build_s" -v n="$n" 'BEGIN { printf "%.2f", 1e6 * b / n }')
    echo "| $n | $(cw_cell "$n" build) | $(cw_cell "$n" init) | $per_cell | $(ratio "$build_s" "$previous") |"
    previous=$build_s
  done
  echo
  echo "## Work and agreement: v_1 at 10 ms (reference $reference_v1; tools must agree to 1e-4)"
  echo
  echo "| N | IDA steps | causeway steps | ngspice time points | v_1 IDA | v_1 causeway | v_1 ngspice | largest difference |"
  echo "|---|---|---|---|---|---|---|---|"
  for n in $sizes; do
    local v_ida v_cw v_spice spread
    v_ida=$(get "ida,$n,v1"); v_cw=$(get "cw,$n,v1"); v_spice=$(get "spice,$n,v1")
    spread=$(echo "$reference_v1 $v_ida $v_cw $v_spice" | awk '{
      lo = hi = $1; for (i = 2; i <= NF; ++i) { if ($i < lo) lo = $i; if ($i > hi) hi = $i }
      printf "%.1e%s", hi - lo, (hi - lo <= 1e-4) ? " ok" : " MISMATCH" }')
    echo "| $n | $(get "ida,$n,steps") | $(get "cw,$n,steps" | sed "s/^$/$(cw_missing "$n")/") | $(get "spice,$n,steps" | sed "s/^$/–/") | ${v_ida:-–} | ${v_cw:-$(cw_missing "$n")} | ${v_spice:-skipped} | $spread |"
  done
}

mkdir -p "$root/bench/results"
# Date and time: a second run of the day must not overwrite the first.
out=$root/bench/results/rc_ladder-$(date +%F-%H%M).md
report | tee "$out"
echo >&2
echo "written to $out" >&2
