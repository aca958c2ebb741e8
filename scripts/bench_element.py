"""The element's throughput on the multi-target sequences of ../shared/data
(PETS S2L1 1-400 with up to 8 walkers, ADL-Rundle-6 at 1920x1080 with up to
10 people, all started from the ground truth), with the filters on 1 and on
2 threads: runs interleaved round by round, so that each ratio comes from one
run on one machine state; prints the median over the rounds.

    bench_element.py [--rounds 3] [--run LABEL EVAL PLUGIN_DIR THREADS ...]

THREADS is the n-threads value, or - to leave it unset (for a build that has
no such property). Without --run: this checkout's build with 1 and with 2.
"""
import argparse
import os
import re
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ctscore  # noqa: E402
import track_all  # noqa: E402

FIGURES = re.compile(r"element ([0-9.]+) fps \(KLT ([0-9.]+) ms, filter "
                     r"([0-9.]+) ms")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--run", nargs=4, action="append",
                    metavar=("LABEL", "EVAL", "PLUGINS", "THREADS"))
    args = ap.parse_args()
    if not os.path.isdir(ctscore.DATA):
        print(f"bench_element: no {ctscore.DATA}: skipped")
        return 77
    runs = args.run or [[f"{n} thread{'s' if n > 1 else ''}", None, None,
                         str(n)] for n in (1, 2)]
    figures = {}
    with tempfile.TemporaryDirectory() as out:
        for _ in range(args.rounds):
            for label, binary, plugins, threads in runs:
                props = [] if threads == "-" else [f"n-threads={threads}"]
                for seq in ctscore.MULTI:
                    _, stdout = track_all.track_sequence(seq, out, props,
                                                         binary, plugins)
                    m = FIGURES.search(stdout)
                    figures.setdefault((seq, label), []).append(
                        tuple(float(x) for x in m.groups()))
    print("| sequence | run | element fps | KLT ms | filter ms | fps / first "
          "run's |")
    print("|---|---|---|---|---|---|")
    for seq in ctscore.MULTI:
        first = None
        for label, *_ in runs:
            fps, klt, filt = (statistics.median(v) for v in
                              zip(*figures[(seq, label)]))
            first = first or fps
            print(f"| {seq} | {label} | {fps:.1f} | {klt:.2f} | {filt:.2f} | "
                  f"{fps / first:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
