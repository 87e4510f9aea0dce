#!/usr/bin/env bash
# Installs the Khronos glTF Validator (the npm package gltf-validator, run with node) into
# the repository's git-ignored .cache/npm, for the test that validates every glTF the tests
# export. Node comes from Debian (nodejs) when the machine has none. Does nothing when the
# pinned version is there already.
# Usage: scripts/install-gltf-validator.sh [DIR]   (default: REPO/.cache/npm)
set -euo pipefail

version=2.0.0-dev.3.10
dir=${1:-$(cd "$(dirname "$0")/.." && pwd)/.cache/npm}
package="$dir/node_modules/gltf-validator/package.json"

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "install-gltf-validator: installing nodejs and npm" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi

if [ -f "$package" ] && grep -q "\"version\": \"$version\"" "$package"; then
  exit 0
fi
echo "install-gltf-validator: installing gltf-validator $version into $dir" >&2
mkdir -p "$dir"
npm install --prefix "$dir" --no-audit --no-fund --no-save --loglevel=error "gltf-validator@$version" >/dev/null
