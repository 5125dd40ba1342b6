#!/usr/bin/env bash
# The main job: the bundled Stanford bunny scans -> a watertight solid and its
# medial axis in out/ (bunny_solid.ply, bunny_solid.om, bunny_mat.ply), and
# the HTML report out/bunny_report.html (open it in a browser, from disk).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
if [ -x build/bin/scan2solid ]; then
  build/bin/scan2solid "$@"
else
  mkdir -p out
  build/bin/powercrust datasets/stanford_bunny/data/bun000.ply -o out/bun000_solid.ply \
    --mat out/bun000_mat.ply "$@"
fi
