#!/usr/bin/env bash
# The maintainer scripts of the mint package (packaging/debian/), run against a scratch root
# (DPKG_ROOT, as dpkg sets it) with stand-ins for adduser, getent, systemctl, deb-systemd-invoke
# and deb-systemd-helper on PATH that record what they were asked:
#  - install: the system user is created, in dialout; systemd reloaded; no instance started;
#  - upgrade: only the instances that were running are try-restarted;
#  - remove: every instance is stopped;
#  - purge: an enabled instance's link is purged and removed, the status folder goes, the run
#    folders stay.
#   maintainer_scripts.sh PACKAGING_DEBIAN_DIR
set -uo pipefail
scripts="$1"
root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
problems=0
fail() { echo "maintainer_scripts.sh: FAIL: $*" >&2; problems=$((problems + 1)); }
expect() {  # expect WHAT PATTERN: the calls so far hold PATTERN
  grep -qE "$2" "$root/calls" || fail "$1: no call matching '$2' in:\n$(cat "$root/calls")"
}
expect_no() {
  ! grep -qE "$2" "$root/calls" || fail "$1: a call matching '$2' in:\n$(cat "$root/calls")"
}

bin="$root/bin"
mkdir -p "$bin" "$root/run/systemd/system" "$root/etc/systemd/system/multi-user.target.wants" \
  "$root/var/lib/mint/cell1" "$root/run/mint/cell1"
for tool in deb-systemd-invoke deb-systemd-helper; do
  printf '#!/bin/sh\necho "%s $*" >> "%s/calls"\n' "$tool" "$root" > "$bin/$tool"
done
# adduser records, and remembers a user made; getent knows it then (dialout always exists).
cat > "$bin/adduser" << EOF2
#!/bin/sh
echo "adduser \$*" >> "$root/calls"
[ "\$1" = --system ] && touch "$root/user-made"
exit 0
EOF2
cat > "$bin/getent" << EOF2
#!/bin/sh
echo "getent \$*" >> "$root/calls"
[ "\$2" = dialout ] || [ -e "$root/user-made" ]
EOF2
# systemctl: two instances, cell1 running, cell2 stopped.
cat > "$bin/systemctl" << EOF2
#!/bin/sh
echo "systemctl \$*" >> "$root/calls"
case "\$*" in
  *--state=running*) echo "mint@cell1.service loaded active running mint cell1" ;;
  *list-units*) printf 'mint@cell1.service loaded active running x\nmint@cell2.service loaded inactive dead x\n' ;;
esac
EOF2
chmod +x "$bin"/*
run() { : > "$root/calls"; DPKG_ROOT="$root" PATH="$bin:/usr/bin:/bin" sh "$scripts/$1" "${@:2}" || fail "$* exited $?"; }

run postinst configure
expect "install" '^adduser --system --group --home /var/lib/mint .* mint$'
expect "install" '^adduser --quiet mint dialout$'
expect "install" '^systemctl --system daemon-reload$'
expect_no "install" 'deb-systemd-invoke'

run postinst configure 0.3.0
expect_no "upgrade" 'adduser --system'
expect "upgrade" '^deb-systemd-invoke try-restart mint@cell1.service$'
expect_no "upgrade" 'mint@cell2'

run prerm upgrade 0.5.0
expect_no "prerm upgrade" 'deb-systemd-invoke'
run prerm remove
expect "remove" '^deb-systemd-invoke stop mint@cell1.service$'
expect "remove" '^deb-systemd-invoke stop mint@cell2.service$'

ln -s /usr/lib/systemd/system/mint@.service "$root/etc/systemd/system/multi-user.target.wants/mint@cell1.service"
run postrm purge
expect "purge" '^deb-systemd-helper purge mint@cell1.service$'
[[ ! -e "$root/etc/systemd/system/multi-user.target.wants/mint@cell1.service" ]] || fail "purge: the link stays"
[[ ! -e "$root/run/mint" ]] || fail "purge: /run/mint stays"
[[ -d "$root/var/lib/mint/cell1" ]] || fail "purge: the run folders went"
expect "purge" '^systemctl --system daemon-reload$'

[[ $problems -eq 0 ]] && echo "maintainer_scripts.sh: install, upgrade, remove and purge do what they say"
exit $((problems > 0))
