#!/usr/bin/env bash
# pqmesh's set-up, build and test driver for a fresh Debian 12 machine (run as root).
#
#   ./build.sh run    install what is missing, build (release), run `pqmesh run` on the
#                     embedded default surface into ./pqmesh-out (surface, pictures, summary)
#   ./build.sh test   install what is missing, build (release), run the whole test suite under
#                     xvfb-run, then build it with AddressSanitizer + UBSan (preset "asan") and
#                     run it again (the accuracy tests excepted), then the libFuzzer targets
#                     (preset "fuzz", clang-14) for a bounded time each
#   ./build.sh asan   only the sanitizer build and its suite (preset "asan")
#
# Idempotent: a second run installs nothing and rebuilds only what changed. The Debian packages
# are listed in debian-packages.txt, the only place they are named.
set -euo pipefail
cd "$(dirname "$0")"

# -noreset: Xvfb resets when its last client disconnects, and a test connecting during the
# reset fails ("bad X server connection"), seen with parallel tests under the sanitizers.
XVFB=(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset")

install_packages() {
  local missing=()
  while read -r package; do
    package="${package%%#*}"
    package="${package//[[:space:]]/}"
    [ -z "$package" ] && continue
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "ok installed"; then
      missing+=("$package")
    fi
  done < debian-packages.txt
  if [ ${#missing[@]} -eq 0 ]; then
    return
  fi
  echo "build.sh: installing ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    sudo=(sudo)
  fi
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() { # preset
  # Configured every time (quick when nothing changed): a build folder made by an older
  # preset picks up the preset's current cache variables.
  cmake --preset "$1" > /dev/null
  cmake --build --preset "$1"
}

case "${1:-}" in
  run)
    install_packages
    build release
    "${XVFB[@]}" build/release/bin/pqmesh run -o pqmesh-out
    ;;
  test)
    install_packages
    build release
    "${XVFB[@]}" ctest --preset release
    build asan
    "${XVFB[@]}" ctest --preset asan
    build fuzz
    ctest --preset fuzz
    ;;
  asan)
    install_packages
    build asan
    "${XVFB[@]}" ctest --preset asan
    ;;
  *)
    echo "usage: ./build.sh run|test|asan" >&2
    exit 2
    ;;
esac
