#!/usr/bin/env bash
# Bounded fuzzing of the live service (loopback only): schemathesis against the committed
# openapi/openapi.json; any 5xx fails the run. Usage: .ci/fuzz.sh VENV_BIN [MAX_EXAMPLES]
set -euo pipefail
bin=${1:-.venv/bin}
examples=${2:-15}
port=8799
SURFBRIDGE_WORKERS=2 "$bin/surfbridge" serve --host 127.0.0.1 --port "$port" --log-level warning > /tmp/surfbridge-fuzz-server.log 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true' EXIT
for _ in $(seq 1 120); do
  if "$bin/python" -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/healthz', timeout=1)" 2>/dev/null; then
    break
  fi
  sleep 0.5
done
# the fuzzing phase only (the coverage phase of this schema is very large), deterministic for a seed
# the JSON Lines bodies of /v1/batch are written by .ci/fuzz_hooks.py (schemathesis has no serializer for them)
SCHEMATHESIS_HOOKS=fuzz_hooks PYTHONPATH="$(dirname "$0")${PYTHONPATH:+:$PYTHONPATH}" \
timeout 600 "$bin/schemathesis" run openapi/openapi.json --url "http://127.0.0.1:$port" \
  --max-examples "$examples" --checks not_a_server_error --workers 2 --request-timeout 120 \
  --phases fuzzing --seed 20261213 --generation-deterministic
