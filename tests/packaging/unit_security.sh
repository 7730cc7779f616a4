#!/usr/bin/env bash
# The security review of mint@.service: `systemd-analyze security --offline=true` rates what the
# service can reach (0 nothing, 10 root with everything); the unit must rate at most 3.0
# (docs/deployment.md, "The service's security review"). Prints the figure and, above the
# limit, what the review holds against the unit.
#   unit_security.sh UNIT_FILE [LIMIT]
set -uo pipefail
unit="$1"
limit="${2:-3.0}"
command -v systemd-analyze > /dev/null || { echo "unit_security.sh: no systemd-analyze: skipped"; exit 0; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cp "$unit" "$scratch/mint@.service"
(cd "$scratch" && systemd-analyze security --offline=true mint@.service > review.txt 2>&1)
exposure="$(sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p' "$scratch/review.txt")"
if [[ -n "$exposure" ]] && awk -v e="$exposure" -v l="$limit" 'BEGIN { exit !(e <= l) }'; then
  echo "unit_security.sh: systemd-analyze security --offline=true mint@.service: $exposure (at most $limit)"
  exit 0
fi
echo "unit_security.sh: exposure '${exposure:-?}', more than $limit:" >&2
grep -F "✗" "$scratch/review.txt" >&2
exit 1
