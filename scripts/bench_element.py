"""The element's throughput on the multi-target sequences of ../shared/data
(PETS S2L1 1-400 with up to 8 walkers, ADL-Rundle-6 at 1920x1080 with up to
10 people, all started from the ground truth), with the filters on 1 and on
2 threads: runs interleaved round by round, so that each ratio comes from one
run on one machine state; prints the median over the rounds.

    bench_element.py [--rounds 3] [--detect | --peer]
                     [--run LABEL EVAL PLUGIN_DIR THREADS ...]

THREADS is the n-threads value, or - to leave it unset (for a build that has
no such property). Without --run: this checkout's build with 1 and with 2.
--detect adds the automatic pipeline on PETS (cornertrackdetect !
cornertrack detections=motion, no initial boxes), for each run but the
first's build: the detector's time is in the pipeline's fps only.
--peer (with --detect) adds, each round, a peer pair on the same frames:
OpenCV's HOG people detector with ByteTrack (scripts/auto_peers.py, PyPI's
`trackers`, which scripts/evaluate.sh installs), whose fps leave its
decoding out where cornertrack's pipeline fps hold it, and each automatic
run's ratio to it.
"""
import argparse
import os
import re
import statistics
import subprocess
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
    ap.add_argument("--detect", action="store_true")
    ap.add_argument("--peer", action="store_true")
    args = ap.parse_args()
    args.detect |= args.peer
    if args.peer:
        try:
            import auto_peers  # noqa: F401
            import trackers  # noqa: F401
        except ImportError as e:
            print(f"bench_element: --peer needs {e.name}: run "
                  "scripts/evaluate.sh once", file=sys.stderr)
            return 2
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
                if args.detect and threads != "-":
                    stdout = automatic(out, binary, plugins, threads)
                    figures.setdefault(("automatic", label), []).append(
                        tuple(float(x) for x in PIPELINE.search(
                            stdout).groups()))
            if args.peer:
                figures.setdefault("peer", []).append(peer_fps())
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
    auto = [(label, figures[("automatic", label)]) for label, *_ in runs
            if ("automatic", label) in figures]
    if auto:
        print("\nThe automatic pipeline on pets09_s2l1 1-400 (decode, "
              "convert, detect, track):\n")
        peer = statistics.median(figures["peer"]) if args.peer else None
        print("| run | pipeline fps | element fps |"
              + (" pipeline fps / HOG + ByteTrack's |" if peer else ""))
        print("|---|---|---|" + ("---|" if peer else ""))
        for label, v in auto:
            pipe, elem = (statistics.median(x) for x in zip(*v))
            print(f"| {label} | {pipe:.1f} | {elem:.1f} |"
                  + (f" {pipe / peer:.1f} |" if peer else ""))
        if peer:
            print(f"| HOG + ByteTrack (detection and tracking) | {peer:.1f} "
                  "| | 1.0 |")
    return 0


PIPELINE = re.compile(r"pipeline ([0-9.]+) fps, element ([0-9.]+) fps")


def automatic(out, binary, plugins, threads):
    """cornertrack-eval --detect on PETS 1-400; its stdout."""
    folder, video, last = ctscore.MULTI["pets09_s2l1"]
    env = dict(os.environ)
    env["GST_PLUGIN_PATH"] = plugins or os.path.join(track_all.ROOT, "build",
                                                     "plugin")
    cmd = [binary or os.path.join(track_all.ROOT, "build", "tools",
                                  "cornertrack-eval"),
           "--input", os.path.join(ctscore.DATA, folder, video), "--output",
           os.path.join(out, "automatic.txt"), "--to", str(last), "--detect",
           "--prop", f"n-threads={threads}"]
    return subprocess.run(cmd, env=env, capture_output=True, text=True,
                          check=True).stdout


def peer_fps():
    """HOG + ByteTrack's detection and tracking fps on PETS 1-400."""
    import auto_peers  # needs OpenCV's Python module and `trackers`
    folder, video, last = ctscore.MULTI["pets09_s2l1"]
    return auto_peers.run(os.path.join(ctscore.DATA, folder, video), last,
                          "HOG", "ByteTrack")[1]


if __name__ == "__main__":
    sys.exit(main())
