#!/usr/bin/env bash
# The viewer's end-to-end tests drive Debian's chromium (never a downloaded browser): install it once.
set -euo pipefail
command -v chromium >/dev/null || { apt-get update && apt-get install -y chromium; }
chromium --version
