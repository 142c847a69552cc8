#!/usr/bin/env bash
# Writes hulls/modified_wigley.stl: the modified Wigley hull of Journee (1992) and Kashiwagi at the
# size of the NSM benchmark model (docs/references/ship_physics.md §2.1: L 2.0 m, B 0.3 m, T 0.125 m; vertical sides
# above the waterline to a flat deck at D 0.2 m), as a binary STL of the analytic form sampled at
# 61 stations and 20 contour points a side (the mesh the simulator integrates over):
#   hulls/generate_modified_wigley_stl.sh [BIN_DIR]
set -eu
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:-$root/build/bin}
"$bin/shipsim-hydrostatics" --hull modified-wigley:L=2,B=0.3,T=0.125,D=0.2 --draft 0.125 \
  --kg 0.1015 --stations 61 --points-per-side 20 --heel 0 \
  --write-stl-binary "$root/hulls/modified_wigley.stl" > /dev/null
