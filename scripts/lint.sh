#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy at the repository root) over the sources of a build directory's
# compile_commands.json, tests/ and generated files left out, and reports every finding.
#   scripts/lint.sh [BUILD_DIR]     BUILD_DIR defaults to build (configure it first: scripts/build.sh)
# Environment: CLANG_TIDY (binary, default clang-tidy), JOBS (parallel instances, default nproc),
#   LINT_FILES (a Python regex: only the sources whose path relative to the root matches).
# Exit status: 0 no finding, 1 findings (listed, then counted per check), 2 could not run.
# The full output of clang-tidy is kept in BUILD_DIR/clang-tidy.log.
# Cost: about 8 s of CPU per source with these checks (parsing Eigen, spdlog and fmt is most of it;
# the full bugprone-* set costs 2-3 times the parse alone), so the ~112 sources outside tests/ take
# about 15 CPU-minutes: ~8 min on 2 free cores (measured on a 2-core VM at load 12, where the same
# run takes over an hour of wall time).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build}
clang_tidy=${CLANG_TIDY:-clang-tidy}
jobs=${JOBS:-$(nproc)}

db="$build/compile_commands.json"
[ -f "$db" ] || { echo "lint.sh: $db not found: configure first (scripts/build.sh)" >&2; exit 2; }
command -v "$clang_tidy" >/dev/null || { echo "lint.sh: $clang_tidy not found (apt-get install clang-tidy)" >&2; exit 2; }
build_abs=$(cd "$build" && pwd)

# The project's own top-level folders, tests/ excepted: sources and headers there are linted.
dirs=$(git ls-files | grep / | cut -d/ -f1 | sort -u | grep -vx 'tests' | paste -sd'|' -)
# `mint_<x>` folders under the build dir hold generated sources: not ours to lint.
mapfile -t files < <(python3 - "$db" "$root" "$build_abs" "$dirs" "${LINT_FILES:-}" <<'EOF'
import json, os, re, sys
db, root, build, dirs, only = sys.argv[1:6]
top = re.compile(r'^(%s)/' % dirs)
seen = set()
for entry in json.load(open(db)):
    path = os.path.normpath(os.path.join(entry['directory'], entry['file']))
    if path.startswith(build + os.sep) or not path.startswith(root + os.sep):
        continue
    rel = os.path.relpath(path, root)
    if not top.match(rel) or (only and not re.search(only, rel)) or rel in seen:
        continue
    seen.add(rel)
    print(path)
EOF
)
[ ${#files[@]} -gt 0 ] || { echo "lint.sh: no sources to lint in $db" >&2; exit 2; }

header_filter="^${root}/(${dirs})/"
log="$build/clang-tidy.log"
echo "lint.sh: clang-tidy on ${#files[@]} sources ($jobs in parallel), headers under ${dirs//|/, }"
start=$(date +%s)
# The build's -Werror is for the compiler; clang's own warnings are not findings here.
extra=(-extra-arg=-Wno-error -extra-arg=-Wno-unknown-warning-option)
if command -v run-clang-tidy >/dev/null; then
  # run-clang-tidy takes regexes: one anchored alternative per file.
  regex="^($(printf '%s\n' "${files[@]}" | sed 's/[.[\*^$()+?{|]/\\&/g' | paste -sd'|' -))\$"
  run-clang-tidy -clang-tidy-binary "$(command -v "$clang_tidy")" -p "$build" -j "$jobs" -quiet \
    -header-filter "$header_filter" "${extra[@]}" "$regex" >"$log" 2>&1 || true
else
  printf '%s\0' "${files[@]}" | xargs -0 -n 1 -P "$jobs" "$clang_tidy" -p "$build" --quiet \
    --header-filter="$header_filter" "${extra[@]}" >"$log" 2>&1 || true
fi
took=$(( $(date +%s) - start ))

# One line per finding, each once (a header's finding comes once per translation unit), with the
# notes of readability-function-size (its figures) joined to the finding.
python3 - "$log" "$root" "$took" "${#files[@]}" <<'EOF'
import collections, os, re, sys
log, root, took, nfiles = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
diag = re.compile(r'^(/[^:]+):(\d+):(\d+): (warning|error): (.*?)(?: \[([\w.,-]+)\])?$')
note = re.compile(r'^(/[^:]+):(\d+):(\d+): note: (\d+ .*\(threshold \d+\))$')
findings, order, last = {}, [], None
ansi = re.compile(r'\x1b\[[0-9;]*m')  # run-clang-tidy asks for colour
for line in open(log, errors='replace'):
    line = ansi.sub('', line.rstrip('\n'))
    m = diag.match(line)
    if m:
        path, ln, col, level, msg, check = m.groups()
        rel = os.path.relpath(path, root)
        last = None
        if rel.startswith('..') or rel.startswith('tests/'):
            continue
        key = (rel, int(ln), int(col), check or level)
        if key not in findings:
            findings[key] = [msg, []]
            order.append(key)
        last = key
        continue
    n = note.match(line)
    if n and last is not None and n.group(4) not in findings[last][1]:
        findings[last][1].append(n.group(4))
per_check = collections.Counter(k[3] for k in order)
for key in sorted(order):
    rel, ln, col, check = key
    msg, notes = findings[key]
    extra = ' (' + '; '.join(notes) + ')' if notes else ''
    print(f'{rel}:{ln}:{col}: {msg}{extra} [{check}]')
print(f'lint.sh: {len(order)} findings in {nfiles} sources, {took} s')
for check, count in per_check.most_common():
    print(f'  {count:4d}  {check}')
errors = sum(1 for l in open(log, errors='replace') if re.match(r'^/[^:]+:\d+:\d+: error: ', ansi.sub('', l)))
if errors:
    print(f'lint.sh: clang-tidy reported {errors} errors (see the log)')
sys.exit(1 if order else 0)
EOF
