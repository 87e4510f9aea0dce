#!/usr/bin/env bash
# Installs the Debian packages Marionette needs, and nothing else.
# Usage: scripts/install-deps.sh [build|test|asan|fuzz]   (each set includes the ones before it)
# Only packages that are missing are installed, so a warm machine pays nothing.
set -euo pipefail

want=${1:-build}
build_pkgs=(build-essential cmake ninja-build pkg-config
  libeigen3-dev libglfw3-dev libimgui-dev libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  libstb-dev libcli11-dev libtinygltf-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libassimp-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libplplot-dev plplot-driver-cairo libsuitesparse-dev)
test_pkgs=(xvfb xauth xdotool x11-utils imagemagick ffmpeg)
asan_pkgs=(clang libclang-rt-14-dev)

pkgs=("${build_pkgs[@]}")
case "$want" in
  build) ;;
  test) pkgs+=("${test_pkgs[@]}") ;;
  asan|fuzz) pkgs+=("${test_pkgs[@]}" "${asan_pkgs[@]}") ;;
  *) echo "install-deps: unknown set '$want' (build, test, asan, fuzz)" >&2; exit 2 ;;
esac

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The tests also run the Khronos glTF Validator: node and an npm package, not a Debian one.
case "$want" in test|asan|fuzz) "$(dirname "$0")/install-gltf-validator.sh" ;; esac
