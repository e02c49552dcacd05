"""Unit tests of tools/mapgen: the clearance search on hand-made maps, every
family's maps (solvable, inside the arena, deterministic per seed), and the
command's options and errors. Run by CTest with /usr/bin/python3."""

import contextlib
import io
import math
import os
import random
import tempfile
import unittest

import yaml

from mapgen import cli, families
from mapgen.clearance import clearance_field, path_to_home
from mapgen.scenario import Block, Map, Wall, start_area_capacity, to_yaml

OBJECT_R = 0.225


def room_with_gap(gap):
    """A 6 x 4 m room split at x = 3 by a wall with a gap `gap` m wide
    centred at y = 2: the object at (5, 2), Home at (1, 2)."""
    half = gap / 2
    return Map(name="t", width=6.0, height=4.0, home=(1.0, 2.0),
               obj=(5.0, 2.0), start_area=(0.1, 0.1, 2.0, 1.0),
               walls=[Wall(3.0, 0.0, 3.0, 2.0 - half - 0.05, 0.1),
                      Wall(3.0, 2.0 + half + 0.05, 3.0, 4.0, 0.1)])


class ClearanceTest(unittest.TestCase):
    def test_open_room_distance_is_straight(self):
        m = Map(name="t", width=6.0, height=4.0, home=(1.0, 2.0),
                obj=(5.0, 2.0), start_area=(0.1, 0.1, 2.0, 1.0))
        # From touching the object's start to touching Home: 4 m between
        # the centres, less the two radii (0.25 + 0.225), on a 5 cm grid.
        length = path_to_home(m, OBJECT_R, 0.05)
        self.assertIsNotNone(length)
        self.assertAlmostEqual(length, 3.55, delta=0.06)

    def test_wall_distance(self):
        m = Map(name="t", width=2.0, height=2.0, home=(0.5, 0.5),
                obj=(1.5, 1.5), start_area=(0, 0, 1, 1),
                walls=[Wall(1.05, 0.0, 1.05, 1.0, 0.1)])
        d = clearance_field(m, res=0.1)
        # cell centre (0.55, 0.55): 0.5 to the wall's axis, 0.45 to its face
        self.assertAlmostEqual(d[5, 5], 0.45, places=9)
        # (1.05, 1.35): 0.35 above the wall's end, minus half its thickness
        self.assertAlmostEqual(d[13, 10], 0.3, places=9)

    def test_block_distance(self):
        m = Map(name="t", width=3.0, height=3.0, home=(0.5, 0.5),
                obj=(2.5, 2.5), start_area=(0, 0, 1, 1),
                blocks=[Block(1.0, 1.0, 2.0, 2.0)])
        d = clearance_field(m, res=0.1)
        self.assertAlmostEqual(d[15, 15], 0.0)            # inside
        self.assertAlmostEqual(d[15, 5], 0.45, places=9)  # left of it
        self.assertAlmostEqual(d[25, 25], 0.45, places=9)  # the boundary

    def test_gap_narrower_than_the_object_blocks_the_way(self):
        # 0.5 m: the object is 0.45 m across, but needs 5 cm either side.
        self.assertIsNone(path_to_home(room_with_gap(0.5), OBJECT_R, 0.05))

    def test_gap_wide_enough_lets_it_through(self):
        self.assertIsNotNone(path_to_home(room_with_gap(0.7), OBJECT_R,
                                          0.05))

    def test_object_start_in_a_wall_is_unsolvable(self):
        m = room_with_gap(1.0)
        m.obj = (3.0, 0.5)
        self.assertIsNone(path_to_home(m, OBJECT_R, 0.05))

    def test_start_area_capacity(self):
        # 1 m: (1 - 0.128) / 0.158 + 1 = 6.5 -> 6 per side
        self.assertEqual(start_area_capacity((0, 0, 1, 1)), 36)
        self.assertEqual(start_area_capacity((0, 0, 0.1, 1)), 0)


def load(m):
    return yaml.safe_load(to_yaml(m))


class FamilyTest(unittest.TestCase):
    SEEDS = range(1, 9)

    def check_map(self, m):
        doc = load(m)
        w, h = doc["arena"]["width"], doc["arena"]["height"]
        for wall in doc.get("walls", []):
            for p in (wall["from"], wall["to"]):
                self.assertTrue(0 <= p[0] <= w and 0 <= p[1] <= h, wall)
        for b in doc.get("blocks", []):
            self.assertTrue(0 <= b["min"][0] < b["max"][0] <= w, b)
            self.assertTrue(0 <= b["min"][1] < b["max"][1] <= h, b)
        # Independent of the generator's own check: the object's start
        # clear of every obstacle, and a way Home.
        d = clearance_field(m, res=0.05)
        col, row = int(m.obj[0] / 0.05), int(m.obj[1] / 0.05)
        self.assertGreater(d[row, col], OBJECT_R)
        self.assertIsNotNone(path_to_home(m, OBJECT_R, 0.05))
        gap = math.hypot(m.obj[0] - m.home[0], m.obj[1] - m.home[1])
        self.assertGreater(gap, 0.25 + OBJECT_R)
        self.assertGreaterEqual(start_area_capacity(m.start_area),
                                2 * doc["robots"]["count"])

    def test_every_family_is_solvable(self):
        for family in sorted(families.FAMILIES):
            for seed in self.SEEDS:
                with self.subTest(family=family, seed=seed):
                    self.check_map(cli.generate(family, seed))

    def test_same_seed_same_file_other_seed_other_file(self):
        for family in sorted(families.FAMILIES):
            with self.subTest(family=family):
                a = to_yaml(cli.generate(family, 5))
                b = to_yaml(cli.generate(family, 5))
                c = to_yaml(cli.generate(family, 6))
                self.assertEqual(a, b)
                self.assertNotEqual(a, c)

    def test_corridor_has_its_turns(self):
        # Walking the free cells of a corridor map from Home: count the
        # changes of direction between consecutive cells.
        for turns in (0, 1, 3, 5):
            m = cli.generate("corridor", 2, turns=turns, width=1.0)
            self.assertIn("with %d turns" % turns, m.comment[2])
            blocked = set()
            for b in m.blocks:
                for x in range(int(round(b.x0)), int(round(b.x1))):
                    for y in range(int(round(b.y0)), int(round(b.y1))):
                        blocked.add((x, y))
            cols, rows = int(round(m.width)), int(round(m.height))
            free = {(x, y) for x in range(cols) for y in range(rows)
                    if (x, y) not in blocked}
            cell = (int(m.home[0]), int(m.home[1]))
            seen, dirs = {cell}, []
            while True:
                nxt = [(cell[0] + dx, cell[1] + dy, (dx, dy))
                       for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
                       if (cell[0] + dx, cell[1] + dy) in free - seen]
                if not nxt:
                    break
                self.assertEqual(len(nxt), 1)  # a corridor never forks
                cell = nxt[0][:2]
                seen.add(cell)
                dirs.append(nxt[0][2])
            self.assertEqual(seen, free)
            changes = sum(1 for a, b in zip(dirs, dirs[1:]) if a != b)
            self.assertEqual(changes, turns)

    def test_maze_has_dead_ends_and_one_way(self):
        m = cli.generate("maze", 4, cols=6, rows=4)
        n = int(m.comment[2].split(", ")[1].split()[0])
        self.assertGreater(n, 0)

    def test_narrow_doors_still_pass_the_object(self):
        for seed in self.SEEDS:
            m = cli.generate("rooms", seed, door=0.7)
            self.assertIsNotNone(path_to_home(m, OBJECT_R, 0.05))

    def test_bad_parameters_are_refused(self):
        for family, opts, text in (
                ("corridor", {"width": 0.5}, "--width must be 0.7 to 5"),
                ("corridor", {"turns": 20}, "--turns must be 0 to 12"),
                ("maze", {"cols": 1}, "--cols and --rows must be 2 to 12"),
                ("maze", {"cell": 1.0}, "--cell must be 1.2 to 5"),
                ("rooms", {"door": 3.0}, "--door must be 0.7 m"),
                ("open", {"size": "big"}, "--size must be WIDTHxHEIGHT"),
                ("home-obstacles", {"obstacles": 0}, "1 to 20")):
            with self.subTest(family=family, opts=opts):
                with self.assertRaises(families.GenerationError) as e:
                    cli.generate(family, 1, **opts)
                self.assertIn(text, str(e.exception))


def run_cli(*argv):
    """(exit status, stdout, stderr) of sil_mapgen with argv."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = cli.main(list(argv))
        except SystemExit as e:
            rc = e.code
    return rc, out.getvalue(), err.getvalue()


class CommandTest(unittest.TestCase):
    def test_help(self):
        rc, out, _ = run_cli("--help")
        self.assertEqual(rc, 0)
        self.assertIn("usage: sil_mapgen", out)
        self.assertIn("home-obstacles", out)

    def test_stdout_is_the_yaml(self):
        rc, out, _ = run_cli("maze", "--seed", "3")
        self.assertEqual(rc, 0)
        doc = yaml.safe_load(out)
        self.assertEqual(doc["name"], "maze-s3")
        self.assertEqual(doc["sim"]["seed"], 3)
        self.assertTrue(out.startswith("# Generated by: sil_mapgen maze "
                                       "--seed 3"))

    def test_seeds_into_a_folder(self):
        with tempfile.TemporaryDirectory() as d:
            rc, _, err = run_cli("rooms", "--seeds", "2-4", "--out", d,
                                 "--robots", "16")
            self.assertEqual(rc, 0, err)
            self.assertEqual(sorted(os.listdir(d)),
                             ["rooms-s2.yaml", "rooms-s3.yaml",
                              "rooms-s4.yaml"])
            with open(os.path.join(d, "rooms-s3.yaml")) as f:
                self.assertEqual(yaml.safe_load(f)["robots"]["count"], 16)

    def test_an_option_of_another_family(self):
        rc, _, err = run_cli("maze", "--turns", "3")
        self.assertEqual(rc, 2)
        self.assertIn("--turns does not apply to maze (its options: "
                      "--cols, --rows, --cell)", err)

    def test_usage_errors(self):
        for argv, text in ((("lake",), "invalid choice: 'lake'"),
                           (("maze", "--seeds", "5-2", "--out", "x"),
                            "--seeds must be"),
                           (("maze", "--seeds", "1-2"), "needs --out"),
                           (("maze", "--seed", "1", "--seeds", "1-2"),
                            "not both"),
                           (("maze", "--seed", "-1"), "0 to 4294967295"),
                           (("maze", "--robots", "0"), "--robots must be"),
                           (("maze", "--time-limit", "0"), "--time-limit")):
            with self.subTest(argv=argv):
                rc, _, err = run_cli(*argv)
                self.assertEqual(rc, 2)
                self.assertIn(text, err)

    def test_generation_error_is_exit_3(self):
        rc, _, err = run_cli("corridor", "--width", "9")
        self.assertEqual(rc, 3)
        self.assertIn("sil_mapgen: seed 1: corridor: --width", err)

    def test_unwritable_output_is_exit_3(self):
        rc, _, err = run_cli("maze", "--out", "/nonexistent/dir/m.yaml")
        self.assertEqual(rc, 3)
        self.assertIn("/nonexistent/dir/m.yaml", err)


if __name__ == "__main__":
    unittest.main()
