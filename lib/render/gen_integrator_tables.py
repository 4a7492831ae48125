#!/usr/bin/env python3
"""Generates integrator_tables.cpp: the coefficient tables of the exact segment integrator.

Run from this folder:  python3 gen_integrator_tables.py > integrator_tables.cpp
Needs mpmath (Debian: python3-mpmath). Deterministic; the output is committed.

1. erfcx(x) = exp(x^2) erfc(x) and dawson(x) / x = exp(-x^2) integral_0^x exp(t^2) dt / x on
   x in [0, 252], in the variable y = 4 / (4 + x) (which maps [0, inf) onto (0, 1] and makes
   both functions smooth in y; the idea of this variable is from S. G. Johnson's Faddeeva notes).
   (1/64, 1] is cut into 63 intervals [i/64, (i+1)/64], i = 1..63; on each, the function is
   interpolated at Chebyshev points in t = 2 (64 y - i) - 1 in [-1, 1] with 50-digit arithmetic
   and the interpolant converted to monomial coefficients in t (Horner in double). Beyond
   x = 252 the callers use the asymptotic series. The script checks the double evaluation
   (same operation order as special_functions.h) against 40-digit values and prints the worst
   relative error as a comment.
2. The small optical depth series of w_front (see integrator.cpp):
   w_front = D * sum_n (-D)^n q_n(kappa),
   q_n(kappa) = (1/n!) integral_0^1 (1-u) (1 + kappa (2u-1)) (u + kappa (u^2-u))^n du,
   exact rationals rounded to double, and for each truncation order N the largest D for which
   the tail sum_{n>N} D^n max|q_n| stays below 2^-56 / 3 * exp(-D) (w_front >= D exp(-D) / 3).
"""
import math
from fractions import Fraction

from mpmath import chebyt, cos, erfc, erfi, exp, mp, mpf, pi, sqrt

mp.dps = 50
INTERVALS = 64
ERFCX_COEFS = 10
DAWSON_COEFS = 10  # both tables share one layout
SERIES_TERMS = 20  # q_0 .. q_19 computed; the code uses at most SERIES_MAX_N + 1 of them
SERIES_MAX_D = 0.25


def erfcx_mp(x):
    return exp(x * x) * erfc(x)


def dawson_over_x_mp(x):
    if x == 0:
        return mpf(1)
    return sqrt(pi) / 2 * exp(-x * x) * erfi(x) / x


def cheb_fit_monomial(g, ya, yb, ncoef):
    """Chebyshev interpolant of g on [ya, yb] as monomial coefficients in t in [-1, 1]."""
    nodes = [cos(pi * (j + mpf(1) / 2) / ncoef) for j in range(ncoef)]
    vals = [g((ya + yb) / 2 + (yb - ya) / 2 * t) for t in nodes]
    cheb = []
    for k in range(ncoef):
        s = sum(vals[j] * cos(pi * k * (j + mpf(1) / 2) / ncoef) for j in range(ncoef))
        cheb.append(s * 2 / ncoef)
    cheb[0] /= 2
    mono = [mpf(0)] * ncoef
    # T_k(t) monomial coefficients by the recurrence T_{k+1} = 2 t T_k - T_{k-1}.
    tprev, tcur = [mpf(1)], [mpf(0), mpf(1)]
    polys = [tprev, tcur]
    for k in range(2, ncoef):
        nxt = [mpf(0)] * (k + 1)
        for i, c in enumerate(polys[k - 1]):
            nxt[i + 1] += 2 * c
        for i, c in enumerate(polys[k - 2]):
            nxt[i] -= c
        polys.append(nxt)
    for k in range(ncoef):
        for i, c in enumerate(polys[k]):
            mono[i] += cheb[k] * c
    return [float(c) for c in mono]


def build_table(f, ncoef):
    rows = []
    for i in range(1, INTERVALS):
        ya, yb = mpf(i) / INTERVALS, mpf(i + 1) / INTERVALS
        rows.append(cheb_fit_monomial(lambda y: f(4 / y - 4), ya, yb, ncoef))
    return rows


def eval_double(rows, x):
    """Mirrors special_functions.h: y = 4 / (4 + x), row i - 1, t = 2 (64 y - i) - 1, Horner."""
    y = 4.0 / (4.0 + x)
    s = y * INTERVALS
    i = min(int(s), INTERVALS - 1)
    t = (s - i) * 2.0 - 1.0
    c = rows[i - 1]
    p = c[-1]
    for k in range(len(c) - 2, -1, -1):
        p = p * t + c[k]
    return p


def check(rows, f, xmax):
    worst = 0.0
    n = 4000
    for j in range(n + 1):
        # dense near 0, geometric beyond 1, plus interval ends
        x = xmax * (j / n) ** 3
        for xx in (x, math.nextafter(x, math.inf)):
            if xx > xmax:
                continue
            ref = f(mpf(xx))
            err = abs((mpf(eval_double(rows, xx)) - ref) / ref)
            worst = max(worst, float(err))
    for i in range(1, INTERVALS + 1):
        y = i / INTERVALS
        x = 4.0 / y - 4.0
        for xx in (x, math.nextafter(x, 0.0), math.nextafter(x, math.inf)):
            if 0 <= xx <= xmax:
                ref = f(mpf(xx))
                worst = max(worst, float(abs((mpf(eval_double(rows, xx)) - ref) / ref)))
    return worst


def series_polys():
    def mul(p, q):
        r = {}
        for (a, b), c in p.items():
            for (d, e), g in q.items():
                r[(a + d, b + e)] = r.get((a + d, b + e), 0) + c * g
        return r

    front = {(0, 0): Fraction(1), (1, 0): Fraction(-1)}                 # 1 - u
    tau = {(0, 0): Fraction(1), (1, 1): Fraction(2), (0, 1): Fraction(-1)}  # 1 + k (2u - 1)
    depth = {(1, 0): Fraction(1), (2, 1): Fraction(1), (1, 1): Fraction(-1)}  # u + k (u^2 - u)
    cur = mul(front, tau)
    qs = []
    for n in range(SERIES_TERMS):
        q = {}
        for (a, b), c in cur.items():  # keys: (power of u, power of kappa)
            q[b] = q.get(b, 0) + c / (a + 1)
        qs.append([q.get(j, Fraction(0)) / math.factorial(n) for j in range(n + 2)])
        cur = mul(cur, depth)
    return qs


def series_limits(qs):
    bound = [float(sum(abs(c) for c in q)) for q in qs]
    target = 2.0 ** -56 / 3
    limits = []
    for order in range(SERIES_TERMS - 3):
        lo, hi = 0.0, 2.0
        for _ in range(80):
            d = (lo + hi) / 2
            tail = sum(d ** n * bound[n] for n in range(order + 1, SERIES_TERMS))
            if tail <= target * math.exp(-d):
                lo = d
            else:
                hi = d
        limits.append(lo)
        if lo >= SERIES_MAX_D:
            break
    return limits


def fmt(v):
    return repr(float(v))


def main():
    erfcx_rows = build_table(erfcx_mp, ERFCX_COEFS)
    dawson_rows = build_table(dawson_over_x_mp, DAWSON_COEFS)
    e1 = check(erfcx_rows, erfcx_mp, 252.0)
    e2 = check(dawson_rows, dawson_over_x_mp, 252.0)
    qs = series_polys()
    limits = series_limits(qs)
    out = []
    out.append("// GENERATED by gen_integrator_tables.py -- do not edit; rerun the script instead.")
    out.append('#include "render/integrator_tables.h"')
    out.append("")
    out.append("namespace vo::detail {")
    out.append("")
    out.append("// [0]: erfcx, [1]: dawson(x)/x, on y = 4/(4+x) in [i/64, (i+1)/64], row i-1; worst")
    out.append(f"// relative error of the double evaluation on [0, 252] found by the generator:")
    out.append(f"// erfcx {e1:.3g}, dawson(x)/x {e2:.3g}.")
    out.append(f"const double kErfcxDawsonTable[2][{INTERVALS - 1}][{ERFCX_COEFS}] = {{")
    for rows in (erfcx_rows, dawson_rows):
        out.append("  {")
        for r in rows:
            out.append("    {" + ", ".join(fmt(c) for c in r) + "},")
        out.append("  },")
    out.append("};")
    out.append("")
    nmax = len(limits) - 1
    out.append("// Small-depth series: q_n(kappa) coefficients, n = 0..N, kappa^0 first, packed.")
    out.append(f"const double kFrontSeries[{sum(n + 2 for n in range(nmax + 1))}] = {{")
    for n in range(nmax + 1):
        out.append("    " + ", ".join(fmt(c) for c in qs[n]) + ",")
    out.append("};")
    out.append("// kFrontSeriesMaxDepth[N]: the series truncated after q_N is accurate for D <= this.")
    out.append(f"const double kFrontSeriesMaxDepth[{nmax + 1}] = {{")
    out.append("    " + ", ".join(fmt(v) for v in limits) + ",")
    out.append("};")
    out.append(f"static_assert(kFrontSeriesMaxOrder == {nmax}, \"regenerate integrator_tables.h\");")
    out.append("")
    out.append("}  // namespace vo::detail")
    print("\n".join(out))


if __name__ == "__main__":
    main()
