#!/bin/sh
# RFC 6455 and handshake rules against the running bridge, with raw sockets (Python stdlib).
B=${B:-build}
PY=$(command -v python3)
if [ -z "$PY" ]; then
    echo "skip: python3 is not installed"
    exit 77
fi
. test/bridge/common.sh
bridge_start models/humanoid.yaml --lockstep --max-clients 3 \
    --allow-origin https://app.foxglove.dev || exit 1
timeout 120 "$PY" test/bridge/raw_ws.py "$BRIDGE_PORT" 3
