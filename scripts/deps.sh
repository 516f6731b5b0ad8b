#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds and tests with, if any
# are missing. Uses apt-get (through sudo when not root) and says so first.
set -euo pipefail

packages=(
    build-essential cmake pkg-config
    libglm-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
    # tinygltf (header only, as upstream ships it): glTF in src/core/formats
    libtinygltf-dev
    libglfw3-dev libosmesa6-dev libstb-dev zlib1g-dev libimgui-dev python3-glad
    # FFmpeg's libraries, for render's .mp4 and .mkv and their sound (src/video)
    libavformat-dev libavcodec-dev libswscale-dev libavutil-dev libswresample-dev
    # assimp: the peer of bench/bench_bvh.cpp's BVH load
    libassimp-dev
    # tinygltf: the glTF 2.0 reader of the core (header only, as we use it)
    libtinygltf-dev
    xvfb xdotool imagemagick clang-format clang libclang-rt-14-dev
)
# node and npm, for three.js in the tests: the machine's own when it has
# them, Debian's otherwise.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
    packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "deps: all ${#packages[@]} Debian packages are installed."
    exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then
    sudo=(sudo)
fi
echo "deps: installing missing Debian packages with apt-get: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
