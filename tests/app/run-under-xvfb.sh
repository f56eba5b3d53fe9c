#!/bin/sh
# Runs a GUI test under a private X server (xvfb-run), or on the current display when there is
# no xvfb-run; exits 77 (ctest: skipped) when neither exists.
if command -v xvfb-run >/dev/null 2>&1; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
elif [ -n "$DISPLAY" ]; then
  exec "$@"
fi
echo "skipping: neither xvfb-run nor a display is available"
exit 77
