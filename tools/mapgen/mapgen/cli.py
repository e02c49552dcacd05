"""The sil_mapgen command (docs/mapgen.md)."""

import argparse
import os
import random
import sys

from . import families
from .scenario import to_yaml

# Which options each family takes, with their defaults (also in --help).
PARAMS = {
    "corridor": {"width": 1.5, "turns": 2},
    "maze": {"cols": 5, "rows": 4, "cell": 2.0},
    "rooms": {"cols": 2, "rows": 2, "room": 3.5, "door": 1.0},
    "open": {"size": "6x6", "walls": 2, "blocks": 2},
    "home-obstacles": {"size": "6x6", "obstacles": 4},
}

EPILOG = """families and their options (defaults in brackets):
  corridor        a corridor in solid rock: --width M [1.5] (0.7-5),
                  --turns K [2] (0-12)
  maze            a perfect maze (one way Home, dead ends): --cols N [5],
                  --rows N [4] (2-12), --cell M [2] (1.2-5)
  rooms           square rooms joined by doorways: --cols N [2], --rows N [2]
                  (1-6), --room M [3.5] (2-10), --door M [1] (0.7 to room-0.8)
  open            an open room with walls (in the middle or from a side) and
                  blocks: --size WxH [6x6] (3-30 m), --walls N [2], --blocks N [2]
  home-obstacles  an open room with blocks and short walls around Home:
                  --size WxH [6x6], --obstacles N [4] (1-20)

Every map is solvable: a grid search checks that the object fits, with 5 cm
to spare on each side, all the way from its start to Home.

examples:
  sil_mapgen maze --seed 3 --out maze-s3.yaml
  sil_mapgen corridor --width 1.2 --turns 4 --seeds 1-10 --out maps/
  sil_mapgen rooms --cols 3 --rows 2 --seed 7      # YAML on stdout

exit status: 0 written, 2 bad usage, 3 no solvable map or a file error."""


class UsageError(Exception):
    pass


def parse_seeds(text):
    """"5" -> [5]; "1-10" -> [1..10]; "1,4,9" -> [1, 4, 9]."""
    seeds = []
    try:
        for part in text.split(","):
            if "-" in part:
                a, b = part.split("-")
                if int(b) < int(a):
                    raise ValueError
                seeds.extend(range(int(a), int(b) + 1))
            else:
                seeds.append(int(part))
    except ValueError:
        raise UsageError("--seeds must be N, A-B or a list N,M,...; not %r"
                         % text) from None
    if not seeds or any(not 0 <= s <= 4294967295 for s in seeds):
        raise UsageError("seeds must be 0 to 4294967295")
    return seeds


def build_parser():
    p = argparse.ArgumentParser(
        prog="sil_mapgen",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Write sil_run scenario files of a family of arenas, "
                    "made from a seed: the same family, options and seed "
                    "always give the same file.",
        epilog=EPILOG)
    p.add_argument("family", choices=sorted(families.FAMILIES),
                   help="the kind of map")
    p.add_argument("--seed", type=int, default=None,
                   help="the map's seed [1]; also the scenario's sim.seed")
    p.add_argument("--seeds", default=None,
                   help="several maps, one per seed: A-B or N,M,... "
                        "(needs --out FOLDER)")
    p.add_argument("--out", default=None,
                   help="a file (one seed) or, with --seeds, a folder that "
                        "receives FAMILY-sSEED.yaml; default: stdout")
    p.add_argument("--robots", type=int, default=8,
                   help="robots.count [8] (the start area holds at least "
                        "twice as many)")
    p.add_argument("--time-limit", type=float, default=3600.0,
                   help="sim.time_limit_s [3600]")
    p.add_argument("--width", type=float, help=argparse.SUPPRESS)
    p.add_argument("--turns", type=int, help=argparse.SUPPRESS)
    p.add_argument("--cols", type=int, help=argparse.SUPPRESS)
    p.add_argument("--rows", type=int, help=argparse.SUPPRESS)
    p.add_argument("--cell", type=float, help=argparse.SUPPRESS)
    p.add_argument("--room", type=float, help=argparse.SUPPRESS)
    p.add_argument("--door", type=float, help=argparse.SUPPRESS)
    p.add_argument("--size", help=argparse.SUPPRESS)
    p.add_argument("--walls", type=int, help=argparse.SUPPRESS)
    p.add_argument("--blocks", type=int, help=argparse.SUPPRESS)
    p.add_argument("--obstacles", type=int, help=argparse.SUPPRESS)
    return p


def family_options(args):
    """The family's options from the command line, refusing the options
    of other families."""
    allowed = PARAMS[args.family]
    opts = {}
    for name in sorted(set(k for v in PARAMS.values() for k in v)):
        value = getattr(args, name)
        if value is None:
            continue
        if name not in allowed:
            raise UsageError("--%s does not apply to %s (its options: %s)"
                             % (name, args.family,
                                ", ".join("--" + k for k in allowed)))
        opts[name] = value
    return opts


def generate(family, seed, robots=8, time_limit=3600.0, **opts):
    """The Map of family for seed: random.Random seeded with the family's
    name and the seed (string seeds hash with SHA-512: the same on every
    machine and Python 3 version)."""
    rng = random.Random("%s:%d" % (family, seed))
    m = families.FAMILIES[family](rng, robots=robots, **opts)
    params = dict(PARAMS[family])
    params.update(opts)
    text = " ".join("--%s %s" % (k, params[k]) for k in sorted(params))
    m.name = "%s-s%d" % (family, seed)
    m.seed = seed
    m.time_limit = time_limit
    m.comment.insert(0, "Generated by: sil_mapgen %s --seed %d --robots %d "
                        "--time-limit %g %s" % (family, seed, robots,
                                                time_limit, text))
    m.comment.insert(1, "(tools/mapgen, docs/mapgen.md). Schema: "
                        "docs/scenarios.md.")
    return m


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        opts = family_options(args)
        if args.seed is not None and args.seeds is not None:
            raise UsageError("give --seed or --seeds, not both")
        seeds = parse_seeds(args.seeds) if args.seeds else \
            [1 if args.seed is None else args.seed]
        if any(not 0 <= s <= 4294967295 for s in seeds):
            raise UsageError("--seed must be 0 to 4294967295")
        if args.seeds and not args.out:
            raise UsageError("--seeds needs --out FOLDER")
        if not 1 <= args.robots <= 4096:
            raise UsageError("--robots must be 1 to 4096")
        if not 0 < args.time_limit <= 1e7:
            raise UsageError("--time-limit must be > 0 and <= 1e7 s")
    except UsageError as e:
        parser.error(str(e))

    folder = args.out if args.seeds else None
    if folder:
        try:
            os.makedirs(folder, exist_ok=True)
        except OSError as e:
            print("sil_mapgen: %s: %s" % (folder, e.strerror), file=sys.stderr)
            return 3
    for seed in seeds:
        try:
            m = generate(args.family, seed, args.robots, args.time_limit,
                         **opts)
        except families.GenerationError as e:
            print("sil_mapgen: seed %d: %s" % (seed, e), file=sys.stderr)
            return 3
        text = to_yaml(m)
        path = os.path.join(folder, "%s.yaml" % m.name) if folder else \
            args.out
        if path is None or path == "-":
            sys.stdout.write(text)
            continue
        try:
            tmp = path + ".tmp"
            with open(tmp, "w") as f:
                f.write(text)
            os.replace(tmp, path)
        except OSError as e:
            print("sil_mapgen: %s: %s" % (path, e.strerror), file=sys.stderr)
            return 3
        print("wrote %s" % path, file=sys.stderr)
    return 0
