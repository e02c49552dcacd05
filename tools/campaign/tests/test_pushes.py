"""What the pushers could see: each case's answer follows from the
geometry written in the test, worked out by hand."""
import os
import tempfile
import unittest

from campaign import outcome, pushes

# A 6 m x 4 m floor, a wall from (3, 2) to (3, 4) 0.1 m thick (faces at
# x = 2.95 and 3.05, its end at y = 2). Home at (1, 1), radius 0.25; the
# object's radius 0.2; the camera sees 5 m.
SCENARIO = {"arena": {"width": 6, "height": 4, "wall_thickness": 0.05},
            "walls": [{"from": [3, 2], "to": [3, 4], "thickness": 0.1}],
            "home": {"position": [1, 1], "radius": 0.25},
            "object": {"position": [2, 1], "radius": 0.2},
            "sensors": {"camera": {"range_m": 5.0}}}
HOME = (1.0, 1.0)


class ClassifyTest(unittest.TestCase):
    def setUp(self):
        self.rects, _ = outcome.solids(SCENARIO)

    def why(self, pusher, obj, guides=(), others=()):
        return pushes.classify(pusher, obj, 0.2, HOME, 0.25, list(guides),
                               list(others), self.rects, 5.0)

    def test_home_behind_the_object(self):
        # pusher, object and Home on y = 1
        self.assertEqual(self.why((2.5, 1.0), (2.0, 1.0)),
                         "behind the object")

    def test_object_beside_the_line_hides_nothing(self):
        # the line y = 1 passes 0.25 m from an object at (2, 1.25)
        self.assertEqual(self.why((2.5, 1.0), (2.0, 1.25)), "in view")

    def test_a_guide_behind_the_object_is_the_premise_too(self):
        # Home behind the wall from (4, 3); a guide at (4, 1) behind the
        # object at (4, 2)
        self.assertEqual(self.why((4.0, 3.0), (4.0, 2.0), guides=[(4.0, 1.0)]),
                         "behind the object")

    def test_home_behind_a_wall(self):
        # from (4, 3) to Home the line crosses x = 3 at y = 2.33, on the
        # wall (y 2 to 4); the object is off to the right
        self.assertEqual(self.why((4.0, 3.0), (4.5, 3.0)), "behind a wall")

    def test_past_the_end_of_the_wall_home_is_in_view(self):
        # from (4, 1.5) the line stays below y = 2 at x = 3
        self.assertEqual(self.why((4.0, 1.5), (4.5, 1.5)), "in view")

    def test_home_out_of_range(self):
        # 5.3 m to Home's centre, 5.05 m to its rim: beyond 5 m
        self.assertEqual(self.why((6.3, 1.0), (6.0, 1.5)), "out of range")
        # 5.2 m to its centre, 4.95 m to its rim: in view
        self.assertEqual(self.why((6.2, 1.0), (6.0, 1.5)), "in view")

    def test_home_behind_a_robot(self):
        self.assertEqual(self.why((2.5, 1.0), (2.5, 1.5),
                                  others=[(1.8, 1.0)]), "behind a robot")
        # a robot 0.1 m off the line leaves it clear
        self.assertEqual(self.why((2.5, 1.0), (2.5, 1.5),
                                  others=[(1.8, 1.1)]), "in view")

    def test_a_guide_in_view_beats_home_behind_a_wall(self):
        self.assertEqual(self.why((4.0, 3.0), (4.5, 3.0),
                                  guides=[(5.0, 3.5)]), "in view")

    def test_a_guide_behind_a_wall_is_no_goal(self):
        self.assertEqual(self.why((4.0, 3.0), (4.5, 3.0),
                                  guides=[(2.0, 3.0)]), "behind a wall")

    def test_a_segment_along_a_face_misses_it(self):
        rect = outcome.solids(SCENARIO)[0][0]
        self.assertFalse(pushes.segment_hits_rect((2.9, 2.5), (2.9, 3.5),
                                                  rect))
        self.assertTrue(pushes.segment_hits_rect((2.9, 2.5), (3.1, 2.5),
                                                 rect))


def write_csv(path, head, rows):
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")


class RunTest(unittest.TestCase):
    """Two robots, samples every 0.5 s for 2 s: robot 0 pushes from
    (2.5, 1) with Home behind the object at (2, 1) for the first three
    samples, then from (4, 3) with Home behind the wall; robot 1 walks."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        d = self.d = self.tmp.name
        times = [0, 0.5, 1, 1.5, 2]
        write_csv(os.path.join(d, "object.csv"), ["t", "x", "y"],
                  [(t, 2.0 if t < 1.5 else 4.5, 1.0 if t < 1.5 else 3.0)
                   for t in times])
        head = ["t", "x", "y", "yaw", "state", "guide"]
        write_csv(os.path.join(d, "robot_0.csv"), head,
                  [(t, 2.5 if t < 1.5 else 4.0, 1.0 if t < 1.5 else 3.0, 0,
                    "push/push-object", 0) for t in times])
        write_csv(os.path.join(d, "robot_1.csv"), head,
                  [(t, 5.5, 0.5, 0, "push/search-object", 0)
                   for t in times])

    def tearDown(self):
        self.tmp.cleanup()

    def test_robot_seconds_by_reason(self):
        got = pushes.of_run(self.d, SCENARIO)
        self.assertEqual(got["behind the object"], 1.5)
        self.assertEqual(got["behind a wall"], 1.0)
        self.assertEqual(sum(got.values()), 2.5)

    def test_until_counts_only_the_first_seconds(self):
        got = pushes.of_run(self.d, SCENARIO, until_s=1.0)
        self.assertEqual(got["behind the object"], 1.5)
        self.assertEqual(got["behind a wall"], 0.0)

    def test_a_guide_counts_as_a_goal(self):
        # robot 1 stands orange at (4, 1): from (4, 3) the line x = 4
        # misses the object at (4.5, 3) by 0.5 m and no wall is on it,
        # so a goal is in view where Home alone was behind the wall.
        write_csv(os.path.join(self.d, "robot_1.csv"),
                  ["t", "x", "y", "yaw", "state", "guide"],
                  [(t, 4.0, 1.0, 0, "guide/follow-object", 1)
                   for t in [0, 0.5, 1, 1.5, 2]])
        got = pushes.of_run(self.d, SCENARIO)
        self.assertEqual(got["in view"], 1.0)
        self.assertEqual(got["behind a wall"], 0.0)

    def test_unreadable_run_is_empty(self):
        os.remove(os.path.join(self.d, "object.csv"))
        self.assertEqual(pushes.of_run(self.d, SCENARIO), {})


if __name__ == "__main__":
    unittest.main()
