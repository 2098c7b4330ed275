#!/usr/bin/env bash
# Runs a command with an X display: the current one, or a virtual one from xvfb-run when there
# is none (CI, ssh). Real windows are needed: this VTK renders through GLX only.
set -euo pipefail
# Force GLX for Qt: with EGL this VTK's GLEW fails (DESIGN.md, platform facts).
export QT_QPA_PLATFORM=xcb QT_XCB_GL_INTEGRATION=xcb_glx
if [ -n "${DISPLAY:-}" ]; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1600x1000x24 +extension GLX +render -noreset" "$@"
