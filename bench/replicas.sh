#!/usr/bin/env bash
# 3 replicas behind HAProxy, one killed under load (bench/replicas.py): installs haproxy when missing, then runs.
set -euo pipefail
cd "$(dirname "$0")/.."
.ci/haproxy-deps.sh
exec .venv/bin/python bench/replicas.py "$@"
