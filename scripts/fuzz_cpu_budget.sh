#!/usr/bin/env bash
# Runs fuzz harnesses one after another, each until it has used a budget of CPU seconds, however busy the
# machine is: scripts/fuzz_cpu_budget.sh read_vtk:3600 pickle:3600 ...  (names as in the Makefile's
# FUZZERS; build them first with `make fuzz FUZZ_SECONDS=1` or cmake on fuzz/). `make fuzz` counts wall
# seconds, which say little when the fuzzers share two cores with builds; this counts the fuzzer's own
# CPU time, its reaped children's (read_hdf5 and hdf5_outside run in fork mode) and its live children's, from /proc.
# A harness that stops early (a find: see build-fuzz/findings) is restarted on its grown corpus, at
# most 10 times. Runs at nice 10 so that builds and tests beside it keep their speed. Logs and one
# summary line per harness: build-fuzz/logs/.
set -u
cd "$(dirname "$0")/.." || exit 1
tick=$(getconf CLK_TCK)
logs=build-fuzz/logs
mkdir -p "$logs" build-fuzz/findings
dictionary() {
  case $1 in
    read_hdf5 | hdf5_outside | read_raw3f | roundtrip | detector) echo - ;;
    pickle) echo npz ;;
    vtkxml_range) echo vtkxml ;;
    *) echo "${1#read_}" ;;
  esac
}
own_ticks() { awk '{print $14 + $15 + $16 + $17}' "/proc/$1/stat" 2>/dev/null || echo 0; }
live_children_ticks() {
  local sum=0 child
  for child in $(pgrep -P "$1"); do
    sum=$((sum + $(awk '{print $14 + $15}' "/proc/$child/stat" 2>/dev/null || echo 0) + $(live_children_ticks "$child")))
  done
  echo $sum
}
for entry in "$@"; do
  name=${entry%%:*} budget=${entry##*:}
  binary=build-fuzz/bin/fuzz_$name
  [ -x "$binary" ] || { echo "fuzz_cpu_budget: $binary is not built" >&2; exit 1; }
  corpus=build-fuzz/corpus/$name
  mkdir -p "$corpus"
  flags=(-max_total_time=1000000 -timeout=60 -rss_limit_mb=2048 -print_final_stats=1
         "-artifact_prefix=build-fuzz/findings/$name-")
  case $name in read_hdf5 | hdf5_outside) flags+=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1) ;; esac
  dict=$(dictionary "$name")
  [ "$dict" = - ] || flags+=("-dict=fuzz/dict/$dict.dict")
  used=0 runs=0 early=0
  while [ "$used" -lt "$budget" ] && [ "$runs" -le 10 ]; do
    OMP_WAIT_POLICY=passive nice -n 10 "$binary" "${flags[@]}" "$corpus" "fuzz/corpus/${name#read_}" \
      >> "$logs/$name.log" 2>&1 &
    pid=$! this_run=0 runs=$((runs + 1))
    while kill -0 "$pid" 2> /dev/null; do
      sleep 10
      now=$((($(own_ticks "$pid") + $(live_children_ticks "$pid")) / tick))
      [ "$now" -gt "$this_run" ] && this_run=$now
      if [ $((used + this_run)) -ge "$budget" ]; then
        # fork mode's job outlives a killed parent: stop the children first
        kill -INT "$pid"; sleep 5; pkill -KILL -P "$pid"; kill -KILL "$pid" 2> /dev/null; break
      fi
    done
    wait "$pid"; status=$?
    used=$((used + this_run))
    [ "$status" -ne 0 ] && [ "$used" -lt "$budget" ] && early=$((early + 1))
    echo "$(date -u +%FT%H:%M) $name run $runs exit $status cpu_s $used" >> "$logs/$name.log"
  done
  echo "$(date -u +%FT%H:%M) $name cpu_s $used runs $runs early_stops $early" | tee -a "$logs/summary"
done
