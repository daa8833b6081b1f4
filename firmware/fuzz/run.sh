#!/usr/bin/env bash
# ./dev fuzz [seconds] [libFuzzer options...]: a longer fuzz of the firmware's input path
# (default 600 s), from the committed seeds (firmware/fuzz/corpus) and what earlier runs
# found (firmware/build/fuzz/corpus, kept between runs; the seeds are never written to).
# Prints the executions, the coverage and the findings; exits non-zero on a finding.
# A finding is written to firmware/build/fuzz/findings/; replay it with
#   HEXSIL_FUZZ_TRACE=1 firmware/build/fuzz/fuzz_input firmware/build/fuzz/findings/crash-...
# libFuzzer stops at the first finding; to go on past them: ./dev fuzz 600 -fork=2 -ignore_crashes=1
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "$here/.." && pwd)/build/fuzz"
secs="${1:-600}"
shift || true
[[ "$secs" =~ ^[0-9]+$ && "$secs" -gt 0 ]] || { echo "usage: ./dev fuzz [seconds] [libFuzzer options]" >&2; exit 2; }
command -v clang >/dev/null || { echo "fuzz: clang is missing (tools/bootstrap installs it)" >&2; exit 1; }

make -s -C "$here" all >&2
work="$build/corpus"
findings="$build/findings"
log="$build/fuzz-last.log"
mkdir -p "$work" "$findings"
before=$(find "$findings" -type f | wc -l)

echo "fuzz: ${secs} s, seeds $(ls "$here/corpus" | wc -l), kept corpus $(ls "$work" | wc -l) (log: $log)" >&2
set +e
"$build/fuzz_input" -max_total_time="$secs" -print_final_stats=1 -timeout=10 \
  -artifact_prefix="$findings/" "$@" "$work" "$here/corpus" 2>&1 \
  | tee "$log" | grep --line-buffered -E 'INITED|pulse|DONE|hexsil fuzz|ERROR|SUMMARY|Test unit written'
rc=${PIPESTATUS[0]}
set -e

stat() { { grep -oE "$1" "$log" || true; } | tail -1 | grep -oE '[0-9]+$' || true; }
execs=$(stat 'stat::number_of_executed_units: *[0-9]+')
rate=$(stat 'stat::average_exec_per_sec: *[0-9]+')
cov=$(stat 'cov: [0-9]+')
ft=$(stat 'ft: [0-9]+')
after=$(find "$findings" -type f | wc -l)
echo "fuzz: executions ${execs:-?} (${rate:-?}/s), coverage cov ${cov:-?} (features ${ft:-?}), corpus $(ls "$work" | wc -l) files"
if ((after > before)); then
  echo "fuzz: $((after - before)) new finding(s) in $findings:"
  ls -t "$findings" | head -n $((after - before)) | sed "s|^|  $findings/|"
  grep -h 'hexsil fuzz: invariant broken' "$log" | sed 's/^/  /' | head -5
elif ((rc != 0)); then
  echo "fuzz: libFuzzer exited with $rc (see $log)"
else
  echo "fuzz: no findings"
fi
exit "$rc"
