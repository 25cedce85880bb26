#!/bin/sh
# Runs a command under an X server of its own: Xvfb picks a free display number itself
# (-displayfd) and says which when it is ready, so two runs at once cannot race for the same
# number as `xvfb-run -a` can. -noreset: by default an X server resets when its last client
# disconnects, and pvpython connects, probes OpenGL, disconnects and connects again; under
# load its second connection met the reset ("bad X server connection", CI at stop 28 with
# xvfb-run; here, with two busy cores, 1 of 6 runs failed without it and 14 of 14 passed with it).
# Usage: run_in_xvfb.sh COMMAND [ARGS...]; exits with the command's status.
set -eu
number_file=$(mktemp)
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$number_file" 2>"$number_file.log" &
server=$!
trap 'kill "$server" 2>/dev/null || true; rm -f "$number_file" "$number_file.log"' EXIT
waited=0
# The number is written (with a newline) only once the server accepts connections.
until grep -q '^[0-9][0-9]*$' "$number_file"; do
  if ! kill -0 "$server" 2>/dev/null || [ "$waited" -ge 300 ]; then
    echo "run_in_xvfb.sh: Xvfb did not start:" >&2
    cat "$number_file.log" >&2
    exit 1
  fi
  sleep 0.1
  waited=$((waited + 1))
done
status=0
DISPLAY=":$(cat "$number_file")" "$@" || status=$?
exit "$status"
