#!/usr/bin/env bash
# Type-check the one import package as it installs: mypy cannot follow setuptools' package-dir mapping
# (surfbridge.converters -> converters/, surfbridge.service -> service/), so lay the package out once more
# as symlinks in a temporary folder and check `-p surfbridge` there. Usage: .ci/mypy.sh [VENV_BIN]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "${1:-$root/.venv/bin}" && pwd)  # absolute: the check runs from the farm
farm=$(mktemp -d)
trap 'rm -rf "$farm"' EXIT
mkdir "$farm/surfbridge"
for f in "$root"/src/surfbridge/*; do ln -s "$f" "$farm/surfbridge/"; done
ln -s "$root/converters" "$farm/surfbridge/converters"
ln -s "$root/service" "$farm/surfbridge/service"
cd "$farm"
"$bin/mypy" --config-file "$root/pyproject.toml" -p surfbridge
