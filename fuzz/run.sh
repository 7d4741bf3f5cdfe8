#!/usr/bin/env bash
# Builds every fuzz target (cargo-fuzz, libFuzzer; stable Rust with -s none) and runs each for SECONDS
# (default 600), two at a time. Crashers are kept in fuzz/artifacts/TARGET/; turn each into a
# regression test under tests/. The last line of each log gives executions and coverage.
#   cargo install cargo-fuzz && fuzz/run.sh 600
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
targets=(values text csv json trajectory convert parallel)
cargo fuzz build -s none
mkdir -p fuzz/logs
run() {
  local t=$1
  mkdir -p "fuzz/corpus/$t" "fuzz/artifacts/$t"
  # -timeout: an input that takes over 10 s is a hang, kept like a crash.
  cargo fuzz run -s none "$t" "fuzz/corpus/$t" -- -max_total_time="$seconds" -close_fd_mask=3 -timeout=10 \
    -artifact_prefix="fuzz/artifacts/$t/" -print_final_stats=1 > "fuzz/logs/$t.log" 2>&1 \
    && echo "$t: ok" || echo "$t: FAILED (see fuzz/logs/$t.log and fuzz/artifacts/$t/)"
  grep -E "^#[0-9]+ +DONE|stat::number_of_executed_units|cov:" "fuzz/logs/$t.log" | tail -1
}
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  run "${targets[i]}" &
  if ((i + 1 < ${#targets[@]})); then run "${targets[i + 1]}" & fi
  wait
done
