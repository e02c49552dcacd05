#!/usr/bin/python3
"""sil_run with faults, as a user runs it: a robot killed at 2 s stops
where it is and reports "dead"; random deaths are the same for the same
seed and others for another seed, and result.json lists them, each with
what its robot was doing as it began (null for one the run never reached);
a fault of a robot --robots removes is refused (exit 2).
Usage: check_faults_run.py SIL_RUN WORK_DIR"""

import json
import os
import subprocess
import sys

DEATH = """arena: {width: 4, height: 4}
home: {position: [0.5, 3.5]}
object: {position: [3.3, 0.7]}
robots:
  poses:
    - {position: [1.0, 2.0], heading: 0}
    - {position: [1.0, 2.6], heading: 0}
    - {position: [1.6, 2.3], heading: 90}
faults:
  - {kind: death, robot: 0, at: 2}
  - {kind: death, robot: 1, at: 20}
"""

RANDOM = """arena: {width: 4, height: 4}
home: {position: [0.5, 3.5]}
object: {position: [3.3, 0.7]}
robots: {count: 6, start_area: {min: [0.1, 2.1], max: [1.7, 3.0]}}
faults:
  - {kind: random_deaths, count: 2, between: [1, 3]}
"""

failures = []


def check(ok, what):
    print("%s %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def run(sil_run, scenario, out, *args):
    return subprocess.run([sil_run, scenario, "--quiet", "--out", out] +
                          list(args), capture_output=True, text=True)


def rows(path):
    with open(path) as f:
        lines = f.read().split("\n")[1:]
    return [line.split(",") for line in lines if line]


def main():
    sil_run, work = sys.argv[1:3]
    os.makedirs(work, exist_ok=True)
    death = os.path.join(work, "death.yaml")
    rand = os.path.join(work, "random.yaml")
    with open(death, "w") as f:
        f.write(DEATH)
    with open(rand, "w") as f:
        f.write(RANDOM)

    out = os.path.join(work, "death")
    r = run(sil_run, death, out, "--until", "8")
    check(r.returncode == 1, "death run exits 1 (time limit): %s" % r.stderr)
    traj = rows(os.path.join(out, "robot_0.csv"))
    before = [t for t in traj if float(t[0]) < 2.0]
    after = [t for t in traj if float(t[0]) >= 2.5]
    check(all(t[4] != "dead" for t in before), "alive before 2 s")
    check(all(t[4] == "dead" for t in after), "state dead from 2 s on")
    moved = {(t[1], t[2], t[3]) for t in after}
    check(len(moved) == 1, "a dead robot does not move (%d poses)" %
          len(moved))
    others = rows(os.path.join(out, "robot_1.csv"))
    check(len({(t[1], t[2]) for t in others}) > 1, "the others still move")
    with open(os.path.join(out, "result.json")) as f:
        res = json.load(f)
    check(res["robots_final"][0]["state"] == "dead", "final state dead")
    # Robot 0 faces the object (29 degrees right) and turns left on the
    # spot: Home, 108 degrees left, is in view within a second, so at 2 s
    # it pushes (docs/firmware.md, Check Home & Object). Robot 1's death at
    # 20 s is never reached.
    f0, f1 = res["faults"]
    check({k: f0[k] for k in ("kind", "robot", "from_s", "until_s",
                              "guide")} ==
          {"kind": "death", "robot": 0, "from_s": 2, "until_s": None,
           "guide": False} and f0["state"].startswith("push/"),
          "result.json: robot 0 died pushing: %s" % f0)
    check(f1 == {"kind": "death", "robot": 1, "from_s": 20,
                 "until_s": None, "state": None, "guide": None},
          "result.json: a death never reached has no state: %s" % f1)

    schedules = []
    for name, seed in (("a", "5"), ("b", "5"), ("c", "6")):
        out = os.path.join(work, "random-" + name)
        r = run(sil_run, rand, out, "--until", "4", "--seed", seed)
        check(r.returncode == 1, "random run %s exits 1" % name)
        with open(os.path.join(out, "result.json")) as f:
            res = json.load(f)
        deaths = [(d["robot"], d["from_s"]) for d in res["faults"]]
        dead = sorted(rb["id"] for rb in res["robots_final"]
                      if rb["state"] == "dead")
        check(len(deaths) == 2 and all(1 <= t <= 3 for _, t in deaths),
              "2 deaths in [1, 3] s: %s" % deaths)
        check(dead == sorted(rb for rb, _ in deaths),
              "the robots listed are the dead ones: %s" % dead)
        schedules.append(deaths)
    check(schedules[0] == schedules[1], "same seed, same deaths")
    check(schedules[0] != schedules[2], "another seed, other deaths")

    r = subprocess.run([sil_run, death, "--robots", "2", "--quiet",
                        "--until", "1"], capture_output=True, text=True)
    check(r.returncode == 1, "--robots 2 keeps robot 0's fault: %s" %
          r.stderr.strip())
    with open(death, "a") as f:
        f.write("  - {kind: camera_dark, robot: 2}\n")
    r = subprocess.run([sil_run, death, "--robots", "2", "--quiet"],
                       capture_output=True, text=True)
    check(r.returncode == 2 and "death.yaml:12:5: faults[2]: robot 2 does "
          "not exist: the run has 2 robots" in r.stderr,
          "--robots 2 refuses a fault of robot 2: %s" % r.stderr.strip())
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
