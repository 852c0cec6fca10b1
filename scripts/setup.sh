#!/usr/bin/env bash
# Idempotent set-up for a Debian 12 machine (as root): installs the missing packages, then configures
# and builds into ./build. Does nothing to the system when every package is already present.
#   bash scripts/setup.sh [--bench]   (or AFSMC_BENCH=1): also the benchmark targets (bench/) and the peer
#   baseline's python3-scipy (bench/scipy_baseline.py, bench/compare_scipy.py), which nothing else needs.
set -euo pipefail
cd "$(dirname "$0")/.."
bench="${AFSMC_BENCH:-0}"
for arg in "$@"; do
  case "$arg" in
    --bench) bench=1 ;;
    *) echo "setup: unknown argument $arg (known: --bench)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev coinor-libipopt-dev librapidcheck-dev catch2 libsundials-dev libboost-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libsleef-dev libflint-arb-dev libbenchmark-dev clang-format
)
[ "$bench" = "1" ] && packages+=(python3-scipy)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: need root to install packages (${missing[*]})" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
benchmarks=OFF  # the Google Benchmark targets: for --bench, and in CI so that they keep compiling
[ "$bench" = "1" ] || [ "${CI:-}" = "true" ] && benchmarks=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DAFSMC_WERROR="$werror" -DAFSMC_BUILD_BENCHMARKS="$benchmarks" >/dev/null
cmake --build build -j"$(nproc)"
