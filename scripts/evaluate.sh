#!/usr/bin/env bash
# Measures cornertrack beside OpenCV's trackers, CMT, a MeanShift baseline and
# GStreamer's cvtracker on ../shared/data, in one run; writes the figures to
# docs/eval/ (results.json, success and precision plots), and runs the
# multi-target sequences without initial boxes beside ByteTrack and SORT.
# Arguments go to scripts/evaluate.py, e.g. --peers KCF,CSRT.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/packages.sh
# The peers: OpenCV 4.6 with its contrib trackers, CMT (scipy), cvtracker,
# and the plots.
install_missing python3-opencv python3-scipy python3-matplotlib gstreamer1.0-opencv
# The peers of the protocol "no initial boxes": ByteTrack and SORT from
# PyPI's `trackers`. Its declared numpy and OpenCV are newer than Debian's,
# on which it runs: it goes in without them, over Debian's own packages.
install_missing python3-rich python3-requests python3-tqdm python3-defusedxml
if ! build/venv/bin/python -c 'import trackers, supervision' 2>/dev/null; then
  build/venv/bin/pip install -q --no-deps trackers==2.6.1 supervision==0.31.2 \
    pydeprecate==0.14.0
fi
build/venv/bin/python scripts/evaluate.py "$@"
