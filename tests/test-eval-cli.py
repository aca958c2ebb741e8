"""cornertrack-eval on the repository's demo clip: good runs write
MOTChallenge rows with the init file's ids; bad input gives a clear message
and a non-zero exit, never a crash.

    test-eval-cli.py EVAL_BINARY CLIP WORKDIR
"""
import os
import subprocess
import sys

binary, clip, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
failures = []


def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def run(*args, env=None):
    r = subprocess.run([binary, *args], capture_output=True, text=True,
                       timeout=120, env=env)
    return r.returncode, r.stdout + r.stderr


def expect(what, rc, out, code_ok, text):
    ok = code_ok(rc) and text in out and rc >= 0
    print(f"{'ok' if ok else 'FAIL'}: {what} (exit {rc})")
    if not ok:
        print(out)
        failures.append(what)


out = os.path.join(work, "tracks.txt")
mot = write("init.txt", "1,9,499,158,31.03,75.17,1,-1,-1,-1\n"
            "1,15,258,219,32.913,88.702,1,-1,-1,-1\n"
            "3,19,633,242,42.338,81.074,1,-1,-1,-1\n"
            "4,9,497,158,31,75,1,-1,-1,-1\n")
rc, text = run("--input", clip, "--init", mot, "--output", out, "--to", "6")
expect("MOT init runs", rc, text, lambda c: c == 0, "frames 6")
rows = [line.split(",") for line in open(out)]
ids = {int(r[1]) for r in rows}
frames = {int(r[0]) for r in rows}
if not (ids <= {9, 15, 19} and 9 in ids and all(len(r) == 10 for r in rows)
        and min(frames) == 1 and max(frames) <= 6
        and all(int(r[0]) >= 3 for r in rows if int(r[1]) == 19)):
    failures.append("rows")
    print("FAIL: rows", rows[:5])
else:
    print(f"ok: {len(rows)} rows, ids {sorted(ids)}")

otb = write("otb.txt", "499,158,31,75\n497,158,31,75\n")
rc, text = run("--input", clip, "--init", otb, "--output", out, "--from",
               "3", "--to", "5")
expect("OTB init from frame 3", rc, text, lambda c: c == 0, "frames 3")
first = min(int(line.split(",")[0]) for line in open(out))
if first != 3:
    failures.append("OTB first frame")
    print("FAIL: OTB first frame", first)

cases = [
    ("missing input", ["--input", os.path.join(work, "nope.avi"), "--init",
                       mot, "--output", out], "no such file"),
    ("missing init", ["--input", clip, "--init", os.path.join(work, "no.txt"),
                      "--output", out], "no.txt"),
    ("malformed row", ["--input", clip, "--init",
                       write("bad.txt", "1,2,3,4,5,6\n2,1,abc,4,5,6\n"),
                       "--output", out], "bad.txt:2"),
    ("id twice in a frame", ["--input", clip, "--init",
                             write("twice.txt", "1,7,10,10,20,20\n"
                                   "1,7,30,30,20,20\n"), "--output", out],
     "appears twice"),
    ("box outside the frame", ["--input", clip, "--init",
                               write("out.txt", "1,1,5000,5000,20,20\n"),
                               "--output", out], "outside"),
    ("box without area", ["--input", clip, "--init",
                          write("zero.txt", "1,1,10,10,0,20\n"),
                          "--output", out], "no area"),
    ("unknown property", ["--input", clip, "--init", mot, "--output", out,
                          "--prop", "no-such=1"], "no-such"),
    ("property out of range", ["--input", clip, "--init", mot, "--output",
                               out, "--prop", "duplicate-iou=2"],
     "duplicate-iou=2"),
    ("unknown enum value", ["--input", clip, "--init", mot, "--output", out,
                            "--prop", "colour-search=sometimes"],
     "colour-search=sometimes"),
    ("value that does not parse", ["--input", clip, "--init", mot,
                                   "--output", out, "--prop",
                                   "n-particles=many"], "n-particles"),
    ("missing arguments", ["--input", clip], "required"),
    ("bad frame range", ["--input", clip, "--init", mot, "--output", out,
                         "--from", "5", "--to", "2"], "range"),
]
# Issue 10's reproducers: a path is never a format or a pipeline fragment,
# and every id, frame and write is checked.
pct = os.path.join(work, "clip 100%.avi")
quote = os.path.join(work, 'vid"éo ! fakesink.avi')
for link in (pct, quote):
    if not os.path.exists(link):
        os.symlink(os.path.abspath(clip), link)
cases += [
    ("%s in a pattern", ["--input", os.path.join(work, "x%s.jpg"), "--init",
                         mot, "--output", out], "image pattern"),
    ("%n in a pattern", ["--input", os.path.join(work, "x%n.jpg"), "--init",
                         mot, "--output", out], "image pattern"),
    ("huge width in a pattern", ["--input",
                                 os.path.join(work, "x%999999999d.jpg"),
                                 "--init", mot, "--output", out],
     "image pattern"),
    ("pattern with no image", ["--input", os.path.join(work, "x%04d.jpg"),
                               "--init", mot, "--output", out], "no image"),
    ("frame past int", ["--input", clip, "--init",
                        write("f.txt", "1e20,1,10,10,20,20\n"), "--output",
                        out], "frame in 1.."),
    ("id past 32 bits", ["--input", clip, "--init",
                         write("i.txt", "1,4294967297,10,10,20,20\n"),
                         "--output", out], "id in 0.."),
    ("box past 2^24", ["--input", clip, "--init",
                       write("b.txt", "1,1,3e9,10,20,20\n"), "--output",
                       out], "2^24"),
    ("output that cannot be written", ["--input", clip, "--init", mot,
                                       "--output", "/dev/full", "--to", "3"],
     "could not write"),
    ("video in a missing folder", ["--input", clip, "--init", mot, "--output",
                                   out, "--to", "3", "--video",
                                   os.path.join(work, "no", "dir", "v.avi")],
     "for writing"),
    ("targets property that does not parse", ["--input", clip, "--init", mot,
                                              "--output", out, "--to", "3",
                                              "--prop", "targets=1,2,3"],
     "expected x,y,w,h"),
]
for what, args, text_expected in cases:
    rc, text = run(*args)
    expect(what, rc, text, lambda c: c > 0, text_expected)

for what, path in (("a video named with %", pct),
                   ("a path with UTF-8, a quote and '!'", quote)):
    rc, text = run("--input", path, "--init", mot, "--output", out, "--to",
                   "3")
    expect(what, rc, text, lambda c: c == 0, "frames 3")

zero = write("zero-id.txt", "1,0,499,158,31,75,1,-1,-1,-1\n")
rc, text = run("--input", clip, "--init", zero, "--output", out, "--to", "3")
expect("id 0 is written", rc, text, lambda c: c == 0, "frames 3")
if not any(line.split(",")[1] == "0" for line in open(out)):
    failures.append("id 0 rows")
    print("FAIL: no row for id 0")

# The element's n-threads changes the speed only: the clip's eight walkers
# give the same rows, byte for byte, on 1, 2 and 4 threads.
init = os.path.join(os.path.dirname(clip), "pets09-s2l1-first200-init.txt")
outputs = []
for n in (1, 2, 4):
    path = os.path.join(work, f"threads-{n}.txt")
    rc, text = run("--input", clip, "--init", init, "--output", path,
                   "--to", "60", "--prop", f"n-threads={n}")
    expect(f"{n} threads", rc, text, lambda c: c == 0, "frames 60")
    outputs.append(open(path, "rb").read() if rc == 0 else b"")
if not outputs[0] or outputs[1] != outputs[0] or outputs[2] != outputs[0]:
    failures.append("threads")
    print("FAIL: rows differ between 1, 2 and 4 threads")
else:
    rows_alike = outputs[0].count(b"\n")
    print(f"ok: {rows_alike} rows alike on 1, 2 and 4 threads")

# With the detector: no --init, every frame feeds the background model and
# --from limits the rows; the tracks keep their own ids.
path = os.path.join(work, "detect.txt")
rc, text = run("--input", clip, "--output", path, "--detect", "--from", "80",
               "--to", "120", "--detect-prop", "min-area=150")
expect("--detect without --init", rc, text, lambda c: c == 0, "frames")
rows = [line.split(",") for line in open(path)] if rc == 0 else []
if not rows or min(int(r[0]) for r in rows) < 80 \
        or max(int(r[0]) for r in rows) > 120:
    failures.append("detect rows")
    print("FAIL: detect rows", rows[:3])
else:
    print(f"ok: {len(rows)} rows from the detector's tracks, frames 80-120")
# The detector and the tracker run on threads of their own (a queue before
# each): the rows must not depend on how the threads were scheduled.
runs = []
for k in range(2):
    again = os.path.join(work, f"detect-{k}.txt")
    rc, text = run("--input", clip, "--output", again, "--detect", "--to",
                   "60", "--detect-prop", "min-area=150")
    expect(f"--detect run {k + 1}", rc, text, lambda c: c == 0, "frames 60")
    runs.append(open(again, "rb").read() if rc == 0 else b"")
if not runs[0] or runs[1] != runs[0]:
    failures.append("detect twice")
    print("FAIL: two --detect runs give different rows")
else:
    rows_alike = runs[0].count(b"\n")
    print(f"ok: {rows_alike} rows alike in two --detect runs")
rc, text = run("--input", clip, "--output", path, "--detect-prop",
               "min-area=150", "--init", mot)
expect("--detect-prop without --detect", rc, text, lambda c: c > 0,
       "needs --detect")
rc, text = run("--input", clip, "--output", path, "--detect",
               "--detect-prop", "min-area=-3")
expect("bad detector property", rc, text, lambda c: c > 0, "min-area=-3")

# The detector-free start: no --init either; the tracks start from moving
# features, also before --from, and keep their own ids.
path = os.path.join(work, "auto.txt")
rc, text = run("--input", clip, "--output", path, "--prop", "auto-init=motion",
               "--from", "40", "--to", "120")
expect("auto-init without --init", rc, text, lambda c: c == 0, "frames")
rows = [line.split(",") for line in open(path)] if rc == 0 else []
if not rows or min(int(r[0]) for r in rows) < 40:
    failures.append("auto-init rows")
    print("FAIL: auto-init rows", rows[:3])
else:
    print(f"ok: {len(rows)} rows from moving features, frames 40-120")
rc, text = run("--input", clip, "--output", path, "--prop", "auto-init=off")
expect("auto-init=off needs --init", rc, text, lambda c: c > 0, "--init")

# Without the plugin: a message that says where to look.
bare = dict(os.environ, GST_PLUGIN_PATH_1_0=work, GST_PLUGIN_PATH=work,
            GST_REGISTRY_1_0=os.path.join(work, "bare-registry.dat"))
rc, text = run("--input", clip, "--init", mot, "--output", out, env=bare)
expect("plugin missing", rc, text, lambda c: c > 0, "GST_PLUGIN_PATH")

print(f"eval-cli: {len(failures)} failed")
sys.exit(1 if failures else 0)
