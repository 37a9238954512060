#!/bin/sh
# RFC 6455 and handshake rules against the running bridge, with raw sockets (Python stdlib).
B=${B:-build}
PY=$(command -v python3)
if [ -z "$PY" ]; then
    echo "skip: python3 is not installed"
    exit 77
fi
# an --allow-origin that is not an origin is refused at the start, never silently matched
msg=$(timeout 20 "$B/bin/tentou" bridge models/humanoid.yaml --port 0 --allow-origin 'https://app.foxglove.dev/' 2>&1) \
    && { echo "FAIL: a malformed --allow-origin was accepted"; exit 1; }
echo "$msg" | grep -q "is not scheme://host\[:port\]" || { echo "FAIL: no reason for the refusal: $msg"; exit 1; }
. test/bridge/common.sh
bridge_start models/humanoid.yaml --lockstep --max-clients 3 \
    --allow-origin https://app.foxglove.dev || exit 1
timeout 120 "$PY" test/bridge/raw_ws.py "$BRIDGE_PORT" 3
