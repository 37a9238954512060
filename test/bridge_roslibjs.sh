#!/bin/sh
# The bridge driven by roslibjs on Node. Skips when node or the npm package roslib (test/node,
# installed by scripts/setup.sh) is missing.
B=${B:-build}
if ! command -v node >/dev/null 2>&1; then
    echo "skip: node is not installed"
    exit 77
fi
if ! [ -f test/node/node_modules/roslib/package.json ]; then
    echo "skip: roslib is not installed in test/node (run scripts/setup.sh, or npm install there)"
    exit 77
fi
. test/bridge/common.sh
bridge_start models/scenarios/paper-push.yaml || exit 1
timeout 90 node test/bridge/roslibjs_client.js "$BRIDGE_PORT" test/node/node_modules
