"""The accuracy guard: cornertrack on every real sequence of ../shared/data
must not fall below the figures it measured when the guards were set, less a
margin. A guard against regressions, not a target. A sequence found there
without a guard fails, so that none goes unwatched. Exit 77 (skipped) when
../shared/data is absent.

    accuracy.py EVAL_BINARY PLUGIN_DIR OUT_DIR
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "scripts"))

# Measured 2026-12-14 with scripts/track_all.py (seed 1, defaults), the
# figures of docs/evaluation.md. Each guard is the measurement less 0.05
# (MOTA: less 0.1, as another seed alone moves it by up to 0.08).
MIN_SUCCESS_AUC = {
    "dtb70_surfing06": 0.423, "otb_coke": 0.479, "otb_crossing": 0.595,
    "otb_deer": 0.017, "otb_freeman1": 0.157, "otb_motorrolling": 0.290,
    "otb_subway": 0.167, "otb_suv": 0.233, "vot2015_ball1": 0.732,
    "vot_bag": 0.440,
}
MIN_MOT = {
    "pets09_s2l1": {"mota": 0.170, "idf1": 0.453},
    "mot15_adl_rundle6_part": {"mota": -0.353, "idf1": 0.301},
}


def main(argv):
    import ctscore
    import track_all
    if not os.path.isdir(ctscore.DATA):
        print(f"accuracy: no {ctscore.DATA}: skipped")
        return 77
    binary, plugins, out = argv[1:4]
    os.makedirs(out, exist_ok=True)
    failures = []

    def check(name, what, value, guard):
        ok = guard is not None and value >= guard
        shown = "none: add one" if guard is None else f"{guard:.3f}"
        print(f"accuracy: {name} {what} {value:.3f} (guard {shown}) "
              f"{'ok' if ok else 'LOW'}")
        if not ok:
            failures.append(f"{name} {what}")

    for name, (folder, _) in ctscore.SINGLE.items():
        tracks, _ = track_all.track_sequence(name, out, (), binary, plugins)
        gt = ctscore.read_boxes(os.path.join(ctscore.DATA, folder, "gt.txt"))
        rows = ctscore.read_rows(tracks)
        boxes = ctscore.single_track(rows[rows[:, 1] == 1], len(gt), gt[0])
        check(name, "success AUC", ctscore.otb_figures(boxes, gt)[
            "success_auc"], MIN_SUCCESS_AUC.get(name))
    for name, (folder, _, last) in ctscore.MULTI.items():
        tracks, _ = track_all.track_sequence(name, out, (), binary, plugins)
        m = ctscore.mot_figures(os.path.join(ctscore.DATA, folder, "gt.txt"),
                                tracks, last)
        for k in ("mota", "idf1"):
            check(name, k, m[k], MIN_MOT.get(name, {}).get(k))
    if failures:
        print("accuracy: below the guard: " + ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
