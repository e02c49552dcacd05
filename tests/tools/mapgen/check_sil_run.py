#!/usr/bin/python3
"""Every family's maps load in sil_run: for each family and seeds 1-3,
sil_mapgen writes the file (as a user would, through the entry script) and
`sil_run FILE --until 1` must run it (exit 1: time limit) with 8 and with
16 robots. Usage: check_sil_run.py SIL_RUN SIL_MAPGEN WORK_DIR"""

import os
import subprocess
import sys

FAMILIES = ("corridor", "maze", "rooms", "open", "home-obstacles")


def main():
    sil_run, mapgen, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    failed = 0
    for family in FAMILIES:
        folder = os.path.join(work, family)
        r = subprocess.run([mapgen, family, "--seeds", "1-3", "--out",
                            folder, "--robots", "16"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            print("FAIL sil_mapgen %s: %s" % (family, r.stderr))
            failed += 1
            continue
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            for robots in ("8", "16"):
                r = subprocess.run([sil_run, path, "--until", "1",
                                    "--robots", robots, "--quiet"],
                                   capture_output=True, text=True)
                ok = r.returncode == 1 and "time limit" in r.stdout
                print("%s %s, %s robots: exit %d %s" %
                      ("ok  " if ok else "FAIL", name, robots,
                       r.returncode, r.stderr.strip()))
                failed += not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
