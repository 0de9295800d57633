#!/bin/sh
# Regenerates the SYNTHETIC bearing measurements of this folder (data/bearing/README.md):
#   data/bearing/generate.sh [BUILD_DIR]     (run from the repository root; default build)
"${1:-build}/rebdyn" calibrate-bearing data/bearing/engine_100mm_synthetic.csv \
  --case data/cases/engine_100mm.yaml --synthetic \
  --speeds 10000,15000,20000 --axial-loads 9000,18000 --radial-loads 2250,4500 \
  --sigma-cage-rpm 5 --sigma-power-w 30 --seed 20261221
