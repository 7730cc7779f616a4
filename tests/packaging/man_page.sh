#!/usr/bin/env bash
# mint(1) as the package makes it (packaging/man_page.cmake, from `mint help`): groff reads it
# without a warning, and it names every built-in command and the packages' commands.
#   man_page.sh MINT SOURCE_DIR WORK_DIR
set -uo pipefail
mint="$1" src="$2" work="$3"
mkdir -p "$work"
cmake -DMINT="$mint" -DVERSION=test -DOUT="$work/mint.1" -P "$src/packaging/man_page.cmake" || exit 1
problems=0
if command -v groff > /dev/null; then
  warnings="$(groff -man -ww -z "$work/mint.1" 2>&1)"
  [[ -z "$warnings" ]] || { echo "man_page.sh: groff warns: $warnings" >&2; problems=1; }
fi
for command in $("$mint" help | sed -n 's/^  \([a-z0-9-]*\) .*/\1/p'); do
  grep -q "^\.B mint ${command//-/\\\\-}\$" "$work/mint.1" || { echo "man_page.sh: mint $command is not in mint(1)" >&2; problems=1; }
done
[[ $problems -eq 0 ]] && echo "man_page.sh: mint(1) names every command of mint help, groff has no warning"
exit $problems
