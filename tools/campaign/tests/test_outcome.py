"""Where the object was left: each case's expected answer is worked out
by hand from the geometry written in the test."""
import os
import tempfile
import unittest

from campaign import outcome

# A 4 m x 3 m floor, a wall from (2, 0) to (2, 2) 0.1 m thick (its faces
# at x = 1.95 and 2.05, its end at y = 2), a block from (3, 2) to (3.5,
# 2.5). The object's radius is 0.2 m.
SCENARIO = {"arena": {"width": 4, "height": 3, "wall_thickness": 0.05},
            "walls": [{"from": [2, 0], "to": [2, 2], "thickness": 0.1}],
            "blocks": [{"min": [3, 2], "max": [3.5, 2.5]}],
            "object": {"position": [1, 1], "radius": 0.2}}


class EndTest(unittest.TestCase):
    def setUp(self):
        self.rects, self.floor = outcome.solids(SCENARIO)

    def end(self, x, y):
        return outcome.classify_end(self.rects, self.floor, x, y, 0.2)

    def test_open_floor(self):
        where, gap = self.end(1.0, 1.5)
        self.assertEqual(where, "in the open")
        self.assertAlmostEqual(gap, 0.75)  # 1.95 - 1.0 - 0.2

    def test_against_the_inner_wall_from_either_side(self):
        self.assertEqual(self.end(1.74, 1.0)[0], "against a wall")
        self.assertEqual(self.end(2.27, 1.0)[0], "against a wall")
        # 6 cm off its face is no longer against it
        self.assertEqual(self.end(1.69, 1.0)[0], "in the open")

    def test_against_the_arena_side(self):
        where, gap = self.end(3.78, 1.0)
        self.assertEqual(where, "against a wall")
        self.assertAlmostEqual(gap, 0.02)

    def test_corner_of_the_arena(self):
        self.assertEqual(self.end(0.21, 2.79)[0], "in a corner")

    def test_corner_of_the_inner_wall_and_the_floor_edge(self):
        # beside the wall's foot at y = 0: its face and the arena's side
        self.assertEqual(self.end(1.74, 0.21)[0], "in a corner")

    def test_round_the_end_of_a_wall_is_one_wall(self):
        # just above the wall's end: touching one solid only
        self.assertEqual(self.end(2.0, 2.22)[0], "against a wall")

    def test_a_block_is_one_wall(self):
        # at the block's lower left corner, from below-left: one solid
        self.assertEqual(self.end(2.85, 1.85)[0], "against a wall")
        # at its right face, 0.08 m from the arena's side (x = 4)
        self.assertEqual(self.end(3.72, 2.25)[0], "against a wall")

    def test_wedged_between_facing_walls_is_no_corner(self):
        rects, floor = outcome.solids({"arena": {"width": 0.44,
                                                 "height": 3}})
        self.assertEqual(outcome.classify_end(rects, floor, 0.22, 1.5,
                                              0.2)[0], "against a wall")


class TrackTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.tmp.name, "object.csv")

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, rows):
        with open(self.path, "w") as f:
            f.write("t,x,y\n")
            for r in rows:
                f.write("%g,%g,%g\n" % r)

    def test_length_first_move_and_end(self):
        self.write([(0, 1, 1), (0.5, 1, 1), (1, 1.03, 1), (1.5, 1.06, 1),
                    (2, 1.06, 1.4)])
        length, first, end = outcome.track(self.path)
        self.assertAlmostEqual(length, 0.46)
        self.assertEqual(first, 1.5)  # 6 cm from the start, not 3
        self.assertEqual(end, (1.06, 1.4))

    def test_never_moved(self):
        self.write([(0, 1, 1), (0.5, 1.01, 1), (1, 1, 1)])
        self.assertIsNone(outcome.track(self.path)[1])
        r = outcome.of_run(self.path, SCENARIO, False)
        self.assertEqual(r["object_end"], "never moved")

    def test_of_run(self):
        self.write([(0, 1, 1), (10, 3.78, 1)])
        r = outcome.of_run(self.path, SCENARIO, False)
        self.assertEqual(r["object_end"], "against a wall")
        self.assertAlmostEqual(r["object_moved_m"], 2.78)
        self.assertEqual(r["object_first_moved_s"], 10)
        self.assertEqual(outcome.of_run(self.path, SCENARIO,
                                        True)["object_end"], "home")

    def test_unreadable_gives_nothing(self):
        self.assertEqual(outcome.of_run(self.path, SCENARIO, False), {})
        self.write([])
        self.assertEqual(outcome.of_run(self.path, SCENARIO, False), {})
        self.write([(0, 1, 1)])
        self.assertEqual(outcome.of_run(self.path, None, False), {})
        self.assertEqual(outcome.of_run(self.path, {"walls": []}, False), {})


if __name__ == "__main__":
    unittest.main()
