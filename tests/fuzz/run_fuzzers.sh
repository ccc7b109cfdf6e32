#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS on its seeds (build/tests/fuzz/seeds) and committed corpus
# (tests/fuzz/corpus/TARGET); new coverage goes to out/fuzz/TARGET, findings to out/fuzz/findings/.
# Prints one line per target: executions, execs/s, corpus size. Exits non-zero on the first finding.
# Usage: tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS TARGET...
set -euo pipefail
build=$1 seconds=$2
shift 2
root=$(cd "$(dirname "$0")/../.." && pwd)
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:quarantine_size_mb=16:max_malloc_fill_size=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
mkdir -p out/fuzz/findings
declare -A seeds=([fuzz_source]=lobe [fuzz_glsl]=lobe [fuzz_scene]=scene [fuzz_obj]=obj [fuzz_brdf]=brdf)
# dictionaries made from lobe's tables (tests/fuzz/make_dict.cpp), for the targets over source text
declare -A dicts=([fuzz_source]=lobe.dict [fuzz_glsl]=lobe.dict [fuzz_brdf]=brdf.dict)
status=0
printf '%-12s %10s %9s %8s  %s\n' target execs execs/s corpus result
for t in "$@"; do
  mkdir -p "out/fuzz/$t"
  log="out/fuzz/$t.log"
  dict=()
  if [ -n "${dicts[$t]:-}" ]; then dict=(-dict="$build/fuzz/${dicts[$t]}"); fi
  set +e
  "$build/fuzz/$t" "${dict[@]}" -max_total_time="$seconds" -timeout=120 -rss_limit_mb=4096 -max_len=8192 \
    -print_final_stats=1 -artifact_prefix="out/fuzz/findings/$t-" \
    "out/fuzz/$t" "$root/tests/fuzz/corpus/$t" "$build/tests/fuzz/seeds/${seeds[$t]}" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  corpus=$(ls "out/fuzz/$t" | wc -l)
  if [ "$rc" = 0 ]; then result=ok; else result="FINDING (rc $rc; see $log)"; status=1; fi
  printf '%-12s %10s %9s %8s  %s\n' "$t" "${execs:-?}" "${rate:-?}" "$corpus" "$result"
  if [ "$rc" != 0 ]; then grep -m5 -E "ERROR|finding|runtime error|SUMMARY" "$log" || true; fi
done
exit $status
