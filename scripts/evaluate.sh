#!/usr/bin/env bash
# Measures cornertrack beside OpenCV's trackers, CMT, a MeanShift baseline and
# GStreamer's cvtracker on ../shared/data, in one run; writes the figures to
# docs/eval/ (results.json, success and precision plots). Arguments go to
# scripts/evaluate.py, e.g. --peers KCF,CSRT.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/packages.sh
# The peers: OpenCV 4.6 with its contrib trackers, CMT (scipy), cvtracker,
# and the plots.
install_missing python3-opencv python3-scipy python3-matplotlib gstreamer1.0-opencv
build/venv/bin/python scripts/evaluate.py "$@"
