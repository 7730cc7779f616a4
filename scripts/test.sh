#!/usr/bin/env bash
# README command 2: installs what is needed, builds, and runs every test (ctest).
#   scripts/test.sh                      the normal build (build/), what CI runs
#   scripts/test.sh --sanitize address   ASan + UBSan build (build-asan/), the whole ctest under it
#   scripts/test.sh --sanitize thread    ThreadSanitizer build (build-tsan/), the whole ctest under it
# (docs/safety.md "Sanitizers": the commands' results.)
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sanitize) sanitize="${2:-}"; shift 2 ;;
    --sanitize=*) sanitize="${1#--sanitize=}"; shift ;;
    *) echo "test.sh: unknown option $1 (use --sanitize address|thread)" >&2; exit 2 ;;
  esac
done
scripts/install-deps.sh
case "$sanitize" in
  "")
    scripts/build.sh
    ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 300 ;;
  address | thread)
    preset=$([[ "$sanitize" == address ]] && echo asan || echo tsan)
    cmake --preset "$preset"
    cmake --build --preset "$preset" -j"$(nproc)"
    ctest --preset "$preset" --output-on-failure -j"$(nproc)" --timeout 900 ;;
  *) echo "test.sh: --sanitize takes address or thread, not '$sanitize'" >&2; exit 2 ;;
esac
