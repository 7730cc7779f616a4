#!/usr/bin/env bash
# Checks the Debian packages in DIR (scripts/package.sh builds them):
#  1. lintian: no error on either package (warnings are printed);
#  2. the declared dependencies (shlibdeps) name the libraries mint links;
#  3. both unpacked (dpkg-deb -x) into a scratch root, the unpacked mint runs from there with an
#     empty environment: `mint plugins` finds every plugin, `mint help` the packages' commands,
#     `mint check` and a short offline `mint run` of an installed configuration, `mint status` of
#     it, `mint rt-check`; apt resolves both packages' dependencies (a simulated install);
#  4. systemd-analyze verify on the installed unit mint@.service, and its security review
#     (systemd-analyze security --offline=true: at most 3.0);
#  5. no root (when run as root): the unpacked mint as an unprivileged user with only the unit's
#     ambient capabilities (CAP_SYS_NICE CAP_IPC_LOCK) still applies cycle.realtime: the cycle
#     thread's policy (SCHED_FIFO) and the locked memory read from /proc;
#  6. the maintainer scripts pass shellcheck, mint(1) and the RSI READMEs are in the package.
#   check_packages.sh DIR
set -uo pipefail
dir="$1"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
problems=0
fail() { echo "check_packages.sh: FAIL: $*" >&2; problems=$((problems + 1)); }
ok() { echo "check_packages.sh: ok: $*"; }

shopt -s nullglob
runtime=("$dir"/mint_*_*.deb)
dev=("$dir"/mint-dev_*_*.deb)
[[ ${#runtime[@]} -eq 1 && ${#dev[@]} -eq 1 ]] || { echo "check_packages.sh: expected one mint_*.deb and one mint-dev_*.deb in $dir" >&2; exit 1; }
echo "packages: ${runtime[0]##*/} ($(du -k "${runtime[0]}" | cut -f1) kB), ${dev[0]##*/} ($(du -k "${dev[0]}" | cut -f1) kB)"

# 1. lintian
if command -v lintian > /dev/null; then
  if lintian --fail-on error "${runtime[0]}" "${dev[0]}" > "$scratch/lintian.txt" 2>&1; then
    ok "lintian: no error ($(grep -c '^W: ' "$scratch/lintian.txt") warnings)"
  else
    fail "lintian reports errors"
  fi
  cat "$scratch/lintian.txt"
else
  echo "check_packages.sh: lintian not installed (scripts/install-deps.sh): skipped" >&2
fi

# 2. dependencies
depends="$(dpkg-deb -f "${runtime[0]}" Depends)"
echo "mint Depends: $depends"
for lib in libyaml-cpp libspdlog libfmt libmodbus libc6 libstdc++6; do
  [[ "$depends" == *"$lib"* ]] || fail "mint does not depend on $lib"
done
echo "mint-dev Depends: $(dpkg-deb -f "${dev[0]}" Depends)"
# apt resolves both packages' dependencies from the archive (a simulation: nothing installed).
if command -v apt-get > /dev/null; then
  if apt-get install --simulate --no-install-recommends "$(realpath "${runtime[0]}")" "$(realpath "${dev[0]}")" \
      > "$scratch/apt.txt" 2>&1; then
    ok "apt-get install --simulate: every dependency resolves ($(grep -c '^Inst ' "$scratch/apt.txt") packages to install here)"
  else
    fail "apt-get cannot install the packages"
    cat "$scratch/apt.txt"
  fi
fi

# 3. unpacked, run from there with no environment
r="$scratch/root"
dpkg-deb -x "${runtime[0]}" "$r"
dpkg-deb -x "${dev[0]}" "$r"
mint="$r/usr/bin/mint"
run() { env -i "$mint" "$@"; }
plugins="$(run plugins 2>&1)" || fail "mint plugins: $plugins"
files=("$r"/usr/lib/*/mint/plugins/mint_*.so "$r"/usr/lib/mint/plugins/mint_*.so)
[[ ${#files[@]} -ge 10 ]] || fail "only ${#files[@]} plugin files in the package"
missing=0
for f in "${files[@]}"; do grep -qF "$f" <<< "$plugins" || { fail "mint plugins does not list $f"; missing=1; }; done
[[ $missing -eq 0 ]] && ok "mint plugins: all ${#files[@]} plugins of the package, from the unpacked folder"
help="$(run help 2>&1)"
grep -q "experiment" <<< "$help" && grep -q "rsi-sim" <<< "$help" && ok "mint help: the packages' commands" \
  || fail "mint help lacks the packages' commands:\n$help"
cfg="$r/usr/share/mint/configs/prototype_sim.yaml"
run check "$cfg" > "$scratch/check.txt" 2>&1 && ok "mint check $cfg" || { fail "mint check"; cat "$scratch/check.txt"; }
run run "$cfg" --cycles 500 --quiet --out "$scratch/run" > "$scratch/run.txt" 2>&1 \
  && [[ $(wc -l < "$scratch/run/run.csv") -eq 501 ]] && ok "mint run (offline, 500 cycles) from the unpacked package" \
  || { fail "mint run"; cat "$scratch/run.txt"; }
run status "$scratch/run" > "$scratch/status.txt" 2>&1
[[ $? -eq 3 ]] && grep -q "ended" "$scratch/status.txt" && ok "mint status of the finished run" \
  || { fail "mint status"; cat "$scratch/status.txt"; }
run rt-check --duration 1s --period-ms 4 --json > "$scratch/rt.json" 2> "$scratch/rt.err"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['cycles']>100; print('rt-check:', j['verdicts'][0]['verdict'], '-', j['verdicts'][0]['reason'])" "$scratch/rt.json" \
  && ok "mint rt-check --json" || fail "mint rt-check: $(cat "$scratch/rt.err")"
[[ -f "$r/usr/include/mint/sdk/plugin.hpp" && -f "$r/usr/lib/$(ls "$r/usr/lib" | grep -m1 linux-gnu)/cmake/mint/mintConfig.cmake" ]] \
  && ok "mint-dev: headers and CMake package" || fail "mint-dev lacks headers or the CMake package"

# 4. the unit
unit="$(find "$r" -name 'mint@.service' | head -1)"
if [[ -z "$unit" ]]; then
  fail "no mint@.service in the package"
elif command -v systemd-analyze > /dev/null; then
  # verify checks that ExecStart's program exists: point it at the unpacked one.
  mkdir -p "$scratch/units"
  sed -E "s#ExecStart=[^ ]*/mint #ExecStart=$mint #" "$unit" > "$scratch/units/mint@.service"
  # A template is verified as an instance (mint@i.service). Any line printed is a problem: an
  # unknown or unparsable setting is only a warning to systemd.
  if systemd-analyze verify --man=no "$scratch/units/mint@.service" > "$scratch/verify.txt" 2>&1 \
      && [[ ! -s "$scratch/verify.txt" ]]; then
    ok "systemd-analyze verify mint@.service: nothing to report"
  else
    fail "systemd-analyze verify mint@.service:"
  fi
  cat "$scratch/verify.txt"
fi

# 4b. the security review of the unit as installed
if [[ -n "$unit" ]]; then
  bash "$(dirname "${BASH_SOURCE[0]}")/unit_security.sh" "$unit" && ok "the unit's security review" \
    || fail "the unit's security review"
fi

# 5. no root: the real-time settings with the unit's two capabilities only
if [[ $(id -u) -eq 0 ]] && command -v setpriv > /dev/null; then
  out="$scratch/rt-run"
  chmod 0755 "$scratch"  # the unprivileged user reaches the unpacked mint
  mkdir -p "$out" && chmod 0777 "$out"
  setpriv --reuid=nobody --regid=nogroup --clear-groups --inh-caps=-all,+sys_nice,+ipc_lock \
    --ambient-caps=-all,+sys_nice,+ipc_lock env -i "$mint" run "$cfg" --clock realtime --duration 4s --quiet \
    --set "cycle.realtime={priority: 80, lock_memory: true}" --out "$out/run" > "$scratch/rt-run.txt" 2>&1 &
  pid=$!
  sleep 2
  fifo=0
  for stat in /proc/"$pid"/task/*/stat; do
    # field 41 of stat is the policy (1: SCHED_FIFO); the name in field 2 may hold spaces
    policy="$(sed 's/^.*) //' "$stat" 2> /dev/null | awk '{print $39}')"
    [[ "$policy" == 1 ]] && fifo=$((fifo + 1))
  done
  locked="$(awk '/^VmLck:/ {print $2}' /proc/"$pid"/status 2> /dev/null)"
  user="$(awk '/^Uid:/ {print $2}' /proc/"$pid"/status 2> /dev/null)"
  wait "$pid"
  if [[ $fifo -ge 1 && ${locked:-0} -gt 0 && "$user" == "$(id -u nobody)" ]]; then
    ok "no root: as nobody with CAP_SYS_NICE CAP_IPC_LOCK, $fifo SCHED_FIFO thread(s), $locked kB locked"
  else
    fail "no root: SCHED_FIFO threads $fifo, locked ${locked:-?} kB, uid ${user:-?}"
    cat "$scratch/rt-run.txt"
  fi
fi

# 6. what the package brings besides the programs
control="$scratch/control"
dpkg-deb -e "${runtime[0]}" "$control"
for script in postinst prerm postrm; do
  [[ -x "$control/$script" ]] || fail "no $script in the mint package"
done
if command -v shellcheck > /dev/null; then
  shellcheck -s sh "$control"/postinst "$control"/prerm "$control"/postrm && ok "maintainer scripts: shellcheck clean" \
    || fail "maintainer scripts: shellcheck"
fi
grep -q "deb-systemd-invoke" "$control/postinst" && grep -q "adduser --system" "$control/postinst" \
  && ok "postinst: the system user and deb-systemd-invoke" || fail "postinst lacks adduser or deb-systemd-invoke"
[[ -f "$r/usr/share/man/man1/mint.1.gz" ]] && zcat "$r/usr/share/man/man1/mint.1.gz" | grep -q "^.B mint run" \
  && ok "mint(1) lists the commands" || fail "no mint(1) with the commands"
for readme in plugins/robots/kuka_rsi/README.md plugins/robots/kuka_rsi/rsi_sim/README.md; do
  [[ -f "$r/usr/share/doc/mint/$readme" ]] || fail "no /usr/share/doc/mint/$readme"
done
maintainer="$(dpkg-deb -f "${runtime[0]}" Maintainer)"
[[ "$maintainer" != *"@localhost"* && "$maintainer" != *"@invalid"* ]] && ok "Maintainer: $maintainer" \
  || fail "Maintainer is a placeholder: $maintainer"

[[ $problems -eq 0 ]] && echo "check_packages.sh: all checks passed" || echo "check_packages.sh: $problems problems" >&2
exit $((problems > 0))
