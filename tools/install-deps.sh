#!/usr/bin/env bash
# Installs wmrnav's Debian 12 build and run dependencies that are missing. Idempotent: when all
# packages are present it only runs dpkg-query and returns in well under a second.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ccache
  libompl-dev libboost-filesystem-dev libboost-serialization-dev libboost-system-dev libode-dev
  libfcl-dev libccd-dev libeigen3-dev libgtest-dev googletest libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libpugixml-dev libstb-dev libpng-dev libcairo2-dev
  libfuzzylite-dev libgif-dev pybind11-dev ompl-demos sqlite3
  python3 python3-matplotlib python3-numpy python3-pytest python3-dev python3-pybind11
  chromium slurm-wlm munge
  # sanitizer stage (tools/sanitize.sh): clang, its ASan/UBSan/TSan/libFuzzer runtimes, the symbolizer
  clang-14 libclang-rt-14-dev llvm-14
  # tools/fuzz.sh: /usr/bin/time (the CPU seconds of each fuzz run)
  time
)

missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "wmrnav: installing missing packages: ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
