"""The peers cornertrack is measured beside, run on the same frames from the
same initial boxes: OpenCV 4.6's trackers (Debian python3-opencv), a
MeanShift baseline as the paper uses, and GStreamer's cvtracker element.

Each run returns {frame: {id: (x, y, w, h)}} in the files' 1-based pixels and
the seconds spent in the tracker alone (decoding excluded).
"""
import time

import cv2
import numpy as np

OPENCV = {
    "KCF": lambda: cv2.TrackerKCF_create(),
    "CSRT": lambda: cv2.TrackerCSRT_create(),
    "MedianFlow": lambda: cv2.legacy.TrackerMedianFlow_create(),
    "MIL": lambda: cv2.TrackerMIL_create(),
    "MOSSE": lambda: cv2.legacy.TrackerMOSSE_create(),
}


class MeanShift:
    """The paper's baseline: a hue histogram of the first box, back-projected
    into each frame and followed by cv2.meanShift (OpenCV's own sample does
    the same); the box keeps its size."""

    def init(self, frame, box):
        x, y, w, h = [int(round(v)) for v in box]
        self.window = (x, y, max(w, 1), max(h, 1))
        hsv = cv2.cvtColor(frame, cv2.COLOR_BGR2HSV)
        roi = hsv[y:y + h, x:x + w]
        mask = cv2.inRange(roi, (0, 60, 32), (180, 255, 255))
        self.hist = cv2.calcHist([roi], [0], mask, [16], [0, 180])
        cv2.normalize(self.hist, self.hist, 0, 255, cv2.NORM_MINMAX)
        self.crit = (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 10, 1)
        return True

    def update(self, frame):
        hsv = cv2.cvtColor(frame, cv2.COLOR_BGR2HSV)
        back = cv2.calcBackProject([hsv], [0], self.hist, [0, 180], 1)
        _, self.window = cv2.meanShift(back, self.window, self.crit)
        return True, self.window


def make(name):
    return MeanShift() if name == "MeanShift" else OPENCV[name]()


def run_cv(name, frames, starts):
    """frames: iterable of (1-based index, BGR image); starts: {frame:
    [(id, box)]} with 1-based boxes. One tracker per id, as cornertrack
    gets; a tracker that reports failure is dropped."""
    trackers, out, busy = {}, {}, 0.0
    for f, img in frames:
        out[f] = {}
        t0 = time.perf_counter()
        for tid, tr in list(trackers.items()):
            ok, box = tr.update(img)
            if ok:
                out[f][tid] = tuple(float(v) + (1 if i < 2 else 0)
                                    for i, v in enumerate(box))
            else:
                del trackers[tid]
        for tid, box in starts.get(f, []):
            tr = make(name)
            b = (box[0] - 1, box[1] - 1, box[2], box[3])
            if name in ("MedianFlow", "MOSSE"):
                tr.init(img, tuple(float(v) for v in b))
            else:
                tr.init(img, tuple(int(round(v)) for v in b))
            trackers[tid] = tr
            out[f][tid] = tuple(box)
        busy += time.perf_counter() - t0
    return out, busy


def run_cvtracker(pattern, first_box, n_frames):
    """GStreamer's cvtracker element (its default algorithm, MedianFlow) on
    an image sequence, read back from the region-of-interest meta it adds."""
    import gi
    gi.require_version("Gst", "1.0")
    gi.require_version("GstVideo", "1.0")
    from gi.repository import Gst, GstVideo
    Gst.init(None)
    x, y, w, h = [int(round(v)) for v in first_box]
    caps = "image/png" if pattern.endswith(".png") else "image/jpeg"
    # GStreamer 1.22's jpegdec fails on one-channel JPEGs; libav's decoder
    # gives GRAY8 (as cornertrack-eval does).
    first = cv2.imread(pattern % 1, cv2.IMREAD_UNCHANGED)
    decoder = ("pngdec" if caps == "image/png" else
               "avdec_mjpeg" if first is not None and first.ndim == 2
               else "jpegdec")
    p = Gst.parse_launch(
        f'multifilesrc location="{pattern}" index=1 stop-index={n_frames} '
        f'caps="{caps},framerate=30/1" ! {decoder} ! videoconvert ! '
        f"identity name=before ! cvtracker draw-rect=false "
        f"object-initial-x={x - 1} object-initial-y={y - 1} "
        f"object-initial-width={w} object-initial-height={h} ! "
        f"identity name=after ! fakesink sync=false")
    out, state = {}, {"frame": 0, "t0": 0.0, "busy": 0.0}

    def before(pad, info):
        state["frame"] += 1
        state["t0"] = time.perf_counter()
        return Gst.PadProbeReturn.OK

    def after(pad, info):
        state["busy"] += time.perf_counter() - state["t0"]
        m = GstVideo.buffer_get_video_region_of_interest_meta_id(
            info.get_buffer(), 0)
        if m is not None:
            out[state["frame"]] = {1: (m.x + 1, m.y + 1, m.w, m.h)}
        return Gst.PadProbeReturn.OK

    p.get_by_name("before").get_static_pad("src").add_probe(
        Gst.PadProbeType.BUFFER, before)
    p.get_by_name("after").get_static_pad("sink").add_probe(
        Gst.PadProbeType.BUFFER, after)
    p.set_state(Gst.State.PLAYING)
    msg = p.get_bus().timed_pop_filtered(
        600 * Gst.SECOND, Gst.MessageType.EOS | Gst.MessageType.ERROR)
    p.set_state(Gst.State.NULL)
    if msg is None or msg.type == Gst.MessageType.ERROR:
        raise RuntimeError("cvtracker pipeline failed")
    return out, state["busy"]


def image_frames(pattern, n):
    for f in range(1, n + 1):
        yield f, cv2.imread(pattern % f)


def video_frames(path, last):
    cap = cv2.VideoCapture(path)
    f = 0
    while f < last:
        ok, img = cap.read()
        if not ok:
            break
        f += 1
        yield f, img
    cap.release()


def to_rows(out):
    rows = []
    for f in sorted(out):
        for tid, b in sorted(out[f].items()):
            rows.append((f, tid) + tuple(b))
    return rows


def write_rows(rows, path):
    with open(path, "w") as fh:
        for f, tid, x, y, w, h in rows:
            fh.write(f"{f},{tid},{x:.2f},{y:.2f},{w:.2f},{h:.2f},1,-1,-1,-1\n")


def single_rows(out, tid=1):
    return np.array([(f, tid) + out[f][tid] + (1, -1, -1, -1)
                     for f in sorted(out) if tid in out[f]]).reshape(-1, 10)
