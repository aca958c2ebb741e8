"""Scoring for cornertrack's evaluation, by the libraries that define it:
MOT figures from py-motmetrics (IoU 0.5), single-target figures as the OTB
benchmark defines them, from GOT-10k's toolkit (got10k.utils.metrics), whose
rect_iou and center_error are the OTB experiment's own.

Both scripts/evaluate.py and tests/accuracy.py use this module.
"""
import os
import re

import numpy as np

DATA = os.environ.get(
    "CT_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "shared",
                            "data"))



def _frames(base):
    """The frames of a sequence folder: an image pattern (img/%0Nd.ext from
    the first file's name) or the one video file; None when neither."""
    img = os.path.join(base, "img")
    if os.path.isdir(img):
        names = sorted(os.listdir(img))
        m = names and re.fullmatch(r"(\d+)\.(jpg|jpeg|png)", names[0])
        if m:
            return f"img/%0{len(m.group(1))}d.{m.group(2)}"
    for name in sorted(os.listdir(base)):
        if name.endswith((".avi", ".mp4", ".mkv", ".webm", ".mov")):
            return name
    return None


def discover(data=None):
    """Every sequence folder of data (../shared/data): single-target ones
    (gt.txt of x,y,w,h rows) as {name: (folder, frames)} and multi-target ones
    (MOTChallenge gt.txt) as {name: (folder, frames, last ground-truth
    frame)}, each sorted by name. No list to keep up to date."""
    data = data or DATA
    single, multi = {}, {}
    if not os.path.isdir(data):
        return single, multi
    for name in sorted(os.listdir(data)):
        base = os.path.join(data, name)
        gt = os.path.join(base, "gt.txt")
        frames = _frames(base) if os.path.isfile(gt) else None
        if frames is None:
            continue
        rows = np.loadtxt(gt, delimiter=",", ndmin=2)
        if rows.shape[1] == 4:
            single[name] = (name, frames)
        elif rows.shape[1] >= 6:
            multi[name] = (name, frames, int(rows[:, 0].max()))
    return single, multi


SINGLE, MULTI = discover()


def read_rows(path):
    """MOTChallenge rows as an (n, 10) float array (empty file: no rows)."""
    rows = np.loadtxt(path, delimiter=",", ndmin=2)
    return rows if rows.size else np.zeros((0, 10))


def read_boxes(path):
    return np.loadtxt(path, delimiter=",", ndmin=2)[:, :4]


def single_track(rows, n_frames, first_box):
    """One box per frame from tracker rows of one id; where the tracker
    reported nothing (lost), its last box counts, as OTB's protocol says."""
    boxes = np.zeros((n_frames, 4))
    last = np.asarray(first_box, dtype=float)
    by_frame = {int(r[0]): r[2:6] for r in rows}
    for f in range(1, n_frames + 1):
        if f in by_frame:
            last = by_frame[f]
        boxes[f - 1] = last
    return boxes


def cornertrack_boxes(tracks_path, gt):
    """One box per frame of gt from cornertrack's tracks file of a single
    target: the rows of id 1, the one the init file starts."""
    rows = read_rows(tracks_path)
    return single_track(rows[rows[:, 1] == 1], len(gt), gt[0])


def otb_figures(boxes, gt):
    """Mean centre error, precision at 20 px and success AUC over IoU
    thresholds 0 to 1 (21 of them, as in OTB)."""
    from got10k.utils.metrics import center_error, rect_iou
    ious = rect_iou(boxes, gt)
    errors = center_error(boxes, gt)
    thresholds = np.linspace(0, 1, 21)
    success = np.array([(ious > t).mean() for t in thresholds])
    precision_curve = np.array([(errors <= t).mean() for t in range(51)])
    return {
        "mean_centre_error": float(errors.mean()),
        "precision20": float((errors <= 20).mean()),
        "success_auc": float(success.mean()),
        "success_curve": success,
        "precision_curve": precision_curve,
    }


def mot_figures(gt_path, tracks_path, last_frame):
    """MOTA, IDF1, ID switches, mostly tracked and lost at IoU 0.5."""
    import motmetrics as mm
    gt = mm.io.loadtxt(gt_path, fmt="mot15-2D", min_confidence=1)
    ts = mm.io.loadtxt(tracks_path, fmt="mot15-2D", min_confidence=-1)
    gt = gt[gt.index.get_level_values(0) <= last_frame]
    ts = ts[ts.index.get_level_values(0) <= last_frame]
    acc = mm.utils.compare_to_groundtruth(gt, ts, "iou", distth=0.5)
    mh = mm.metrics.create()
    names = ["mota", "idf1", "num_switches", "mostly_tracked",
             "mostly_lost", "num_unique_objects", "motp"]
    s = mh.compute(acc, metrics=names, name="x")
    return {n: float(s[n]["x"]) for n in names}


def multi_init(gt_path, last_frame, out_path):
    """Each ground-truth id's first visible row (flag 1) up to last_frame:
    the protocol adds every target at the first frame it appears."""
    rows = read_rows(gt_path)
    rows = rows[(rows[:, 0] <= last_frame) & (rows[:, 6] == 1)]
    seen, keep = set(), []
    for r in rows[np.lexsort((rows[:, 0], rows[:, 1]))]:
        if int(r[1]) not in seen:
            seen.add(int(r[1]))
            keep.append(r)
    keep.sort(key=lambda r: (r[0], r[1]))
    with open(out_path, "w") as f:
        for r in keep:
            f.write(",".join(f"{v:g}" for v in r) + "\n")
    return keep
