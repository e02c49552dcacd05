"""sil_campaign pushes: what each pusher could have seen while it pushed.

Occlusion-based pushing rests on one premise: a robot at the object that
sees no goal has the goal hidden behind the object, so pushing from where
it stands moves the object toward the goal. The simulator knows whether
that was so. For every sample of a robot in push/push-object in a run's
trajectories, this draws the line from the robot's centre to the centre
of each goal it could use (Home, and every robot standing as a guide at
that moment) and names the first thing true of them, in this order:

- "behind the object": some goal's line crosses the object's disc (the
  premise holds);
- "in view": some goal within the camera's range has a clear line (the
  robot pushes on for a moment after a goal comes into view, or took one
  beside the object for hidden, goal_beside_hidden);
- otherwise why Home was not in view: "behind a wall" (an inner wall or
  block crosses the line), "out of range" (its near rim beyond the
  camera's range_m), "behind a robot" (another robot's disc crosses it).

Lines run centre to centre on the floor plan: heights, the camera's
60-degree view and its band are not modelled, so a goal half hidden
counts as hidden or clear by its centre alone. The shares are of the
robot-time spent pushing."""

import math
import os

from . import outcome, tracks

REASONS = ("behind the object", "in view", "behind a wall", "out of range",
           "behind a robot")
PUSHING = "push/push-object"
# Robot and camera as sil_run builds them (docs/physics.md, docs/camera.md).
ROBOT_RADIUS_M = 0.064
DEFAULT_RANGE_M = 6.0


def segment_hits_circle(a, b, centre, radius):
    """The segment a-b passes within radius of centre."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    t = 0.0
    if length2 > 0.0:
        t = ((centre[0] - a[0]) * dx + (centre[1] - a[1]) * dy) / length2
        t = max(0.0, min(1.0, t))
    return math.hypot(a[0] + t * dx - centre[0],
                      a[1] + t * dy - centre[1]) < radius


def segment_hits_rect(a, b, rect):
    """The segment a-b crosses the rectangle (outcome's (cx, cy, half
    length, half width, cos yaw, sin yaw)): slabs in its own frame."""
    cx, cy, hx, hy, c, s = rect

    def local(p):
        px, py = p[0] - cx, p[1] - cy
        return px * c + py * s, -px * s + py * c

    (ax, ay), (bx, by) = local(a), local(b)
    lo, hi = 0.0, 1.0
    for p0, d, half in ((ax, bx - ax, hx), (ay, by - ay, hy)):
        if d == 0.0:
            if abs(p0) > half:
                return False
            continue
        t0, t1 = (-half - p0) / d, (half - p0) / d
        if t0 > t1:
            t0, t1 = t1, t0
        lo, hi = max(lo, t0), min(hi, t1)
        if lo > hi:
            return False
    return True


def classify(pusher, obj, obj_radius, home, home_radius, guides, others,
             rects, range_m):
    """Which of REASONS holds for one pushing robot at pusher (x, y), the
    object's centre obj, Home's centre home, the standing guides' centres
    (this robot excluded) and the other robots' centres."""
    goals = [(home, home_radius)] + [(g, ROBOT_RADIUS_M) for g in guides]
    for goal, _ in goals:
        if segment_hits_circle(pusher, goal, obj, obj_radius):
            return "behind the object"

    def walled(goal):
        return any(segment_hits_rect(pusher, goal, r) for r in rects)

    def robot_between(goal):
        return any(segment_hits_circle(pusher, goal, o, ROBOT_RADIUS_M)
                   for o in others if o != goal)

    def in_range(goal, radius):
        return math.hypot(goal[0] - pusher[0],
                          goal[1] - pusher[1]) - radius <= range_m

    for goal, radius in goals:
        if in_range(goal, radius) and not walled(goal) and \
                not robot_between(goal):
            return "in view"
    if walled(home):
        return "behind a wall"
    if not in_range(home, home_radius):
        return "out of range"
    return "behind a robot"


def of_run(run_dir, scenario, until_s=None):
    """{reason: robot-seconds spent pushing} of one finished run folder
    (up to until_s of simulated time, when given), from its object.csv
    and robot_*.csv; {} when they cannot be read."""
    try:
        _, obj = tracks.read_track(os.path.join(run_dir, "object.csv"))
        robots = [(head.index("state"), head.index("guide"), track)
                  for head, track in tracks.robot_tracks(run_dir)]
        rects, _ = outcome.solids(scenario)
        home = scenario["home"]["position"]
        home_radius = float(scenario["home"].get("radius", 0.25))
        obj_radius = float((scenario.get("object") or {}).get("radius",
                                                              0.225))
        camera = (scenario.get("sensors") or {}).get("camera") or {}
        range_m = float(camera.get("range_m", DEFAULT_RANGE_M))
    except (OSError, ValueError, KeyError, TypeError, StopIteration):
        return {}
    times = sorted(obj)
    dt = (times[1] - times[0]) / 1000.0 if len(times) > 1 else 0.0
    out = dict.fromkeys(REASONS, 0.0)
    for t in times:
        if until_s is not None and t > until_s * 1000.0:
            break
        now = [(int(tr[t][si] == PUSHING), tr[t][gi] == "1",
                (float(tr[t][1]), float(tr[t][2])))
               for si, gi, tr in robots if t in tr]
        if not any(p for p, _, _ in now):
            continue
        o = (float(obj[t][1]), float(obj[t][2]))
        for i, (pushing, _, xy) in enumerate(now):
            if not pushing:
                continue
            guides = [q for j, (_, g, q) in enumerate(now) if g and j != i]
            others = [q for j, (_, _, q) in enumerate(now) if j != i]
            out[classify(xy, o, obj_radius, home, home_radius, guides,
                         others, rects, range_m)] += dt
    return out


def table(root, families=False, until_s=None, variants=None):
    """Rows of pushes' table: per scenario (or map family) x robots x
    variant x outcome ("Home" or "not Home", in that order), the runs, the
    robot-minutes spent pushing per run (up to until_s) and each reason's
    share of them."""
    scenarios, rows = {}, []
    for key, members in tracks.grouped(root, families, variants):
        g = {"runs": len(members), "read": 0,
             "time": dict.fromkeys(REASONS, 0.0)}
        for run, _, run_dir in members:
            scen = outcome.load_scenario(run["scenario"], scenarios)
            got = of_run(run_dir, scen, until_s) if scen else {}
            if got:
                g["read"] += 1
                for k in REASONS:
                    g["time"][k] += got[k]
        total = sum(g["time"].values())
        rows.append({"scenario": key[0], "robots": key[1],
                     "variant": key[2], "outcome": key[3],
                     "runs": g["runs"], "read": g["read"],
                     "push_min_per_run": total / 60.0 / g["read"]
                     if g["read"] else None,
                     "shares": {k: g["time"][k] / total if total else None
                                for k in REASONS}})
    return rows


def markdown(rows, root, until_s=None):
    """pushes' table as Markdown."""
    out = ["# What the pushers could see: %s%s" % (
        root, "" if until_s is None else ", the first %g s of each run"
        % until_s), "",
           "Each robot-second in push/push-object, by the first that held "
           "of: a goal (Home or a standing guide) behind the object (OBP's "
           "premise), a goal in view, else Home behind a wall, out of the "
           "camera's range, or behind a robot. Centre-to-centre lines on "
           "the floor plan (docs/campaigns.md).", "",
           "| scenario | robots | variant | outcome | runs | pushing, "
           "robot-min per run | " + " | ".join(REASONS) + " |",
           "|---|---|---|---|---|---|" + "---|" * len(REASONS)]
    for r in rows:
        runs = "%d" % r["runs"] if r["read"] == r["runs"] else \
            "%d (%d read)" % (r["runs"], r["read"])
        push = "" if r["push_min_per_run"] is None else \
            "%.1f" % r["push_min_per_run"]
        cells = ["" if r["shares"][k] is None else
                 "%.0f %%" % (100.0 * r["shares"][k]) for k in REASONS]
        out.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            r["scenario"], r["robots"], r["variant"], r["outcome"], runs,
            push, " | ".join(cells)))
    return "\n".join(out) + "\n"
