#!/usr/bin/env bash
# Every test: native (ctest), the module and UI logic (Vitest), the browser end to end
# (Playwright + Debian's Chromium). Runs them all, then fails if any failed.
set -uo pipefail
cd "$(dirname "$0")/.."
status=0

echo "== native tests (ctest)"
ctest --test-dir build/native --output-on-failure -j2 || status=1

echo "== type check (tsc)"
npx tsc -p web/tsconfig.json --noEmit || status=1

echo "== module and UI logic (vitest)"
npx vitest run || status=1

echo "== end to end (playwright-core, /usr/bin/chromium)"
node tests/e2e/run.mjs --no-build || status=1

exit $status
