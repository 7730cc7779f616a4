#!/usr/bin/env bash
# Builds the Debian packages from the CMake install rules and checks them (docs/deployment.md):
#   packages/mint_<version>_amd64.deb      mint, its plugins and commands, configurations, the
#                                           documents and the systemd unit mint@.service
#   packages/mint-dev_<version>_amd64.deb  the SDK: headers, CMake package, contract test kits
# The build is its own (build-package/: RelWithDebInfo as the dev build, so ccache shares the
# plugins' objects; prefix /usr; no tests; cpack strips the binaries); then
# tests/packaging/check_packages.sh runs lintian, unpacks both packages into a scratch folder and
# runs the unpacked mint from there with no environment variable, and verifies the unit.
#
#   scripts/package.sh                 # build, package, check
#   scripts/package.sh --out DIR       # the .deb files go to DIR (default: packages/)
#   scripts/package.sh --check-only    # check the packages already in DIR
# Environment: MINT_PACKAGE_BUILD (default build-package), JOBS (default: nproc), MINT_PACKAGE_CONTACT
# ("Name <email>": the Maintainer; default DEBFULLNAME <DEBEMAIL>, or git's user.name <user.email>).
# Needs dpkg-dev (dpkg-shlibdeps) and lintian: scripts/install-deps.sh installs them.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MINT_PACKAGE_BUILD:-$root/build-package}"
out="$root/packages"
check_only=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) out="$(realpath -m "$2")"; shift 2 ;;
    --check-only) check_only=1; shift ;;
    *) echo "package.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

if [[ $check_only -eq 0 ]]; then
  launcher=()
  command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # The packages' Maintainer: MINT_PACKAGE_CONTACT, else DEBFULLNAME <DEBEMAIL>, else git's user.
  contact="${MINT_PACKAGE_CONTACT:-}"
  if [[ -z "$contact" && -n "${DEBFULLNAME:-}" && -n "${DEBEMAIL:-}" ]]; then contact="$DEBFULLNAME <$DEBEMAIL>"; fi
  if [[ -z "$contact" ]] && name="$(git -C "$root" config user.name)" && email="$(git -C "$root" config user.email)"; then
    contact="$name <$email>"
  fi
  if [[ -z "$contact" ]]; then
    echo "package.sh: who maintains these packages? set MINT_PACKAGE_CONTACT=\"Name <email>\" (or DEBFULLNAME and DEBEMAIL, or git's user.name and user.email)" >&2
    exit 2
  fi
  cmake -S "$root" -B "$build" -G Ninja -DMINT_PACKAGE_CONTACT="$contact" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_INSTALL_PREFIX=/usr \
    -DMINT_BUILD_TESTS=OFF -DMINT_BUILD_BENCHMARKS=OFF -DMINT_WERROR=ON "${launcher[@]}"
  cmake --build "$build" -j"${JOBS:-$(nproc)}"
  mkdir -p "$out"
  (cd "$build" && cpack -G DEB -B "$out/_cpack")
  mv -f "$out"/_cpack/*.deb "$out"/
  rm -rf "$out/_cpack"
fi
bash "$root/tests/packaging/check_packages.sh" "$out"
