#!/usr/bin/env bash
# A short, bounded fuzz run for CI, outside the test suite's time: each atheris target for
# FUZZ_SECONDS (default 60) from the committed seeds, in a scratch corpus. The run is
# reproducible: libFuzzer's seed is fixed (FUZZ_SEED, default 1) and the runs are capped
# (FUZZ_RUNS, default 150000), so CI replays the same inputs a local run checked; a slower
# machine stops at the time cap, earlier on the same sequence. Open-ended random fuzzing is
# the README's long runs (FUZZ_SEED=0 picks a random seed here too). A crash (an exception
# that is not a ModelgenError, a slow input, a failed round trip) fails the step and leaves the
# input in $FUZZ_OUT/crash-*. Without atheris (no wheel for this Python) the step says so and
# passes: the targets are not part of the tests.
set -euo pipefail
cd "$(dirname "$0")/../.."
PYTHON="${PYTHON:-.venv/bin/python}"
SECONDS_EACH="${FUZZ_SECONDS:-60}"
SEED="${FUZZ_SEED:-1}"
RUNS="${FUZZ_RUNS:-150000}"
OUT="${FUZZ_OUT:-$(mktemp -d /tmp/modelgen-fuzz.XXXXXX)}"
if ! "$PYTHON" -c "import atheris" 2>/dev/null; then
  echo "fuzz: atheris is not installed for $PYTHON; skipped (pip install atheris)"
  exit 0
fi
# Set iteration order (hence the coverage feedback) the same every run.
export PYTHONHASHSEED=0
status=0
for target in parser loader; do
  mkdir -p "$OUT/$target"
  echo "fuzz: $target for ${SECONDS_EACH} s"
  if ! "$PYTHON" "tests/fuzz/fuzz_$target.py" -max_total_time="$SECONDS_EACH" -seed="$SEED" -runs="$RUNS" \
      -timeout=20 -rss_limit_mb=2048 -dict="tests/fuzz/$target.dict" -artifact_prefix="$OUT/" \
      -print_final_stats=1 "$OUT/$target" "tests/fuzz/seeds/$target" 2>"$OUT/$target.log"; then
    status=1
    tail -40 "$OUT/$target.log"
  fi
  grep -E "^stat::number_of_executed_units|Done [0-9]+ runs" "$OUT/$target.log" || true
done
exit $status
