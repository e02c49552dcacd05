#!/usr/bin/python3
"""A stand-in for sil_run in sil_campaign's tests: --print-params prints
a small parameter set; a run writes a result.json whose success and time
follow from the seed (success when the seed is odd, at 100 * seed s, or
at 100 * seed * 440 / cruise_pwm s with another cruise_pwm).
FAKE_FAIL_SEED makes that seed exit 3 without results; FAKE_HANG_SEED
makes that seed wait for SIGINT (then exit 130, results marked
interrupted). Each run writes an object.csv: the object pushed from
(1, 1) to (3.78, 1) for an even seed, to (2, 1.5) for an odd one. Every
run appends its seed to $FAKE_LOG. With FAKE_SERVE
set, --help names --serve and --serve serves runs as sil_run --serve does
(each a child process, stops passed on), noting each in $FAKE_SERVE_LOG.
With FAKE_FAULTS set, robot 0 dies at 50 s, standing as a guide when the
seed is a multiple of 3, pushing otherwise."""
import json
import os
import signal
import subprocess
import sys
import time

args = sys.argv[1:]


def serve():
    child = [None]

    def on_stop(sig, frame):
        if child[0] is None:
            sys.exit(130)
        child[0].send_signal(sig)
        stopped.append(sig)

    stopped = []
    signal.signal(signal.SIGINT, on_stop)
    signal.signal(signal.SIGTERM, on_stop)
    for line in sys.stdin:
        fields = line.rstrip("\n").split("\t")
        with open(fields[0], "a") as log:
            child[0] = subprocess.Popen(
                [sys.executable, os.path.abspath(__file__)] + fields[1:],
                stdout=log, stderr=log, stdin=subprocess.DEVNULL)
            rc = child[0].wait()
            child[0] = None
        if os.environ.get("FAKE_SERVE_LOG"):
            with open(os.environ["FAKE_SERVE_LOG"], "a") as f:
                f.write("%s\n" % fields[1:])
        print(rc, flush=True)
        if stopped:
            sys.exit(130)
    sys.exit(0)


if args == ["--help"]:
    print("usage: fake_sil_run%s" % (" [--serve]" if os.environ.get(
        "FAKE_SERVE") else ""))
    sys.exit(0)
if args == ["--serve"] and os.environ.get("FAKE_SERVE"):
    serve()


def opt(name, default=None):
    return args[args.index(name) + 1] if name in args else default


params = {"cruise_pwm": 440, "guide_spacing_m": 3.5}
preset = opt("--preset", "default")
for i, a in enumerate(args):
    if a == "--set":
        k, v = args[i + 1].split("=", 1)
        if k not in params:
            sys.stderr.write("--set %s: unknown firmware parameter '%s'\n"
                             % (args[i + 1], k))
            sys.exit(2)
        params[k] = json.loads(v)
if "--print-params" in args:
    print(json.dumps({"firmware_preset": preset, "firmware": params}))
    sys.exit(0)
seed = int(opt("--seed", "1"))
out = opt("--out")
if os.environ.get("FAKE_LOG"):
    with open(os.environ["FAKE_LOG"], "a") as f:
        f.write("%d\n" % seed)
interrupted = False
if str(seed) == os.environ.get("FAKE_HANG_SEED"):
    stop = []
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    with open(os.path.join(out, "hanging"), "w"):
        pass
    while not stop:
        time.sleep(0.05)
    interrupted = True
if str(seed) == os.environ.get("FAKE_FAIL_SEED"):
    sys.stderr.write("fake: the camera failed\n")
    sys.exit(3)
until = float(opt("--until", "3600"))
home_s = 100.0 * seed * 440 / params["cruise_pwm"]
success = seed % 2 == 1 and home_s <= until and not interrupted
r = {"scenario": args[0], "seed": seed,
     "robots": int(opt("--robots", "6")), "success": success,
     "interrupted": interrupted,
     "sim_time_s": home_s if success else until,
     "time_to_home_s": home_s if success else None,
     "guide_phase_s": 10.0 * seed, "guides": {"count": seed % 3,
                                              "positions": []},
     "wall_time_s": 0.01, "real_time_factor": 1000.0, "robots_final": [],
     "time_limit_s": until, "firmware_preset": preset, "firmware": params}
if os.environ.get("FAKE_FAULTS"):
    guide = seed % 3 == 0
    r["faults"] = [{"kind": "death", "robot": 0, "from_s": 50,
                    "until_s": None,
                    "state": "guide/light-and-turn" if guide
                    else "push/push-object", "guide": guide}]
# The object from (1, 1): even seeds leave it against the side of a
# 4 m wide arena, odd ones in the open.
end = (3.78, 1.0) if seed % 2 == 0 else (2.0, 1.5)
with open(os.path.join(out, "object.csv"), "w") as f:
    f.write("t,x,y\n0,1,1\n%g,%g,%g\n" % ((r["sim_time_s"],) + end))
with open(os.path.join(out, "result.json"), "w") as f:
    json.dump(r, f)
print("fake: done")
sys.exit(130 if interrupted else 0 if success else 1)
