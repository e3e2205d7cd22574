#!/usr/bin/env bash
# Installs what is needed, builds (release, build/), starts the workbench on the bundled corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
exec build/bin/hdcg-workbench "${@:-assets/corpus}"
