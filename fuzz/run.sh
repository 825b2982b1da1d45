#!/usr/bin/env bash
# Runs every libFuzzer harness for SECONDS each (default 60) on a copy of fuzz/corpus in a temporary
# folder: the checkout is never written. A crash exits non-zero; its input is kept in build/fuzz/findings/.
set -euo pipefail
seconds=${1:-60}
here=$(cd "$(dirname "$0")" && pwd)
bin=$here/../build/fuzz/fuzz
work=$(mktemp -d "${TMPDIR:-/tmp}/armtraj-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for h in task_file robot_file urdf_file cli_flags cell_file viewer_scene online; do
  mkdir -p "$work/$h" "$work/artifacts-$h"
  cp -r "$here/corpus/$h/." "$work/$h/"
  if (cd "$work" && "$bin/fuzz_$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
        -artifact_prefix="$work/artifacts-$h/" -print_final_stats=1 "$work/$h" >"$work/$h.log" 2>&1); then
    execs=$(grep -m1 'stat::number_of_executed_units' "$work/$h.log" | awk '{print $2}' || true)
    echo "fuzz_$h: ${execs:-?} executions in ${seconds} s, no finding"
  else
    status=1
    mkdir -p "$here/../build/fuzz/findings"
    cp -r "$work/artifacts-$h/." "$here/../build/fuzz/findings/" 2>/dev/null || true
    echo "fuzz_$h: FINDING (input kept in build/fuzz/findings/)" >&2
    grep -E 'ERROR|SUMMARY|runtime error' "$work/$h.log" | head -5 >&2 || true
  fi
done
exit $status
