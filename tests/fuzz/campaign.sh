#!/usr/bin/env bash
# A long fuzz campaign of one target that may span several sittings (docs/testing.md, "Long runs"):
# libFuzzer's fork mode with JOBS workers on DIR/corpus, its seeds and committed corpus, for at most
# SECONDS, or until the campaign's executions reach GOAL. Every run appends one row to DIR/campaign.tsv
# (start, end, commit, binary's sha256, executions, seconds, corpus files, result) and the next run
# resumes from the corpus the last one left. In fork mode libFuzzer itself restarts its workers from
# the corpus every job (10-60 s each), so a resumed run continues where the last one stopped.
# Findings go to DIR/findings/; the run stops at the first one and the script exits non-zero.
# Usage: tests/fuzz/campaign.sh BUILD_DIR TARGET DIR SECONDS [JOBS] [GOAL]
set -euo pipefail
build=$1 t=$2 dir=$3 seconds=$4 jobs=${5:-$(nproc)} goal=${6:-10000000}
root=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=tests/fuzz/targets.sh
source "$root/tests/fuzz/targets.sh"
if [ -z "${seeds[$t]:-}" ] || [ ! -x "$build/fuzz/$t" ]; then
  echo "campaign.sh: no fuzz target '$t' in $build/fuzz (targets: ${!seeds[*]}; build them with make sanitize-build)" >&2
  exit 2
fi
mkdir -p "$dir/corpus" "$dir/findings"
table="$dir/campaign.tsv"
[ -f "$table" ] || printf 'start\tend\tcommit\tbinary_sha256\texecutions\tseconds\tcorpus\tresult\n' >"$table"
total() { awk -F'\t' 'NR > 1 { s += $5 } END { print s + 0 }' "$table"; }
# One row for the run whose log is $1: its executions and seconds from the fork-mode parent's status
# lines ("#EXECUTIONS: cov: … time: SECONDSs job: …"), and its result ($2).
record() {
  local log=$1 result=$2 base=${1%.log} execs secs
  [ -f "$log" ] || : >"$log" # killed before the run started: a row of 0
  execs=$(sed -n 's/^#\([0-9]*\): cov:.*/\1/p' "$log" | tail -1)
  secs=$(sed -n 's/^#[0-9]*: cov:.* time: \([0-9]*\)s.*/\1/p' "$log" | tail -1)
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$(cat "$base.meta")" "$(date -u -r "$log" +%Y-%m-%dT%H:%M:%SZ)" \
    "${execs:-0}" "${secs:-0}" "$(ls "$dir/corpus" | wc -l)" "$result" |
    awk -F'\t' -v OFS='\t' '{ print $1, $4, $2, $3, $5, $6, $7, $8 }' >>"$table"
  rm "$base.meta"
}
# a sitting that was killed (no row written): its row from its log
for meta in "$dir"/run-*.meta; do
  [ -e "$meta" ] && record "${meta%.meta}.log" "killed; counted from its log"
done
before=$(total)
if [ "$before" -ge "$goal" ]; then
  echo "$t: the campaign has $before executions, the goal of $goal is reached"
  exit 0
fi
start=$(date -u +%Y-%m-%dT%H:%M:%SZ)
log="$dir/run-$start.log"
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$root" diff --quiet HEAD -- lang runtime tests/fuzz || echo -dirty)
printf '%s\t%s\t%s\n' "$start" "$commit" "$(sha256sum "$build/fuzz/$t" | cut -c1-16)" >"$dir/run-$start.meta"
read -ra dict <<<"$(fuzz_dict_option "$t" "$build")"
echo "$t: run $(wc -l <"$table") of the campaign, from $before executions, $jobs jobs, at most $seconds s; log $log"
pid=
trap '[ -n "$pid" ] && kill -INT -- -"$pid" 2>/dev/null' INT TERM
set +e
# its own process group, so that an interruption stops the workers with it
setsid "$build/fuzz/$t" -fork="$jobs" "${dict[@]}" "${fuzz_options[@]}" -runs=$((goal - before)) \
  -max_total_time="$seconds" -timeout=600 -artifact_prefix="$dir/findings/$t-" \
  "$dir/corpus" "$root/tests/fuzz/corpus/$t" "$build/tests/fuzz/seeds/${seeds[$t]}" >"$log" 2>&1 &
pid=$!
wait $pid
rc=$?
while kill -0 $pid 2>/dev/null; do wait $pid; rc=$?; done
set -e
found=$(find "$dir/findings" -newer "$dir/run-$start.meta" -name "$t-*" ! -name "$t-slow-unit-*" | head -1)
if [ -n "$found" ] || grep -q "ERROR: libFuzzer\|==ERROR\|lobe fuzz finding" "$log"; then
  result="FINDING ${found:-see $log}"
elif [ "$rc" = 0 ]; then result=ok; else result="stopped (rc $rc)"; fi
record "$log" "$result"
echo "$t: $(tail -1 "$table" | cut -f5) executions in this run, $(total) of $goal in the campaign; $result"
case $result in FINDING*) exit 1 ;; esac
