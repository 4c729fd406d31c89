#!/usr/bin/env bash
# A short, bounded fuzz run for CI, outside the test suite's time: each atheris target for
# FUZZ_SECONDS (default 60) from the committed seeds, in a scratch corpus. A crash (an exception
# that is not a ModelgenError, a slow input, a failed round trip) fails the step and leaves the
# input in $FUZZ_OUT/crash-*. Without atheris (no wheel for this Python) the step says so and
# passes: the targets are not part of the tests.
set -euo pipefail
cd "$(dirname "$0")/../.."
PYTHON="${PYTHON:-.venv/bin/python}"
SECONDS_EACH="${FUZZ_SECONDS:-60}"
OUT="${FUZZ_OUT:-$(mktemp -d /tmp/modelgen-fuzz.XXXXXX)}"
if ! "$PYTHON" -c "import atheris" 2>/dev/null; then
  echo "fuzz: atheris is not installed for $PYTHON; skipped (pip install atheris)"
  exit 0
fi
status=0
for target in parser loader; do
  mkdir -p "$OUT/$target"
  echo "fuzz: $target for ${SECONDS_EACH} s"
  if ! "$PYTHON" "tests/fuzz/fuzz_$target.py" -max_total_time="$SECONDS_EACH" -timeout=20 \
      -rss_limit_mb=2048 -dict="tests/fuzz/$target.dict" -artifact_prefix="$OUT/" \
      -print_final_stats=1 "$OUT/$target" "tests/fuzz/seeds/$target" 2>"$OUT/$target.log"; then
    status=1
    tail -40 "$OUT/$target.log"
  fi
  grep -E "^stat::number_of_executed_units|Done [0-9]+ runs" "$OUT/$target.log" || true
done
exit $status
