#!/usr/bin/env bash
# Installs the Debian packages Sextant needs that this machine lacks.
# Safe to run again: packages already installed are skipped, and apt is not
# touched at all when nothing is missing.
#
#   toolchain/bootstrap.sh            host build: compiler, CMake, Eigen, doctest, CLI11, JSON
#   toolchain/bootstrap.sh --cross    also the aarch64 and Cortex-M7 cross toolchains and qemu
#   toolchain/bootstrap.sh --fuzz     also clang with libFuzzer
#   toolchain/bootstrap.sh --test     also what the test scripts use (python3 reads their JSON;
#                                     clang-format and clang-tidy for toolchain/lint.sh)
set -euo pipefail

packages=(g++ make cmake libeigen3-dev doctest-dev libcli11-dev nlohmann-json3-dev)
for arg in "$@"; do
  case "$arg" in
    --cross) packages+=(g++-aarch64-linux-gnu gcc-arm-none-eabi binutils-arm-none-eabi
                        libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-user qemu-system-arm) ;;
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    --test) packages+=(python3 clang-format clang-tidy) ;;
    *) echo "bootstrap.sh: unknown option '$arg' (accepted: --cross, --fuzz, --test)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "bootstrap: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
