#!/usr/bin/env bash
# Installs every Debian package shadecheck needs to build, test and run. Safe to run twice:
# apt-get skips what is already installed. Run as root (or through sudo).
set -euo pipefail

packages=(
    # toolchain, and the formatter of the sources (tests/cmake/check_format.cmake)
    build-essential cmake pkg-config git clang-format-14
    # the sanitizer build (preset sanitize): Clang, its sanitizer runtimes, llvm-symbolizer
    clang libclang-rt-14-dev llvm-14
    # libraries the code links
    libosmesa6-dev libegl-dev libgl1-mesa-dri libglm-dev
    libvulkan-dev mesa-vulkan-drivers glslc glslang-tools spirv-tools vulkan-tools
    vulkan-validationlayers
    libpng-dev libdeflate-dev libopenexr-dev zlib1g-dev
    # an independent decoder of the PNG and EXR files, in tests (test_image_io_oiio)
    libopenimageio-dev openimageio-tools
    libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
    libre2-dev libssl-dev
    # tests and benchmarks
    libgtest-dev libgmock-dev libbenchmark-dev
    # the browser test of the HTML report (tests/reports/test_browser_report.cpp)
    chromium
)

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages present"
    exit 0
fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
