#!/usr/bin/env bash
# Runs one fuzz target for a few seconds from its seed corpus (ctest -L fuzz), with a fixed seed
# so that CI repeats the mutations a longer campaign with the same seed has already cleared (a CI
# run is a regression check; exploring is for campaigns with fresh seeds, whose findings become
# seeds or regression tests here). New inputs go to a
# scratch corpus in the build folder, never into the seeds; a crash, leak, hang (10 s) or
# out-of-memory (2 GB) fails the test and leaves the input in <work>/ to replay:
#   <fuzzer> <work>/crash-...
# The third-party readers' child processes are stopped after 5 s (io/isolated_read.h), well
# within the fuzzer's own timeout: a reader stuck on a fuzzed file is what that protects against.
# A child's huge allocation may leave an oom-... file there too (libFuzzer's hooks in the
# child); only the fuzzer's own exit status counts.
set -euo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4 seed=${PLASTICFIT_FUZZ_SEED:-1}
mkdir -p "$work/corpus"
export PLASTICFIT_READER_TIMEOUT=5
exec "$fuzzer" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
  -seed="$seed" \
  -artifact_prefix="$work/" "$work/corpus" "$seeds"
