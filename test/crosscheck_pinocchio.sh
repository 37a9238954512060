#!/bin/sh
# tentou against Pinocchio (test/crosscheck/run.sh)
exec sh test/crosscheck/run.sh pinocchio
