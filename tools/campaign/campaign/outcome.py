"""Where a run left the object: how far it was pushed, when it first
moved, and what it ended against (a wall, a corner, nothing), from the
run's object.csv and its scenario's geometry. This is how a campaign
tells "never found" from "pushed into a corner" without watching every
replay."""

import csv
import math

import yaml

# The object's rim this near a wall or block counts as against it: a
# pushed object pressed on a wall sits a few millimetres off it.
TOUCH_M = 0.05
# Moved less than this in the whole run: nobody pushed it.
MOVED_M = 0.05
# Two walls touched from directions 45 to 135 degrees apart make a
# corner (wedged between two facing walls is against a wall).
CORNER_COS = math.cos(math.radians(45.0))

ENDS = ("home", "never moved", "in the open", "against a wall",
        "in a corner")


def _rect(cx, cy, length, width, yaw):
    return (cx, cy, 0.5 * length, 0.5 * width, math.cos(yaw), math.sin(yaw))


def _nearest_on_rect(rect, x, y):
    """The point of the rectangle nearest to (x, y)."""
    cx, cy, hx, hy, c, s = rect
    px, py = x - cx, y - cy
    u = max(-hx, min(hx, px * c + py * s))
    v = max(-hy, min(hy, -px * s + py * c))
    return cx + u * c - v * s, cy + u * s + v * c


def solids(scenario):
    """The inner walls and blocks of a scenario (a parsed YAML mapping) as
    rectangles, as sil_run builds them (a wall a box centred on its
    segment, exactly as long), and the arena's free floor (width,
    height)."""
    arena = scenario.get("arena") or {}
    thickness = float(arena.get("wall_thickness", 0.05))
    out = []
    for w in scenario.get("walls") or []:
        (x0, y0), (x1, y1) = w["from"], w["to"]
        out.append(_rect(0.5 * (x0 + x1), 0.5 * (y0 + y1),
                         math.hypot(x1 - x0, y1 - y0),
                         float(w.get("thickness", thickness)),
                         math.atan2(y1 - y0, x1 - x0)))
    for b in scenario.get("blocks") or []:
        (x0, y0), (x1, y1) = b["min"], b["max"]
        out.append(_rect(0.5 * (x0 + x1), 0.5 * (y0 + y1), x1 - x0,
                         y1 - y0, 0.0))
    return out, (float(arena["width"]), float(arena["height"]))


def contacts(rects, floor, x, y):
    """(gap, direction) to every wall and block and each side of the arena,
    gap measured from (x, y), direction a unit vector toward it."""
    width, height = floor
    out = [(x, (-1.0, 0.0)), (width - x, (1.0, 0.0)), (y, (0.0, -1.0)),
           (height - y, (0.0, 1.0))]
    for r in rects:
        nx, ny = _nearest_on_rect(r, x, y)
        d = math.hypot(nx - x, ny - y)
        out.append((d, ((nx - x) / d, (ny - y) / d) if d > 0 else
                    (0.0, 0.0)))
    return out


def classify_end(rects, floor, x, y, radius):
    """What an object of radius at (x, y) is left against, and its rim's
    gap to the nearest solid: ("in a corner" | "against a wall" | "in the
    open", gap_m)."""
    near = contacts(rects, floor, x, y)
    gap = min(d for d, _ in near) - radius
    touching = [u for d, u in near if d - radius < TOUCH_M]
    for i, a in enumerate(touching):
        for b in touching[i + 1:]:
            if abs(a[0] * b[0] + a[1] * b[1]) < CORNER_COS:
                return "in a corner", gap
    return ("against a wall" if touching else "in the open"), gap


def track(path):
    """From an object.csv (t, x, y per row): the length of the path the
    object was pushed along (m), the first time it had moved MOVED_M from
    its start (s, None if never), and its last position."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = csv.DictReader(f)
        length, first, start, last = 0.0, None, None, None
        for row in rows:
            t, x, y = float(row["t"]), float(row["x"]), float(row["y"])
            if start is None:
                start = last = (x, y)
                continue
            length += math.hypot(x - last[0], y - last[1])
            last = (x, y)
            if first is None and math.hypot(x - start[0],
                                            y - start[1]) >= MOVED_M:
                first = t
    if start is None:
        raise ValueError("%s: no positions" % path)
    return length, first, last


def load_scenario(path, cache):
    """The parsed scenario at path (None if it cannot be read), once."""
    if path not in cache:
        try:
            with open(path, encoding="utf-8") as f:
                cache[path] = yaml.safe_load(f)
        except (OSError, yaml.YAMLError):
            cache[path] = None
    return cache[path]


def of_run(object_csv, scenario, success):
    """The object's columns of runs.csv for one finished run, or {} when
    its object.csv or scenario cannot be read."""
    try:
        length, first, (x, y) = track(object_csv)
        rects, floor = solids(scenario)
        radius = float((scenario.get("object") or {}).get("radius", 0.225))
        where, gap = classify_end(rects, floor, x, y, radius)
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return {}
    if success:
        where = "home"
    elif first is None:
        where = "never moved"
    return {"object_moved_m": length, "object_first_moved_s": first,
            "object_end_x": x, "object_end_y": y, "object_gap_m": gap,
            "object_end": where}
