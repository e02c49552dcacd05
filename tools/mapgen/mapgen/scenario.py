"""The scenario a generator builds, and its YAML text (docs/scenarios.md).

A Map holds what sil_run needs: the arena, inner walls and blocks, Home,
the object, the robots' start area, sensor and sim settings. to_yaml()
writes it in the style of the shipped scenarios (flow-style items, a
header comment saying how to make the same file again).
"""

from dataclasses import dataclass, field

# Sizes shared with the C side (sil/scenario/scenario.h, docs/scenarios.md).
ROBOT_RADIUS = 0.064
PLACE_SPACING = 2 * ROBOT_RADIUS + 0.03  # scenario_start_area_capacity()
OBJECT_RADIUS = 0.225
HOME_RADIUS = 0.25


@dataclass
class Wall:
    x0: float
    y0: float
    x1: float
    y1: float
    thickness: float


@dataclass
class Block:
    x0: float
    y0: float
    x1: float
    y1: float


@dataclass
class Map:
    name: str
    width: float
    height: float
    home: tuple
    obj: tuple
    start_area: tuple  # (x0, y0, x1, y1)
    robots: int = 8
    walls: list = field(default_factory=list)
    blocks: list = field(default_factory=list)
    wall_height: float = 0.3
    wall_thickness: float = 0.05
    camera_range: float = 6.0
    time_limit: float = 3600.0
    seed: int = 1
    comment: list = field(default_factory=list)  # header lines
    object_mass: float = 2.0


def num(x):
    """A number as the scenario files write it: at most 3 decimals, no
    trailing zeros, never "-0"."""
    text = "%.3f" % x
    text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def point(p):
    return "[%s, %s]" % (num(p[0]), num(p[1]))


def start_area_capacity(area):
    """How many robots a square grid at the placement spacing fits in the
    area, every body inside: the bound scenario_validate() applies."""
    x0, y0, x1, y1 = area
    per_x = int((x1 - x0 - 2 * ROBOT_RADIUS) / PLACE_SPACING + 1e-9) + 1
    per_y = int((y1 - y0 - 2 * ROBOT_RADIUS) / PLACE_SPACING + 1e-9) + 1
    if x1 - x0 < 2 * ROBOT_RADIUS or y1 - y0 < 2 * ROBOT_RADIUS:
        return 0
    return per_x * per_y


def to_yaml(m):
    """The scenario file's text."""
    out = ["# " + line if line else "#" for line in m.comment]
    out.append("name: %s" % m.name)
    out.append("arena: {width: %s, height: %s, wall_height: %s, "
               "wall_thickness: %s}" % (num(m.width), num(m.height),
                                        num(m.wall_height),
                                        num(m.wall_thickness)))
    if m.walls:
        out.append("walls:")
        for w in m.walls:
            out.append("  - {from: %s, to: %s, thickness: %s}" %
                       (point((w.x0, w.y0)), point((w.x1, w.y1)),
                        num(w.thickness)))
    if m.blocks:
        out.append("blocks:")
        for b in m.blocks:
            out.append("  - {min: %s, max: %s}" %
                       (point((b.x0, b.y0)), point((b.x1, b.y1))))
    out.append("home: {position: %s, radius: %s, height: 0.1}" %
               (point(m.home), num(HOME_RADIUS)))
    out.append("object: {position: %s, radius: %s, height: 0.2, mass: %s, "
               "friction: 0.4}" % (point(m.obj), num(OBJECT_RADIUS),
                                   num(m.object_mass)))
    x0, y0, x1, y1 = m.start_area
    out.append("robots:")
    out.append("  count: %d" % m.robots)
    out.append("  start_area: {min: %s, max: %s}" %
               (point((x0, y0)), point((x1, y1))))
    out.append("sensors:")
    out.append("  camera: {width_px: 128, fov_deg: 60, frame_rate_hz: 10, "
               "range_m: %s}" % num(m.camera_range))
    out.append("sim: {physics_step_s: 0.01, time_limit_s: %s, seed: %d}" %
               (num(m.time_limit), m.seed))
    return "\n".join(out) + "\n"
