#!/usr/bin/python3
"""Reference values of the Mittag-Leffler function E_{alpha,beta}(-x) at high precision.

Independent of the C++ code: the power series sum_k (-x)^k / Gamma(alpha k + beta), summed in
mpmath with enough digits to absorb its cancellation (the largest term is about
exp(x^(1/alpha))), then rounded to 20 significant digits. Regenerate with
    /usr/bin/python3 tests/fractional/data/gen_mittag_leffler.py > tests/fractional/data/mittag_leffler_reference.csv
(needs Debian's python3-mpmath; the CSV is committed so the tests do not).
"""
import mpmath as mp


def ml_series(alpha, beta, z):
    r = abs(z) ** (1 / alpha) if z != 0 else mp.mpf(0)
    mp.mp.dps = int(40 + float(r) / 2.302585 + 10)
    alpha, beta, z = mp.mpf(alpha), mp.mpf(beta), mp.mpf(z)
    total, k = mp.mpf(0), 0
    tol = mp.mpf(10) ** (-(mp.mp.dps - 5))
    while True:
        term = z**k * mp.rgamma(alpha * k + beta)
        total += term
        # the terms decrease monotonically once alpha k + beta is well past |z|^(1/alpha)
        if alpha * k + beta > 2 * r + 10 and abs(term) < tol * abs(total):
            break
        k += 1
    return total


def main():
    alphas = [0.5, 0.75, 0.9, 1.0, 1.05, 1.2, 1.4, 1.5, 1.6, 1.8, 1.9, 1.95, 1.99, 2.0]
    betas = [1.0, 2.0, 1.1, 1.5, 1.9]
    # x^(1/alpha) from 1e-3 to 100: the range that contacts up to 20 contact times need
    rs = [1e-3, 0.01, 0.1, 0.3, 0.7, 1.0, 1.7, 2.5, 3.3, 4.4, 5.5, 7.0, 9.0, 11.5, 14.0, 17.0,
          21.0, 26.0, 31.4, 38.0, 45.0, 55.0, 66.0, 80.0, 100.0]
    print("alpha,beta,z,value")
    for a in alphas:
        for b in betas:
            for r in rs:
                x = float(mp.mpf(r) ** a)
                v = ml_series(a, b, -mp.mpf(x))
                print(f"{a!r},{b!r},{-x!r},{mp.nstr(v, 20, min_fixed=-1, max_fixed=0)}")


if __name__ == "__main__":
    main()
