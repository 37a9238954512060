"""scripts/stats.py against SciPy, an independent implementation: Welch's t and its p, the
Mann-Whitney U test (exact and asymptotic), the incomplete beta function, bootstrap intervals
that contain the mean and narrow with n, and the sample size of a t test against its power."""
import math
import os
import random
import sys

import numpy as np
import pytest
from scipy import special, stats as sps

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "scripts"))
import stats  # noqa: E402


def samples(seed, n1, n2, shift=0.0, ties=False):
    rng = random.Random(seed)
    a = [rng.gauss(10.0 + shift, 2.0) for _ in range(n1)]
    b = [rng.gauss(10.0, 3.0) for _ in range(n2)]
    if ties:
        a = [round(x) for x in a]
        b = [round(x) for x in b]
    return a, b


@pytest.mark.parametrize("a,b,x", [(0.5, 0.5, 0.3), (2.5, 0.5, 0.9), (10, 0.5, 0.01),
                                   (30, 0.5, 0.999), (1, 1, 0.5), (7.3, 2.1, 0.62)])
def test_betainc(a, b, x):
    assert stats.betainc(a, b, x) == pytest.approx(special.betainc(a, b, x), rel=1e-12, abs=1e-14)


@pytest.mark.parametrize("seed,n1,n2,shift", [(1, 5, 5, 0.0), (2, 5, 7, 3.0), (3, 20, 20, 1.0),
                                              (4, 30, 12, -2.0), (5, 3, 30, 5.0)])
def test_welch(seed, n1, n2, shift):
    a, b = samples(seed, n1, n2, shift)
    t, df, p = stats.welch(a, b)
    ref = sps.ttest_ind(a, b, equal_var=False)
    assert t == pytest.approx(ref.statistic, rel=1e-12)
    assert p == pytest.approx(ref.pvalue, rel=1e-9, abs=1e-15)
    assert df == pytest.approx(ref.df, rel=1e-12)


@pytest.mark.parametrize("seed,n1,n2,shift,ties", [(1, 5, 5, 0.0, False), (2, 5, 8, 3.0, False),
                                                   (3, 20, 20, 1.0, False), (4, 12, 30, -2.0, False),
                                                   (5, 20, 20, 1.0, True), (6, 60, 55, 0.5, False)])
def test_mann_whitney(seed, n1, n2, shift, ties):
    a, b = samples(seed, n1, n2, shift, ties)
    u, p = stats.mann_whitney(a, b)
    method = "asymptotic" if ties or n1 >= 50 or n2 >= 50 else "exact"
    ref = sps.mannwhitneyu(a, b, alternative="two-sided", method=method)
    assert u == pytest.approx(ref.statistic, abs=1e-12)
    assert p == pytest.approx(ref.pvalue, rel=1e-9, abs=1e-15)


def test_bootstrap_contains_the_mean_and_narrows():
    a, _ = samples(7, 10, 1)
    lo, hi = stats.bootstrap_ci(a)
    assert lo < stats.mean_sd(a)[0] < hi
    big = a * 10
    blo, bhi = stats.bootstrap_ci(big)
    assert bhi - blo < (hi - lo) / 2  # ten times the data: about a third of the width
    # the same seed gives the same interval; the difference's interval holds the difference
    assert stats.bootstrap_ci(a) == (lo, hi)
    x, y = samples(8, 20, 20, 4.0)
    dlo, dhi = stats.bootstrap_diff_ci(x, y)
    assert dlo < stats.mean_sd(x)[0] - stats.mean_sd(y)[0] < dhi and dlo > 0


def test_seeds_needed_gives_the_power_it_promises():
    # the exact power of a two-sample t test with n per group, by the noncentral t (SciPy)
    def exact_power(d, n, alpha=0.05):
        df = 2 * n - 2
        crit = sps.t.ppf(1 - alpha / 2, df)
        nc = d * math.sqrt(n / 2)
        return sps.nct.sf(crit, df, nc) + sps.nct.cdf(-crit, df, nc)

    for d in (0.5, 0.8, 1.0, 1.5, 2.5):
        n = stats.seeds_needed(d)
        assert exact_power(d, n) >= 0.78, (d, n)
        assert exact_power(d, n - 2) < 0.8, (d, n)
        for m in (3, 5, 10, 20, 30):
            ref = exact_power(d, m)
            if math.isnan(ref):  # SciPy's noncentral t gives up where the power is 1
                assert stats.power_of(d, m) > 1 - 1e-9, (d, m)
            else:
                assert stats.power_of(d, m) == pytest.approx(ref, abs=1e-5), (d, m)


def test_compare_reads_a_clear_difference():
    a, b = samples(9, 20, 20, 6.0)
    c = stats.compare(a, b)
    assert c["welch_p"] < 1e-4 and c["mw_p"] < 1e-4 and c["diff_ci"][0] > 0
    assert c["seeds_needed"] <= 20 and c["power"] > 0.99
    same = stats.compare(a, list(a))
    assert same["welch_p"] == pytest.approx(1.0) and same["diff"] == 0.0
