#!/usr/bin/env bash
# Runs one libFuzzer harness of tests/fuzz (docs/reliability.md "Fuzzing").
#   tools/fuzz.sh list             the harness names
#   tools/fuzz.sh NAME SECONDS     configure build-fuzz with clang-14 if needed (RTR_FUZZ=ON), build
#                                  rtr_fuzz_NAME, fuzz a copy of tests/fuzz/corpus/NAME for SECONDS, print
#                                  the figures; new corpus entries stay in build-fuzz/corpus/NAME and
#                                  crashing inputs in build-fuzz/findings/NAME (nothing is committed for you)
#   tools/fuzz.sh merge NAME       minimise build-fuzz/corpus/NAME into tests/fuzz/corpus/NAME (-merge=1)
# One fuzzer process, one job (-jobs=1 is libFuzzer's default for a plain run). Limits: 2 GiB RSS, 10 s per
# input, inputs up to 64 KiB (the texture and glTF harnesses 256 KiB). Environment: FUZZ_ARGS adds libFuzzer
# options; FUZZ_SKIP_BUILD=1 runs the harness as built (e.g. while another build of build-fuzz runs).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-fuzz"
say() { printf 'fuzz.sh: %s\n' "$*"; }

names() { sed -n 's/^rtr_add_fuzz_harness(\([a-z_]*\) .*/\1/p' "$root/tests/fuzz/CMakeLists.txt"; }

ensure_tools() {
  local missing=()
  for p in clang-14 libclang-rt-14-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { say "need root or sudo to install: ${missing[*]}"; exit 1; }
    sudo="sudo"
  fi
  say "installing ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

ensure_build() {
  local name=$1
  if [ ! -f "$build/build.ninja" ]; then
    say "configuring (clang-14, RTR_FUZZ=ON) in build-fuzz/"
    local launcher=()
    command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
      -DRTR_FUZZ=ON "${launcher[@]}"
  fi
  say "building rtr_fuzz_$name"
  cmake --build "$build" --parallel "$(nproc)" --target "rtr_fuzz_$name"
}

max_len() {
  case "$1" in
    texture | gltf | glb) echo 262144 ;;
    *) echo 65536 ;;
  esac
}

dict_for() {
  case "$1" in
    scene_json | effect_json) echo "$root/tests/fuzz/dict/scene.dict" ;;
    gltf | glb) echo "$root/tests/fuzz/dict/gltf.dict" ;;
    multipass) echo "$root/tests/fuzz/dict/multipass.dict" ;;
    shadertoy) echo "$root/tests/fuzz/dict/glsl.dict" ;;
  esac
}

# CPU seconds (user + system) of this shell's finished children, from bash's `times` (run in this shell,
# not in a pipe's subshell, which has no children of its own).
child_cpu() {
  local f
  f=$(mktemp)
  times >"$f"
  sed -n 2p "$f" | awk '{ t = 0; for (i = 1; i <= 2; i++) { split($i, a, /[ms]/); t += a[1] * 60 + a[2] } print t }'
  rm -f "$f"
}

check_name() {
  names | grep -qx "$1" || { say "unknown harness '$1' (tools/dev.sh fuzz list)"; exit 2; }
}

run() {
  local name=$1 seconds=$2
  check_name "$name"
  [[ "$seconds" =~ ^[0-9]+$ ]] || { say "SECONDS must be a whole number, not '$seconds'"; exit 2; }
  ensure_tools
  [ "${FUZZ_SKIP_BUILD:-0}" = 1 ] || ensure_build "$name"
  local corpus="$build/corpus/$name" findings="$build/findings/$name" log="$build/findings/$name.log"
  mkdir -p "$corpus" "$findings"
  cp -n "$root/tests/fuzz/corpus/$name/"* "$corpus/" 2>/dev/null || true
  local dict=() d
  d=$(dict_for "$name")
  [ -n "$d" ] && dict=("-dict=$d")
  say "fuzzing $name for $seconds s (corpus $corpus, findings $findings, log $log)"
  local start end status cpu0 cpu1
  start=$(date +%s)
  child_cpu >"$build/findings/.cpu0"; cpu0=$(cat "$build/findings/.cpu0")
  # detect_leaks stays on (libFuzzer's default under ASan); malloc_limit_mb defaults to rss_limit_mb.
  set +e
  "$build/fuzz/rtr_fuzz_$name" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -max_len="$(max_len "$name")" -print_final_stats=1 -artifact_prefix="$findings/" "${dict[@]}" \
    ${FUZZ_ARGS:-} "$corpus" 2>&1 | tee "$log" | grep -E '^#[0-9]+.*(INITED|DONE|pulse)|^stat::|ERROR|SUMMARY|fuzz:'
  status=${PIPESTATUS[0]}
  set -e
  child_cpu >"$build/findings/.cpu1"; cpu1=$(cat "$build/findings/.cpu1")
  end=$(date +%s)
  local execs cov ft
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  say "$name: $((end - start)) s wall, $(awk "BEGIN{printf \"%.1f\", ($cpu1 - $cpu0) / 60}") CPU-minutes," \
    "${execs:-?} executions, cov ${cov:-?}, ft ${ft:-?}, corpus $(ls "$corpus" | wc -l) files," \
    "findings $(ls "$findings" | wc -l), exit $status"
  return "$status"
}

merge() {
  local name=$1
  check_name "$name"
  [ "${FUZZ_SKIP_BUILD:-0}" = 1 ] || ensure_build "$name"
  local out="$root/tests/fuzz/corpus/$name" tmp
  tmp=$(mktemp -d)
  # -merge=1 keeps a small set of inputs (smallest first) that reaches every feature of the union;
  # -use_counters=0 makes the features coverage edges only (not hit counts), which keeps the committed
  # corpus to a few hundred files.
  "$build/fuzz/rtr_fuzz_$name" -merge=1 -use_counters=0 -rss_limit_mb=2048 -timeout=10 -max_len="$(max_len "$name")" \
    "$tmp" "$out" "$build/corpus/$name"
  # Inputs that found bugs (bug-*) are kept whatever the merge says, and so are the files unit tests read
  # (rgb8_bmp: tests/core/bmp_check_test.cpp).
  find "$out" -maxdepth 1 -type f ! -name 'bug-*' ! -name 'rgb8_bmp' -delete
  cp -n "$tmp"/* "$out/" 2>/dev/null || true
  # libFuzzer names merged inputs by their SHA-1: drop the copies of the bug-* inputs.
  for f in "$out"/bug-*; do
    [ -f "$f" ] && rm -f "$out/$(sha1sum "$f" | cut -d' ' -f1)"
  done
  rm -rf "$tmp"
  say "$name: $(ls "$out" | wc -l) files, $(du -sh "$out" | cut -f1) in tests/fuzz/corpus/$name"
}

case "${1:-}" in
  list) names ;;
  merge) merge "${2:?usage: tools/fuzz.sh merge NAME}" ;;
  "" | -h | --help) echo "usage: tools/fuzz.sh list | NAME SECONDS | merge NAME" >&2; exit 2 ;;
  *) run "$1" "${2:?usage: tools/fuzz.sh NAME SECONDS}" ;;
esac
