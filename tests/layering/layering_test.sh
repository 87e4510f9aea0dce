#!/usr/bin/env bash
# The layers may use only the layers below them (docs/architecture.md):
#   core  <- render <- app <- cli          (cli may use all three)
# core knows no GL, no window and no ImGui; render knows no window; and the SIMD kernels'
# internal headers (core/skinning/kernels/) are used by the skinning module alone.
set -u
src=${1:?usage: layering_test.sh SRC_DIR}
fails=0
# forbid DIR REGEX WHY: no file under DIR includes a header matching REGEX.
forbid() {
  local hits
  hits=$(grep -rEn "^#include [<\"]($2)" "$src/$1" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "FAIL: $1 $3:"
    echo "$hits"
    fails=$((fails + 1))
  fi
}
forbid core 'render/|app/|cli/|epoxy|GL/|GLFW|EGL|imgui' "must not use GL, a window, or the layers above it"
forbid render 'app/|cli/|GLFW|imgui' "must not use the window or the layers above it"
forbid app 'cli/' "must not use the command line"
forbid video 'render/|app/|cli/|epoxy|GL/|GLFW|EGL|imgui' "must not use GL, a window, or the layers above it"
# Kernel internals: only src/core/skinning's own files may include them.
hits=$(grep -rEln '^#include "core/skinning/kernels/' "$src" | grep -v "^$src/core/skinning/")
if [ -n "$hits" ]; then
  echo "FAIL: the kernels' internal headers are included outside core/skinning: $hits"
  fails=$((fails + 1))
fi
# No public header of the skinning module exposes them either.
hits=$(grep -lE '^#include "core/skinning/kernels/' "$src"/core/skinning/*.hpp 2>/dev/null)
if [ -n "$hits" ]; then
  echo "FAIL: public skinning headers include kernel internals: $hits"
  fails=$((fails + 1))
fi
[ $fails -eq 0 ] && echo "layering: core < render < app < cli holds"
[ $fails -eq 0 ]
