#!/usr/bin/env bash
# Formats every tracked C++ file with .clang-format (Debian's clang-format).
#   scripts/format.sh          rewrites the files in place
#   scripts/format.sh --check  changes nothing; fails (exit 1) naming each file that is not formatted
# CLANG_FORMAT=clang-format-14 picks another binary.
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" >/dev/null || { echo "format.sh: $clang_format not found (apt-get install clang-format)" >&2; exit 2; }

mode=apply
case "${1:-}" in
  "") ;;
  --check) mode=check ;;
  -h|--help) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "format.sh: unknown argument '$1' (use --check)" >&2; exit 2 ;;
esac

files=()
while IFS= read -r -d '' f; do files+=("$f"); done \
  < <(git ls-files -z --cached --others --exclude-standard -- '*.cpp' '*.hpp' '*.h' '*.cc' '*.cxx' '*.hxx')
[ ${#files[@]} -gt 0 ] || { echo "format.sh: no tracked C++ files" >&2; exit 2; }

if [ "$mode" = apply ]; then
  printf '%s\0' "${files[@]}" | xargs -0 -n 50 -P "$(nproc)" "$clang_format" -i --style=file
  echo "format.sh: formatted ${#files[@]} files"
  exit 0
fi

log=$(mktemp)
trap 'rm -f "$log"' EXIT
# One process at a time: parallel runs would interleave their messages (the check takes seconds).
if printf '%s\0' "${files[@]}" | xargs -0 "$clang_format" --dry-run --Werror --style=file 2>"$log"; then
  echo "format.sh: ${#files[@]} files, all formatted"
  exit 0
fi
bad=$(grep -E '^[^ ]+:[0-9]+:[0-9]+: (error|warning): ' "$log" | cut -d: -f1 | sort -u)
head -n 40 "$log" >&2
echo "format.sh: $(printf '%s\n' "$bad" | grep -c .) of ${#files[@]} files are not formatted (run scripts/format.sh):" >&2
printf '  %s\n' $bad >&2
exit 1
