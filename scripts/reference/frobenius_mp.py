#!/usr/bin/env python3
"""Arbitrary-precision reference frequencies for flexhub-exact's tests.

An independent implementation (Python + mpmath, not the Rust code) of the
seed's Frobenius series (MODEL.md, eqs. 21-29) in as many digits as the
cancellation needs. For each case the root is found by mpmath's secant
solver started from a guess, at two precisions P and P + 40 digits; the
row is kept only if both agree to 25 significant digits, so the printed
17 digits are exact.

Usage: python3 scripts/reference/frobenius_mp.py < guesses.csv > reference.csv
guesses.csv rows: eta,alpha,mu,mode,omega_out_guess
Output rows:      eta,alpha,mu,mode,omega_out  (out-of-plane; in-plane by
omega_in^2 = omega_out^2 - eta^2).
"""
import csv
import sys

import mpmath as mp


def determinant(s, eta, alpha, mu):
    e2 = eta * eta
    eps = alpha + mp.mpf(1) / 2 + mu * (1 + alpha)
    tiny = mp.mpf(10) ** (-mp.mp.dps - 5)
    cols = []
    for first in (2, 3):
        a = [mp.mpf(0)] * 4
        a[first] = mp.mpf(1)
        sums = [mp.mpf(0)] * 4
        k0 = mp.mpf(first)
        w = [1, k0, k0 * (k0 - 1), k0 * (k0 - 1) * (k0 - 2)]
        sums = [mp.mpf(x) for x in w]
        big = mp.mpf(1)
        quiet = 0
        k = 4
        while True:
            ak = (e2 * eps * (k - 2) * (k - 3) * a[k - 2]
                  - e2 * alpha * (k - 3) ** 2 * a[k - 3]
                  - (e2 * (k - 3) * (k - 4) / 2 - s) * a[k - 4]) / (k * (k - 1) * (k - 2) * (k - 3))
            a.append(ak)
            w = [1, k, k * (k - 1), k * (k - 1) * (k - 2)]
            for d in range(4):
                sums[d] += w[d] * ak
            term = abs(w[3] * ak)
            big = max(big, term)
            quiet = quiet + 1 if term < tiny * big else 0
            if quiet >= 4 and k > 20:
                break
            k += 1
        cols.append(sums)
    ct = mu * (1 + alpha) * e2

    def b(v):
        return v[3] - ct * v[1] + mu * s * v[0]

    return cols[0][2] * b(cols[1]) - cols[1][2] * b(cols[0])


def root(eta, alpha, mu, guess, dps):
    mp.mp.dps = dps
    eta, alpha, mu = mp.mpf(eta), mp.mpf(alpha), mp.mpf(mu)
    f = lambda w: determinant(w * w, eta, alpha, mu)
    g = mp.mpf(guess)
    return mp.findroot(f, (g * (1 - mp.mpf(10) ** -9), g * (1 + mp.mpf(10) ** -9)), solver="secant", verify=False, maxsteps=200)


def main():
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["eta", "alpha", "mu", "mode", "omega_out"])
    for row in csv.reader(sys.stdin):
        if row[0] == "eta":
            continue
        eta, alpha, mu, mode, guess = row
        # Digits lost: the columns grow like exp(1.2 eta sqrt(2 g(0))) / 2
        # (MODEL.md: 2 * 0.6 * eta / ln 10 digits at g(0) = 1/2), i.e.
        # about 0.74 eta sqrt(g(0)) digits; take 0.8 and add 40 to spare.
        # The second solve at P + 40 digits checks that P was enough.
        g0 = float(alpha) + 0.5 + float(mu) * (1 + float(alpha))
        p = int(40 + 0.8 * float(eta) * g0 ** 0.5)
        r1 = root(eta, alpha, mu, guess, p)
        r2 = root(eta, alpha, mu, guess, p + 40)
        mp.mp.dps = p + 40
        if abs(r1 - r2) > abs(r2) * mp.mpf(10) ** -25:
            print(f"skip {row}: precisions disagree", file=sys.stderr)
            continue
        out.writerow([eta, alpha, mu, mode, mp.nstr(r2, 20, strip_zeros=False)])
        sys.stdout.flush()


if __name__ == "__main__":
    main()
