# Sourced by the install and package tests: BUILD_DIR SOURCE_DIR from the arguments, a temporary work
# folder removed at exit, a home and settings folder of its own, no data folder named by the environment.
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset HDCG_DATA_DIR HDCG_ASSETS
export HOME="$work/home" HDCG_CONFIG_DIR="$work/config"
mkdir -p "$HOME"
fail() { echo "FAIL: $*"; exit 1; }
