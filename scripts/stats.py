"""Statistics for comparing two groups of seeds (5 to 30 runs each): means with bootstrap
confidence intervals, Welch's t test, the Mann-Whitney U test and the seeds a difference needs.
Standard library only, so the reports need no scientific stack; test/test_stats.py checks every
function against SciPy.

Sources: Welch (1947), Biometrika 34:28-35 (t with Satterthwaite's degrees of freedom);
Mann and Whitney (1947), Ann. Math. Statist. 18:50-60 (U, its exact null distribution by
their recurrence, the normal approximation with tie correction for larger samples);
Efron and Tibshirani (1993), An Introduction to the Bootstrap, ch. 13 (percentile intervals);
Guenther (1981), The American Statistician 35:243 (sample size of a two-sample t test);
the regularized incomplete beta function by Lentz's continued fraction, as in Press et al.,
Numerical Recipes, 3rd ed., section 6.4."""
import math
import random
import statistics

_NORMAL = statistics.NormalDist()


def mean_sd(xs):
    """Mean and sample standard deviation (0 for a single value)."""
    m = statistics.fmean(xs)
    return m, (statistics.stdev(xs) if len(xs) > 1 else 0.0)


def _betacf(a, b, x):
    """The continued fraction of the incomplete beta function (modified Lentz)."""
    tiny, eps = 1e-300, 1e-15
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 10000):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < eps:
            return h
    raise ArithmeticError("incomplete beta: the continued fraction did not converge")


def betainc(a, b, x):
    """The regularized incomplete beta function I_x(a, b), 0 <= x <= 1."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    lbeta = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
    front = math.exp(lbeta + a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _betacf(a, b, x) / a
    return 1.0 - front * _betacf(b, a, 1.0 - x) / b


def t_sf2(t, df):
    """Two-sided tail probability P(|T| >= |t|) of Student's t with df degrees of freedom."""
    if math.isinf(t):
        return 0.0
    return betainc(df / 2.0, 0.5, df / (df + t * t))


def welch(a, b):
    """Welch's t test of mean(a) - mean(b): (t, degrees of freedom, two-sided p)."""
    ma, sa = mean_sd(a)
    mb, sb = mean_sd(b)
    va, vb = sa * sa / len(a), sb * sb / len(b)
    se = math.sqrt(va + vb)
    if se == 0.0:
        return (0.0 if ma == mb else math.copysign(math.inf, ma - mb)), float(len(a) + len(b) - 2), \
            (1.0 if ma == mb else 0.0)
    t = (ma - mb) / se
    df = (va + vb) ** 2 / (va * va / (len(a) - 1) + vb * vb / (len(b) - 1))
    return t, df, t_sf2(t, df)


def _ranks(values):
    """Mid-ranks (1-based) of values, ties sharing their average rank."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return ranks


def _u_counts(n1, n2):
    """How many of the C(n1+n2, n1) orderings give each U = 0 .. n1*n2 (Mann-Whitney's
    recurrence f(n1, n2, u) = f(n1-1, n2, u-n2) + f(n1, n2-1, u))."""
    # table[j] holds the counts for (i, j) as i grows
    table = [[1] for _ in range(n2 + 1)]  # i = 0: only U = 0
    for i in range(1, n1 + 1):
        new = [[1]]  # j = 0: only U = 0
        for j in range(1, n2 + 1):
            size = i * j + 1
            row = [0] * size
            left = new[j - 1]   # (i, j-1)
            down = table[j]     # (i-1, j), shifted by j
            for u, c in enumerate(left):
                row[u] += c
            for u, c in enumerate(down):
                row[u + j] += c
            new.append(row)
        table = new
    return table[n2]


def mann_whitney(a, b):
    """The Mann-Whitney U test of a against b: (U of a, two-sided p). Exact when both groups
    have fewer than 50 values and there are no ties; the normal approximation with tie and
    continuity corrections otherwise (SciPy's 'auto' method does the same)."""
    n1, n2 = len(a), len(b)
    ranks = _ranks(list(a) + list(b))
    u1 = sum(ranks[:n1]) - n1 * (n1 + 1) / 2.0
    ties = len(set(list(a) + list(b))) < n1 + n2
    if n1 < 50 and n2 < 50 and not ties:
        counts = _u_counts(n1, n2)
        total = math.comb(n1 + n2, n1)
        u = max(u1, n1 * n2 - u1)
        tail = sum(counts[int(round(u)):]) / total
        return u1, min(1.0, 2.0 * tail)
    n = n1 + n2
    tie_term = 0.0
    all_values = sorted(list(a) + list(b))
    i = 0
    while i < n:
        j = i
        while j + 1 < n and all_values[j + 1] == all_values[i]:
            j += 1
        t = j - i + 1
        tie_term += t ** 3 - t
        i = j + 1
    mu = n1 * n2 / 2.0
    sigma = math.sqrt(n1 * n2 / 12.0 * ((n + 1) - tie_term / (n * (n - 1))))
    if sigma == 0.0:
        return u1, 1.0
    z = (abs(u1 - mu) - 0.5) / sigma
    return u1, min(1.0, 2.0 * (1.0 - _NORMAL.cdf(max(z, 0.0))))


def bootstrap_ci(xs, level=0.95, resamples=10000, seed=1):
    """Percentile bootstrap interval of the mean of xs."""
    rng = random.Random(seed)
    n = len(xs)
    means = sorted(statistics.fmean(rng.choices(xs, k=n)) for _ in range(resamples))
    return _percentiles(means, level)


def bootstrap_diff_ci(a, b, level=0.95, resamples=10000, seed=1):
    """Percentile bootstrap interval of mean(a) - mean(b), each group resampled on its own."""
    rng = random.Random(seed)
    diffs = sorted(statistics.fmean(rng.choices(a, k=len(a))) -
                   statistics.fmean(rng.choices(b, k=len(b))) for _ in range(resamples))
    return _percentiles(diffs, level)


def _percentiles(sorted_values, level):
    lo = (1.0 - level) / 2.0
    n = len(sorted_values)
    return (sorted_values[min(n - 1, int(math.floor(lo * n)))],
            sorted_values[min(n - 1, int(math.ceil((1.0 - lo) * n)) - 1)])


def cohen_d(a, b):
    """The difference of means in units of the pooled standard deviation."""
    ma, sa = mean_sd(a)
    mb, sb = mean_sd(b)
    pooled = math.sqrt(((len(a) - 1) * sa * sa + (len(b) - 1) * sb * sb) / (len(a) + len(b) - 2))
    return (ma - mb) / pooled if pooled > 0 else math.inf


def seeds_needed(d, alpha=0.05, power=0.8):
    """Seeds per group a two-sided two-sample t test needs to detect a difference of d pooled
    standard deviations with the given power (Guenther's normal approximation with its
    small-sample correction, within one seed of the exact noncentral-t answer)."""
    if d == 0:
        return math.inf
    if math.isinf(d):
        return 2
    za = _NORMAL.inv_cdf(1.0 - alpha / 2.0)
    zb = _NORMAL.inv_cdf(power)
    return max(2, math.ceil(2.0 * ((za + zb) / abs(d)) ** 2 + za * za / 4.0))


def t_cdf(t, df):
    """P(T <= t) of Student's t with df degrees of freedom."""
    tail = t_sf2(t, df) / 2.0
    return 1.0 - tail if t > 0 else tail


def t_quantile(p, df):
    """The t with P(T <= t) = p (bisection on t_cdf; p in (0, 1))."""
    lo, hi = -1e3, 1e3
    for _ in range(200):
        mid = (lo + hi) / 2.0
        if t_cdf(mid, df) < p:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2.0


def power_of(d, n, alpha=0.05):
    """The power of a two-sided two-sample t test with n seeds per group to detect a
    difference of d pooled standard deviations. T = (Z + delta) / sqrt(V / df) with V
    chi-square: P(|T| > c) = E_V[Phi(delta - c s) + Phi(-delta - c s)], s = sqrt(V / df),
    integrated over V by Simpson's rule (exact to about 1e-7)."""
    if math.isinf(d):
        return 1.0
    df = 2 * n - 2
    c = t_quantile(1.0 - alpha / 2.0, df)
    delta = abs(d) * math.sqrt(n / 2.0)
    k = df / 2.0
    log_norm = -math.lgamma(k) - k * math.log(2.0)
    top = df + 40.0 * math.sqrt(2.0 * df) + 40.0
    steps = 4000
    h = top / steps
    total = 0.0
    for i in range(steps + 1):
        v = i * h
        if v == 0.0:
            dens = 0.0 if df > 2 else (0.5 if df == 2 else 0.0)
        else:
            dens = math.exp(log_norm + (k - 1.0) * math.log(v) - v / 2.0)
        sv = math.sqrt(v / df)
        f = dens * (_NORMAL.cdf(delta - c * sv) + _NORMAL.cdf(-delta - c * sv))
        total += f * (1 if i in (0, steps) else (4 if i % 2 else 2))
    return total * h / 3.0


def compare(a, b, seed=1):
    """Everything the reports say about two groups: a dict of means, sds, bootstrap intervals,
    Welch, Mann-Whitney, Cohen's d, the power at this size and the seeds needed."""
    (ma, sa), (mb, sb) = mean_sd(a), mean_sd(b)
    t, df, p = welch(a, b)
    u, pu = mann_whitney(a, b)
    d = cohen_d(a, b)
    return {
        "n": (len(a), len(b)), "mean": (ma, mb), "sd": (sa, sb),
        "ci": (bootstrap_ci(a, seed=seed), bootstrap_ci(b, seed=seed + 1)),
        "diff": ma - mb, "diff_ci": bootstrap_diff_ci(a, b, seed=seed + 2),
        "welch_t": t, "welch_df": df, "welch_p": p, "mw_u": u, "mw_p": pu,
        "d": d, "power": power_of(d, min(len(a), len(b))), "seeds_needed": seeds_needed(d),
    }
