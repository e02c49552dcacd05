"""sil_campaign states: where the robots' time went, and how much of it
moved the object.

From a run's trajectories (robot_*.csv, object.csv; one sample every
0.5 s), two measures:

- the robot-time spent in each firmware state (the trajectories' state
  column, mode/state as docs/firmware.md names them);
- the pushing's duty cycle, from the object's first move (its first
  sample more than MOVED_M from where it started) to the run's end: the
  share of that time the object moved (faster than MOVING_M_S between
  two samples), and how many robots pushed at once (in push/push-object
  with their centre within TOUCH_MARGIN_M of touching the object's rim:
  not driving back to it after a check)
  (none, one, two, three or more), and the share with two or more
  pushing and the object still: pushing what does not move, most often
  an object in a corner or against a wall. The 2 kg object needs two
  pushers (docs/physics.md): time with one is time it stands still."""

import os

from . import outcome, tracks
from .pushes import ROBOT_RADIUS_M

PUSHING = "push/push-object"
MOVED_M = 0.1
MOVING_M_S = 0.01
TOUCH_MARGIN_M = 0.03
DEFAULT_OBJECT_RADIUS_M = 0.225
AT_ONCE = ("none", "one", "two", "three or more")
# A state gets a column of its own when it holds this share of the
# robot-time of some row; the rest are summed as "other".
COLUMN_SHARE = 0.03


def of_run(run_dir, until_s=None, touch_m=DEFAULT_OBJECT_RADIUS_M +
           ROBOT_RADIUS_M + TOUCH_MARGIN_M):
    """{"state_s": {state: robot-seconds}, "push_phase_s": seconds from the
    object's first move, "moving_s": seconds of those it moved,
    "at_once_s": [seconds with 0, 1, 2, 3 or more robots pushing],
    "stuck_s": seconds with two or more pushing and the object still} of one
    finished run folder, up to until_s of simulated time when given; {}
    when its trajectories cannot be read. A robot pushes when in
    push/push-object with its centre within touch_m of the object's."""
    try:
        _, obj = tracks.read_track(os.path.join(run_dir, "object.csv"))
        robots = [(h.index("state"), track)
                  for h, track in tracks.robot_tracks(run_dir)]
        for _, track in robots:
            for row in track.values():
                row[1], row[2] = float(row[1]), float(row[2])
        times = sorted(obj)
        xy = {t: (float(obj[t][1]), float(obj[t][2])) for t in times}
    except (OSError, ValueError, IndexError, StopIteration):
        return {}
    dt = (times[1] - times[0]) / 1000.0 if len(times) > 1 else 0.0
    out = {"state_s": {}, "push_phase_s": 0.0, "moving_s": 0.0,
           "at_once_s": [0.0] * len(AT_ONCE), "stuck_s": 0.0}
    if not times:
        return out
    x0, y0 = xy[times[0]]
    moved, last = False, None
    for t in times:
        if until_s is not None and t > until_s * 1000.0:
            break
        pushing = 0
        x, y = xy[t]
        for si, track in robots:
            row = track.get(t)
            if row is None:
                continue
            out["state_s"][row[si]] = out["state_s"].get(row[si], 0.0) + dt
            pushing += row[si] == PUSHING and \
                (row[1] - x) ** 2 + (row[2] - y) ** 2 <= touch_m ** 2
        moved = moved or (x - x0) ** 2 + (y - y0) ** 2 > MOVED_M ** 2
        if moved:
            out["push_phase_s"] += dt
            out["at_once_s"][min(pushing, len(AT_ONCE) - 1)] += dt
            lx, ly = xy[last] if last is not None else (x, y)
            if dt > 0.0 and \
                    ((x - lx) ** 2 + (y - ly) ** 2) ** 0.5 / dt > MOVING_M_S:
                out["moving_s"] += dt
            elif pushing >= 2:
                out["stuck_s"] += dt
        last = t
    return out


def table(root, families=False, until_s=None, variants=None):
    """Rows of states' tables: per scenario (or map family) x robots x
    variant x outcome ("Home" before "not Home"), the runs and how many
    were read, robot-minutes per run and each state's share of them; the
    runs whose object moved, minutes per run from its first move, the
    share of those the object moved, and the shares with 0, 1, 2, 3 or
    more robots pushing at once."""
    scenarios, rows = {}, []
    for key, members in tracks.grouped(root, families, variants):
        read, moved_runs, state_s = 0, 0, {}
        phase_s, moving_s, stuck_s = 0.0, 0.0, 0.0
        at_once_s = [0.0] * len(AT_ONCE)
        for run, _, run_dir in members:
            scen = outcome.load_scenario(run["scenario"], scenarios) or {}
            radius = float((scen.get("object") or {}).get(
                "radius", DEFAULT_OBJECT_RADIUS_M))
            got = of_run(run_dir, until_s,
                         radius + ROBOT_RADIUS_M + TOUCH_MARGIN_M)
            if not got:
                continue
            read += 1
            for k, v in got["state_s"].items():
                state_s[k] = state_s.get(k, 0.0) + v
            if got["push_phase_s"] > 0.0:
                moved_runs += 1
                phase_s += got["push_phase_s"]
                moving_s += got["moving_s"]
                stuck_s += got["stuck_s"]
                at_once_s = [a + b for a, b in zip(at_once_s,
                                                   got["at_once_s"])]
        total = sum(state_s.values())
        rows.append({
            "scenario": key[0], "robots": key[1], "variant": key[2],
            "outcome": key[3], "runs": len(members), "read": read,
            "robot_min_per_run": total / 60.0 / read if read else None,
            "states": {k: v / total for k, v in state_s.items()}
            if total else {},
            "moved_runs": moved_runs,
            "phase_min_per_run": phase_s / 60.0 / moved_runs
            if moved_runs else None,
            "moving": moving_s / phase_s if phase_s else None,
            "stuck": stuck_s / phase_s if phase_s else None,
            "at_once": [a / phase_s for a in at_once_s] if phase_s
            else None})
    return rows


def columns(rows):
    """The states that get a column: those with at least COLUMN_SHARE of
    some row's robot-time, most robot-time over all rows first."""
    overall = {}
    for r in rows:
        for k, v in r["states"].items():
            overall[k] = overall.get(k, 0.0) + v
    keep = {k for r in rows for k, v in r["states"].items()
            if v >= COLUMN_SHARE}
    return sorted(keep, key=lambda k: (-overall[k], k))


def _pct(v):
    return "" if v is None else "%.0f %%" % (100.0 * v)


def markdown(rows, root, until_s=None):
    """states' two tables as Markdown."""
    cols = columns(rows)
    span = "" if until_s is None else ", the first %g s of each run" % until_s
    out = ["# Where the robots' time went: %s%s" % (root, span), "",
           "Each robot's time by firmware state, from the trajectories "
           "(docs/campaigns.md); states under %.0f %% in every row are "
           "summed as other." % (100.0 * COLUMN_SHARE), "",
           "| scenario | robots | variant | outcome | runs | robot-min per "
           "run | " + " | ".join(cols) + " | other |",
           "|---|---|---|---|---|---|" + "---|" * (len(cols) + 1)]

    def runs_cell(r):
        return "%d" % r["runs"] if r["read"] == r["runs"] else \
            "%d (%d read)" % (r["runs"], r["read"])

    def head_cells(r):
        return "| %s | %s | %s | %s | " % (r["scenario"], r["robots"],
                                           r["variant"], r["outcome"])

    for r in rows:
        minutes = "" if r["robot_min_per_run"] is None else \
            "%.1f" % r["robot_min_per_run"]
        other = sum(v for k, v in r["states"].items() if k not in cols)
        cells = [_pct(r["states"].get(k, 0.0) if r["states"] else None)
                 for k in cols]
        out.append(head_cells(r) + "%s | %s | %s | %s |" % (
            runs_cell(r), minutes, " | ".join(cells),
            _pct(other if r["states"] else None)))
    out += ["", "## From the object's first move",
            "", "From the first sample with the object more than %g m "
            "from where it started: the share of that time it moved "
            "(faster than %g m/s), how many robots were in %s at once "
            "(the 2 kg object needs two), and the share with two or more "
            "pushing while it stood still." % (MOVED_M, MOVING_M_S,
                                               PUSHING), "",
            "| scenario | robots | variant | outcome | runs it moved in | "
            "min per run | object moving | pushing at once: " +
            " | ".join(AT_ONCE) + " | two or more, object still |",
            "|---|---|---|---|---|---|---|" + "---|" * (len(AT_ONCE) + 1)]
    for r in rows:
        minutes = "" if r["phase_min_per_run"] is None else \
            "%.1f" % r["phase_min_per_run"]
        at_once = r["at_once"] or [None] * len(AT_ONCE)
        out.append(head_cells(r) + "%d of %s | %s | %s | %s | %s |" % (
            r["moved_runs"], runs_cell(r), minutes, _pct(r["moving"]),
            " | ".join(_pct(v) for v in at_once), _pct(r["stuck"])))
    return "\n".join(out) + "\n"
