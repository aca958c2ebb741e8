"""Measures cornertrack beside its peers on ../shared/data, by the protocol of
../shared/data/README.md, in one run, and writes the report's tables and
plots (docs/eval/). Run it through scripts/evaluate.sh, which builds the
project and prepares the Python packages.

    evaluate.py [--peers KCF,CSRT,...] [--out DIR] [--report FILE]
"""
import argparse
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ctpeers  # noqa: E402
import ctscore  # noqa: E402
import track_all  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), ".."))
ALL_PEERS = ["KCF", "CSRT", "MedianFlow", "MIL", "MOSSE", "MeanShift"]


def cornertrack(inp, init, out, last, props=()):
    """The element's and the pipeline's frames per second on one input."""
    stdout = track_all.run(inp, init, out, last, props)
    m = re.search(r"pipeline ([0-9.]+) fps, element ([0-9.]+) fps", stdout)
    return float(m.group(2)), float(m.group(1))


def single(name, peers, out_dir):
    folder, pattern = ctscore.SINGLE[name]
    base = os.path.join(ctscore.DATA, folder)
    gt = ctscore.read_boxes(os.path.join(base, "gt.txt"))
    n = len(gt)
    imgs = os.path.join(base, pattern)
    results = {}
    tracks = os.path.join(out_dir, f"{name}-cornertrack.txt")
    fps, pipe_fps = cornertrack(imgs, os.path.join(base, "gt.txt"), tracks, n)
    rows = ctscore.read_rows(tracks)
    boxes = ctscore.single_track(rows[rows[:, 1] == 1], n, gt[0])
    results["cornertrack"] = dict(ctscore.otb_figures(boxes, gt), fps=fps,
                                  pipeline_fps=pipe_fps)
    for peer in peers:
        out, busy = ctpeers.run_cv(peer, ctpeers.image_frames(imgs, n),
                                   {1: [(1, tuple(gt[0]))]})
        boxes = ctscore.single_track(ctpeers.single_rows(out), n, gt[0])
        results[peer] = dict(ctscore.otb_figures(boxes, gt), fps=n / busy)
    out, busy = ctpeers.run_cvtracker(imgs, gt[0], n)
    boxes = ctscore.single_track(ctpeers.single_rows(out), n, gt[0])
    results["cvtracker"] = dict(ctscore.otb_figures(boxes, gt), fps=n / busy)
    return results


def multi(name, peers, out_dir):
    folder, video, last = ctscore.MULTI[name]
    base = os.path.join(ctscore.DATA, folder)
    gt = os.path.join(base, "gt.txt")
    init = os.path.join(out_dir, f"{name}-init.txt")
    rows = ctscore.multi_init(gt, last, init)
    starts = {}
    for r in rows:
        starts.setdefault(int(r[0]), []).append((int(r[1]), tuple(r[2:6])))
    results = {}
    tracks = os.path.join(out_dir, f"{name}-cornertrack.txt")
    fps, pipe_fps = cornertrack(os.path.join(base, video), init, tracks, last)
    results["cornertrack"] = dict(ctscore.mot_figures(gt, tracks, last),
                                  fps=fps, pipeline_fps=pipe_fps)
    for peer in peers:
        out, busy = ctpeers.run_cv(peer, ctpeers.video_frames(
            os.path.join(base, video), last), starts)
        path = os.path.join(out_dir, f"{name}-{peer}.txt")
        ctpeers.write_rows(ctpeers.to_rows(out), path)
        results[peer] = dict(ctscore.mot_figures(gt, path, last),
                             fps=last / busy)
    return results


def plots(name, results, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for tracker, r in sorted(results.items(),
                             key=lambda kv: -kv[1]["success_auc"]):
        width = 2.5 if tracker == "cornertrack" else 1.2
        a.plot(np.linspace(0, 1, 21), r["success_curve"], lw=width,
               label=f"{tracker} [{r['success_auc']:.3f}]")
        b.plot(range(51), r["precision_curve"], lw=width,
               label=f"{tracker} [{r['precision20']:.3f}]")
    a.set(title=f"{name}: success", xlabel="IoU threshold",
          ylabel="success rate")
    b.set(title=f"{name}: precision", xlabel="centre error threshold (px)",
          ylabel="precision")
    a.legend(fontsize=7)
    b.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(out_dir, f"{name}.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


NAMES = {
    "otb_crossing": "OTB Crossing (360x240, 120 frames)",
    "vot_bag": "VOT bag (480x360, 196 frames)",
    "vot2015_ball1": "VOT 2015 ball1 (1280x720, 105 frames)",
    "pets09_s2l1": "PETS 2009 S2.L1, frames 1-400 (768x576, 10 people)",
}


def tables(report):
    """The report's result tables, in markdown."""
    out = []
    for seq in ctscore.SINGLE:
        r = report[seq]
        ours = r["cornertrack"]["fps"]
        out += [f"### {NAMES.get(seq, seq)}", "",
                f"![success and precision](eval/{seq}.png)", "",
                "| tracker | success AUC | precision @20 px | mean centre "
                "error px | fps (tracker alone) | cornertrack fps / its fps |",
                "|---|---|---|---|---|---|"]
        for t, v in sorted(r.items(), key=lambda kv: -kv[1]["success_auc"]):
            name = f"**{t}**" if t == "cornertrack" else t
            out.append(f"| {name} | {v['success_auc']:.3f} | "
                       f"{v['precision20']:.3f} | "
                       f"{v['mean_centre_error']:.1f} | {v['fps']:.0f} | "
                       f"{ours / v['fps']:.2f} |")
        out.append("")
    for seq in ctscore.MULTI:
        r = report[seq]
        ours = r["cornertrack"]["fps"]
        out += [f"### {NAMES.get(seq, seq)}", "",
                "| tracker | MOTA | IDF1 | ID switches | mostly tracked | "
                "mostly lost | fps (tracker alone) | cornertrack fps / its "
                "fps |", "|---|---|---|---|---|---|---|---|"]
        for t, v in sorted(r.items(), key=lambda kv: -kv[1]["mota"]):
            name = f"**{t}**" if t == "cornertrack" else t
            out.append(f"| {name} | {v['mota']:.3f} | {v['idf1']:.3f} | "
                       f"{v['num_switches']:.0f} | {v['mostly_tracked']:.0f} "
                       f"| {v['mostly_lost']:.0f} | {v['fps']:.1f} | "
                       f"{ours / v['fps']:.2f} |")
        c = r["cornertrack"]
        out += ["", f"cornertrack's whole pipeline (decode, convert, track) "
                f"ran at {c['pipeline_fps']:.1f} fps on {seq}, the element "
                f"alone at {c['fps']:.1f} fps.", ""]
    return "\n".join(out)


def update_report(path, report):
    """Rewrites the results between the report's markers."""
    start, end = "<!-- results:start -->", "<!-- results:end -->"
    text = open(path).read()
    a, b = text.index(start) + len(start), text.index(end)
    with open(path, "w") as f:
        f.write(text[:a] + "\n" + tables(report) + "\n" + text[b:])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--peers", default=",".join(ALL_PEERS))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "eval"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "docs", "eval"))
    ap.add_argument("--report", default=os.path.join(ROOT, "docs",
                                                     "evaluation.md"))
    args = ap.parse_args()
    peers = [p for p in args.peers.split(",") if p]
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    report = {}
    for name in ctscore.SINGLE:
        print(f"evaluate: {name}", flush=True)
        r = single(name, peers, args.out)
        plots(name, r, args.figures)
        report[name] = {k: {m: v for m, v in d.items()
                            if not m.endswith("curve")} for k, d in r.items()}
    for name in ctscore.MULTI:
        print(f"evaluate: {name}", flush=True)
        report[name] = multi(name, peers, args.out)
    path = os.path.join(args.figures, "results.json")
    with open(path, "w") as f:
        json.dump(report, f, indent=1, sort_keys=True)
    if args.report:
        update_report(args.report, report)
    print(tables(report))
    print(f"evaluate: figures in {args.figures}, tables in {args.report}")


if __name__ == "__main__":
    main()
