"""The families of maps. Each generator takes a random.Random and its
parameters and returns a Map (scenario.py) that clearance.py finds
solvable; a layout that is not is drawn again (at most TRIES times).

Conventions shared by the families (docs/mapgen.md):
- inner walls are 0.1 m thick, every wall 0.3 m high (above the robots'
  cameras, so nothing is seen over a wall);
- the robots start in a rectangle next to Home, as in the thesis;
- the camera range is 8 m when the arena is longer than 6 m on a side
  (as in exp3/exp4), else 6 m;
- the object keeps OBJECT_MARGIN on each side on its way Home.
"""

import math

from .clearance import path_to_home
from .scenario import (Block, Map, OBJECT_RADIUS, HOME_RADIUS, ROBOT_RADIUS,
                       Wall, start_area_capacity)

WALL_T = 0.1
OBJECT_MARGIN = 0.05  # each side of the object, on the whole way Home
TRIES = 200
START_ROOM = 16  # every start area holds at least this many robots


class GenerationError(Exception):
    """The parameters admit no solvable map (or none was found)."""


def _uniform(rng, lo, hi):
    return lo + (hi - lo) * rng.random()


def _below(rng, n):
    """An integer in [0, n) from rng.random() alone (stable across Python
    versions, unlike randrange's internals)."""
    return min(n - 1, int(rng.random() * n))


def _choice(rng, items):
    return items[_below(rng, len(items))]


def _shuffle(rng, items):
    for i in range(len(items) - 1, 0, -1):
        j = _below(rng, i + 1)
        items[i], items[j] = items[j], items[i]


def _camera_range(width, height):
    return 8.0 if max(width, height) > 6.0 else 6.0


def _finish(m, robots, what):
    """Check the start area and solvability; raise when they fail."""
    if start_area_capacity(m.start_area) < max(START_ROOM, 2 * robots):
        raise GenerationError("%s: the start area is too small for %d "
                              "robots" % (what, robots))
    m.camera_range = _camera_range(m.width, m.height)
    length = path_to_home(m, OBJECT_RADIUS, OBJECT_MARGIN)
    if length is None:
        return None
    m.comment.append("object's way Home: %.1f m (grid search, clearance "
                     "%.2f m each side)" % (length, OBJECT_MARGIN))
    return m


# ---- corridor --------------------------------------------------------------

_DIRS = ((1, 0), (0, 1), (-1, 0), (0, -1))


def _corridor_cells(rng, turns):
    """A self-avoiding path of grid cells with exactly `turns` turns, no
    cell touching (even diagonally) a cell other than its neighbours on the
    path, so that separate stretches never merge. None when stuck."""
    cells = [(0, 0)]
    heading = 0
    for seg in range(turns + 1):
        if seg == 0:
            length = 4 + _below(rng, 3)      # Home, start area, room
        elif seg == turns:
            length = 3 + _below(rng, 3)      # room behind the object
        else:
            length = 2 + _below(rng, 4)
        if seg > 0:
            heading = (heading + _choice(rng, (1, 3))) % 4
        dx, dy = _DIRS[heading]
        for _ in range(length if seg else length - 1):
            x, y = cells[-1]
            q = (x + dx, y + dy)
            for p in cells[:-2]:
                if max(abs(p[0] - q[0]), abs(p[1] - q[1])) <= 1:
                    return None
            if q in cells:
                return None
            cells.append(q)
    return cells


def _fill_blocks(open_cells, cols, rows, size):
    """Solid blocks over every cell not open, merged along rows."""
    blocks = []
    for r in range(rows):
        c = 0
        while c < cols:
            if (c, r) in open_cells:
                c += 1
                continue
            start = c
            while c < cols and (c, r) not in open_cells:
                c += 1
            blocks.append(Block(start * size, r * size, c * size,
                                (r + 1) * size))
    return blocks


def corridor(rng, width=1.5, turns=2, robots=8):
    """A corridor `width` wide with `turns` turns, in solid rock: Home at
    one end, the object near the other."""
    if not 0.7 <= width <= 5.0:
        raise GenerationError("corridor: --width must be 0.7 to 5 m")
    if not 0 <= turns <= 12:
        raise GenerationError("corridor: --turns must be 0 to 12")
    for _ in range(TRIES):
        cells = _corridor_cells(rng, turns)
        if cells is None:
            continue
        x_min = min(c[0] for c in cells)
        y_min = min(c[1] for c in cells)
        cells = [(c[0] - x_min, c[1] - y_min) for c in cells]
        cols = max(c[0] for c in cells) + 1
        rows = max(c[1] for c in cells) + 1

        def centre(c):
            return ((c[0] + 0.5) * width, (c[1] + 0.5) * width)

        a, b = cells[1], cells[2]  # the start area: two cells after Home
        inset = 0.02
        area = (min(a[0], b[0]) * width + inset,
                min(a[1], b[1]) * width + inset,
                (max(a[0], b[0]) + 1) * width - inset,
                (max(a[1], b[1]) + 1) * width - inset)
        m = Map(name="", width=cols * width, height=rows * width,
                home=centre(cells[0]), obj=centre(cells[-2]),
                start_area=area, robots=robots,
                blocks=_fill_blocks(set(cells), cols, rows, width))
        m.comment.append("corridor %.2f m wide with %d turns, %d cells of "
                         "%.2f m" % (width, turns, len(cells), width))
        if _finish(m, robots, "corridor"):
            return m
    raise GenerationError("corridor: no layout with %d turns found in %d "
                          "tries" % (turns, TRIES))


# ---- maze ------------------------------------------------------------------

def _grid_walls(cols, rows, size, open_edges):
    """Walls on every inner grid edge not in open_edges (pairs of cells),
    merged along each grid line; ends reach half a thickness past the grid
    node (corners close), except at the boundary."""
    walls = []
    width, height = cols * size, rows * size
    # vertical grid lines x = i * size between columns i-1 and i
    for i in range(1, cols):
        r = 0
        while r < rows:
            if frozenset({(i - 1, r), (i, r)}) in open_edges:
                r += 1
                continue
            start = r
            while r < rows and frozenset({(i - 1, r), (i, r)}) \
                    not in open_edges:
                r += 1
            y0 = max(0.0, start * size - WALL_T / 2)
            y1 = min(height, r * size + WALL_T / 2)
            walls.append(Wall(i * size, y0, i * size, y1, WALL_T))
    for j in range(1, rows):
        c = 0
        while c < cols:
            if frozenset({(c, j - 1), (c, j)}) in open_edges:
                c += 1
                continue
            start = c
            while c < cols and frozenset({(c, j - 1), (c, j)}) \
                    not in open_edges:
                c += 1
            x0 = max(0.0, start * size - WALL_T / 2)
            x1 = min(width, c * size + WALL_T / 2)
            walls.append(Wall(x0, j * size, x1, j * size, WALL_T))
    return walls


def _spanning_tree(rng, cols, rows, root, style="dfs"):
    """A random tree over the grid's cells (a perfect maze: one way
    between any two cells, dead ends at its leaves). "dfs" (randomised
    depth-first search) makes long winding passages with few branches,
    "prim" (randomised Prim) many short branches and dead ends. Returns
    the open edges and each cell's depth (in cells) from root."""
    open_edges = set()
    parent = {root: None}
    frontier = [root]
    while frontier:
        if style == "dfs":
            c = frontier[-1]
        else:
            c = frontier[_below(rng, len(frontier))]
        nexts = [(c[0] + dx, c[1] + dy) for dx, dy in _DIRS]
        nexts = [n for n in nexts if 0 <= n[0] < cols and 0 <= n[1] < rows
                 and n not in parent]
        if not nexts:
            frontier.remove(c)
            continue
        n = _choice(rng, nexts)
        open_edges.add(frozenset({c, n}))
        parent[n] = c
        frontier.append(n)
    depth = {}
    for c in parent:
        d, p = 0, c
        while parent[p] is not None:
            p = parent[p]
            d += 1
        depth[c] = d
    return open_edges, depth


def _far_cell(rng, depth, root):
    """A cell among the farthest quarter from root (never root)."""
    deepest = max(depth.values())
    far = sorted(c for c, d in depth.items() if d >= 0.75 * deepest
                 and c != root)
    return _choice(rng, far)


def maze(rng, cols=5, rows=4, cell=2.0, robots=8):
    """A perfect maze of cols x rows cells: one way from Home to the object,
    every branch off it a dead end."""
    if not (2 <= cols <= 12 and 2 <= rows <= 12):
        raise GenerationError("maze: --cols and --rows must be 2 to 12")
    if not 1.2 <= cell <= 5.0:
        raise GenerationError("maze: --cell must be 1.2 to 5 m")
    root = (0, rows - 1)  # Home in the top left cell, as in exp4
    for _ in range(TRIES):
        open_edges, depth = _spanning_tree(rng, cols, rows, root, "prim")
        goal = _far_cell(rng, depth, root)
        inset = WALL_T / 2 + 0.02
        home = ((root[0] + 0.5) * cell, (root[1] + 0.5) * cell)
        area = (root[0] * cell + inset, root[1] * cell + inset,
                (root[0] + 1) * cell - inset, (root[1] + 1) * cell - inset)
        m = Map(name="", width=cols * cell, height=rows * cell, home=home,
                obj=((goal[0] + 0.5) * cell, (goal[1] + 0.5) * cell),
                start_area=area, robots=robots,
                walls=_grid_walls(cols, rows, cell, open_edges))
        dead_ends = sum(1 for c in depth if c not in (root, goal) and sum(
            1 for e in open_edges if c in e) == 1)
        m.comment.append("maze of %d x %d cells of %.2f m, %d dead ends, "
                         "the object %d cells from Home" %
                         (cols, rows, cell, dead_ends, depth[goal]))
        if _finish(m, robots, "maze"):
            return m
    raise GenerationError("maze: no solvable layout found")


# ---- rooms -----------------------------------------------------------------

def rooms(rng, cols=2, rows=2, room=3.5, door=1.0, robots=8):
    """cols x rows square rooms, `room` m across, joined by doorways `door`
    m wide: one between each pair of rooms of a random tree, so the way
    Home is unique."""
    if not (1 <= cols <= 6 and 1 <= rows <= 6 and cols * rows >= 2):
        raise GenerationError("rooms: --cols and --rows must be 1 to 6, "
                              "at least 2 rooms")
    if not 2.0 <= room <= 10.0:
        raise GenerationError("rooms: --room must be 2 to 10 m")
    if not 0.7 <= door <= room - 0.8:
        raise GenerationError("rooms: --door must be 0.7 m to --room "
                              "minus 0.8 m")
    root = (0, rows - 1)
    for _ in range(TRIES):
        tree, depth = _spanning_tree(rng, cols, rows, root)
        goal = _far_cell(rng, depth, root)
        walls = _grid_walls(cols, rows, room, set())
        # Cut each tree edge's doorway out of its wall.
        for edge in sorted(tuple(sorted(e)) for e in tree):
            (c0, r0), (c1, r1) = edge
            lo = _uniform(rng, 0.3 + door / 2, room - 0.3 - door / 2)
            if c0 != c1:   # rooms side by side: a door in x = c1 * room
                walls = _cut(walls, True, c1 * room,
                             r0 * room + lo - door / 2,
                             r0 * room + lo + door / 2)
            else:          # one above the other: y = r1 * room
                walls = _cut(walls, False, r1 * room,
                             c0 * room + lo - door / 2,
                             c0 * room + lo + door / 2)
        # Home in its room's top left part, the start area beside it.
        x0, y0 = root[0] * room, root[1] * room
        home = (x0 + 0.6, y0 + room - 0.6)
        area = (x0 + WALL_T / 2 + 0.02, y0 + WALL_T / 2 + 0.02,
                x0 + room - WALL_T / 2 - 0.02,
                y0 + room - 1.0)
        gx, gy = goal[0] * room, goal[1] * room
        obj = (_uniform(rng, gx + 0.7, gx + room - 0.7),
               _uniform(rng, gy + 0.7, gy + room - 0.7))
        m = Map(name="", width=cols * room, height=rows * room, home=home,
                obj=obj, start_area=area, robots=robots, walls=walls)
        m.comment.append("%d x %d rooms of %.2f m, doorways %.2f m wide, "
                         "the object %d rooms from Home" %
                         (cols, rows, room, door, depth[goal]))
        if _finish(m, robots, "rooms"):
            return m
    raise GenerationError("rooms: no solvable layout found")


def _cut(walls, vertical, at, lo, hi):
    """Remove [lo, hi] from the wall(s) on the grid line x = at (vertical)
    or y = at, leaving two pieces where it was."""
    out = []
    for w in walls:
        on_line = (vertical and w.x0 == w.x1 == at) or \
                  (not vertical and w.y0 == w.y1 == at)
        a, b = (w.y0, w.y1) if vertical else (w.x0, w.x1)
        if not on_line or hi <= a or lo >= b:
            out.append(w)
            continue
        for s, e in ((a, lo), (hi, b)):
            if e - s >= 0.05:
                out.append(Wall(at, s, at, e, w.thickness) if vertical
                           else Wall(s, at, e, at, w.thickness))
    return out


# ---- open rooms with walls and blocks ------------------------------------

def _clear_of(box, discs, rects, gap):
    """True when the box (x0, y0, x1, y1) keeps gap from the discs
    ((x, y, r)) and the rectangles."""
    x0, y0, x1, y1 = box
    for x, y, r in discs:
        dx = max(x0 - x, 0.0, x - x1)
        dy = max(y0 - y, 0.0, y - y1)
        if math.hypot(dx, dy) < r + gap:
            return False
    for a in rects:
        if x0 < a[2] + gap and a[0] - gap < x1 and \
           y0 < a[3] + gap and a[1] - gap < y1:
            return False
    return True


def _corner_layout(rng, width, height):
    """Home in a random corner, the start area beside it, the object in
    the far half of the room."""
    left, bottom = rng.random() < 0.5, rng.random() < 0.5
    hx = 0.6 if left else width - 0.6
    hy = 0.6 if bottom else height - 0.6
    aw, ah = min(1.8, width / 3), min(1.4, height / 3)
    ax0 = 0.05 if left else width - 0.05 - aw
    ay0 = (1.0 if bottom else height - 1.0 - ah)
    area = (ax0, ay0, ax0 + aw, ay0 + ah)
    ox = _uniform(rng, width * 0.55, width - 0.5) if left else \
        _uniform(rng, 0.5, width * 0.45)
    oy = _uniform(rng, height * 0.5, height - 0.5) if bottom else \
        _uniform(rng, 0.5, height * 0.5)
    return (hx, hy), area, (ox, oy)


def _wall_box(w):
    t = w.thickness / 2
    return (min(w.x0, w.x1) - t, min(w.y0, w.y1) - t,
            max(w.x0, w.x1) + t, max(w.y0, w.y1) + t)


def _random_obstacle(rng, m, kind, near=None):
    """A wall (from a side or free-standing, axis-aligned) or a block,
    anywhere in the room or, with near=(x, y, r0, r1), r0..r1 from a
    point."""
    w, h = m.width, m.height
    if near:
        # Mostly on the side facing the object: in its way to Home.
        toward = math.atan2(m.obj[1] - near[1], m.obj[0] - near[0])
        ang = toward + _uniform(rng, -0.6 * math.pi, 0.6 * math.pi)
        dist = _uniform(rng, near[2], near[3])
        cx, cy = near[0] + dist * math.cos(ang), near[1] + dist * math.sin(ang)
    else:
        cx, cy = _uniform(rng, 0.5, w - 0.5), _uniform(rng, 0.5, h - 0.5)
    if kind == "block":
        sx, sy = _uniform(rng, 0.3, 1.2), _uniform(rng, 0.3, 1.2)
        b = Block(max(0.0, cx - sx / 2), max(0.0, cy - sy / 2),
                  min(w, cx + sx / 2), min(h, cy + sy / 2))
        return b, (b.x0, b.y0, b.x1, b.y1)
    length = _uniform(rng, 0.8, max(1.0, (0.3 if near else 0.5) * min(w, h)))
    vertical = rng.random() < 0.5
    if kind == "side" and not near:
        # From a side: one end on the boundary.
        if vertical:
            y0 = 0.0 if rng.random() < 0.5 else h - length
            wall = Wall(cx, y0, cx, y0 + length, WALL_T)
        else:
            x0 = 0.0 if rng.random() < 0.5 else w - length
            wall = Wall(x0, cy, x0 + length, cy, WALL_T)
    elif vertical:
        wall = Wall(cx, max(0.0, cy - length / 2), cx,
                    min(h, cy + length / 2), WALL_T)
    else:
        wall = Wall(max(0.0, cx - length / 2), cy, min(w, cx + length / 2),
                    cy, WALL_T)
    if math.hypot(wall.x1 - wall.x0, wall.y1 - wall.y0) < 0.3:
        return None, None
    return wall, _wall_box(wall)


def _add_obstacles(rng, m, kinds, near=None):
    """Place obstacles of the given kinds one by one, each clear of Home,
    the object and the start area and keeping the map solvable; an
    obstacle that cannot be placed in TRIES draws is left out."""
    discs = [(m.home[0], m.home[1], HOME_RADIUS + 0.15),
             (m.obj[0], m.obj[1], OBJECT_RADIUS + 0.3)]
    placed = 0
    for kind in kinds:
        for _ in range(TRIES):
            ob, box = _random_obstacle(rng, m, kind, near)
            if ob is None or not _clear_of(box, discs, [m.start_area],
                                           2 * ROBOT_RADIUS):
                continue
            target = m.blocks if isinstance(ob, Block) else m.walls
            target.append(ob)
            if path_to_home(m, OBJECT_RADIUS, OBJECT_MARGIN) is not None:
                placed += 1
                break
            target.pop()
    return placed


def _parse_size(size, what):
    try:
        w, h = (float(v) for v in size.lower().split("x"))
    except ValueError:
        raise GenerationError("%s: --size must be WIDTHxHEIGHT in metres, "
                              "e.g. 6x5, not %r" % (what, size)) from None
    if not (3.0 <= w <= 30.0 and 3.0 <= h <= 30.0):
        raise GenerationError("%s: --size sides must be 3 to 30 m" % what)
    return w, h


def open_room(rng, size="6x6", walls=2, blocks=2, robots=8):
    """An open room with `walls` walls (in the middle or from a side) and
    `blocks` blocks between Home and the object."""
    width, height = _parse_size(size, "open")
    if not (0 <= walls <= 20 and 0 <= blocks <= 20):
        raise GenerationError("open: --walls and --blocks must be 0 to 20")
    home, area, obj = _corner_layout(rng, width, height)
    m = Map(name="", width=width, height=height, home=home, obj=obj,
            start_area=area, robots=robots)
    kinds = [_choice(rng, ("middle", "side")) for _ in range(walls)] + \
        ["block"] * blocks
    _shuffle(rng, kinds)
    n = _add_obstacles(rng, m, kinds)
    m.comment.append("open room %g x %g m, %d walls and %d blocks asked "
                     "for, %d placed" % (width, height, walls, blocks, n))
    if _finish(m, robots, "open") is None:
        raise GenerationError("open: the empty room is not solvable")
    return m


def home_obstacles(rng, size="6x6", obstacles=4, robots=8):
    """An open room with `obstacles` blocks and short walls 0.7-1.8 m
    from Home, mostly on the side facing the object (within +-108 degrees
    of the line to it): the object must be pushed around them."""
    width, height = _parse_size(size, "home-obstacles")
    if not 1 <= obstacles <= 20:
        raise GenerationError("home-obstacles: --obstacles must be 1 to 20")
    home, area, obj = _corner_layout(rng, width, height)
    # Home away from the corner, so that obstacles can stand all round it.
    home = (min(max(home[0], 1.6), width - 1.6),
            min(max(home[1], 1.6), height - 1.6))
    m = Map(name="", width=width, height=height, home=home, obj=obj,
            start_area=area, robots=robots)
    kinds = [_choice(rng, ("block", "middle")) for _ in range(obstacles)]
    n = _add_obstacles(rng, m, kinds, near=(home[0], home[1], 0.7, 1.8))
    m.comment.append("room %g x %g m with %d obstacles asked for near "
                     "Home, %d placed" % (width, height, obstacles, n))
    if _finish(m, robots, "home-obstacles") is None:
        raise GenerationError("home-obstacles: not solvable")
    return m


FAMILIES = {
    "corridor": corridor,
    "maze": maze,
    "rooms": rooms,
    "open": open_room,
    "home-obstacles": home_obstacles,
}
