"""A finished run's trajectories, and a campaign's finished runs grouped
the way the verbs that read them (pushes, states) tabulate them."""

import csv
import glob
import os

from . import runs as runs_mod
from .compare import MAP_SEED_RE


def read_track(path):
    """The columns of a trajectory CSV and {t in ms: row}. Raises OSError
    or ValueError (and StopIteration when empty) on a bad file."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = csv.reader(f)
        head = next(rows)
        return head, {int(round(float(r[0]) * 1000.0)): r for r in rows if r}


def robot_tracks(run_dir):
    """[(columns, track)] of every robot_*.csv of run_dir, as read_track
    gives them."""
    return [read_track(path) for path in
            sorted(glob.glob(os.path.join(run_dir, "robot_*.csv")))]


def grouped(root, families=False, variants=None):
    """The finished runs of campaign folder root as [(key, members)], key
    (scenario, robots, variant, "Home" or "not Home") and members
    [(run, result, run folder)]: groups in the order their scenario x
    robots x variant first occurs, "Home" before "not Home". With
    families, scenario names lose a trailing -s<seed> (sil_mapgen's
    maps). With variants (a list of names), only those variants' runs;
    ValueError when one of them has no run in the folder. Raises OSError
    or ValueError on a folder that is no campaign's."""
    doc = runs_mod.load_folder(root)
    known = {run["variant"] for run in doc["runs"]}
    for name in variants or ():
        if name not in known:
            raise ValueError("%s has no variant %r (it has %s)" % (
                root, name, ", ".join(sorted(known))))
    groups, order = {}, []
    for run in doc["runs"]:
        if variants and run["variant"] not in variants:
            continue
        state, result = runs_mod.state_of(root, run)
        if state != "done":
            continue
        label = run["label"]
        if families:
            label = MAP_SEED_RE.sub("", label)
        key = (label, result["robots"], run["variant"],
               "Home" if result["success"] else "not Home")
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append((run, result, runs_mod.run_dir(root, run)))
    first = {}
    for key in order:
        first.setdefault(key[:3], len(first))
    order.sort(key=lambda k: (first[k[:3]], k[3] != "Home"))
    return [(key, groups[key]) for key in order]
