#!/usr/bin/python3
"""check_replay.py - open sil_run's replay.html in headless Chromium and
check it against the run's CSV files (docs/replay.md, "Testing").

  check_replay.py --sil-run PATH --scenario exp1.yaml --work DIR

1. runs a short scenario with --out DIR/run;
2. loads replay.html#t=30 and reads the page's own state (#replay-state,
   via --dump-dom): every robot's position, heading, state and shell must
   be those of robot_<id>.csv at t = 30 s; at t = 12.25 s, half-way between
   two samples, the page must show the midpoint;
3. takes a screenshot at t = 30 s and finds each robot's shell colour where
   the CSV says the robot is;
4. breaks the data block (truncated, then empty) and expects a clear
   message on the page rather than a blank one.

Chromium's start-up on a loaded machine can take long: each launch has a
generous bound (CHROMIUM_TIMEOUT_S) and one retry, and nothing is timed.
Exit status 0 when everything holds; the first failure is printed.
"""
import argparse
import csv
import html
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

CHROMIUM_TIMEOUT_S = 300
WINDOW = "1280,800"  # the page is told a canvas size that fits
SHELL = {False: (40, 170, 60), True: (255, 150, 20)}


class Failure(Exception):
    pass


def chromium_binary():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    raise Failure("no chromium on PATH: run `make deps` (Debian package "
                  "chromium)")


def chromium(args, work):
    """Run headless Chromium with a fresh profile; its stdout."""
    for attempt in (1, 2):
        profile = tempfile.mkdtemp(prefix="profile-", dir=work)
        cmd = [chromium_binary(), "--headless", "--no-sandbox",
               "--disable-gpu", "--disable-background-networking",
               "--disable-component-update", "--disable-sync",
               "--no-first-run", "--hide-scrollbars",
               "--force-device-scale-factor=1",
               "--window-size=" + WINDOW,
               "--user-data-dir=" + profile] + args
        try:
            out = subprocess.run(cmd, stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE,
                                 timeout=CHROMIUM_TIMEOUT_S, check=False)
        except subprocess.TimeoutExpired:
            print("chromium did not finish within %d s (attempt %d)"
                  % (CHROMIUM_TIMEOUT_S, attempt))
            continue
        finally:
            shutil.rmtree(profile, ignore_errors=True)
        if out.returncode == 0:
            return out.stdout.decode("utf-8", "replace")
        print("chromium exit status %d (attempt %d): %s"
              % (out.returncode, attempt,
                 out.stderr.decode("utf-8", "replace")[-2000:]))
    raise Failure("chromium failed twice: " + " ".join(args))


def page_state(url, work):
    dom = chromium(["--dump-dom", url], work)
    m = re.search(r'<pre id="replay-state"[^>]*>(.*?)</pre>', dom, re.S)
    if not m:
        raise Failure("no #replay-state in the page at " + url)
    return json.loads(html.unescape(m.group(1)))


def page_message(url, work):
    dom = chromium(["--dump-dom", url], work)
    m = re.search(r'<div id="message"([^>]*)>(.*?)</div>', dom, re.S)
    return (m.group(1) if m else ""), html.unescape(m.group(2) if m else "")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def row_at(rows, t):
    for r in rows:
        if abs(float(r["t"]) - t) < 1e-9:
            return r
    raise Failure("no sample at t = %g s" % t)


def angle_diff(a, b):
    d = (a - b) % (2 * math.pi)
    return min(d, 2 * math.pi - d)


def check_poses(state, out_dir, t, robots):
    if state.get("status") != "ready":
        raise Failure("page not ready: %r" % state)
    if abs(state["t"] - t) > 1e-9:
        raise Failure("page shows t = %r, asked for %g" % (state["t"], t))
    if len(state["robots"]) != robots:
        raise Failure("page shows %d robots, not %d"
                      % (len(state["robots"]), robots))
    for r in state["robots"]:
        row = row_at(read_csv(os.path.join(out_dir, "robot_%d.csv"
                                           % r["id"])), t)
        # Millimetres and 1/4096 turn are the page's fixed point.
        if (abs(r["x"] - float(row["x"])) > 0.001 or
                abs(r["y"] - float(row["y"])) > 0.001):
            raise Failure("robot %d at (%.4f, %.4f) on the page, (%s, %s) "
                          "in its CSV" % (r["id"], r["x"], r["y"],
                                          row["x"], row["y"]))
        if angle_diff(r["yaw"], float(row["yaw"])) > 0.002:
            raise Failure("robot %d heading %.4f on the page, %s in its CSV"
                          % (r["id"], r["yaw"], row["yaw"]))
        if r["state"] != row["state"]:
            raise Failure("robot %d in state %r on the page, %r in its CSV"
                          % (r["id"], r["state"], row["state"]))
        if r["guide"] != (row["guide"] == "1"):
            raise Failure("robot %d guide %r on the page, %s in its CSV"
                          % (r["id"], r["guide"], row["guide"]))


def check_midpoint(state, out_dir, t0, t1):
    t = (t0 + t1) / 2
    if abs(state["t"] - t) > 1e-9:
        raise Failure("page shows t = %r, asked for %g" % (state["t"], t))
    for r in state["robots"]:
        rows = read_csv(os.path.join(out_dir, "robot_%d.csv" % r["id"]))
        a, b = row_at(rows, t0), row_at(rows, t1)
        for k in ("x", "y"):
            mid = (float(a[k]) + float(b[k])) / 2
            if abs(r[k] - mid) > 0.001:
                raise Failure("robot %d %s = %.4f at t = %g on the page, "
                              "not the midpoint %.4f" % (r["id"], k, r[k],
                                                         t, mid))


def read_png(path):
    """8-bit RGB or RGBA, non-interlaced (what Chromium writes)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise Failure(path + " is not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = \
                struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise Failure("%s: unexpected PNG format" % path)
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for j in range(height):
        f = raw[j * (stride + 1)]
        line = bytearray(raw[j * (stride + 1) + 1:(j + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else b if pb <= pc else c
                line[i] = (line[i] + pred) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def check_screenshot(png, state, out_dir, t):
    width, height, bpp, rows = read_png(png)
    view = state["view"]

    def pixel(i, j):
        o = i * bpp
        return tuple(rows[j][o:o + 3])

    for r in state["robots"]:
        row = row_at(read_csv(os.path.join(out_dir, "robot_%d.csv"
                                           % r["id"])), t)
        u = view["left"] + float(row["x"]) * view["scale"]
        v = view["top"] - float(row["y"]) * view["scale"]
        want = SHELL[row["guide"] == "1"]
        yaw = float(row["yaw"])
        rad = view["robot_px"]

        def is_shell(x, y):
            i, j = int(x), int(y)
            if not (0 <= i < width and 0 <= j < height):
                raise Failure("robot %d is off the screenshot" % r["id"])
            got = pixel(i, j)
            return max(abs(g - w) for g, w in zip(got, want)) <= 30

        # The heading tick starts a third of the radius out: the centre
        # and a pixel around it on the side away from the tick, then four
        # points three quarters out (the tick may cover one): a robot drawn
        # more than a quarter radius off its CSV place fails.
        back = 0.2 * rad
        near = sum(is_shell(u - back * math.cos(yaw) + du,
                            v + back * math.sin(yaw) + dv)
                   for du, dv in ((0, 0), (-1, 0), (1, 0), (0, -1), (0, 1)))
        rim = sum(is_shell(u + 0.75 * rad * math.cos(yaw + a),
                           v - 0.75 * rad * math.sin(yaw + a))
                  for a in (math.pi / 4, 3 * math.pi / 4, 5 * math.pi / 4,
                            7 * math.pi / 4))
        if near < 4 or rim < 3:
            raise Failure("robot %d: shell colour %r not found in the "
                          "screenshot around (%.1f, %.1f), where its CSV "
                          "puts it" % (r["id"], want, u, v))


def broken_copy(src, dst, replacement):
    with open(src, encoding="utf-8") as f:
        page = f.read()
    m = re.search(r'(<script id="replay-data"[^>]*>)(.*?)(</script>)',
                  page, re.S)
    if not m:
        raise Failure("replay.html has no data block")
    with open(dst, "w", encoding="utf-8") as f:
        f.write(page[:m.start(2)] + replacement(m.group(2)) +
                page[m.end(2):])


def check_error_page(path, work, expect):
    attrs, text = page_message("file://" + path, work)
    if "hidden" in attrs or expect not in text:
        raise Failure("%s: expected a visible message with %r, got %r"
                      % (path, expect, text))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sil-run", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()

    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    out_dir = os.path.join(a.work, "run")
    run = subprocess.run([a.sil_run, a.scenario, "--seed", "1", "--until",
                          "40", "--quiet", "--out", out_dir],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if run.returncode != 1:
        raise Failure("sil_run exit status %d (1 expected: time limit): %s"
                      % (run.returncode, run.stdout.decode()))
    page = os.path.join(out_dir, "replay.html")
    robots = len([n for n in os.listdir(out_dir)
                  if re.match(r"robot_\d+\.csv$", n)])

    state = page_state("file://%s#t=30&size=900x700" % page, a.work)
    check_poses(state, out_dir, 30.0, robots)
    print("t = 30 s: %d robots where their CSV says" % robots)

    check_midpoint(page_state("file://%s#t=12.25" % page, a.work), out_dir,
                   12.0, 12.5)
    print("t = 12.25 s: robots half-way between their samples")

    png = os.path.join(a.work, "t30.png")
    chromium(["--screenshot=" + png, "file://%s#t=30&size=900x700" % page], a.work)
    check_screenshot(png, state, out_dir, 30.0)
    print("screenshot at t = 30 s: every robot's shell where its CSV says")

    truncated = os.path.join(a.work, "truncated.html")
    broken_copy(page, truncated, lambda d: d[:len(d) // 2])
    check_error_page(truncated, a.work, "broken")
    empty = os.path.join(a.work, "empty.html")
    broken_copy(page, empty, lambda d: "")
    check_error_page(empty, a.work, "empty")
    print("broken and empty data: a clear message on the page")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Failure as e:
        print("check_replay: FAILED: %s" % e)
        sys.exit(1)
