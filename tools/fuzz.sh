#!/usr/bin/env bash
# Build the libFuzzer targets (fuzz/, clang, ASan+UBSan) in build-fuzz/ and run each for a
# given time on a copy of its committed seed corpus; report executions, coverage (cov = edges,
# ft = features) and crashes. Crash/hang/OOM inputs are kept in build-fuzz/artifacts/<target>/.
# Usage: tools/fuzz.sh [seconds per target, default 60] [target ...]
# Environment: GF_FUZZ_JOBS (build parallelism, default 2), GF_FUZZ_NICE (default 10).
# Exit code: 0 when no target found a failure, 1 otherwise.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
secs="${1:-60}"
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scenario_yaml estimator_yaml calibration_yaml tum dataset rinex_obs rinex_nav rosbag)
bdir="$here/build-fuzz"
nice_n="${GF_FUZZ_NICE:-10}"
unset DISPLAY

# Configure once (clang, only the fuzz targets are built; the shared build/ is never touched).
if [ ! -f "$bdir/build.ninja" ]; then
  cmake -S "$here" -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_COMPILER=clang++ -DGF_BUILD_FUZZ=ON -DGF_BUILD_TESTS=OFF -DGF_BUILD_BENCH=OFF >/dev/null
fi
exes=()
for t in "${targets[@]}"; do exes+=("${t}_fuzz"); done
flock /tmp/gf-build.lock nice -n "$nice_n" cmake --build "$bdir" --target "${exes[@]}" -j "${GF_FUZZ_JOBS:-2}"

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
printf '%-17s %10s %7s %7s %7s  %s\n' target execs exec/s cov ft result
for t in "${targets[@]}"; do
  work="$bdir/corpus/$t"; art="$bdir/artifacts/$t"; log="$bdir/logs/$t.log"
  mkdir -p "$work" "$art" "$(dirname "$log")"
  cp -n "$here/fuzz/corpus/$t/"* "$work/" 2>/dev/null || true
  maxlen=16384
  [ "$t" = rosbag ] && maxlen=65536  # a bag's records and index: the seed bags are ~10-40 KB
  set +e
  # -timeout: a single input taking > 10 s is a hang; -rss_limit_mb/-malloc_limit_mb: unbounded
  # allocation. New interesting inputs go to build-fuzz/corpus (not the committed seeds).
  nice -n "$nice_n" "$bdir/bin/${t}_fuzz" "$work" -max_total_time="$secs" -timeout=10 \
       -rss_limit_mb=2048 -malloc_limit_mb=512 -max_len="$maxlen" -print_final_stats=1 \
       -artifact_prefix="$art/" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '#[0-9]+.*cov: [0-9]+' "$log" | tail -1)
  cov=$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<<"$last"); ft=$(sed -nE 's/.*ft: ([0-9]+).*/\1/p' <<<"$last")
  result=ok
  if [ $rc -ne 0 ]; then
    result="FAILED (see $log; inputs in $art)"
    status=1
  fi
  printf '%-17s %10s %7s %7s %7s  %s\n' "$t" "${execs:-0}" "${rate:-0}" "${cov:-?}" "${ft:-?}" "$result"
done
rm -rf /dev/shm/gf_fuzz_* 2>/dev/null || true
exit $status
