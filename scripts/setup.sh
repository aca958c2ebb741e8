#!/usr/bin/env bash
# Installs, only when missing, the Debian packages that cornertrack's build,
# tests and demo use, then configures and builds build/. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/packages.sh

packages=(
  # build
  gcc g++ meson ninja-build pkg-config libglib2.0-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-video-dev
  libopencv-features2d-dev
  libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev
  # tests (Check; gst-check comes with libgstreamer1.0-dev) and the
  # valgrind test setup
  check valgrind
  # elements the tests, demo and examples put in pipelines: videotestsrc,
  # videoconvert, appsink (base), avidemux, jpegenc, avimux (good), the
  # MS-MPEG4 decoder and encoder of the demo clip (libav), gst-launch (tools)
  gstreamer1.0-plugins-base gstreamer1.0-plugins-good gstreamer1.0-libav
  gstreamer1.0-tools
  # the Python example, through GObject introspection; python3-gst-1.0 adds
  # GStreamer's overrides, without which PyGObject cannot read a
  # GstValueArray such as the tracks of a cornertrack message
  python3-gi python3-gst-1.0 gir1.2-gstreamer-1.0 gir1.2-gst-plugins-base-1.0
  # the accuracy suite's scoring: Debian's numeric stack under a venv that
  # adds py-motmetrics and GOT-10k's OTB metrics from PyPI
  python3-venv python3-numpy python3-pandas python3-scipy python3-shapely
)

install_missing "${packages[@]}"

# Scoring packages Debian lacks, in a venv that sees Debian's own.
if ! build/venv/bin/python -c 'import motmetrics, got10k.utils.metrics' 2>/dev/null; then
  mkdir -p build
  /usr/bin/python3 -m venv --system-site-packages build/venv
  build/venv/bin/pip install -q motmetrics==1.4.0 xmltodict==0.13.0
  build/venv/bin/pip install -q --no-deps got10k==0.1.3
fi

# CI builds with warnings as errors; a user's newer compiler need not.
werror=false
[ "${CI:-}" = "true" ] && werror=true
if [ -f build/build.ninja ]; then
  meson configure build -Dwerror=$werror >/dev/null
else
  meson setup build -Dwerror=$werror
fi
meson compile -C build
