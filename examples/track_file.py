#!/usr/bin/python3
"""Tracks objects in a video file and prints every track of every frame,
through GObject introspection (Debian: python3-gi, gir1.2-gstreamer-1.0).

    track_file.py VIDEO "x,y,w,h[;x,y,w,h...]" [MAX_FRAMES]

PyGObject cannot iterate a buffer's meta in GStreamer 1.22 (the iterator's
state pointer is not introspectable), so this reads the tracks from the
element messages that post-messages=true posts for every frame.
"""
import sys

import gi

gi.require_version("Gst", "1.0")
from gi.repository import GLib, Gst  # noqa: E402


def main(argv):
    Gst.init(None)
    if len(argv) < 3:
        print(f"usage: {argv[0]} VIDEO 'x,y,w,h[;...]' [MAX_FRAMES]",
              file=sys.stderr)
        return 2
    max_frames = int(argv[3]) if len(argv) > 3 else -1
    pipeline = Gst.parse_launch(
        "filesrc name=src ! decodebin ! videoconvert ! "
        "cornertrack name=tracker post-messages=true ! fakesink sync=false")
    pipeline.get_by_name("src").set_property("location", argv[1])
    tracker = pipeline.get_by_name("tracker")
    tracker.set_property("targets", argv[2])
    tracker.connect("target-dropped",
                    lambda _element, track: print(f"track {track} dropped"))

    loop = GLib.MainLoop()
    frames = [0]
    status = [0]

    def on_message(_bus, msg):
        if msg.type == Gst.MessageType.ELEMENT:
            s = msg.get_structure()
            if s.get_name() != "cornertrack":
                return True
            frames[0] += 1
            t = s.get_value("timestamp") / Gst.SECOND
            for track in s.get_value("tracks"):
                print(f"frame {frames[0]} {t:.3f}s track {track['id']} "
                      f"{track['state']} box {track['x']},{track['y']} "
                      f"{track['w']}x{track['h']} "
                      f"confidence {track['confidence']:.2f}")
            if frames[0] == max_frames:
                loop.quit()
        elif msg.type == Gst.MessageType.ERROR:
            err, _debug = msg.parse_error()
            print(f"error: {err.message}", file=sys.stderr)
            status[0] = 1
            loop.quit()
        elif msg.type == Gst.MessageType.EOS:
            loop.quit()
        return True

    bus = pipeline.get_bus()
    bus.add_signal_watch()
    bus.connect("message", on_message)
    pipeline.set_state(Gst.State.PLAYING)
    loop.run()
    pipeline.set_state(Gst.State.NULL)
    bus.remove_signal_watch()
    return status[0] if frames[0] > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
