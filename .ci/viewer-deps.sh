#!/usr/bin/env bash
# The viewer's end-to-end tests drive Debian's chromium (never a downloaded browser): install it once.
set -euo pipefail
command -v chromium >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; }
chromium --version
