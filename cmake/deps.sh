#!/usr/bin/env bash
# Install the Debian 12 packages auvlos needs, only those that are missing (idempotent).
# Usage: cmake/deps.sh [--missing] GROUP...   groups: build plots python test firmware slurm all
#   --missing  install nothing: print the groups' packages that are not installed (one line,
#              empty when none is missing; cmake/check.sh: which skipped tests are allowed)
#   build     compiler, CMake, Ninja, Eigen, Boost (odeint), yaml-cpp, CLI11, nlohmann/json, Catch2,
#             Google Benchmark
#   plots     Debian's python3 with matplotlib, for the PNG figures; three.js and dygraphs, which
#             the interactive page view.html inlines (apps/view/auvview.py)
#   python    pybind11, Python headers, NumPy, pytest, matplotlib: the module `auvlos` (python/)
#   test      clang (fuzzers, clang-tidy), cppcheck, sanitizer runtimes; chromium, in which the
#             page tests open view.html headless (tests/view/)
#   firmware  arm-none-eabi cross toolchain, newlib, qemu-system-arm
#   slurm     Slurm (slurmctld, slurmd, client commands) and MUNGE: the single-node cluster
#             the campaign test starts (tests/campaign/check_slurm.py, docs/slurm.md)
set -euo pipefail

declare -A GROUP=(
  [build]="cmake ninja-build make g++ libeigen3-dev libboost-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev catch2 libbenchmark-dev"
  [plots]="python3 python3-matplotlib python3-numpy python3-yaml libjs-three libjs-dygraphs"
  [python]="pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-matplotlib"
  [test]="clang clang-tidy cppcheck libclang-rt-14-dev chromium"
  [firmware]="gcc-arm-none-eabi binutils-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm"
  [slurm]="slurmctld slurmd slurm-client munge"
)

list_missing=0
if [ "${1:-}" = --missing ]; then
  list_missing=1
  shift
fi
wanted=()
for g in "$@"; do
  if [ "$g" = all ]; then
    for k in build plots python test firmware slurm; do wanted+=(${GROUP[$k]}); done
  elif [ -n "${GROUP[$g]:-}" ]; then
    wanted+=(${GROUP[$g]})
  else
    echo "deps.sh: unknown group '$g' (build plots python test firmware slurm all)" >&2
    exit 2
  fi
done

missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "$list_missing" = 1 ]; then
  echo "${missing[*]}"
  exit 0
fi
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "deps.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}" >/dev/null
