# Shared by the bridge script tests: start `tentou bridge` on a free loopback port, wait (bounded)
# for its "listening" line, and kill it on exit. Source it, then call bridge_start ARGS...
# Sets BRIDGE_PORT and BRIDGE_PID; the trap removes the server and the temp folder.
BRIDGE_TMP=$(mktemp -d)
BRIDGE_PID=""
bridge_cleanup() {
    if [ -n "$BRIDGE_PID" ]; then
        kill "$BRIDGE_PID" 2>/dev/null
        i=0
        while kill -0 "$BRIDGE_PID" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
        kill -9 "$BRIDGE_PID" 2>/dev/null
    fi
    rm -rf "$BRIDGE_TMP"
}
trap bridge_cleanup EXIT INT TERM

bridge_start() {
    "$B/bin/tentou" bridge "$@" --bind 127.0.0.1 --port 0 >"$BRIDGE_TMP/out" 2>"$BRIDGE_TMP/err" &
    BRIDGE_PID=$!
    i=0
    while [ $i -lt 100 ]; do
        BRIDGE_PORT=$(sed -n 's/.*listening on ws:\/\/127\.0\.0\.1:\([0-9]*\).*/\1/p' "$BRIDGE_TMP/out" 2>/dev/null)
        [ -n "$BRIDGE_PORT" ] && return 0
        kill -0 "$BRIDGE_PID" 2>/dev/null || break
        sleep 0.1
        i=$((i + 1))
    done
    echo "bridge did not start:"; cat "$BRIDGE_TMP/err"
    return 1
}
