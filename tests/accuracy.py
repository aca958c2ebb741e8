"""The accuracy guard: cornertrack on every real sequence of ../shared/data,
the mean over seeds 1-3, must not fall below the figures it measured when the
guards were set, less a margin: the mean, since one seed alone moves a
sequence by up to 0.4 (docs/evaluation.md). Each multi-target sequence is
guarded twice: started from its ground truth, and with no initial boxes,
cornertrackdetect starting the tracks. A guard against regressions, not
a target. A sequence found there without a guard fails, so that none goes
unwatched. Exit 77 (skipped) when ../shared/data is absent.

    accuracy.py EVAL_BINARY PLUGIN_DIR OUT_DIR
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "scripts"))

# Measured 2026-12-14 with scripts/score_seeds.py (seeds 1-3, defaults),
# the figures of docs/evaluation.md, and raised on 2026-12-15 where the
# defaults of that day (model_update, the box search's second start) did
# better; none was lowered. Each guard is the three seeds' mean less 0.05
# (MOTA: 0.1) or less twice its standard error, whichever is more. Deer's
# was raised on 2026-12-15 with keypoint recovery (0.567, 0.596, 0.530):
# without it, seed 3 loses the deer (0.184) and the mean falls under it.
# The multi-target MOTA guards were raised the same way with duplicate_iou
# 0.2 (PETS 0.279, 0.299, 0.161; ADL-Rundle-6 -0.246, -0.242, -0.260), and
# ADL-Rundle-6's again on 2026-12-21 with the box search's grid (MOTA
# -0.225, -0.251, -0.243; IDF1 0.355, 0.347, 0.352; with --detect MOTA
# -1.146, -1.165, -1.155 and IDF1 0.146, 0.156, 0.141).
# Deer's was lowered on 2026-12-22 (third stop), from 0.514 to 0.475, when
# each KLT feature came to be sought first where its last motion puts it:
# its seeds 1-3 went to 0.379, 0.587, 0.568 (mean 0.511) while its mean
# over seeds 1-8 rose from 0.504 to 0.519 and over seeds 9-16 held (0.461,
# 0.459). The old guard took the standard error from three seeds that
# agreed (0.033); over eight the deer's spread is 0.077, so a mean of three
# moves by 0.044 with the seeds alone, and 0.475 is the build before's
# 0.564 less twice that.
# ADL-Rundle-6's MOTA was raised on 2026-12-24 (fifth stop), when a new
# feature came to serve only a still target's lost corner (MOTA -0.209,
# -0.236, -0.196; over 24 seeds -0.177 against -0.251, every seed better).
# Freeman1's and suv's were raised on 2026-12-24 (seventh stop), when a
# shift against followed corners came to need a second pull (freeman1
# 0.223, 0.230, 0.215; suv 0.287, 0.351, 0.310). Subway's stays: its seeds
# 1-3 (0.235, 0.230, 0.513) fall in two groups, and the rule gives 0.139.
# On 2026-12-24 (eighth stop) colour_model both became the default and
# published boxes took the ground plane's size: subway's seeds 1-3 went to
# 0.514, 0.549, 0.513 (guard 0.475), deer's to 0.628, 0.639, 0.636 (0.546:
# the mean less twice the 0.044 its eight seeds' spread gives a mean of
# three), ADL-Rundle-6's MOTA to -0.106, -0.109, -0.134 and IDF1 to 0.380,
# 0.397, 0.362 (-0.217 and 0.330), PETS's MOTA to 0.293, 0.296, 0.322
# (0.204). Then the surround model came to refuse shifts beside another
# target too: ADL-Rundle-6's MOTA -0.063, 0.062, -0.063 and IDF1 0.394,
# 0.464, 0.402 (-0.121 and 0.370), PETS's MOTA 0.388, 0.295, 0.281 (0.221).
# PETS's were raised on 2026-12-25 (fourth stop), when published boxes
# took the first boxes' mean aspect: MOTA 0.412, 0.472, 0.423 (0.336) and
# IDF1 0.565, 0.675, 0.493 (0.472); over 24 seeds MOTA 0.337 -> 0.431,
# every seed better.
# Suv's and freeman1's were raised on 2026-12-25 (fifth stop), when a
# target alone in the tracker came to be kept while lost instead of
# dropped (suv 0.449, 0.493, 0.425; freeman1 0.251, 0.249, 0.250; over 24
# seeds suv 0.328 -> 0.439 and freeman1 0.229 -> 0.252).
# Subway's was raised on 2026-12-25 (seventh stop), when a held box's
# shift came to need to keep half of the target's own followed corners
# (0.693, 0.721, 0.717; over 24 seeds 0.529 -> 0.655, spread 0.070, so
# the mean of three less twice 0.040).
MIN_SUCCESS_AUC = {
    "dtb70_surfing06": 0.439, "otb_coke": 0.579, "otb_crossing": 0.594,
    "otb_deer": 0.546, "otb_freeman1": 0.200, "otb_motorrolling": 0.094,
    "otb_subway": 0.629, "otb_suv": 0.406, "vot2015_ball1": 0.733,
    "vot_bag": 0.448,
}
MIN_MOT = {
    "pets09_s2l1": {"mota": 0.336, "idf1": 0.472},
    "mot15_adl_rundle6_part": {"mota": -0.121, "idf1": 0.370},
}
# The protocol "no initial boxes", cornertrackdetect starting the tracks
# (cornertrack-eval --detect), set the same way on 2026-12-15 with the split
# of blobs side by side (PETS MOTA 0.445, 0.441, 0.452), and raised on
# 2026-12-25 with the pieces stacked one above another merged (PETS MOTA
# 0.497, 0.485, 0.515, IDF1 0.619, 0.610, 0.629; ADL-Rundle-6 MOTA -0.081,
# -0.063, -0.057, IDF1 0.293, 0.338, 0.319).
MIN_MOT_DETECT = {
    "pets09_s2l1": {"mota": 0.399, "idf1": 0.569},
    "mot15_adl_rundle6_part": {"mota": -0.167, "idf1": 0.267},
}
SEEDS = (1, 2, 3)


def main(argv):
    import ctscore
    import score_seeds
    import track_all
    if not os.path.isdir(ctscore.DATA):
        print(f"accuracy: no {ctscore.DATA}: skipped")
        return 77
    binary, plugins, out = argv[1:4]
    os.makedirs(out, exist_ok=True)
    failures = []

    def check(name, what, values, guard):
        value = sum(values) / len(values)
        ok = guard is not None and value >= guard
        shown = "none: add one" if guard is None else f"{guard:.3f}"
        seeds = ", ".join(f"{v:.3f}" for v in values)
        print(f"accuracy: {name} {what} {value:.3f} (seeds {seeds}; guard "
              f"{shown}) {'ok' if ok else 'LOW'}")
        if not ok:
            failures.append(f"{name} {what}")

    results = score_seeds.score_seeds(out, SEEDS, (), binary, plugins)
    for name, figs in results.items():
        if "auc" in figs:
            check(name, "success AUC", figs["auc"], MIN_SUCCESS_AUC.get(name))
            continue
        for k in ("mota", "idf1"):
            check(name, k, figs[k], MIN_MOT.get(name, {}).get(k))
    for name, (folder, frames, last) in ctscore.MULTI.items():
        base = os.path.join(ctscore.DATA, folder)
        figs = {}
        for seed in SEEDS:
            tracks = os.path.join(out, f"seed{seed}", f"{name}-detect.txt")
            track_all.run(os.path.join(base, frames), None, tracks, last,
                          [f"seed={seed}"], binary, plugins, ("--detect",))
            m = ctscore.mot_figures(os.path.join(base, "gt.txt"), tracks, last)
            for k in ("mota", "idf1"):
                figs.setdefault(k, []).append(m[k])
        for k in ("mota", "idf1"):
            check(name, f"{k} with --detect", figs[k],
                  MIN_MOT_DETECT.get(name, {}).get(k))
    if failures:
        print("accuracy: below the guard: " + ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
