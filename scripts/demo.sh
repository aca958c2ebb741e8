#!/usr/bin/env bash
# The main job on a fresh machine: builds everything, then finds and tracks
# the people of a PETS 2009 clip (carried in data/) with no box given:
# cornertrackdetect ! cornertrack detections=motion, the real elements. It
# writes an annotated video and a MOTChallenge tracks file. With --init, the
# clip's ground-truth boxes start the tracks instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
export GST_PLUGIN_PATH="$PWD/build/plugin${GST_PLUGIN_PATH:+:$GST_PLUGIN_PATH}"
start=(--detect)
[ "${1:-}" = "--init" ] && start=(--init data/pets09-s2l1-first200-init.txt)
build/tools/cornertrack-eval \
  --input data/pets09-s2l1-first200.avi \
  "${start[@]}" \
  --output out/demo-tracks.txt \
  --video out/demo-annotated.avi
echo "demo: annotated video  $PWD/out/demo-annotated.avi"
echo "demo: tracks (MOT rows: frame,id,x,y,w,h,conf,-1,-1,-1)  $PWD/out/demo-tracks.txt"
