#!/usr/bin/env bash
# CTest's entry to the browser tests (report_test.mjs, or the script in BROWSER_TEST, e.g.
# dashboard_test.mjs): skips with exit 77 and a message when node, Chromium or the pinned
# playwright-core (npm ci --prefix tests/browser) is missing.
#   [BROWSER_TEST=dashboard_test.mjs] tests/browser/run.sh CELLGUARD_EXE OUT_DIR [options]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
exe=$1
out=$2
shift 2
# A skipped run leaves no output of an earlier one behind (DashboardProjectorPngs reads it).
rm -rf "$out"
if ! command -v node >/dev/null; then
  echo "SKIP: no node (Debian packages nodejs npm; scripts/setup installs them)"
  exit 77
fi
if [[ -z ${CHROMIUM:-} ]] && ! command -v chromium >/dev/null && ! command -v chromium-browser >/dev/null; then
  echo "SKIP: no Chromium (Debian package chromium; scripts/setup installs it)"
  exit 77
fi
if [[ ! -f $here/node_modules/playwright-core/package.json ]]; then
  echo "SKIP: no playwright-core in tests/browser/node_modules (run: npm ci --prefix tests/browser)"
  exit 77
fi
if [[ ${BROWSER_TEST:-} == ar_test.mjs && ! -f $here/node_modules/iwer/package.json ]]; then
  echo "SKIP: no iwer in tests/browser/node_modules (run: npm ci --prefix tests/browser)"
  exit 77
fi
exec node "$here/${BROWSER_TEST:-report_test.mjs}" --cellguard "$exe" --out "$out" "$@"
