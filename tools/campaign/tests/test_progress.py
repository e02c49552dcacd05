"""The progress display away from a terminal: one honest line per run."""
import io
import unittest

from campaign.progress import Progress, fmt_duration


class Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


class ProgressTest(unittest.TestCase):
    def test_lines_and_time_left(self):
        out, clock = io.StringIO(), Clock()
        p = Progress(4, 0, 0, 2, out, clock)
        self.assertIsNone(p.time_left())
        clock.t = 10.0
        p.finished("a-s1", "done", {"success": True, "time_to_home_s": 12.5})
        # 10 s for 1 run here, 3 to go: 30 s.
        self.assertEqual(p.time_left(), 30.0)
        clock.t = 20.0
        p.finished("a-s2", "failed", None)
        lines = out.getvalue().splitlines()
        self.assertEqual(lines[0], "[1/4] a-s1: success at 12.5 s "
                         "(1 successes, time left 0:00:30)")
        self.assertEqual(lines[1], "[2/4] a-s2: failed (1 successes, "
                         "1 failed, time left 0:00:20)")
        self.assertIn("2/4 runs, 1 successes, 1 FAILED", p.line())

    def test_resumed_counts_start_from_done(self):
        p = Progress(10, 6, 4, 2, io.StringIO(), Clock())
        self.assertIn("6/10 runs, 4 successes", p.line())
        self.assertIn("time left estimating", p.line())

    def test_durations(self):
        self.assertEqual(fmt_duration(3725), "1:02:05")
        self.assertEqual(fmt_duration(None), "estimating")


if __name__ == "__main__":
    unittest.main()
