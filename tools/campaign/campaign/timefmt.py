"""Simulated times as people read them in tables: m:ss below an hour,
h:mm:ss above."""


def clock(seconds):
    """seconds as m:ss or h:mm:ss, rounded to the second, with a minus
    sign for a negative difference; '–' for nan or None."""
    if seconds is None or seconds != seconds:  # nan
        return "–"
    sign = "−" if seconds < 0 else ""
    s = int(round(abs(seconds)))
    h, m = divmod(s, 3600)
    m, s = divmod(m, 60)
    return sign + ("%d:%02d:%02d" % (h, m, s) if h else "%d:%02d" % (m, s))
