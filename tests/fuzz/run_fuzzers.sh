#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS on its seeds (build/tests/fuzz/seeds) and committed corpus
# (tests/fuzz/corpus/TARGET); new coverage goes to out/fuzz/TARGET, findings to out/fuzz/findings/.
# Prints one line per target: executions, execs/s, corpus size. Exits non-zero on the first finding.
# Usage: tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS TARGET...
set -euo pipefail
build=$1 seconds=$2
shift 2
root=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=tests/fuzz/targets.sh
source "$root/tests/fuzz/targets.sh"
mkdir -p out/fuzz/findings
status=0
printf '%-12s %10s %9s %8s  %s\n' target execs execs/s corpus result
for t in "$@"; do
  mkdir -p "out/fuzz/$t"
  log="out/fuzz/$t.log"
  read -ra dict <<<"$(fuzz_dict_option "$t" "$build")"
  set +e
  "$build/fuzz/$t" "${dict[@]}" "${fuzz_options[@]}" -max_total_time="$seconds" -timeout=120 \
    -artifact_prefix="out/fuzz/findings/$t-" \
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
