#!/usr/bin/env bash
# `make run`: opens the viewer on the built-in character, or, on a machine with no
# display, renders it to a PNG and says where it is.
set -euo pipefail
# (grep without -q: it reads the whole help, so `marionette --help` never dies of SIGPIPE,
# which pipefail would report as a failed check once the help outgrows the pipe.)
bin=$1
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && "$bin" --help 2>/dev/null | grep '^ *view' >/dev/null; then
  exec "$bin" view
fi
if "$bin" --help 2>/dev/null | grep '^ *render' >/dev/null; then
  out=${TMPDIR:-/tmp}/marionette-humanoid.png
  "$bin" render humanoid -o "$out"
  echo "no display: rendered the built-in character to $out (marionette render --help for more)"
  exit 0
fi
# Until the viewer exists: show what the built-in character is.
exec "$bin" info humanoid
