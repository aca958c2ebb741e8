#!/usr/bin/env bash
# The main job on a fresh machine: builds everything, then tracks the people
# of a PETS 2009 clip (carried in data/) through the real cornertrack element
# and writes an annotated video and a MOTChallenge tracks file.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
export GST_PLUGIN_PATH="$PWD/build/plugin${GST_PLUGIN_PATH:+:$GST_PLUGIN_PATH}"
build/tools/cornertrack-eval \
  --input data/pets09-s2l1-first200.avi \
  --init data/pets09-s2l1-first200-init.txt \
  --output out/demo-tracks.txt \
  --video out/demo-annotated.avi
echo "demo: annotated video  $PWD/out/demo-annotated.avi"
echo "demo: tracks (MOT rows: frame,id,x,y,w,h,conf,-1,-1,-1)  $PWD/out/demo-tracks.txt"
