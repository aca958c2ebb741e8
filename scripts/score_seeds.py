"""Scores cornertrack on every sequence of ../shared/data with several seeds:
the measure a change is judged by (docs/parameters.md), since one seed alone
moves a sequence's figures by more than most changes do.

    score_seeds.py OUT_DIR [--seeds 1 2 3] [--prop NAME=VALUE ...]
                   [--binary EVAL] [--plugins DIR] [--json FILE]

Prints one row per sequence: the figure for each seed and their mean (success
AUC for single targets, MOTA and IDF1 for multi-target sequences), then the
mean success AUC over the single-target sequences. --json writes the same
numbers, for comparing two builds.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ctscore  # noqa: E402
import track_all  # noqa: E402


def score(name, tracks):
    """{figure: value} for one tracks file of sequence name."""
    if name in ctscore.SINGLE:
        folder, _ = ctscore.SINGLE[name]
        gt = ctscore.read_boxes(os.path.join(ctscore.DATA, folder, "gt.txt"))
        boxes = ctscore.cornertrack_boxes(tracks, gt)
        return {"auc": ctscore.otb_figures(boxes, gt)["success_auc"]}
    folder, _, last = ctscore.MULTI[name]
    m = ctscore.mot_figures(os.path.join(ctscore.DATA, folder, "gt.txt"),
                            tracks, last)
    return {"mota": m["mota"], "idf1": m["idf1"]}


def score_seeds(out, seeds, props=(), binary=None, plugins=None):
    """{sequence: {figure: [value per seed]}} over every sequence."""
    results = {}
    for seed in seeds:
        seed_out = os.path.join(out, f"seed{seed}")
        os.makedirs(seed_out, exist_ok=True)
        for name in list(ctscore.SINGLE) + list(ctscore.MULTI):
            tracks, _ = track_all.track_sequence(
                name, seed_out, list(props) + [f"seed={seed}"], binary,
                plugins)
            for k, v in score(name, tracks).items():
                results.setdefault(name, {}).setdefault(k, []).append(v)
    return results


def mean(v):
    return sum(v) / len(v)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--prop", action="append", default=[])
    ap.add_argument("--binary")
    ap.add_argument("--plugins")
    ap.add_argument("--json")
    args = ap.parse_args()
    if not os.path.isdir(ctscore.DATA):
        print(f"score_seeds: no {ctscore.DATA}")
        return 2
    r = score_seeds(args.out, args.seeds, args.prop, args.binary,
                    args.plugins)
    seeds = " | ".join(f"seed {s}" for s in args.seeds)
    print(f"| sequence | figure | {seeds} | mean |")
    print("|---|---|" + "---|" * (len(args.seeds) + 1))
    for name, figs in r.items():
        for k, v in figs.items():
            cells = " | ".join(f"{x:.3f}" for x in v)
            print(f"| {name} | {k} | {cells} | {mean(v):.3f} |")
    aucs = [mean(f["auc"]) for f in r.values() if "auc" in f]
    print(f"\nmean success AUC over {len(aucs)} single-target sequences: "
          f"{mean(aucs):.3f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(r, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
