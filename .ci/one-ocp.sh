#!/usr/bin/env bash
# After `pip install -e ".[cadquery]"`: leave ONE OCP wheel in the environment. Usage: .ci/one-ocp.sh VENV_BIN
#
# build123d 0.11-0.13 require cadquery-ocp-novtk and cadquery 2.6-2.8 require cadquery-ocp; both wheels write
# site-packages/OCP/ (whichever pip installs last wins) and no released versions agree, so no pins can give one
# wheel (pyproject.toml, the cadquery extra). Keep cadquery-ocp, the superset with VTK that cadquery imports,
# remove cadquery-ocp-novtk, and reinstall cadquery-ocp's files that the removal deleted from the shared folder.
# `pip check` then reports build123d's unmet cadquery-ocp-novtk requirement; that is expected.
set -euo pipefail
bin=${1:-.venv-cq/bin}
ocp=$("$bin/python" -c 'from importlib.metadata import version; print(version("cadquery-ocp"))')
"$bin/pip" uninstall -q -y cadquery-ocp-novtk
"$bin/pip" install -q --no-deps --force-reinstall "cadquery-ocp==$ocp"
"$bin/python" - <<'PY'
from importlib import metadata

wheels = []
for name in ("cadquery-ocp", "cadquery-ocp-novtk"):
    try:
        wheels.append(f"{name} {metadata.version(name)}")
    except metadata.PackageNotFoundError:
        pass
assert len(wheels) == 1 and wheels[0].startswith("cadquery-ocp 7.9."), f"expected cadquery-ocp 7.9.x alone: {wheels}"
print("one OCP wheel:", wheels[0])
PY
