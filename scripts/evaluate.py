"""Measures cornertrack beside its peers on ../shared/data, by the protocol of
../shared/data/README.md, in one run, and writes the report's tables and
plots (docs/eval/). Every sequence folder there is found by itself
(ctscore.discover). Single targets also get CMT (../shared/peers/cmt.py), and
cornertrack runs four times: with its defaults, as the paper's filter alone
(colour-search=off perspective=false), with the search's object-surround
model alone (colour-model=surround), and with its background model alone
(colour-model=background, the default before 2026-12-24's eighth stop).
Multi-target sequences are also run by the protocol "no initial boxes":
cornertrack starts its own tracks, from cornertrackdetect and from moving
features (auto-init=motion), beside detector and tracker pairs from PyPI's
`trackers` (scripts/auto_peers.py). Run it through
scripts/evaluate.sh, which builds the project and prepares the Python
packages.

    evaluate.py [--peers KCF,CSRT,...] [--no-cmt] [--no-auto | --auto-only]
                [--only SEQ,...] [--out DIR] [--report FILE]

A run with --only or --auto-only updates its sequences in the last whole
run's results (docs/eval/results.json) and the report.
"""
import argparse
import json
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import auto_peers  # noqa: E402
import ctpeers  # noqa: E402
import ctscore  # noqa: E402
import track_all  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), ".."))
ALL_PEERS = ["KCF", "CSRT", "MedianFlow", "MIL", "MOSSE", "MeanShift"]
CMT = os.path.join(ROOT, "..", "shared", "peers", "cmt.py")
# cornertrack's rows in the report: the defaults, the paper's filter, and
# the search's other models (docs/parameters.md).
VARIANTS = {"cornertrack": (),
            "cornertrack colour-search=off perspective=false":
            ("colour-search=off", "perspective=false"),
            "cornertrack colour-model=surround": ("colour-model=surround",),
            "cornertrack colour-model=background":
            ("colour-model=background",)}
# The protocol "no initial boxes": how cornertrack starts, and its peers.
AUTO_VARIANTS = {"cornertrack, cornertrackdetect": ("--detect",),
                 "cornertrack, cornertrackdetect, colour-model=surround":
                 ("--detect", "--prop", "colour-model=surround"),
                 "cornertrack, auto-init=motion":
                 ("--prop", "auto-init=motion")}
AUTO_PEERS = [("MOG2", "ByteTrack"), ("MOG2", "SORT"), ("HOG", "ByteTrack"),
              ("HOG", "SORT")]
AUTO = "no initial boxes"


def cmt(base, n, out_dir, name):
    """CMT's boxes (x, y, w, h, has_result per frame, the last box where it
    has none) and its fps, from its own single-threaded timing."""
    path = os.path.join(out_dir, f"{name}-CMT.txt")
    r = subprocess.run(["/usr/bin/python3", CMT, base, "--save", path],
                       capture_output=True, text=True, check=True)
    fps = float(r.stdout.strip().splitlines()[-1].split()[-1])
    return np.loadtxt(path, delimiter=",", ndmin=2)[:n, :4], fps


def cornertrack(inp, init, out, last, props=()):
    """The element's and the pipeline's frames per second on one input."""
    stdout = track_all.run(inp, init, out, last, props)
    m = re.search(r"pipeline ([0-9.]+) fps, element ([0-9.]+) fps", stdout)
    return float(m.group(2)), float(m.group(1))


def single(name, peers, out_dir, with_cmt):
    folder, pattern = ctscore.SINGLE[name]
    base = os.path.join(ctscore.DATA, folder)
    gt = ctscore.read_boxes(os.path.join(base, "gt.txt"))
    n = len(gt)
    imgs = os.path.join(base, pattern)
    results = {}
    for label, props in VARIANTS.items():
        tracks = os.path.join(out_dir, f"{name}-{label.replace(' ', '-')}.txt")
        fps, pipe_fps = cornertrack(imgs, os.path.join(base, "gt.txt"),
                                    tracks, n, props)
        boxes = ctscore.cornertrack_boxes(tracks, gt)
        results[label] = dict(ctscore.otb_figures(boxes, gt), fps=fps,
                              pipeline_fps=pipe_fps)
    if with_cmt:
        boxes, fps = cmt(base, n, out_dir, name)
        results["CMT"] = dict(ctscore.otb_figures(boxes, gt), fps=fps)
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
    for label, props in VARIANTS.items():
        tracks = os.path.join(out_dir, f"{name}-{label.replace(' ', '-')}.txt")
        fps, pipe_fps = cornertrack(os.path.join(base, video), init, tracks,
                                    last, props)
        results[label] = dict(ctscore.mot_figures(gt, tracks, last), fps=fps,
                              pipeline_fps=pipe_fps)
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


def automatic(name, out_dir):
    """The protocol "no initial boxes" on one multi-target sequence: every
    frame from the first, nothing given; fps of detection and tracking
    (cornertrack's: its whole pipeline, decoding included)."""
    folder, video, last = ctscore.MULTI[name]
    base = os.path.join(ctscore.DATA, folder)
    gt, inp = os.path.join(base, "gt.txt"), os.path.join(base, video)
    results = {}
    for label, args in AUTO_VARIANTS.items():
        slug = "-".join(label.split(", ")[1:]).replace("=", "-")
        tracks = os.path.join(out_dir, f"{name}-auto-{slug}.txt")
        stdout = track_all.run(inp, None, tracks, last, args=args)
        m = re.search(r"pipeline ([0-9.]+) fps", stdout)
        results[label] = dict(ctscore.mot_figures(gt, tracks, last),
                              fps=float(m.group(1)))
    try:
        import trackers  # noqa: F401
    except ImportError:
        print("evaluate: no `trackers` package, no peer pairs", flush=True)
        return results
    for detector, tracker in AUTO_PEERS:
        rows, fps = auto_peers.run(inp, last, detector, tracker)
        path = os.path.join(out_dir, f"{name}-auto-{detector}-{tracker}.txt")
        ctpeers.write_rows(rows, path)
        results[f"{detector} + {tracker}"] = dict(
            ctscore.mot_figures(gt, path, last), fps=fps)
    return results


def shown(tracker):
    """cornertrack's rows in bold."""
    return f"**{tracker}**" if tracker.startswith("cornertrack") else tracker


def summary(report):
    """One table over the whole set: each tracker's mean and worst success
    AUC over the single targets and how many it leads, then MOTA, IDF1 and
    ID switches on each multi-target sequence, with initial boxes and
    without."""
    singles = [s for s in ctscore.SINGLE if s in report]
    trackers = sorted({t for s in singles for t in report[s]})
    out = ["| tracker | mean success AUC | worst | sequences led (of "
           f"{len(singles)}) |", "|---|---|---|---|"]
    rows = []
    for t in trackers:
        aucs = {s: report[s][t]["success_auc"] for s in singles
                if t in report[s]}
        if len(aucs) < len(singles):
            continue
        worst = min(aucs, key=aucs.get)
        led = [s for s in singles if aucs[s] >= max(
            v["success_auc"] for v in report[s].values())]
        rows.append((np.mean(list(aucs.values())), t, aucs[worst], worst,
                     led))
    for mean, t, low, worst, led in sorted(rows, reverse=True):
        name = shown(t)
        out.append(f"| {name} | {mean:.3f} | {low:.3f} ({worst}) | "
                   f"{len(led)} |")
    for seq in ctscore.MULTI:
        if seq not in report:
            continue
        out += ["", f"{seq}:", "", "| tracker | MOTA | IDF1 | ID switches |",
                "|---|---|---|---|"]
        for t, v in sorted(report[seq].items(), key=lambda kv: -kv[1]["mota"]):
            name = shown(t)
            out.append(f"| {name} | {v['mota']:.3f} | {v['idf1']:.3f} | "
                       f"{v['num_switches']:.0f} |")
    for seq, r in report.get(AUTO, {}).items():
        out += ["", f"{seq}, {AUTO} (fps: detection and tracking):", "",
                "| tracker | MOTA | IDF1 | ID switches | fps |",
                "|---|---|---|---|---|"]
        for t, v in sorted(r.items(), key=lambda kv: -kv[1]["mota"]):
            out.append(f"| {shown(t)} | {v['mota']:.3f} | {v['idf1']:.3f} | "
                       f"{v['num_switches']:.0f} | {v['fps']:.1f} |")
    return out


def tables(report):
    """The report's result tables, in markdown."""
    out = ["### Summary", ""] + summary(report) + [""]
    for seq in [s for s in ctscore.SINGLE if s in report]:
        r = report[seq]
        ours = r["cornertrack"]["fps"]
        out += [f"### {NAMES.get(seq, seq)}", "",
                f"![success and precision](eval/{seq}.png)", "",
                "| tracker | success AUC | precision @20 px | mean centre "
                "error px | fps (tracker alone) | cornertrack fps / its fps |",
                "|---|---|---|---|---|---|"]
        for t, v in sorted(r.items(), key=lambda kv: -kv[1]["success_auc"]):
            name = shown(t)
            out.append(f"| {name} | {v['success_auc']:.3f} | "
                       f"{v['precision20']:.3f} | "
                       f"{v['mean_centre_error']:.1f} | {v['fps']:.0f} | "
                       f"{ours / v['fps']:.2f} |")
        out.append("")
    for seq in [s for s in ctscore.MULTI if s in report]:
        r = report[seq]
        ours = r["cornertrack"]["fps"]
        out += [f"### {NAMES.get(seq, seq)}", "",
                "| tracker | MOTA | IDF1 | ID switches | mostly tracked | "
                "mostly lost | fps (tracker alone) | cornertrack fps / its "
                "fps |", "|---|---|---|---|---|---|---|---|"]
        for t, v in sorted(r.items(), key=lambda kv: -kv[1]["mota"]):
            name = shown(t)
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
    ap.add_argument("--no-cmt", dest="cmt", action="store_false")
    ap.add_argument("--no-auto", dest="auto", action="store_false",
                    help="leave out the protocol without initial boxes")
    ap.add_argument("--auto-only", action="store_true",
                    help="only the protocol without initial boxes")
    ap.add_argument("--only", help="comma-separated sequences, for a check")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "eval"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "docs", "eval"))
    ap.add_argument("--report", default=os.path.join(ROOT, "docs",
                                                     "evaluation.md"))
    args = ap.parse_args()
    peers = [p for p in args.peers.split(",") if p]
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    report = {}
    only = set(args.only.split(",")) if args.only else None
    for name in ctscore.SINGLE:
        if (only and name not in only) or args.auto_only:
            continue
        print(f"evaluate: {name}", flush=True)
        r = single(name, peers, args.out, args.cmt and os.path.exists(CMT))
        plots(name, r, args.figures)
        report[name] = {k: {m: v for m, v in d.items()
                            if not m.endswith("curve")} for k, d in r.items()}
    for name in ctscore.MULTI:
        if only and name not in only:
            continue
        if not args.auto_only:
            print(f"evaluate: {name}", flush=True)
            report[name] = multi(name, peers, args.out)
        if args.auto or args.auto_only:
            print(f"evaluate: {name}, {AUTO}", flush=True)
            report.setdefault(AUTO, {})[name] = automatic(name, args.out)
    path = os.path.join(args.figures, "results.json")
    if (only or args.auto_only) and os.path.exists(path):
        # A partial run updates its sequences in the last whole one.
        with open(path) as f:
            last = json.load(f)
        auto = dict(last.get(AUTO, {}), **report.pop(AUTO, {}))
        report = dict(last, **report)
        if auto:
            report[AUTO] = auto
    with open(path, "w") as f:
        json.dump(report, f, indent=1, sort_keys=True)
    if args.report:
        update_report(args.report, report)
    print(tables(report))
    print(f"evaluate: figures in {args.figures}, tables in {args.report}")


if __name__ == "__main__":
    main()
