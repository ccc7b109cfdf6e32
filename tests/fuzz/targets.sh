# Sourced by run_fuzzers.sh and campaign.sh: each fuzz target's seed folder (under BUILD/tests/fuzz/seeds)
# and dictionary (under BUILD/fuzz; tests/fuzz/make_dict.cpp), and the libFuzzer options every run shares.
# shellcheck shell=bash
# shellcheck disable=SC2034 # used by the scripts that source this file
declare -A seeds=([fuzz_source]=lobe [fuzz_glsl]=lobe [fuzz_scene]=scene [fuzz_obj]=obj [fuzz_brdf]=brdf)
declare -A dicts=([fuzz_source]=lobe.dict [fuzz_glsl]=lobe.dict [fuzz_brdf]=brdf.dict)
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:quarantine_size_mb=16:max_malloc_fill_size=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
# -entropic_scale_per_exec_time: a corpus input's share of the mutations falls with its execution time.
# Without it fuzz_source spends most of its time mutating the few inputs that expand a macro chain to
# the 2^20-token limit (1-1.5 s each under ASan, against ~2 ms for most): 175 against 500 execs/s on one
# core, side by side from the same corpus (docs/testing.md, "Long runs").
# shellcheck disable=SC2034
fuzz_options=(-entropic_scale_per_exec_time=1 -rss_limit_mb=4096 -max_len=8192 -print_final_stats=1)

# The dictionary option for target $1 of build $2 (none for the targets without one).
fuzz_dict_option() {
  if [ -n "${dicts[$1]:-}" ]; then echo "-dict=$2/fuzz/${dicts[$1]}"; fi
}
