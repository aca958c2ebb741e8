"""The peers of the protocol "no initial boxes": a detector and a
multi-object tracker from PyPI's `trackers` (ByteTrack, SORT), run on every
frame of a video with nothing given at the start.

Detectors:
- "MOG2": OpenCV's background subtractor with the settings, morphology and
  filters of cornertrackdetect's defaults, so that the blobs are the ones
  cornertrack gets; every blob scores 1, as a blob has no confidence.
- "HOG": OpenCV's HOG people detector (Dalal and Triggs, 2005); its box is
  the person inside the 64x128 window, which holds a margin of 16 px on
  each side of its training people, and its SVM margin is the score. The
  window finds people 96 px tall or taller, and PETS's walkers are about
  80 px: frames narrower than 1280 px are enlarged 1.5 times first (the
  boxes are brought back), which doubles its recall there.

    auto_peers.py VIDEO LAST DETECTOR TRACKER OUT.txt
"""
import sys
import time

import cv2
import numpy as np

import ctpeers

# cornertrackdetect's min-area, min-fill, split-valley and stack-gap
MIN_AREA, MIN_FILL, SPLIT_VALLEY, STACK_GAP = 100, 0.2, 0.6, 10.0
# lib/detect/ct-heights.cpp's objects kept, bands, band size and R^2
HEIGHTS_SEEN, HEIGHTS_BANDS, HEIGHTS_BAND_MIN, EXPLAINED = 4096, 8, 5, 0.9
MIN_PIECE = 3  # lib/detect/ct-groups.cpp's narrowest piece
HOG_MARGIN = 16 / 64, 16 / 128  # of the window, each side (Dalal-Triggs)
HOG_ENLARGE, HOG_ENLARGE_BELOW = 1.5, 1280  # the factor, and for what width


def split_blob(blob, x, y):
    """cornertrackdetect's cut between objects side by side
    (lib/detect/ct-groups.cpp): blob is the component's mask in its box at
    (x, y); the boxes of its pieces, x0, y0, x1, y1."""
    counts = blob.sum(0).astype(float)
    ranges, boxes = [(0, blob.shape[1])], []
    while ranges:
        a, b = ranges.pop()
        cut = None
        if b - a >= 2 * MIN_PIECE + 1:
            k = max(1, int(round((b - a) / 8))) | 1
            smooth = np.convolve(counts[a:b], np.ones(k), "same") / k
            best = SPLIT_VALLEY
            for c in range(MIN_PIECE, b - a - MIN_PIECE):
                peak = min(smooth[:c].max(), smooth[c:].max())
                if peak > 0 and smooth[c] / peak < SPLIT_VALLEY \
                        and smooth[c] / peak < best:
                    best, cut = smooth[c] / peak, a + c
        if cut is not None:
            ranges += [(cut, b), (a, cut)]
            continue
        cols = np.nonzero(counts[a:b])[0]
        rows = np.nonzero(blob[:, a:b].any(1))[0]
        if counts[a:b].sum() >= MIN_AREA:
            boxes.append((x + a + cols[0], y + rows[0], x + a + cols[-1] + 1,
                          y + rows[-1] + 1))
    return boxes


class Heights:
    """lib/detect/ct-heights.cpp: the objects' height as a line in their
    foot row, fitted to the median height of each eighth of the objects
    seen lately, ordered by foot row."""

    def __init__(self):
        self.seen, self.line = np.zeros((0, 2)), None  # foot row, height

    def add(self, boxes):
        rows = np.array([(b[3], b[3] - b[1]) for b in boxes], float)
        self.seen = np.concatenate([self.seen, rows.reshape(-1, 2)])[
            -HEIGHTS_SEEN:]

    def fit(self):
        # In numpy: it runs inside the peers' timed loop, on every frame.
        self.line = None
        n = len(self.seen)
        if n < HEIGHTS_BANDS * HEIGHTS_BAND_MIN:
            return
        p = self.seen[np.argsort(self.seen[:, 0], kind="stable")]
        edges = [n * b // HEIGHTS_BANDS for b in range(HEIGHTS_BANDS + 1)]
        bands = list(zip(edges[:-1], edges[1:]))
        xs = np.array([p[(lo + hi) // 2, 0] for lo, hi in bands])
        ys = np.array([np.partition(p[lo:hi, 1], (hi - lo) // 2)
                       [(hi - lo) // 2] for lo, hi in bands])
        sxx = ((xs - xs.mean()) ** 2).sum()
        syy = ((ys - ys.mean()) ** 2).sum()
        sxy = ((xs - xs.mean()) * (ys - ys.mean())).sum()
        if sxx > 0 and syy > 0 and sxy > 0 and \
                sxy * sxy / (sxx * syy) > EXPLAINED:
            slope = sxy / sxx
            self.line = (slope, ys.mean() - slope * xs.mean())

    def one_object(self, top, foot):
        return self.line is None or \
            foot - top < 1.5 * (self.line[0] * foot + self.line[1])


def stack(stats, heights):
    """lib/detect/ct-groups.cpp's ct_stack_blobs: the components' groups,
    those stacked one above another merged (each a list of labels)."""
    n = len(stats)
    parent = list(range(n))
    rows = [(y, y + h) for _, y, _, h, _ in stats]  # each stack's, at its root

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    order = sorted(range(1, n), key=lambda i: stats[i][0]) \
        if STACK_GAP > 0 else []
    for k, a in enumerate(order):
        xa, ya, wa, ha = stats[a][:4]
        for b in order[k + 1:]:
            xb, yb, wb, hb = stats[b][:4]
            if xb >= xa + wa:
                break
            overlap = min(xa + wa, xb + wb) - max(xa, xb)
            apart = max(ya, yb) - min(ya + ha, yb + hb)
            if 2 * overlap < min(wa, wb) or \
                    not apart < STACK_GAP * min(ha, hb):
                continue
            ra, rb = root(a), root(b)
            whole = (min(rows[ra][0], rows[rb][0]),
                     max(rows[ra][1], rows[rb][1]))
            if ra != rb and heights.one_object(*whole):
                parent[max(ra, rb)] = min(ra, rb)
                rows[min(ra, rb)] = whole
    groups = {}
    for i in range(1, n):
        groups.setdefault(root(i), []).append(i)
    return list(groups.values())


class Mog2:
    def __init__(self):
        self.mog = cv2.createBackgroundSubtractorMOG2(500, 16, True)
        self.open = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (3, 3))
        self.close = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (9, 9))
        self.heights = Heights()

    def __call__(self, img):
        mask = self.mog.apply(img)
        mask = np.where(mask == 255, 255, 0).astype(np.uint8)
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, self.open)
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, self.close)
        n, labels, stats, _ = cv2.connectedComponentsWithStats(mask, 8)
        boxes = []
        for group in stack(stats, self.heights):
            x0 = min(stats[i][0] for i in group)
            y0 = min(stats[i][1] for i in group)
            x1 = max(stats[i][0] + stats[i][2] for i in group)
            y1 = max(stats[i][1] + stats[i][3] for i in group)
            area = sum(stats[i][4] for i in group)
            if area >= MIN_AREA and area >= MIN_FILL * (x1 - x0) * (y1 - y0):
                blob = np.isin(labels[y0:y1, x0:x1], group)
                boxes += split_blob(blob, x0, y0)
        self.heights.add(boxes)
        self.heights.fit()
        return np.array(boxes, float).reshape(-1, 4), np.ones(len(boxes))


class Hog:
    def __init__(self):
        self.hog = cv2.HOGDescriptor()
        self.hog.setSVMDetector(cv2.HOGDescriptor_getDefaultPeopleDetector())

    def __call__(self, img):
        k = HOG_ENLARGE if img.shape[1] < HOG_ENLARGE_BELOW else 1.0
        if k != 1.0:
            img = cv2.resize(img, None, fx=k, fy=k,
                             interpolation=cv2.INTER_LINEAR)
        rects, weights = self.hog.detectMultiScale(
            img, winStride=(8, 8), padding=(8, 8), scale=1.05)
        r = np.array(rects, float).reshape(-1, 4) / k
        margin = r[:, 2:] * HOG_MARGIN
        boxes = np.column_stack([r[:, :2] + margin,
                                 r[:, :2] + r[:, 2:] - margin])
        return boxes, np.array(weights, float).reshape(-1)


def make_tracker(name):
    from trackers import ByteTrackTracker, SORTTracker
    return {"ByteTrack": ByteTrackTracker, "SORT": SORTTracker}[name](
        frame_rate=25.0)


def run(video, last, detector, tracker):
    """MOTChallenge rows (frame, id, x, y, w, h) and the frames per second
    of detection and tracking together (decoding left out)."""
    import supervision as sv
    detect = {"MOG2": Mog2, "HOG": Hog}[detector]()
    track = make_tracker(tracker)
    frames = (ctpeers.image_frames(video, last) if "%" in video
              else ctpeers.video_frames(video, last))
    rows, busy = [], 0.0
    for f, img in frames:
        t0 = time.perf_counter()
        boxes, scores = detect(img)
        dets = sv.Detections(xyxy=boxes, confidence=scores,
                             class_id=np.zeros(len(boxes), int))
        out = track.update(dets)
        busy += time.perf_counter() - t0
        for (x0, y0, x1, y1), tid in zip(out.xyxy, out.tracker_id):
            if tid >= 0:
                rows.append((f, int(tid) + 1, x0, y0, x1 - x0, y1 - y0))
    return rows, last / busy


def main():
    video, last, detector, tracker, out = sys.argv[1:6]
    rows, fps = run(video, int(last), detector, tracker)
    ctpeers.write_rows(rows, out)
    print(f"{detector} + {tracker}: {fps:.1f} fps")


if __name__ == "__main__":
    main()
