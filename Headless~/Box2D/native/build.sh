#!/usr/bin/env bash
# Builds the Box2D shim (libtouchdown_box2d.so) into native/build. Called by Touchdown.Box2D.csproj before it builds,
# so the README's test command does the set-up on a fresh Debian/Ubuntu machine that has only the .NET SDK.
# Installs libbox2d-dev, g++ and cmake when run as root and they are missing; otherwise stops with one line.
# TOUCHDOWN_BOX2D=off skips the build: the Box2D suites then report themselves as not run.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$here/build"

if [ "${TOUCHDOWN_BOX2D:-on}" = "off" ]; then
  echo "box2d: TOUCHDOWN_BOX2D=off, shim not built; the Box2D suites will report NOT RUN"
  exit 0
fi

missing=()
[ -f /usr/include/box2d/box2d.h ] || missing+=(libbox2d-dev)
command -v g++ >/dev/null 2>&1 || missing+=(g++)
command -v cmake >/dev/null 2>&1 || missing+=(cmake)
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "box2d: installing ${missing[*]} with apt-get"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >/dev/null
    apt-get install -y -qq "${missing[@]}" >/dev/null
  else
    echo "box2d: error: missing ${missing[*]}; install them with: sudo apt-get install -y ${missing[*]} (or set TOUCHDOWN_BOX2D=off to skip the Box2D suites)" >&2
    exit 1
  fi
fi

mkdir -p "$build"
# One build at a time even when several projects ask at once.
exec 9>"$build/.lock"
flock 9
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" -- -s >/dev/null
