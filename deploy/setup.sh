#!/usr/bin/env bash
# naoloop set-up: installs what the project needs on Debian 12, builds it, and runs it.
#
#   bash deploy/setup.sh deps    install the Debian packages the project needs (skips what is there)
#   bash deploy/setup.sh build   deps, then configure and build everything incrementally into build/
#   bash deploy/setup.sh test    build, then run every test (ctest), then the sanitizer job: the unit
#                                tests built with ASan and UBSan, the fuzz targets' seeds, and a
#                                reproducible bounded run of every fuzz target (fixed seed and inputs)
#   bash deploy/setup.sh demo    the packages the main job needs, build only its programs, run it
#                                (naoloop demo)
#
# Extra arguments after `demo` go to `naoloop demo`. BUILD_DIR overrides build/; JOBS the parallelism.
# SANITIZE_BUILD_DIR overrides build-sanitize/. Longer exploratory fuzzing is deploy/fuzz.sh.
# Compilations go through ccache (its cache in ~/.cache/ccache, or CCACHE_DIR): a second build of
# the same sources, from any clone, recompiles only what changed. NAOLOOP_CCACHE=0 turns it off.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$here/build}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}

packages=(
  # toolchain; ccache keeps compiled objects across clones and rebuilds
  g++ make cmake pkg-config ca-certificates ccache
  # DDS: Fast DDS 2.9, its CDR library, the IDL code generator and the fastdds CLI (discovery server)
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # maths, optimisation, vision, robot models
  libeigen3-dev libceres-dev libopencv-dev liburdfdom-dev
  # the strict image decoder calls libjpeg(-turbo) and libpng itself: OpenCV's imdecode hides their
  # warnings and returns a truncated or corrupt JPEG as a whole image (common/calibration/vision/image_decode.h)
  libjpeg62-turbo-dev libpng-dev
  # urdfdom's XML parser, read directly to check a URDF's joint tree first
  libtinyxml-dev
  # motion: the physics-simulated NAO (MuJoCo) and the real NAO's LoLA socket (MessagePack)
  libmujoco-dev libmsgpack-cxx-dev
  # MuJoCo's CMake package asks for OpenGL (headers, libOpenGL, libGLX) even though no viewer is built
  libgl-dev libopengl-dev
  # localization: MRPT 2.5's Monte Carlo localization, the baseline naoloop bench-localization holds
  # the project's filter against (what a user would pick instead; common/localization/mrpt_mcl).
  # Its slam module and what that depends on (maps, obs, bayes, vision, ...), not the libmrpt-dev
  # meta package of every module (GUI, hardware drivers, the ROS 1 bridge)
  libmrpt-slam-dev
  # configuration, command lines, JSON, compression
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libzstd-dev zlib1g-dev libtinyxml2-dev
  # the recorder's CRC-32: ISA-L's folds 512 bits at a time with VPCLMULQDQ (3.5x libdeflate's)
  libisal-dev
  # DDS Security: the team PKI (certificates, S/MIME-signed governance and permissions)
  libssl-dev
  # naoloop view: the Foxglove WebSocket server is Boost.Beast (header-only, on Boost.Asio)
  libboost-dev
  # the test programs (configured with the rest of the build)
  libgtest-dev
)

# Only the test command needs these (the demo does without them).
test_packages=(
  # tests: network namespaces for the across-hosts tests
  iproute2
  # tests: AddressSanitizer, UBSan and libFuzzer (clang and its runtime libraries); the format check
  clang libclang-rt-14-dev clang-format
  # tests: OpenCV's sample chessboard photographs (left01.jpg ...) for the marker detector
  opencv-doc
  # tests: the independent MCAP checker (tests/platform/recording/js) and the independent Foxglove
  # client of naoloop view (tests/platform/foxglove/js) run on Node.js with npm packages
  nodejs npm
)

as_root() {
  if [ "$(id -u)" = 0 ]; then "$@"
  elif command -v sudo >/dev/null; then sudo "$@"
  else echo "setup: need root (or sudo) to run: $*" >&2; exit 1; fi
}

# A package is present if dpkg says so; node and npm also count when their commands are on PATH
# (a Node.js installed another way ships its own npm and conflicts with Debian's npm package).
have_package() {
  case "$1" in
    nodejs) command -v node >/dev/null && return 0 ;;
    npm) command -v npm >/dev/null && return 0 ;;
  esac
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

# install_deps [demo]: every package, or with `demo` only those the main job needs.
install_deps() {
  local wanted=("${packages[@]}") missing=()
  [ "${1:-}" = demo ] || wanted+=("${test_packages[@]}")
  for p in "${wanted[@]}"; do
    have_package "$p" || missing+=("$p")
  done
  if [ ${#missing[@]} = 0 ]; then echo "setup: all ${#wanted[@]} packages present"; return; fi
  echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  # Refresh the package lists when they are missing or older than a day.
  if [ -z "$(find /var/lib/apt/lists -maxdepth 1 -name '*_Packages' -mmin -1440 2>/dev/null | head -1)" ]; then
    as_root apt-get update -qq
  fi
  local start=$SECONDS
  as_root apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "setup: packages installed in $((SECONDS - start)) s"
}

# The Node.js checkers' npm packages (the MCAP checker, the Foxglove client), installed with `npm ci`
# from the committed package-lock.json beside each checker's copy in the build tree; skipped while
# they match the lock file.
install_js_checkers() {
  install_js_checker "$build_dir/tests/platform/recording/js" "the MCAP checker"
  install_js_checker "$build_dir/tests/platform/foxglove/js" "the Foxglove client"
}

# install_js_checker DIR WHAT
install_js_checker() {
  local dir=$1 what=$2
  [ -f "$dir/package-lock.json" ] || return 0
  if cmp -s "$dir/package-lock.json" "$dir/node_modules/.naoloop-lock" 2>/dev/null; then return 0; fi
  echo "setup: installing $what's npm packages (npm ci in $dir)"
  local npm_ci=(npm ci --no-audit --no-fund --loglevel=error)
  if ! (cd "$dir" && "${npm_ci[@]}") && ! { sleep 5; (cd "$dir" && "${npm_ci[@]}"); }; then
    # Without the registry (no network, or a proxy whose certificate npm does not trust) the build
    # and every other test still work; the independent checks then report themselves skipped.
    echo "setup: WARNING: npm could not install $what's packages; its tests will be skipped" >&2
    return 0
  fi
  cp "$dir/package-lock.json" "$dir/node_modules/.naoloop-lock"
}

# ccache for the project's compilations, with paths taken relative to the clone so that another
# clone of the same sources hits the same cache entries.
launcher=()
if [ "${NAOLOOP_CCACHE:-1}" != 0 ]; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$here} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
fi

# configure DIR [cmake arguments...]: configures a build directory the first time it is used.
configure() {
  local dir=$1
  shift
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    launcher=()
    if [ "${NAOLOOP_CCACHE:-1}" != 0 ] && command -v ccache >/dev/null; then
      launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    fi
    cmake -S "$here" -B "$dir" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
  fi
}

# build [targets...]: the named targets (everything when none is named).
build() {
  configure "$build_dir"
  local targets=() start=$SECONDS
  for t in "$@"; do targets+=(--target "$t"); done
  cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
  echo "setup: built ${*:-everything} in $((SECONDS - start)) s"
}

# The unit tests (no processes, no DDS participants) built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, then run (with them the replay of every committed fuzz seed, ctest -L
# fuzz); then every fuzz target of tests/fuzz explores a fixed number of inputs from a fixed seed
# (tests/fuzz/run_fuzz.sh: the same verdict on every machine). Only the libraries those need are built. The crash test of the
# offsets file (a writer killed at random instants) runs in the normal suite only: under ASan a forked
# writer starts too slowly for the kills to land mid-write. So does the statistical benchmark test
# (200 solves against the CRLB): clang's -O1 arithmetic moves one multi-start trial of its fixed seed,
# and it checks estimator efficiency, not memory.
sanitize() {
  local dir=${SANITIZE_BUILD_DIR:-$here/build-sanitize}
  configure "$dir" -DCMAKE_CXX_COMPILER=clang++ -DNAOLOOP_FUZZ=ON
  cmake --build "$dir" -j "$jobs" --target naoloop_unit_tests naoloop_fuzz_targets
  ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$here/tests/fuzz/lsan.supp:print_suppressions=0 \
    ctest --test-dir "$dir" -j "$jobs" --output-on-failure --timeout 600 -LE 'integration|netns|dds' \
      -E '_NOT_BUILT$|^RobotOffsetsCrash\.|^Benchmark\.MonteCarloSpreadAgreesWithTheBound$'
  bash "$here/tests/fuzz/run_fuzz.sh" "$dir"
}

# The DDS tests use fixed domain ids on loopback: two runs of the suite on one machine would hear each
# other's robots (a service refuses a robot id already in use, and the test fails). A second run
# waits for the first; the lock ends with the process that holds it. It lives in /dev/shm, beside
# Fast DDS's shared-memory ports, so a run in a chroot that shares them shares the lock too.
wait_for_other_test_runs() {
  local lock=/dev/shm/naoloop-dds-tests.lock
  [ -d /dev/shm ] && [ -w /dev/shm ] || lock=${TMPDIR:-/tmp}/naoloop-dds-tests.lock
  exec 9>"$lock"
  if ! flock -n 9; then
    echo "setup: another naoloop test run on this machine holds $lock (the DDS tests share domain ids); waiting for it" >&2
    flock 9
  fi
}

cmd=${1:-}
[ $# -gt 0 ] && shift
case "$cmd" in
  deps) install_deps ;;
  build) install_deps; build; install_js_checkers ;;
  test)
    install_deps
    build
    install_js_checkers
    wait_for_other_test_runs
    ctest --test-dir "$build_dir" -j "$jobs" --output-on-failure --timeout 300 "$@"
    sanitize
    ;;
  demo)
    install_deps demo
    build naoloop_main_job
    "$build_dir/bin/naoloop" demo "$@"
    ;;
  *)
    sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | grep '^#' | sed 's/^# \{0,1\}//'
    [ -z "$cmd" ] || [ "$cmd" = -h ] || [ "$cmd" = --help ] || exit 2
    ;;
esac
