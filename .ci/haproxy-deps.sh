#!/usr/bin/env bash
# The replicas test (tests/test_replicas.py) and bench/replicas.sh put 3 replicas behind Debian's haproxy (never a
# downloaded build): install it once.
set -euo pipefail
command -v haproxy >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq haproxy >/dev/null; }
haproxy -v | sed -n 1p  # sed reads it all: head would close the pipe early (SIGPIPE under pipefail)
