#!/bin/sh
# How many PETS pipelines run at once with each one keeping up with 25 fps:
# N cornertrack-eval processes on the repository's clip (PETS S2L1, 768x576,
# 200 frames, eight walkers from the ground truth), started together, for
# N = 1, 2, ... until the slowest falls below 25 fps or N reaches MAX.
# Each process's fps is its whole pipeline's (decode, convert, track).
#
#   scripts/bench-streams.sh [MAX] [N_THREADS]   (defaults 10 and 1)
#
# N_THREADS - leaves n-threads unset. CT_EVAL and CT_PLUGINS name another
# build's tool and plugin folder, to compare two builds in one sitting: the
# machines are shared, and only ratios measured together hold. Run after
# scripts/test.sh has built build/.
set -eu
cd "$(dirname "$0")/.."
max=${1:-10}
threads=${2:-1}
eval_bin=${CT_EVAL:-build/tools/cornertrack-eval}
clip=data/pets09-s2l1-first200.avi
init=data/pets09-s2l1-first200-init.txt
[ -x "$eval_bin" ] || { echo "bench-streams: build first (scripts/test.sh)" >&2; exit 2; }
export GST_PLUGIN_PATH="${CT_PLUGINS:-$PWD/build/plugin}"

track () {
  if [ "$threads" = "-" ]; then
    "$eval_bin" --input "$clip" --init "$init" --output "$1"
  else
    "$eval_bin" --input "$clip" --init "$init" --output "$1" \
      --prop n-threads="$threads"
  fi
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| pipelines at once | n-threads | slowest fps | fastest fps | frames a second in all |"
echo "|---|---|---|---|---|"
n=1
while [ "$n" -le "$max" ]; do
  i=1
  while [ "$i" -le "$n" ]; do
    track "$work/$i.txt" > "$work/$i.log" 2>&1 &
    i=$((i + 1))
  done
  wait
  # "pipeline X fps" from each process's summary line.
  fps=$(sed -n 's/.*pipeline \([0-9.]*\) fps.*/\1/p' "$work"/*.log | sort -n)
  count=$(echo "$fps" | wc -l)
  [ "$count" -eq "$n" ] || { cat "$work"/*.log >&2; exit 1; }
  slow=$(echo "$fps" | head -1)
  fast=$(echo "$fps" | tail -1)
  sum=$(echo "$fps" | awk '{ s += $1 } END { printf "%.0f", s }')
  echo "| $n | $threads | $slow | $fast | $sum |"
  rm -f "$work"/*.log
  awk -v s="$slow" 'BEGIN { exit !(s < 25) }' && break
  n=$((n + 1))
done
