#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, ASan + UBSan, UB fatal) in build-fuzz/ and runs each
# for SECONDS (default 60), one after the other, at nice 10. Each target starts from the inputs it
# found before (build-fuzz/corpus/TARGET/, written by libFuzzer) plus the committed seeds of
# fuzz/corpus/TARGET/, which it only reads. Crash, leak, timeout and out-of-memory inputs go to
# build-fuzz/crashes/TARGET/; the run's output to build-fuzz/logs/TARGET.log.
# Prints a line a target (CPU seconds, executions, coverage, crash files); exits 1 on any finding,
# 2 if the build or the scratch folder fails, 3 if a fuzzer was interrupted (SIGINT or SIGTERM:
# libFuzzer's exit 72) before its time without a finding; an interrupt (Ctrl-C reaches the fuzzer
# first) stops the list.
# usage: scripts/fuzz.sh [SECONDS] [TARGET ...]   (targets: config grain_csv mesh_obj mesh_stl
#        sweep_plan run_file run_contents; default all).  HOPPERFLOW_FUZZ_BUILD: the build folder.
#        HOPPERFLOW_FUZZ_KEEP_GOING=1: go on after a finding (libFuzzer's -fork=1 -ignore_crashes=1),
#        for run_file, where Debian's HDF5 crashes on corrupt files within seconds (docs/RELIABILITY.md).
#        HOPPERFLOW_FUZZ_TIMEOUT: seconds of wall time an input may take (default 10). libFuzzer's
#        timeout is an alarm, not CPU time: beside other work at a lower nice a fuzzer can wait
#        that long for the CPU, so a timeout found on a busy machine must be re-run alone.
#        HOPPERFLOW_FUZZ_SCRATCH: the folder in which a fresh folder for the targets' input files is
#        made; that fresh folder is removed when the script ends, or by a later run once the script
#        that made it is gone (killed) (default /dev/shm when writable, else BUILD/tmp).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
(($#)) && shift
targets=("$@")
((${#targets[@]})) || targets=(config grain_csv mesh_obj mesh_stl sweep_plan run_file run_contents)
build=${HOPPERFLOW_FUZZ_BUILD:-build-fuzz}
keep_going=()
[ "${HOPPERFLOW_FUZZ_KEEP_GOING:-0}" = 1 ] && keep_going=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)

build_failed() { echo "fuzz.sh: building the fuzz targets in $build failed (see the output above)" >&2; exit 2; }
CC=clang CXX=clang++ nice -n 10 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHOPPERFLOW_FUZZ=ON -DHOPPERFLOW_TESTS=OFF >/dev/null || build_failed
nice -n 10 cmake --build "$build" -j2 --target "${targets[@]/%/_fuzz}" >/dev/null || build_failed

# Every text and mesh input is written to a file before it is parsed: on a disk that is the
# fuzzer's bound (grain_csv ran 780 inputs a second on this machine's disk, 14,200 on tmpfs).
scratch_base=${HOPPERFLOW_FUZZ_SCRATCH:-}
if [ -z "$scratch_base" ]; then
  scratch_base=$build/tmp
  [ -d /dev/shm ] && [ -w /dev/shm ] && scratch_base=/dev/shm
fi
# The folder is named after this script's PID: a kill (ctest's timeout, SIGKILL) skips the trap,
# and a later run removes what such a run left in memory.
scratch_root=$(mkdir -p "$scratch_base" && mktemp -d "$scratch_base/hopperflow-fuzz.$$.XXXXXX") ||
  { echo "fuzz.sh: cannot make a scratch folder in $scratch_base (HOPPERFLOW_FUZZ_SCRATCH)" >&2; exit 2; }
scratch_root=$(realpath "$scratch_root")
trap 'rm -rf "$scratch_root" || true' EXIT
for stale in "$scratch_base"/hopperflow-fuzz.*.*; do
  owner=${stale##*/hopperflow-fuzz.}
  owner=${owner%%.*}
  [[ $owner =~ ^[0-9]+$ ]] && ! kill -0 "$owner" 2>/dev/null && rm -rf "$stale"
done

status=0
printf '%-11s %8s %12s %6s %6s %7s  %s\n' target cpu_s executions cov ft corpus findings
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t crashes=$build/crashes/$t log=$build/logs/$t.log
  mkdir -p "$corpus" "$crashes" "$(dirname "$log")"
  cpu=$build/logs/$t.cpu stamp=$build/logs/$t.start
  touch "$stamp"  # findings of earlier runs stay in $crashes but count only there
  # -timeout 10 by default: one input of a few KB taking seconds is a hang worth keeping.
  # The targets' scratch folders (fuzz/fuzz_input.cpp) go here: a sanitizer's report ends a
  # fuzzer without its cleanup, and -fork ends many.
  scratch=$scratch_root/$t
  mkdir -p "$scratch"
  rc=0
  TIMEFORMAT='%U %S'  # bash's own time: user and system CPU seconds of the fuzzer
  # The suppressions (fuzz/lsan.supp) name a function inside libhdf5, which has no frame
  # pointers: only the slow unwinder sees it.
  asan=""
  [[ $t = run_* ]] && asan=fast_unwind_on_malloc=0
  { time TMPDIR=$scratch ASAN_OPTIONS=$asan LSAN_OPTIONS=suppressions=$(realpath fuzz/lsan.supp) nice -n 10 "$build/fuzz/${t}_fuzz" -max_total_time="$seconds" -timeout="${HOPPERFLOW_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$crashes/" "${keep_going[@]}" "$corpus" "fuzz/corpus/$t" >"$log" 2>&1; } 2>"$cpu" || rc=$?
  rm -rf "$scratch"
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$last")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$last")
  execs=$(sed -nE 's/^stat::number_of_executed_units: ([0-9]+)/\1/p' "$log")
  [ -n "$execs" ] || execs=$(sed -nE 's/^#([0-9]+).*/\1/p' <<<"$last")  # -fork prints no final stats
  found=$(find "$crashes" -type f -newer "$stamp" | wc -l)
  printf '%-11s %8.1f %12s %6s %6s %7s  %s\n' "$t" "$(tail -1 "$cpu" | awk '{print $1 + $2}')" \
    "${execs:-?}" "${cov:-?}" "${ft:-?}" "$(find "$corpus" -type f | wc -l)" "$found"
  if ((found > 0 || (rc != 0 && rc != 72))); then
    status=1
    echo "  $t: exit $rc, findings in $crashes/ (log: $log)" >&2
  elif ((rc == 72)); then
    ((status == 1)) || status=3
    echo "  $t: interrupted before its $seconds s, no findings (log: $log); any targets after it are not run" >&2
  fi
  ((rc != 72)) || break
done
exit "$status"
