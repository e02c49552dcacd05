"""Is a map solvable? A grid search over the object's clearance.

The object (a disc) can travel from its start to Home when there is a path
for its centre along which it keeps at least its radius plus a margin from
every wall, block and the arena's boundary. clearance_field() samples the
distance to the nearest obstacle on a grid; path_to_home() searches the
cells whose clearance is enough, 4-connected, from the object's cell to
any cell where the object would touch Home.

The distance is 1-Lipschitz, so between two neighbouring samples (res
apart) it drops by at most res / 2 below their values: with margin >=
res / 2 a grid path is a real path with clearance of at least the radius.
"""

from collections import deque

import numpy as np


def _segment_distance(px, py, w):
    """Distance from points to wall w's slab: to the segment, minus half
    the thickness. That is the distance to a slab with round ends, which
    contains the real flat-ended one: never more than the true distance."""
    ax, ay, bx, by = w.x0, w.y0, w.x1, w.y1
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = ((px - ax) * dx + (py - ay) * dy) / length2
    t = np.clip(t, 0.0, 1.0)
    cx, cy = ax + t * dx, ay + t * dy
    return np.hypot(px - cx, py - cy) - w.thickness / 2.0


def _box_distance(px, py, b):
    """Distance from points to an axis-aligned box (0 inside)."""
    dx = np.maximum(np.maximum(b.x0 - px, px - b.x1), 0.0)
    dy = np.maximum(np.maximum(b.y0 - py, py - b.y1), 0.0)
    return np.hypot(dx, dy)


def cell_centres(m, res):
    xs = np.arange(res / 2.0, m.width, res)
    ys = np.arange(res / 2.0, m.height, res)
    return np.meshgrid(xs, ys)  # arrays indexed [row (y), column (x)]


def clearance_field(m, res=0.05):
    """Distance (m) from each grid cell's centre to the nearest wall, block
    or boundary wall; the grid covers the free floor, res apart."""
    px, py = cell_centres(m, res)
    d = np.minimum(np.minimum(px, m.width - px), np.minimum(py, m.height - py))
    for w in m.walls:
        d = np.minimum(d, _segment_distance(px, py, w))
    for b in m.blocks:
        d = np.minimum(d, _box_distance(px, py, b))
    return d


def path_to_home(m, radius, margin=0.05, res=0.05):
    """The length (m) of the shortest grid path along which a disc of
    radius keeps radius + margin from everything, from the object's start
    to touching Home; None when there is none (or the start itself is too
    tight)."""
    from .scenario import HOME_RADIUS

    d = clearance_field(m, res)
    free = d >= radius + margin
    px, py = cell_centres(m, res)
    goal = np.hypot(px - m.home[0], py - m.home[1]) <= HOME_RADIUS + radius
    rows, cols = free.shape
    r0 = min(rows - 1, int(m.obj[1] / res))
    c0 = min(cols - 1, int(m.obj[0] / res))
    if not free[r0, c0]:
        return None
    free_flat = free.ravel()
    goal_flat = goal.ravel()
    dist = np.full(rows * cols, -1, dtype=np.int64)
    start = r0 * cols + c0
    dist[start] = 0
    queue = deque([start])
    while queue:
        i = queue.popleft()
        if goal_flat[i]:
            return float(dist[i]) * res
        r, c = divmod(i, cols)
        for j, ok in ((i - 1, c > 0), (i + 1, c < cols - 1),
                      (i - cols, r > 0), (i + cols, r < rows - 1)):
            if ok and dist[j] < 0 and free_flat[j]:
                dist[j] = dist[i] + 1
                queue.append(j)
    return None
