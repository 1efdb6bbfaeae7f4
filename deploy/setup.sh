#!/usr/bin/env bash
# naoloop set-up: installs what the project needs on Debian 12, builds it, and runs it.
#
#   bash deploy/setup.sh deps    install the Debian packages the project needs (skips what is there)
#   bash deploy/setup.sh build   deps, then configure and build incrementally into build/
#   bash deploy/setup.sh test    build, then run every test (ctest)
#   bash deploy/setup.sh demo    build, then run the main job (naoloop demo) on this machine
#
# Extra arguments after `demo` go to `naoloop demo`. BUILD_DIR overrides build/; JOBS the parallelism.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$here/build}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}

packages=(
  # toolchain
  g++ make cmake pkg-config ca-certificates
  # DDS: Fast DDS 2.9, its CDR library, the IDL code generator and the fastdds CLI (discovery server)
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # maths, optimisation, vision, robot models
  libeigen3-dev libceres-dev libopencv-dev liburdfdom-dev
  # configuration, command lines, JSON, compression
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libzstd-dev zlib1g-dev
  # tests
  libgtest-dev iproute2
)

as_root() {
  if [ "$(id -u)" = 0 ]; then "$@"
  elif command -v sudo >/dev/null; then sudo "$@"
  else echo "setup: need root (or sudo) to run: $*" >&2; exit 1; fi
}

install_deps() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} = 0 ]; then echo "setup: all ${#packages[@]} packages present"; return; fi
  echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  # Refresh the package lists when they are missing or older than a day.
  if [ -z "$(find /var/lib/apt/lists -maxdepth 1 -name '*_Packages' -mmin -1440 2>/dev/null | head -1)" ]; then
    as_root apt-get update -qq
  fi
  as_root apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "setup: packages installed"
}

build() {
  install_deps
  if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  cmake --build "$build_dir" -j "$jobs"
}

cmd=${1:-}
[ $# -gt 0 ] && shift
case "$cmd" in
  deps) install_deps ;;
  build) build ;;
  test)
    build
    ctest --test-dir "$build_dir" -j "$jobs" --output-on-failure --timeout 300 "$@"
    ;;
  demo)
    build
    "$build_dir/bin/naoloop" demo "$@"
    ;;
  *)
    sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    [ -z "$cmd" ] || [ "$cmd" = -h ] || [ "$cmd" = --help ] || exit 2
    ;;
esac
