#!/usr/bin/env bash
# A fuzz campaign by hand: each target run through run_fuzzer.sh (the CI flags, a fresh work
# corpus beside the seeds) with the sanitizer options of the `fuzz` test preset, two at a time
# (the machine is shared). Seed 1 repeats, longer, what CI's short run mutates; other seeds
# explore. One line per target in <out>/<seed>/summary.txt: exit status, executions, artifacts
# (a crash-/leak-/timeout- file is a finding to replay; oom- files from the readers' child
# processes are expected, see run_fuzzer.sh).
#   fuzz/run_campaign.sh build/sanitize /tmp/campaign 1 200 fuzz_project fuzz_obj ...
set -u
build=$1 out=$2 seed=$3 seconds=$4
shift 4
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$source_dir/fuzz/lsan.supp:print_suppressions=0
mkdir -p "$out/$seed"
run_one() {
  local target=$1 work=$out/$seed/$1
  rm -rf "$work" && mkdir -p "$work"
  PLASTICFIT_FUZZ_SEED=$seed nice -n 5 bash "$source_dir/fuzz/run_fuzzer.sh" \
    "$build/fuzz/$target" "$source_dir/fuzz/corpus/$target" "$work" "$seconds" \
    > "$work.log" 2>&1
  local status=$?
  local executions
  executions=$(grep -o 'number_of_executed_units: [0-9]*' "$work.log" | tail -1 | cut -d' ' -f2)
  echo "$target status=$status executions=$executions artifacts=$(ls "$work" | grep -v '^corpus$' | tr '\n' ' ')" \
    >> "$out/$seed/summary.txt"
}
for target in "$@"; do
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do sleep 1; done
  run_one "$target" &
done
wait
cat "$out/$seed/summary.txt"
