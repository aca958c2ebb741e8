"""Runs cornertrack on every sequence of ../shared/data by the evaluation
protocol and writes one MOTChallenge file per sequence, SEQ.txt, in OUT_DIR:
what a restructuring must leave byte for byte the same (compare two runs with
`cmp`), and what the scoring reads.

    track_all.py OUT_DIR [--prop NAME=VALUE ...]

Prints one line per sequence with the element's frames per second; a
sequence the tool cannot track is reported and the run goes on (exit 1 at
the end).
"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ctscore  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), ".."))


def run(inp, init, out, last, props=(), binary=None, plugins=None,
        args=()):
    """cornertrack-eval on one input; returns its stdout, raises on failure.
    init None: the tracks start by themselves (args such as --detect)."""
    env = dict(os.environ)
    env["GST_PLUGIN_PATH"] = plugins or os.path.join(ROOT, "build", "plugin")
    cmd = [binary or os.path.join(ROOT, "build", "tools", "cornertrack-eval"),
           "--input", inp, "--output", out, "--to", str(last), *args]
    if init is not None:
        cmd += ["--init", init]
    for p in props:
        cmd += ["--prop", p]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"cornertrack-eval failed: {r.stderr.strip()}")
    return r.stdout


def track_sequence(name, out_dir, props=(), binary=None, plugins=None):
    """Tracks one sequence of ctscore.SINGLE or ctscore.MULTI; returns the
    tracks file and the tool's stdout."""
    tracks = os.path.join(out_dir, f"{name}.txt")
    if name in ctscore.SINGLE:
        folder, frames = ctscore.SINGLE[name]
        base = os.path.join(ctscore.DATA, folder)
        gt = os.path.join(base, "gt.txt")
        last = len(ctscore.read_boxes(gt))
        init = gt
    else:
        folder, frames, last = ctscore.MULTI[name]
        base = os.path.join(ctscore.DATA, folder)
        init = os.path.join(out_dir, f"{name}-init.txt")
        ctscore.multi_init(os.path.join(base, "gt.txt"), last, init)
    stdout = run(os.path.join(base, frames), init, tracks, last, props,
                 binary, plugins)
    return tracks, stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--prop", action="append", default=[])
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    failed = []
    for name in list(ctscore.SINGLE) + list(ctscore.MULTI):
        try:
            _, stdout = track_sequence(name, args.out, args.prop)
            print(f"{name}: {stdout.strip()}", flush=True)
        except RuntimeError as e:
            print(f"{name}: {e}", flush=True)
            failed.append(name)
    if failed:
        print("track_all: failed on " + ", ".join(failed))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
