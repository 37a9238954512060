#!/bin/sh
# The bridge driven by roslibpy (the Python rosbridge client): rates, commands, lockstep and
# every service. Skips when roslibpy is not installed in .venv (scripts/setup.sh installs it).
B=${B:-build}
PY=.venv/bin/python
if ! [ -x "$PY" ] || ! "$PY" -c 'import roslibpy' 2>/dev/null; then
    echo "skip: roslibpy is not installed in .venv (run scripts/setup.sh)"
    exit 77
fi
. test/bridge/common.sh
bridge_start models/scenarios/paper-push.yaml || exit 1
timeout 120 "$PY" test/bridge/roslibpy_client.py "$BRIDGE_PORT" models/humanoid.yaml
