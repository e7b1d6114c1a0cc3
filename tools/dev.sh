#!/usr/bin/env bash
# rtr developer entry point.
#   tools/dev.sh demo   install what is missing, build (Release), render the default scene to out/default.png
#   tools/dev.sh test   the same set-up, then the whole test suite through ctest
#   tools/dev.sh test --sanitize [--ci] [ctest args]
#                       the same in build-asan/, built with ASan + UBSan (RTR_SANITIZE=ON); --ci builds and
#                       runs only what CI's sanitizer step covers (see sanitize_ci below)
#   tools/dev.sh build  set-up and build only
#   tools/dev.sh fuzz NAME SECONDS   run one libFuzzer harness (tools/fuzz.sh; clang-14 build in build-fuzz/)
#   tools/dev.sh fuzz list           the harness names
# Each step skips what is already done: packages already installed, an existing build tree, an
# up-to-date build (ninja's own no-op).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build"
cd "$root"

say() { printf 'dev.sh: %s\n' "$*"; }

# --- packages -------------------------------------------------------------------------------
ensure_packages() {
  local wanted missing=()
  wanted=$(grep -vE '^\s*(#|$)' "$root/tools/debian-packages.txt")
  for p in $wanted; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    say "packages: all $(echo "$wanted" | wc -w) present"
    return
  fi
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { say "need root or sudo to install: ${missing[*]}"; exit 1; }
    sudo="sudo"
  fi
  say "installing ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# --- environment ----------------------------------------------------------------------------
# The Vulkan loader and Mesa complain on stderr when XDG_RUNTIME_DIR is unset; give them a private one.
ensure_runtime_dir() {
  if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -d "${XDG_RUNTIME_DIR}" ]; then
    export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/rtr-runtime-$(id -u)"
  fi
  mkdir -p "$XDG_RUNTIME_DIR"
  chmod 700 "$XDG_RUNTIME_DIR"
}

# --- build ----------------------------------------------------------------------------------
# ccache (when installed) keeps rebuilds after a branch switch or a fresh clone short. base_dir makes
# the cached commands independent of where the clone lives; RTR_NO_CCACHE=1 builds without it.
ensure_build() {
  local launcher=()
  if [ -z "${RTR_NO_CCACHE:-}" ] && command -v ccache >/dev/null; then
    export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
    # The test executables use precompiled headers; ccache caches their users only with this sloppiness.
    export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-pch_defines,time_macros}"
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  if [ ! -f "$build/build.ninja" ]; then
    say "configuring (Release) in build/"
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
  fi
  say "building"
  cmake --build "$build" --parallel "$(nproc)"
}

setup() {
  ensure_packages
  ensure_runtime_dir
  ensure_build
}

# --- sanitizer build (docs/reliability.md, "Sanitizers") --------------------------------------------
asan_build="$root/build-asan"
# CI's sanitizer step: the loaders' (tests/scene, tests/core), the reference's, the CLI's bad-input tests
# and the fuzz corpus replays, selected by ctest name prefix (folder name + dot), and the one build target
# (tests/CMakeLists.txt, rtr_sanitize_ci) that holds exactly the binaries they run.
sanitize_ci_regex='^(scene|core|reference)\.|^cli\..*(BadInput|TextureInput|DiffCli)|^fuzz\.replay\.'

ensure_asan_build() { # $1: target to build
  if [ ! -f "$asan_build/build.ninja" ]; then
    say "configuring (RelWithDebInfo, RTR_SANITIZE=ON) in build-asan/"
    cmake -S "$root" -B "$asan_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRTR_SANITIZE=ON
  fi
  say "building ${1} in build-asan/"
  cmake --build "$asan_build" --parallel "$(nproc)" --target "$1"
}

# The run-time options (tools/sanitizers/options.env, also set on every ctest entry by tests/CMakeLists.txt)
# exported here too, so ctest's test discovery and any entry registered without that environment use them.
export_sanitizer_options() {
  local line
  while IFS= read -r line; do
    case "$line" in [A-Z]*=*) export "${line//@DIR@/$root/tools/sanitizers}" ;; esac
  done <"$root/tools/sanitizers/options.env"
}

test_sanitize() {
  local ci=0
  if [ "${1:-}" = "--ci" ]; then ci=1; shift; fi
  ensure_packages
  ensure_runtime_dir
  export_sanitizer_options
  if [ $ci -eq 1 ]; then
    ensure_asan_build rtr_sanitize_ci
    ctest --test-dir "$asan_build" --output-on-failure --parallel "$(nproc)" -R "$sanitize_ci_regex" "$@"
  else
    ensure_asan_build all
    ctest --test-dir "$asan_build" --output-on-failure --parallel "$(nproc)" "$@"
  fi
}

cmd=${1:-help}
shift || true
case "$cmd" in
  demo)
    setup
    mkdir -p "$root/out"
    start=$(date +%s.%N)
    "$build/rtr" render "$root/assets/scenes/default.json" -o "$root/out/default.png" --verbose "$@"
    end=$(date +%s.%N)
    say "wrote $root/out/default.png in $(awk "BEGIN{printf \"%.2f\", $end-$start}") s"
    ;;
  test)
    if [ "${1:-}" = "--sanitize" ]; then
      shift
      test_sanitize "$@"
      exit
    fi
    setup
    # Tests always run with validation on; each test asserts zero validation messages itself.
    ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" "$@"
    ;;
  build)
    setup
    ;;
  fuzz)
    # The fuzz build is its own tree (build-fuzz/, clang-14); fuzz.sh installs clang if it is missing.
    [ "${1:-}" = list ] || ensure_packages
    exec "$root/tools/fuzz.sh" "$@"
    ;;
  *)
    echo "usage: tools/dev.sh demo|build|test [--sanitize [--ci]] [ctest args] | fuzz NAME SECONDS | fuzz list" >&2
    exit 2
    ;;
esac
