"""The accuracy guard: cornertrack on the real sequences of ../shared/data
must not fall below the figures it measured when the thresholds were set
(docs/evaluation.md), less a margin. A guard against regressions, not a
target. Exit 77 (skipped) when ../shared/data is absent.

    accuracy.py EVAL_BINARY PLUGIN_DIR OUT_DIR
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "scripts"))

# Measured 2026-12-13 with scripts/evaluate.sh (docs/evaluation.md): success
# AUC otb_crossing 0.645, vot_bag 0.490, vot2015_ball1 0.782; PETS MOTA
# 0.270, IDF1 0.503. Each guard is the measurement less 0.05 (MOTA: less
# 0.1: another seed alone moves it by up to 0.08).
MIN_SUCCESS_AUC = {"otb_crossing": 0.595, "vot_bag": 0.440,
                   "vot2015_ball1": 0.732}
MIN_PETS = {"mota": 0.170, "idf1": 0.453}


def main(argv):
    import ctscore
    if not os.path.isdir(ctscore.DATA):
        print(f"accuracy: no {ctscore.DATA}: skipped")
        return 77
    binary, plugins, out = argv[1:4]
    os.makedirs(out, exist_ok=True)
    env = dict(os.environ, GST_PLUGIN_PATH=plugins)
    failures = []

    def run(inp, init, tracks, last):
        subprocess.run([binary, "--input", inp, "--init", init, "--output",
                        tracks, "--to", str(last), "-q"], env=env, check=True)

    for name, (folder, pattern) in ctscore.SINGLE.items():
        base = os.path.join(ctscore.DATA, folder)
        gt = ctscore.read_boxes(os.path.join(base, "gt.txt"))
        tracks = os.path.join(out, f"{name}.txt")
        run(os.path.join(base, pattern), os.path.join(base, "gt.txt"),
            tracks, len(gt))
        rows = ctscore.read_rows(tracks)
        boxes = ctscore.single_track(rows[rows[:, 1] == 1], len(gt), gt[0])
        auc = ctscore.otb_figures(boxes, gt)["success_auc"]
        ok = auc >= MIN_SUCCESS_AUC[name]
        print(f"accuracy: {name} success AUC {auc:.3f} "
              f"(guard {MIN_SUCCESS_AUC[name]:.3f}) {'ok' if ok else 'LOW'}")
        if not ok:
            failures.append(name)
    folder, video, last = ctscore.MULTI["pets09_s2l1"]
    gt = os.path.join(ctscore.DATA, folder, "gt.txt")
    init = os.path.join(out, "pets-init.txt")
    ctscore.multi_init(gt, last, init)
    tracks = os.path.join(out, "pets.txt")
    run(os.path.join(ctscore.DATA, folder, video), init, tracks, last)
    m = ctscore.mot_figures(gt, tracks, last)
    for k, guard in MIN_PETS.items():
        ok = m[k] >= guard
        print(f"accuracy: pets09_s2l1 {k} {m[k]:.3f} (guard {guard:.3f}) "
              f"{'ok' if ok else 'LOW'}")
        if not ok:
            failures.append(f"pets09_s2l1 {k}")
    if failures:
        print("accuracy: below the guard: " + ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
