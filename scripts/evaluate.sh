#!/usr/bin/env bash
# Measures cornertrack beside OpenCV's trackers, a MeanShift baseline and
# GStreamer's cvtracker on ../shared/data, in one run; writes the figures to
# docs/eval/ (results.json, success and precision plots). Arguments go to
# scripts/evaluate.py, e.g. --peers KCF,CSRT.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# The peers: OpenCV 4.6 with its contrib trackers, cvtracker, plots.
peers=(python3-opencv python3-matplotlib gstreamer1.0-opencv)
missing=()
for p in "${peers[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' \
    || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
fi
build/venv/bin/python scripts/evaluate.py "$@"
