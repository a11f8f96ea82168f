#!/usr/bin/env python3
"""SymPy derivation of the flatness inverse (include/flatarm/inverse.hpp) and of the paper's
errata in Eq. (9) and Eq. (10).

Plant (Eq. (3) with the motor model):
  link:  JL (th'' + al'') + Ks al - m g h sin(th + al) = 0
  motor: Jh th'' - Ks al = tau - b th' - fc sgn(th')
  amplifier (eta = 1, as in the paper): V = Rm tau / (Kg Km) + Kg Km th'
Flat output y = th + al. Run: python3 tools/derivation/inverse.py  (exit 0 when every check holds)
"""
import sys

import sympy as sp

t = sp.symbols("t")
m, g, h, Ks, JL, Jh, b, fc, Rm, Km, Kg, S = sp.symbols("m g h K_s J_L J_h b f_c R_m K_m K_g S")
y = sp.Function("y")(t)
Y = [sp.diff(y, t, r) for r in range(5)]
mgh = m * g * h

# alpha from the link equation written in y: JL y'' + Ks al - mgh sin y = 0.
al = sp.solve(sp.Eq(JL * Y[2] + Ks * sp.Symbol("al") - mgh * sp.sin(y), 0), sp.Symbol("al"))[0]
th = y - al
th_d, al_d = sp.diff(th, t), sp.diff(al, t)
th_dd, al_dd = sp.diff(th_d, t), sp.diff(al_d, t)
# S stands for sgn(th'), constant between sign changes.
tau = Jh * th_dd - Ks * al + b * th_d + fc * S
V = Rm * tau / (Kg * Km) + Kg * Km * th_d

checks = []


def check(name, expr, expect_zero=True):
    z = sp.simplify(sp.expand(expr)) == 0
    ok = z if expect_zero else not z
    checks.append(ok)
    print(f"{'ok ' if ok else 'FAIL'} {name}")


# The link equation and the motor equation hold identically with these states and tau.
check("link equation", JL * (th_dd + al_dd) + Ks * al - mgh * sp.sin(th + al))
check("motor equation", Jh * th_dd - Ks * al - (tau - b * th_d - fc * S))

# Eq. (9) as printed vs corrected.
yd, y3 = Y[1], Y[3]
theta_dot_printed = yd - (yd * mgh * sp.cos(y) + JL * y3) / Ks
theta_dot_fixed = yd - (mgh * sp.cos(y) * yd - JL * y3) / Ks
check("Eq. (9) theta = y + (-mgh sin y + JL y'')/Ks", th - (y + (-mgh * sp.sin(y) + JL * Y[2]) / Ks))
check("Eq. (9) alpha' as printed", al_d - (yd * mgh * sp.cos(y) - JL * y3) / Ks)
check("Eq. (9) theta' corrected (minus JL y''')", th_d - theta_dot_fixed)
check("Eq. (9) theta' as printed is wrong", th_d - theta_dot_printed, expect_zero=False)


def eq10(yd_in_KsRmJL, yd_in_z2z3, A1, A2):
    """Eq. (10) as printed, with the two contested factors and A1, A2 as parameters."""
    z1, z2, z3 = Km**2 * Kg**2, mgh * sp.cos(y), Jh * Rm
    return (mgh * (-Ks * Rm * sp.sin(y) + sp.sin(y) * Y[1] ** 2 * z3) + A2 * S * Ks * z3
            + A1 * Y[3] * JL * z3 + A1 * Y[1] * Ks * z3 + Ks * Rm * yd_in_KsRmJL * JL
            - A1 * Y[1] * z2 * z3 + Ks * Y[2] * z3 + Y[4] * JL * z3 - yd_in_z2z3 * z2 * z3
            + z1 * Y[3] * JL + z1 * Y[1] * Ks - z1 * Y[1] * z2) / (Ks * Km * Kg)


check("Eq. (10) corrected (y'' twice, A1 = b/Jh, A2 = fc/Jh) equals V", V - eq10(Y[2], Y[2], b / Jh, fc / Jh))
check("Eq. (10) as printed (y' twice) is wrong", V - eq10(Y[1], Y[1], b / Jh, fc / Jh), expect_zero=False)

# Eq. (17): the rest-to-rest 9th-order polynomial from 0 to 0.06 rad in 1 s.
d = sp.symbols("d")
c = sp.symbols("c0:10")
p = sum(ci * d**i for i, ci in enumerate(c))
eqs = [sp.diff(p, d, r).subs(d, 0) for r in range(5)]
eqs += [sp.diff(p, d, r).subs(d, 1) - (sp.Rational(6, 100) if r == 0 else 0) for r in range(5)]
sol = sp.solve(eqs, c)
eq17 = [sp.Rational(756, 100), -sp.Rational(252, 10), sp.Rational(324, 10), -sp.Rational(189, 10), sp.Rational(42, 10)]
check("Eq. (17) coefficients 7.56, -25.2, 32.4, -18.9, 4.2", sum(abs(sol[c[5 + i]] - eq17[i]) for i in range(5)))

passed = sum(checks)
print(f"derivation: {passed} passed, {len(checks) - passed} failed")
sys.exit(0 if all(checks) else 1)
