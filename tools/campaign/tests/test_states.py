"""Where the robots' time went: every figure below is counted by hand
from the trajectories written in the test."""
import os
import tempfile
import unittest

from campaign import states

TIMES = [0, 0.5, 1, 1.5, 2, 2.5, 3]
HEAD = ["t", "x", "y", "yaw", "state", "guide"]


def write_csv(path, head, rows):
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")


XS = [2.0, 2.0, 2.0, 2.06, 2.12, 2.12, 2.12]


class RunTest(unittest.TestCase):
    """Samples every 0.5 s for 3 s. The object (radius 0.225 m) stands at
    (2, 1) until 1 s, is at 2.06 at 1.5 s and 2.12 from 2 s on: its first
    sample more than 0.1 m from the start is 2 s, and it moved (0.12 m/s)
    only into that sample. Robot 0 pushes throughout, 0.3 m from the
    object's centre (touching is 0.225 + 0.064 = 0.289 m, and 0.03 m more
    still counts); robot 1 searches until 2 s and pushes from 2.5 s, as
    near."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        d = self.d = self.tmp.name
        write_csv(os.path.join(d, "object.csv"), ["t", "x", "y"],
                  [(t, x, 1.0) for t, x in zip(TIMES, XS)])
        write_csv(os.path.join(d, "robot_0.csv"), HEAD,
                  [(t, x + 0.3, 1.0, 0, "push/push-object", 0)
                   for t, x in zip(TIMES, XS)])
        write_csv(os.path.join(d, "robot_1.csv"), HEAD,
                  [(t, x - 0.3, 1.0, 0, "push/push-object" if t >= 2.5
                    else "push/search-object", 0)
                   for t, x in zip(TIMES, XS)])

    def tearDown(self):
        self.tmp.cleanup()

    def test_robot_seconds_by_state(self):
        got = states.of_run(self.d)
        self.assertEqual(got["state_s"], {"push/push-object": 4.5,
                                          "push/search-object": 2.5})

    def test_the_push_phase_starts_at_the_first_move(self):
        got = states.of_run(self.d)
        # the samples at 2, 2.5 and 3 s
        self.assertEqual(got["push_phase_s"], 1.5)
        self.assertEqual(got["moving_s"], 0.5)
        # at 2 s robot 0 alone, at 2.5 and 3 s both, the object still
        self.assertEqual(got["at_once_s"], [0.0, 0.5, 1.0, 0.0])
        self.assertEqual(got["stuck_s"], 1.0)

    def test_a_pusher_driving_back_to_the_object_is_not_pushing(self):
        # robot 2 in push/push-object 0.33 m from the object's centre,
        # 0.011 m beyond the margin: it adds robot-time, no pusher
        write_csv(os.path.join(self.d, "robot_2.csv"), HEAD,
                  [(t, x, 1.33, 0, "push/push-object", 0)
                   for t, x in zip(TIMES, XS)])
        got = states.of_run(self.d)
        self.assertEqual(got["state_s"]["push/push-object"], 8.0)
        self.assertEqual(got["at_once_s"], [0.0, 0.5, 1.0, 0.0])

    def test_three_or_more_share_one_count(self):
        for k in (2, 3):
            write_csv(os.path.join(self.d, "robot_%d.csv" % k), HEAD,
                      [(t, x, 1.3, 0, "push/push-object", 0)
                       for t, x in zip(TIMES, XS)])
        got = states.of_run(self.d)
        # robots 0, 2, 3 at 2 s; all four at 2.5 and 3 s; the object
        # moved into the sample at 2 s, so only 2.5 and 3 s push it still
        self.assertEqual(got["at_once_s"], [0.0, 0.0, 0.0, 1.5])
        self.assertEqual(got["stuck_s"], 1.0)

    def test_until_counts_only_the_first_seconds(self):
        got = states.of_run(self.d, until_s=2.0)
        self.assertEqual(got["state_s"], {"push/push-object": 2.5,
                                          "push/search-object": 2.5})
        self.assertEqual(got["push_phase_s"], 0.5)
        self.assertEqual(got["at_once_s"], [0.0, 0.5, 0.0, 0.0])
        self.assertEqual(got["stuck_s"], 0.0)

    def test_an_object_that_never_moved_has_no_push_phase(self):
        write_csv(os.path.join(self.d, "object.csv"), ["t", "x", "y"],
                  [(t, 2.09, 1.0) if t == 1 else (t, 2.0, 1.0)
                   for t in TIMES])
        got = states.of_run(self.d)
        self.assertEqual(got["push_phase_s"], 0.0)
        self.assertEqual(got["moving_s"], 0.0)
        self.assertEqual(got["at_once_s"], [0.0, 0.0, 0.0, 0.0])
        self.assertEqual(got["stuck_s"], 0.0)

    def test_unreadable_run_is_empty(self):
        os.remove(os.path.join(self.d, "object.csv"))
        self.assertEqual(states.of_run(self.d), {})
        with open(os.path.join(self.d, "object.csv"), "w") as f:
            f.write("t,x,y\n0,not a number,1\n")
        self.assertEqual(states.of_run(self.d), {})


class ColumnsTest(unittest.TestCase):
    def test_a_state_gets_a_column_at_three_percent_of_some_row(self):
        rows = [{"states": {"a": 0.9, "b": 0.08, "c": 0.02}},
                {"states": {"a": 0.5, "c": 0.03, "d": 0.47}}]
        # most robot-time over both rows first: a 1.4, d 0.47, b 0.08,
        # c 0.05; every one reaches 3 % in some row
        self.assertEqual(states.columns(rows), ["a", "d", "b", "c"])
        rows[1]["states"]["c"] = 0.029
        self.assertEqual(states.columns(rows), ["a", "d", "b"])


class FigureTest(unittest.TestCase):
    def test_draws_a_png_with_and_without_a_push_phase(self):
        from campaign import figures
        base = {"scenario": "exp2", "robots": 8, "variant": "default",
                "runs": 2, "read": 2, "robot_min_per_run": 10.0,
                "states": {"push/push-object": 0.4, "push/rest": 0.58,
                           "push/search-object": 0.02}}
        rows = [dict(base, outcome="Home", moved_runs=2,
                     phase_min_per_run=5.0, moving=0.25, stuck=0.0,
                     at_once=[0.5, 0.25, 0.25, 0.0]),
                dict(base, outcome="not Home", moved_runs=0,
                     phase_min_per_run=None, moving=None, stuck=None,
                     at_once=None)]
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "states.png")
            figures.states_figure(rows, "test", path)
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")


if __name__ == "__main__":
    unittest.main()
