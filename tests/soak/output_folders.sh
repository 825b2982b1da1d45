#!/usr/bin/env bash
# Signal and concurrency loops on results folders (docs/reliability.md). In a temporary folder only:
#  - SIGNALS times: start `armtraj plan` (random --outputs, into the existing folder res or the new folder
#    new/a/b), send SIGTERM, SIGINT, SIGHUP or (one in eight) SIGKILL after a random delay. Every run must exit
#    within 5 s of the signal (else: a hang). Then res must hold the user's file, a marker whose every file exists,
#    no file outside the marker (its files or, after a kill while files moved, its pending ones), no staging folder of the stopped run (after TERM/INT/HUP), and only tagged staging
#    folders of SIGKILLed runs, which the next complete run removes; new/ must not exist unless the run completed.
#  - RACES rounds: three runs with different --outputs (ros, csv, json) into res at once; each exits 0 or 2, the
#    folder stays consistent, and a run after the round succeeds.
# Usage: tests/soak/output_folders.sh [SIGNALS] [RACES] [CLI]   (default armtraj: build/release)
set -euo pipefail
signals=${1:-1000}
races=${2:-200}
cli=${3:-$(cd "$(dirname "$0")/../.." && pwd)/build/release/apps/armtraj}
work=$(mktemp -d "${TMPDIR:-/tmp}/armtraj-soak.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export HOME="$work"
fail=0 hangs=0 left_new=0
check() {  # $1: the pid whose staging folder must be gone ("" when none)
  [ "$(cat res/mine.txt)" = "the user's own file" ] || { echo "user file lost"; return 1; }
  /usr/bin/python3 - "$1" <<'PY' || return 1
import json, os, sys
marker = json.load(open("res/.armtraj-results"))
files, pending = marker["files"], marker.get("pending", [])
for f in files:
    assert os.path.isfile(os.path.join("res", f)), f"listed but missing: {f}"
for f in os.listdir("res"):
    if f in ("mine.txt", ".armtraj-results") or f in files or f in pending: continue
    if f.startswith(".armtraj-staging-"):
        pid = f.split("-")[2]
        if pid == sys.argv[1]: raise SystemExit(f"the stopped run left its staging folder: {f}")
        if not os.path.isfile(os.path.join("res", f, ".armtraj-staging")): raise SystemExit(f"untagged staging: {f}")
        continue  # a SIGKILLed run's, tagged: the next run that writes removes it
    raise SystemExit(f"unexpected entry: {f}")
PY
}
# Waits for $1 up to 5 s; a run still alive then is a hang (killed, counted).
wait_bounded() {
  local pid=$1
  for _ in $(seq 1 500); do
    kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null || true; return 0; }
    sleep 0.01
  done
  echo "run $pid still alive 5 s after its signal"
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  return 1
}
"$cli" plan --quiet --optimizer gkso --out res
echo "the user's own file" > res/mine.txt
declare -A by_signal=([TERM]=0 [INT]=0 [HUP]=0 [KILL]=0)
for ((i = 0; i < signals; i++)); do
  sig=$(shuf -n1 -e TERM INT HUP TERM INT HUP TERM KILL)
  outputs=$(shuf -n1 -e all json ros csv csv,json)
  dest=$(shuf -n1 -e res new/a/b)
  args=(plan --quiet --optimizer gkso --out "$dest")
  [ "$outputs" = all ] || args+=(--outputs "$outputs")
  "$cli" "${args[@]}" & pid=$!
  sleep "$(awk -v r="$RANDOM" 'BEGIN { printf "%.3f", r / 32767 * 1.2 }')"
  kill -s "$sig" "$pid" 2>/dev/null || true
  wait_bounded "$pid" || hangs=$((hangs + 1))
  by_signal[$sig]=$((by_signal[$sig] + 1))
  if (( (i + 1) % 100 == 0 )); then echo "signal loop: $((i + 1)) runs, $hangs hangs, $fail inconsistent ($(date +%T))"; fi
  if [ "$dest" = res ]; then
    if [ "$sig" = KILL ]; then check "" || fail=$((fail + 1)); else check "$pid" || fail=$((fail + 1)); fi
  elif [ -e new ]; then
    if [ "$sig" != KILL ] && [ ! -f new/a/b/.armtraj-results ]; then
      echo "signal $sig left new folders without results"; left_new=$((left_new + 1))
    fi
    rm -rf new 2>/dev/null || { sleep 1; rm -rf new 2>/dev/null || true; }  # a SIGKILLed run's gnuplot may still draw
  fi
done
"$cli" plan --quiet --no-plots --optimizer gkso --out res
check "" || fail=$((fail + 1))
if ls -d res/.armtraj-staging-* >/dev/null 2>&1; then echo "a completed run left stale staging folders"; fail=$((fail + 1)); fi
race_fail=0
for ((i = 0; i < races; i++)); do
  pids=()
  for o in ros csv json; do "$cli" plan --quiet --no-plots --optimizer gkso --outputs "$o" --out res & pids+=($!); done
  for p in "${pids[@]}"; do
    code=0
    wait "$p" || code=$?
    [ "$code" -eq 0 ] || [ "$code" -eq 2 ] || { echo "race run exited $code"; race_fail=$((race_fail + 1)); }
  done
  check "" || race_fail=$((race_fail + 1))
  "$cli" plan --quiet --no-plots --optimizer gkso --outputs json --out res || { echo "folder unusable"; race_fail=$((race_fail + 1)); }
done
echo "signal loop: $signals runs (SIGTERM ${by_signal[TERM]}, SIGINT ${by_signal[INT]}, SIGHUP ${by_signal[HUP]}," \
  "SIGKILL ${by_signal[KILL]}): $hangs hangs, $fail inconsistent folders, $left_new new folders left"
echo "race loop: $races rounds × 3 concurrent runs (ros, csv, json): $race_fail failures"
[ "$fail" -eq 0 ] && [ "$hangs" -eq 0 ] && [ "$left_new" -eq 0 ] && [ "$race_fail" -eq 0 ]
