#!/usr/bin/env bash
# Every test: native (ctest), the module and UI logic (Vitest), the browser end to end
# (Playwright + Debian's Chromium). Runs them all, then fails if any failed.
# The tests that need ../shared/data (or $MOTIONSEG_DATA) skip where it is absent, unless
# MOTIONSEG_DATA_REQUIRED=1 (as .ci/run sets it): then a missing data folder fails the run, so
# that a broken data path cannot hide every real-data floor.
set -uo pipefail
cd "$(dirname "$0")/.."
status=0

data="${MOTIONSEG_DATA:-$(cd .. && pwd)/shared/data}"
if [[ -f "$data/SOURCES.md" ]]; then
  echo "== the bench's HDM05 joins are the ones their seeds draw (scripts/draw-joins.mjs --check)"
  node scripts/draw-joins.mjs --data "$data" --check || status=1
elif [[ "${MOTIONSEG_DATA_REQUIRED:-}" == 1 ]]; then
  echo "test: MOTIONSEG_DATA_REQUIRED=1 but there is no motion-capture data at $data (SOURCES.md not found)" >&2
  exit 1
else
  echo "== no motion-capture data at $data: the tests that need it skip (set MOTIONSEG_DATA)"
fi

echo "== native tests (ctest)"
ctest --test-dir build/native --output-on-failure -j2 || status=1

echo "== type check (tsc)"
npx tsc -p web/tsconfig.json --noEmit || status=1

echo "== module and UI logic (vitest)"
npx vitest run || status=1

echo "== end to end (playwright-core, /usr/bin/chromium)"
node tests/e2e/run.mjs --no-build || status=1

exit $status
