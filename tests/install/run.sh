#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and builds a consumer project against it with
# find_package(visorder): the installed package must be usable as documented in the README.
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
cmake -S "$src" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release > "$tmp/cfg.log"
cmake --build "$tmp/consumer" > "$tmp/build.log"
"$tmp/consumer/consumer" | grep -q "order size 1"
echo "installed package works"
