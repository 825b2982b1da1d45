#!/usr/bin/env bash
# Kill and concurrency loops on one results folder (docs/reliability.md). In a temporary folder only:
#  - KILLS times: start `armtraj plan` (with plots), stop it after a random delay with SIGTERM, SIGINT or
#    SIGKILL; then the folder must hold the user's file, a marker whose every file exists, no file outside the
#    marker, no staging folder of the stopped run (after SIGTERM/SIGINT), and only tagged staging folders of
#    SIGKILLed runs, which the final complete run must remove.
#  - RACES times: three runs into the same folder at once; all must exit 0 and leave a consistent folder.
# Usage: tests/soak/output_folders.sh [KILLS] [RACES]   (armtraj from build/release)
set -euo pipefail
kills=${1:-100}
races=${2:-20}
cli=$(cd "$(dirname "$0")/../.." && pwd)/build/release/apps/armtraj
work=$(mktemp -d "${TMPDIR:-/tmp}/armtraj-soak.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() {  # $1: the pid whose staging folder must be gone ("" when none), e.g. the run stopped by SIGTERM
  [ "$(cat res/mine.txt)" = "the user's own file" ] || { echo "user file lost"; return 1; }
  python3 - "$1" <<'PY' || return 1
import json, os, sys
files = json.load(open("res/.armtraj-results"))["files"]
for f in files:
    assert os.path.isfile(os.path.join("res", f)), f"listed but missing: {f}"
for f in os.listdir("res"):
    if f in ("mine.txt", ".armtraj-results") or f in files: continue
    if f.startswith(".armtraj-staging-"):
        pid = f.split("-")[2]
        if pid == sys.argv[1]: raise SystemExit(f"the stopped run left its staging folder: {f}")
        if not os.path.isfile(os.path.join("res", f, ".armtraj-staging")): raise SystemExit(f"untagged staging: {f}")
        continue  # a SIGKILLed run's, tagged: the next run that writes removes it
    raise SystemExit(f"unexpected entry: {f}")
PY
}
"$cli" plan --quiet --optimizer gkso --out res
echo "the user's own file" > res/mine.txt
declare -A by_signal=([TERM]=0 [INT]=0 [KILL]=0)
for ((i = 0; i < kills; i++)); do
  sig=$(shuf -n1 -e TERM INT KILL)
  "$cli" plan --quiet --optimizer gkso --out res & pid=$!
  sleep "$(awk -v r="$RANDOM" 'BEGIN { printf "%.3f", r / 32767 * 1.5 }')"
  kill -s "$sig" "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  by_signal[$sig]=$((by_signal[$sig] + 1))
  if [ "$sig" = KILL ]; then check "" || fail=$((fail + 1)); else check "$pid" || fail=$((fail + 1)); fi
done
"$cli" plan --quiet --no-plots --optimizer gkso --out res
check "" || fail=$((fail + 1))
if ls -d res/.armtraj-staging-* >/dev/null 2>&1; then echo "a completed run left stale staging folders"; fail=$((fail + 1)); fi
race_fail=0
for ((i = 0; i < races; i++)); do
  pids=()
  for _ in 1 2 3; do "$cli" plan --quiet --no-plots --optimizer gkso --out res & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p" || race_fail=$((race_fail + 1)); done
  check "" || race_fail=$((race_fail + 1))
done
echo "kill loop: $kills runs (SIGTERM ${by_signal[TERM]}, SIGINT ${by_signal[INT]}, SIGKILL ${by_signal[KILL]}), $fail inconsistent folders"
echo "race loop: $races × 3 concurrent runs, $race_fail failures"
[ "$fail" -eq 0 ] && [ "$race_fail" -eq 0 ]
