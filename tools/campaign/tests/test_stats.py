"""Wilson intervals, quartiles, the median's interval, the sign test and
times as m:ss, against values worked out by hand."""
import math
import unittest

from campaign import compare, stats, timefmt


class StatsTest(unittest.TestCase):
    def test_wilson_half(self):
        lo, hi = stats.wilson(5, 10)
        # p = 0.5, n = 10, z = 1.96: 0.5 -/+ 0.2634
        self.assertAlmostEqual(lo, 0.2366, places=4)
        self.assertAlmostEqual(hi, 0.7634, places=4)

    def test_wilson_ends_are_exact(self):
        self.assertEqual(stats.wilson(0, 10)[0], 0.0)
        self.assertAlmostEqual(stats.wilson(0, 10)[1], 0.2775, places=4)
        self.assertEqual(stats.wilson(10, 10)[1], 1.0)
        self.assertAlmostEqual(stats.wilson(10, 10)[0], 0.7225, places=4)
        self.assertAlmostEqual(stats.wilson(45, 50)[0], 0.7864, places=4)

    def test_wilson_empty(self):
        self.assertTrue(all(math.isnan(v) for v in stats.wilson(0, 0)))

    def test_sign_test_by_hand(self):
        # 2 wins, 4 losses: P(X <= 2) for X ~ Bin(6, 1/2) is 22/64.
        self.assertAlmostEqual(stats.sign_test_p(2, 4), 44 / 64)
        self.assertAlmostEqual(stats.sign_test_p(4, 2), 44 / 64)
        self.assertAlmostEqual(stats.sign_test_p(0, 5), 2 / 32)
        self.assertAlmostEqual(stats.sign_test_p(10, 0), 2 / 1024)
        # An even split is as likely as any: p is 1, never above.
        self.assertEqual(stats.sign_test_p(3, 3), 1.0)
        self.assertEqual(stats.sign_test_p(0, 0), 1.0)

    def test_median_ci_by_hand(self):
        # n = 10: P(B <= 1) = 11/1024 <= 0.025 < P(B <= 2) = 56/1024, so
        # ranks 2 and 9 (of 1..10), in whatever order the values come.
        self.assertEqual(stats.median_ci([10, 1, 9, 2, 8, 3, 7, 4, 6, 5]),
                         (2.0, 9.0))
        # n = 6: only the ends, P(B <= 0) = 1/64 <= 0.025.
        self.assertEqual(stats.median_ci([6, 5, 4, 3, 2, 1]), (1.0, 6.0))
        # n = 5: 1/32 > 0.025, no interval of 95 %.
        self.assertTrue(all(math.isnan(v)
                            for v in stats.median_ci([1, 2, 3, 4, 5])))
        self.assertTrue(all(math.isnan(v) for v in stats.median_ci([])))
        # n = 44 (experiment 3's successes): ranks 16 and 29.
        self.assertEqual(stats.median_ci(range(1, 45)), (16.0, 29.0))

    def test_compare_row_gives_the_paired_difference_interval(self):
        # Seven pairs both Home, B 10, 20, ..., 70 s slower: median 40 s;
        # n = 7, P(B <= 0) = 1/128 <= 0.025 < P(B <= 1) = 8/128, so the
        # smallest and the largest difference bound it.
        pairs = [({"success": True, "time_to_home_s": 100.0 * i},
                  {"success": True, "time_to_home_s": 100.0 * i + 10 * i})
                 for i in range(1, 8)]
        row = compare.pair_stats("exp", 8, pairs)
        self.assertEqual(row["diff_ci_s"], (10.0, 70.0))
        text = compare.markdown([row], "a", "x", "b", "y")
        self.assertIn("| 0:40 (7; 0:10 to 1:10) |", text)
        # Five pairs: no interval, only the count.
        row = compare.pair_stats("exp", 8, pairs[:5])
        self.assertIn("| 0:30 (5) |",
                      compare.markdown([row], "a", "x", "b", "y"))

    def test_quartiles(self):
        self.assertEqual(stats.quartiles([4, 1, 3, 2]), (1.75, 2.5, 3.25))
        self.assertEqual(stats.quartiles([7]), (7.0, 7.0, 7.0))
        self.assertTrue(all(math.isnan(v) for v in stats.quartiles([])))

    def test_clock(self):
        self.assertEqual(timefmt.clock(100.0), "1:40")
        self.assertEqual(timefmt.clock(59.6), "1:00")  # to the second
        self.assertEqual(timefmt.clock(3867.0), "1:04:27")
        self.assertEqual(timefmt.clock(-90.0), "−1:30")
        self.assertEqual(timefmt.clock(float("nan")), "–")
        self.assertEqual(timefmt.clock(None), "–")


if __name__ == "__main__":
    unittest.main()
