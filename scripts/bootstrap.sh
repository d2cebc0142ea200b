#!/usr/bin/env bash
# Rayster's two entry points on a fresh Debian 12 machine (README.md):
#
#   scripts/bootstrap.sh run    install what is missing, build, render the built-in default
#                               scene both ways and compare (report in rayster-out/compare/)
#   scripts/bootstrap.sh test   install what is missing, build, run every test (ctest)
#   scripts/bootstrap.sh fuzz   build the libFuzzer harnesses (fuzz/, clang) and run each for
#                               RAYSTER_FUZZ_SECONDS (default 60); fails on a crash or a hang
#
# Only Debian packages are fetched (apt-get, skipped when everything is present); the build
# itself downloads nothing. Set RAYSTER_PRESET=debug|asan to build another preset, and
# RAYSTER_TEST_EXCLUDE=REGEX to leave tests out by name.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
mode="${1:-}"
preset="${RAYSTER_PRESET:-release}"

packages=(
  cmake ninja-build g++ binutils pkg-config clang-format
  libembree-dev libtbb-dev libglm-dev libopenimageio-dev openimageio-tools catch2
  nlohmann-json3-dev libtinyobjloader-dev libcli11-dev libfmt-dev
  fonts-dejavu-core
  libosmesa6-dev
  python3-matplotlib python3-openimageio python3-jsonschema
  dpkg-dev file
  libcpp-httplib-dev chromium
)

install_missing_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "== installing Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The browser tests (tests/browser/, ctest label "browser"): Playwright from the npm registry,
# pinned by tests/browser/package-lock.json, driving Debian's chromium (never Playwright's own
# browser download). Debian 12's nodejs (18) and npm are separate packages; an image that
# already has a Node with npm inside must not get Debian's npm (it conflicts), so they are
# installed only when there is no npm command.
install_browser_tests() {
  if ! command -v npm >/dev/null 2>&1; then
    packages=(nodejs npm)
    install_missing_packages
  fi
  if [ ! -d tests/browser/node_modules/@playwright/test ]; then
    echo "== installing the browser tests' npm packages (tests/browser/package-lock.json)"
    (cd tests/browser && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
  fi
}

build() {
  echo "== configuring and building (preset $preset)"
  # CI builds with -Werror (RAYSTER_WERROR); a local build only warns.
  local werror=()
  [ -n "${CI:-}" ] && werror=(-DRAYSTER_WERROR=ON)
  cmake --preset "$preset" "${werror[@]}" >/dev/null
  cmake --build --preset "$preset" -j "$(nproc)"
}

fuzz_packages=(clang libclang-rt-14-dev)

run_fuzzers() {
  packages=("${packages[@]}" "${fuzz_packages[@]}")
  install_missing_packages
  echo "== configuring and building the fuzzers (preset fuzz)"
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j "$(nproc)"
  local seconds="${RAYSTER_FUZZ_SECONDS:-60}" dir="build/fuzz/fuzz" failed=0
  for corpus in fuzz/corpus/*/; do
    local name
    name="fuzz_$(basename "$corpus")"
    # The committed seeds stay as they are: the run grows a copy of them.
    local work="build/fuzz/run/$name"
    rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
    cp "$corpus"* "$work/corpus/"
    echo "== $name for ${seconds} s"
    if ! "$dir/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
        -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" \
        >"$work/log.txt" 2>&1; then
      echo "!! $name found a problem (log: $work/log.txt, input: $work/artifacts/):"
      grep -E "ERROR|SUMMARY|not an InputError|runtime error" "$work/log.txt" | head -5
      failed=1
    else
      grep -E "^stat::number_of_executed_units" "$work/log.txt" | sed "s/^/   /"
    fi
  done
  return "$failed"
}

case "$mode" in
  run)
    install_missing_packages
    build
    bin="build/$preset/rayster"
    out="rayster-out"
    mkdir -p "$out"
    echo "== the built-in default scene"
    "$bin" info
    echo "== rendering it both ways (ray casting, z-buffer rasterization) and comparing"
    "$bin" compare --out "$out/compare"
    ;;
  test)
    install_missing_packages
    install_browser_tests
    build
    # RAYSTER_TEST_EXCLUDE: a regular expression of test names to leave out (ctest -E), for
    # CI's sanitizer run (.ci/run); unset, every test runs.
    if [ -n "${RAYSTER_TEST_EXCLUDE:-}" ]; then
      echo "== running every test but those matching: $RAYSTER_TEST_EXCLUDE"
      ctest --preset "$preset" -E "$RAYSTER_TEST_EXCLUDE"
    else
      echo "== running every test"
      ctest --preset "$preset"
    fi
    ;;
  fuzz)
    run_fuzzers
    ;;
  *)
    echo "usage: scripts/bootstrap.sh run|test|fuzz" >&2
    exit 2
    ;;
esac
