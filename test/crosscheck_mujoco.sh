#!/bin/sh
# tentou against MuJoCo (test/crosscheck/run.sh)
exec sh test/crosscheck/run.sh mujoco
