"""The statistics of summary: Wilson score interval, quartiles, the
median's interval, the sign test."""

import math

import numpy

Z95 = 1.959963984540054  # the 97.5 % point of the standard normal


def wilson(successes, n, z=Z95):
    """The Wilson score interval (lo, hi) of a proportion successes/n, in
    0..1; (nan, nan) when n is 0."""
    if n == 0:
        return float("nan"), float("nan")
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    # Exactly 0 and 1 at the ends, not 1e-17 off by rounding.
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == n else min(1.0, centre + half)
    return lo, hi


def quartiles(values):
    """(q1, median, q3) by linear interpolation (numpy's default, as
    matplotlib's box plots draw them); nans when values is empty."""
    if len(values) == 0:
        nan = float("nan")
        return nan, nan, nan
    q = numpy.percentile(numpy.asarray(values, dtype=float), [25, 50, 75])
    return float(q[0]), float(q[1]), float(q[2])


def median(values):
    return quartiles(values)[1]


def median_ci(values, level=0.95):
    """A distribution-free interval (lo, hi) of the median of what values
    are a sample of: the order statistics x(l) and x(n + 1 - l), l the
    largest rank with P(B <= l - 1) <= (1 - level) / 2 for B binomial
    (n, 1/2), so that it covers the median with at least that chance.
    (nan, nan) for fewer than 6 values, where even the smallest and the
    largest cover the median less often than 95 %."""
    xs = sorted(float(v) for v in values)
    n = len(xs)
    tail = (1.0 - level) / 2.0
    cdf, rank = 0.0, 0
    for k in range(n):
        cdf += math.comb(n, k) / 2.0 ** n  # P(B <= k)
        if cdf > tail:
            break
        rank = k + 1
    if rank == 0:
        nan = float("nan")
        return nan, nan
    return xs[rank - 1], xs[n - rank]


def sign_test_p(wins, losses):
    """Two-sided exact p-value of `wins` against `losses` among the pairs
    whose outcomes differ, if either side were as likely to win each
    (McNemar's exact test, a binomial sign test with p = 1/2); 1.0 when
    no pair differs."""
    n = wins + losses
    if n == 0:
        return 1.0
    k = min(wins, losses)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)
