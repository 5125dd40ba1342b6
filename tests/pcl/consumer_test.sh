#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The installed package from the outside: installs BUILD_DIR to a scratch
# prefix, builds tests/pcl/consumer against it alone and runs it.
# usage: consumer_test.sh CMAKE BUILD_DIR CONSUMER_SOURCE_DIR PROJECT_SOURCE_DIR
set -eu
cmake=$1 build=$2 source=$3 project=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/powercrust_consumer.XXXXXX")
trap 'rm -rf "$work"' EXIT

"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log" ||
  { cat "$work/install.log"; exit 1; }
# Only the prefix: the consumer must not see the source tree or the build.
"$cmake" -S "$source" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_FLAGS="-Wall -Wextra" \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
if grep -q -e "$project/modules" -e "$build" "$work/build/compile_commands.json"; then
  echo "the consumer compiles against the source or build tree, not the prefix"; exit 1
fi
start=$(date +%s)
"$cmake" --build "$work/build" -j2
echo "consumer built in $(( $(date +%s) - start )) s"
"$work/build/consumer"
