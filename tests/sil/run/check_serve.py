#!/usr/bin/python3
"""sil_run --serve as sil_campaign uses it: runs forked from one server
give the files sil_run alone gives, bit for bit (but for the wall time in
result.json), the second run as the first; a bad request gets exit status
2 and its message in its log, and the server goes on; a stop during a run
ends it as interrupted (exit 130, result.json marked so) and then the
server; the end of input ends the server with status 0.
Usage: check_serve.py SIL_RUN SCENARIO_DIR WORK_DIR"""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

failures = []


def check(ok, what):
    print("%s %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def same_outputs(a, b):
    """Every file of run folder a is in b with the same bytes; result.json
    the same but for the wall time."""
    names = sorted(os.listdir(a))
    if names != sorted(os.listdir(b)):
        return False
    for name in names:
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        if name == "result.json":
            ra, rb = (json.load(open(p)) for p in (pa, pb))
            for r in (ra, rb):
                r.pop("wall_time_s")
                r.pop("real_time_factor")
            if ra != rb:
                return False
        elif open(pa, "rb").read() != open(pb, "rb").read():
            return False
    return True


def serve(sil_run):
    return subprocess.Popen([sil_run, "--serve"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, bufsize=1)


def request(server, log, args):
    server.stdin.write("\t".join([log] + args) + "\n")
    server.stdin.flush()
    return int(server.stdout.readline())


def main():
    sil_run, scen, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    runs = {
        "exp2": [os.path.join(scen, "exp2.yaml"), "--seed", "3",
                 "--until", "40", "--quiet"],
        "exp1": [os.path.join(scen, "exp1.yaml"), "--seed", "2",
                 "--robots", "3", "--until", "60", "--quiet"],
    }
    for name, args in runs.items():
        rc = subprocess.run([sil_run] + args + ["--out", os.path.join(
            work, "alone-" + name)], stdout=subprocess.DEVNULL).returncode
        check(rc == 1, "%s alone: time limit (exit 1), got %d" % (name, rc))

    server = serve(sil_run)
    for name in ("exp2", "exp1", "exp2"):
        out = os.path.join(work, "served-%s-%d" % (name, len(os.listdir(
            work))))
        log = out + ".log"
        rc = request(server, log, runs[name] + ["--out", out])
        check(rc == 1, "%s served: exit status 1, got %d" % (name, rc))
        check(same_outputs(os.path.join(work, "alone-" + name), out),
              "%s served: every file as alone" % name)
        check("time limit" in open(log).read(),
              "%s served: the summary line in its log" % name)

    log = os.path.join(work, "bad.log")
    rc = request(server, log, [os.path.join(scen, "exp1.yaml"),
                               "--robots", "many"])
    check(rc == 2, "a bad request: exit status 2, got %d" % rc)
    check("--robots" in open(log).read(), "a bad request: its message in "
          "its log")
    rc = request(server, os.path.join(work, "no-such-dir", "x.log"),
                 [os.path.join(scen, "exp1.yaml")])
    check(rc == 3, "a log that cannot be written: exit status 3, got %d"
          % rc)
    server.stdin.close()
    check(server.wait(timeout=60) == 0, "end of input: the server exits 0")

    # A stop during a run: the run writes its results, marked interrupted.
    server = serve(sil_run)
    out = os.path.join(work, "stopped")
    log = out + ".log"
    server.stdin.write("\t".join([log, os.path.join(scen, "exp3.yaml"),
                                  "--quiet", "--out", out]) + "\n")
    server.stdin.flush()
    # The folder is made before the run starts; exp3 takes far longer
    # than the second given to it here.
    deadline = time.time() + 30
    while not os.path.isdir(out) and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)
    server.send_signal(signal.SIGINT)
    reply = server.stdout.readline()
    check(reply.strip() == "130", "a stop: the run's exit status 130, got %r"
          % reply)
    try:
        interrupted = json.load(open(os.path.join(out, "result.json"))
                                )["interrupted"]
    except (OSError, ValueError, KeyError):
        interrupted = None
    check(interrupted is True, "a stop: result.json marked interrupted")
    check(server.wait(timeout=60) == 130, "a stop: then the server ends, "
          "exit status 130")

    rc = subprocess.run([sil_run, "--serve", "--seed", "1"],
                        capture_output=True, text=True)
    check(rc.returncode == 2 and "--serve takes nothing else" in rc.stderr,
          "--serve with options: exit 2 and why")
    if failures:
        print("%d checks failed" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
