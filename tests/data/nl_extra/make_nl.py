"""Generate Hock-Schittkowski (and a few CUTEst-style) test problems as AMPL .nl files.

Usage: python make_nl.py [NAME ...]   (all problems without names; needs Pyomo)
"""
import math, sys
from pyomo.environ import (ConcreteModel, Var, Objective, Constraint, ConstraintList,
                           RangeSet, exp, log, sin, cos, sqrt, minimize, Reals)

import os
# the directory the .nl files go to: this script's own
OUT = os.path.dirname(os.path.abspath(__file__))
PROBS = {}


def prob(name):
    def deco(f):
        PROBS[name] = f
        return f
    return deco


def mk(n, x0, lb=None, ub=None):
    m = ConcreteModel()
    m.I = RangeSet(1, n)
    def bnd(mm, i):
        l = None if lb is None else lb[i - 1]
        u = None if ub is None else ub[i - 1]
        return (l, u)
    m.x = Var(m.I, bounds=bnd, initialize=lambda mm, i: x0[i - 1])
    m.c = ConstraintList()
    return m, m.x


N = None


@prob("hs002")
def _():
    m, x = mk(2, [-2, 1], [N, 1.5], [N, N])
    m.f = Objective(expr=100 * (x[2] - x[1] ** 2) ** 2 + (1 - x[1]) ** 2)
    return m


@prob("hs005")
def _():
    m, x = mk(2, [0, 0], [-1.5, -3], [4, 3])
    m.f = Objective(expr=sin(x[1] + x[2]) + (x[1] - x[2]) ** 2 - 1.5 * x[1] + 2.5 * x[2] + 1)
    return m


@prob("hs008")
def _():
    m, x = mk(2, [2, 1])
    m.f = Objective(expr=-1 + 0 * x[1])
    m.c.add(x[1] ** 2 + x[2] ** 2 - 25 == 0)
    m.c.add(x[1] * x[2] - 9 == 0)
    return m


@prob("hs013")
def _():
    m, x = mk(2, [-2, -2], [0, 0], [N, N])
    m.f = Objective(expr=(x[1] - 2) ** 2 + x[2] ** 2)
    m.c.add((1 - x[1]) ** 3 - x[2] >= 0)
    return m


def rosen(x):
    return 100 * (x[2] - x[1] ** 2) ** 2 + (1 - x[1]) ** 2


@prob("hs016")
def _():
    m, x = mk(2, [-2, 1], [-0.5, N], [0.5, 1])
    m.f = Objective(expr=rosen(x))
    m.c.add(x[1] + x[2] ** 2 >= 0)
    m.c.add(x[1] ** 2 + x[2] >= 0)
    return m


@prob("hs017")
def _():
    m, x = mk(2, [-2, 1], [-0.5, N], [0.5, 1])
    m.f = Objective(expr=rosen(x))
    m.c.add(x[2] ** 2 - x[1] >= 0)
    m.c.add(x[1] ** 2 - x[2] >= 0)
    return m


@prob("hs019")
def _():
    m, x = mk(2, [20.1, 5.84], [13, 0], [100, 100])
    m.f = Objective(expr=(x[1] - 10) ** 3 + (x[2] - 20) ** 3)
    m.c.add((x[1] - 5) ** 2 + (x[2] - 5) ** 2 - 100 >= 0)
    m.c.add(-(x[2] - 5) ** 2 - (x[1] - 6) ** 2 + 82.81 >= 0)
    return m


@prob("hs020")
def _():
    m, x = mk(2, [-2, 1], [-0.5, N], [0.5, N])
    m.f = Objective(expr=rosen(x))
    m.c.add(x[1] + x[2] ** 2 >= 0)
    m.c.add(x[1] ** 2 + x[2] >= 0)
    m.c.add(x[1] ** 2 + x[2] ** 2 - 1 >= 0)
    return m


@prob("hs022")
def _():
    m, x = mk(2, [2, 2])
    m.f = Objective(expr=(x[1] - 2) ** 2 + (x[2] - 1) ** 2)
    m.c.add(-x[1] - x[2] + 2 >= 0)
    m.c.add(-x[1] ** 2 + x[2] >= 0)
    return m


@prob("hs023")
def _():
    m, x = mk(2, [3, 1], [-50, -50], [50, 50])
    m.f = Objective(expr=x[1] ** 2 + x[2] ** 2)
    m.c.add(x[1] + x[2] - 1 >= 0)
    m.c.add(x[1] ** 2 + x[2] ** 2 - 1 >= 0)
    m.c.add(9 * x[1] ** 2 + x[2] ** 2 - 9 >= 0)
    m.c.add(x[1] ** 2 - x[2] >= 0)
    m.c.add(x[2] ** 2 - x[1] >= 0)
    return m


@prob("hs025")
def _():
    m, x = mk(3, [100, 12.5, 3], [0.1, 0, 0], [100, 25.6, 5])
    terms = []
    for i in range(1, 100):
        u = 25 + (-50 * math.log(0.01 * i)) ** (2.0 / 3.0)
        terms.append((-0.01 * i + exp(-(u - x[2]) ** x[3] / x[1])) ** 2)
    m.f = Objective(expr=sum(terms))
    return m


@prob("hs027")
def _():
    m, x = mk(3, [2, 2, 2])
    m.f = Objective(expr=0.01 * (x[1] - 1) ** 2 + (x[2] - x[1] ** 2) ** 2)
    m.c.add(x[1] + x[3] ** 2 + 1 == 0)
    return m


@prob("hs030")
def _():
    m, x = mk(3, [1, 1, 1], [1, -10, -10], [10, 10, 10])
    m.f = Objective(expr=x[1] ** 2 + x[2] ** 2 + x[3] ** 2)
    m.c.add(x[1] ** 2 + x[2] ** 2 - 1 >= 0)
    return m


@prob("hs032")
def _():
    m, x = mk(3, [0.1, 0.7, 0.2], [0, 0, 0], [N, N, N])
    m.f = Objective(expr=(x[1] + 3 * x[2] + x[3]) ** 2 + 4 * (x[1] - x[2]) ** 2)
    m.c.add(6 * x[2] + 4 * x[3] - x[1] ** 3 - 3 >= 0)
    m.c.add(1 - x[1] - x[2] - x[3] == 0)
    return m


@prob("hs033")
def _():
    m, x = mk(3, [0, 0, 3], [0, 0, 0], [N, N, 5])
    m.f = Objective(expr=(x[1] - 1) * (x[1] - 2) * (x[1] - 3) + x[3])
    m.c.add(x[3] ** 2 - x[2] ** 2 - x[1] ** 2 >= 0)
    m.c.add(x[1] ** 2 + x[2] ** 2 + x[3] ** 2 - 4 >= 0)
    return m


@prob("hs036")
def _():
    m, x = mk(3, [10, 10, 10], [0, 0, 0], [20, 11, 42])
    m.f = Objective(expr=-x[1] * x[2] * x[3])
    m.c.add(72 - x[1] - 2 * x[2] - 2 * x[3] >= 0)
    return m


@prob("hs037")
def _():
    m, x = mk(3, [10, 10, 10], [0, 0, 0], [42, 42, 42])
    m.f = Objective(expr=-x[1] * x[2] * x[3])
    m.c.add(72 - x[1] - 2 * x[2] - 2 * x[3] >= 0)
    m.c.add(x[1] + 2 * x[2] + 2 * x[3] >= 0)
    return m


@prob("hs041")
def _():
    m, x = mk(4, [2, 2, 2, 2], [0, 0, 0, 0], [1, 1, 1, 2])
    m.f = Objective(expr=2 - x[1] * x[2] * x[3])
    m.c.add(x[1] + 2 * x[2] + 2 * x[3] - x[4] == 0)
    return m


@prob("hs044")
def _():
    m, x = mk(4, [0, 0, 0, 0], [0] * 4, [N] * 4)
    m.f = Objective(expr=x[1] - x[2] - x[3] - x[1] * x[3] + x[1] * x[4] + x[2] * x[3] - x[2] * x[4])
    m.c.add(8 - x[1] - 2 * x[2] >= 0)
    m.c.add(12 - 4 * x[1] - x[2] >= 0)
    m.c.add(12 - 3 * x[1] - 4 * x[2] >= 0)
    m.c.add(8 - 2 * x[3] - x[4] >= 0)
    m.c.add(8 - x[3] - 2 * x[4] >= 0)
    m.c.add(5 - x[3] - x[4] >= 0)
    return m


@prob("hs045")
def _():
    m, x = mk(5, [2] * 5, [0] * 5, [1, 2, 3, 4, 5])
    m.f = Objective(expr=2 - x[1] * x[2] * x[3] * x[4] * x[5] / 120)
    return m


@prob("hs046")
def _():
    m, x = mk(5, [0.5 * math.sqrt(2), 1.75, 0.5, 2, 2])
    m.f = Objective(expr=(x[1] - x[2]) ** 2 + (x[3] - 1) ** 2 + (x[4] - 1) ** 4 + (x[5] - 1) ** 6)
    m.c.add(x[1] ** 2 * x[4] + sin(x[4] - x[5]) - 1 == 0)
    m.c.add(x[2] + x[3] ** 4 * x[4] ** 2 - 2 == 0)
    return m


@prob("hs047")
def _():
    m, x = mk(5, [2, math.sqrt(2), -1, 2 - math.sqrt(2), 0.5])
    m.f = Objective(expr=(x[1] - x[2]) ** 2 + (x[2] - x[3]) ** 3 + (x[3] - x[4]) ** 4 + (x[4] - x[5]) ** 4)
    m.c.add(x[1] + x[2] ** 2 + x[3] ** 3 - 3 == 0)
    m.c.add(x[2] - x[3] ** 2 + x[4] - 1 == 0)
    m.c.add(x[1] * x[5] - 1 == 0)
    return m


@prob("hs049")
def _():
    m, x = mk(5, [10, 7, 2, -3, 0.8])
    m.f = Objective(expr=(x[1] - x[2]) ** 2 + (x[3] - 1) ** 2 + (x[4] - 1) ** 4 + (x[5] - 1) ** 6)
    m.c.add(x[1] + x[2] + x[3] + 4 * x[4] - 7 == 0)
    m.c.add(x[3] + 5 * x[5] - 6 == 0)
    return m


@prob("hs050")
def _():
    m, x = mk(5, [35, -31, 11, 5, -5])
    m.f = Objective(expr=(x[1] - x[2]) ** 2 + (x[2] - x[3]) ** 2 + (x[3] - x[4]) ** 4 + (x[4] - x[5]) ** 2)
    m.c.add(x[1] + 2 * x[2] + 3 * x[3] - 6 == 0)
    m.c.add(x[2] + 2 * x[3] + 3 * x[4] - 6 == 0)
    m.c.add(x[3] + 2 * x[4] + 3 * x[5] - 6 == 0)
    return m


def f52(x):
    return (4 * x[1] - x[2]) ** 2 + (x[2] + x[3] - 2) ** 2 + (x[4] - 1) ** 2 + (x[5] - 1) ** 2


@prob("hs052")
def _():
    m, x = mk(5, [2] * 5)
    m.f = Objective(expr=f52(x))
    m.c.add(x[1] + 3 * x[2] == 0)
    m.c.add(x[3] + x[4] - 2 * x[5] == 0)
    m.c.add(x[2] - x[5] == 0)
    return m


@prob("hs053")
def _():
    m, x = mk(5, [2] * 5, [-10] * 5, [10] * 5)
    m.f = Objective(expr=f52(x))
    m.c.add(x[1] + 3 * x[2] == 0)
    m.c.add(x[3] + x[4] - 2 * x[5] == 0)
    m.c.add(x[2] - x[5] == 0)
    return m


@prob("hs055")
def _():
    m, x = mk(6, [1, 2, 0, 0, 0, 2], [0] * 6, [1, N, N, 1, N, N])
    m.f = Objective(expr=x[1] + 2 * x[2] + 4 * x[5] + exp(x[1] * x[4]))
    m.c.add(x[1] + 2 * x[2] + 5 * x[5] - 6 == 0)
    m.c.add(x[1] + x[2] + x[3] - 3 == 0)
    m.c.add(x[4] + x[5] + x[6] - 2 == 0)
    m.c.add(x[1] + x[4] - 1 == 0)
    m.c.add(x[2] + x[5] - 2 == 0)
    m.c.add(x[3] + x[6] - 2 == 0)
    return m


@prob("hs057")
def _():
    a = [8, 8, 10, 10, 10, 10, 12, 12, 12, 12, 14, 14, 14, 16, 16, 16, 18, 18, 20, 20, 20,
         22, 22, 22, 24, 24, 24, 26, 26, 26, 28, 28, 30, 30, 30, 32, 32, 34, 36, 36, 38, 38, 40, 42]
    b = [.49, .49, .48, .47, .48, .47, .46, .46, .45, .43, .45, .43, .43, .44, .43, .43, .46,
         .45, .42, .42, .43, .41, .41, .40, .42, .40, .40, .41, .40, .41, .41, .40, .40, .40,
         .38, .41, .40, .40, .41, .38, .40, .40, .39, .39]
    assert len(a) == 44 and len(b) == 44
    m, x = mk(2, [0.42, 5], [0.4, -4], [N, N])
    m.f = Objective(expr=sum((b[i] - x[1] - (0.49 - x[1]) * exp(-x[2] * (a[i] - 8))) ** 2 for i in range(44)))
    m.c.add(0.49 * x[2] - x[1] * x[2] - 0.09 >= 0)
    return m


@prob("hs058")
def _():
    m, x = mk(2, [-2, 1], [-2, N], [0.5, N])
    m.f = Objective(expr=rosen(x))
    m.c.add(x[2] ** 2 - x[1] >= 0)
    m.c.add(x[1] ** 2 - x[2] >= 0)
    m.c.add(x[1] ** 2 + x[2] ** 2 - 1 >= 0)
    return m


@prob("hs059")
def _():
    m, x = mk(2, [90, 10], [0, 0], [75, 65])
    x1, x2 = x[1], x[2]
    m.f = Objective(expr=-75.196 + 3.8112 * x1 + 0.0020567 * x1 ** 3 - 1.0345e-5 * x1 ** 4
                    + 6.8306 * x2 - 0.030234 * x1 * x2 + 1.28134e-3 * x2 * x1 ** 2
                    + 2.266e-7 * x1 ** 4 * x2 - 0.25645 * x2 ** 2 + 0.0034604 * x2 ** 3
                    - 1.3514e-5 * x2 ** 4 + 28.106 / (x2 + 1) + 5.2375e-6 * x1 ** 2 * x2 ** 2
                    + 6.3e-8 * x1 ** 3 * x2 ** 2 - 7e-10 * x1 ** 3 * x2 ** 3
                    - 3.405e-4 * x1 * x2 ** 2 + 1.6638e-6 * x1 * x2 ** 3
                    + 2.8673 * exp(0.0005 * x1 * x2) - 3.5256e-5 * x1 ** 3 * x2)
    m.c.add(x1 * x2 - 700 >= 0)
    m.c.add(x2 - x1 ** 2 / 125 >= 0)
    m.c.add((x2 - 50) ** 2 - 5 * (x1 - 55) >= 0)
    return m


@prob("hs061")
def _():
    m, x = mk(3, [0, 0, 0])
    m.f = Objective(expr=4 * x[1] ** 2 + 2 * x[2] ** 2 + 2 * x[3] ** 2 - 33 * x[1] + 16 * x[2] - 24 * x[3])
    m.c.add(3 * x[1] - 2 * x[2] ** 2 - 7 == 0)
    m.c.add(4 * x[1] - x[3] ** 2 - 11 == 0)
    return m


@prob("hs062")
def _():
    m, x = mk(3, [0.7, 0.2, 0.1], [0] * 3, [1] * 3)
    m.f = Objective(expr=-32.174 * (255 * log((x[1] + x[2] + x[3] + 0.03) / (0.09 * x[1] + x[2] + x[3] + 0.03))
                                     + 280 * log((x[2] + x[3] + 0.03) / (0.07 * x[2] + x[3] + 0.03))
                                     + 290 * log((x[3] + 0.03) / (0.13 * x[3] + 0.03))))
    m.c.add(x[1] + x[2] + x[3] - 1 == 0)
    return m


@prob("hs064")
def _():
    m, x = mk(3, [1, 1, 1], [1e-5] * 3, [N] * 3)
    m.f = Objective(expr=5 * x[1] + 50000 / x[1] + 20 * x[2] + 72000 / x[2] + 10 * x[3] + 144000 / x[3])
    m.c.add(1 - 4 / x[1] - 32 / x[2] - 120 / x[3] >= 0)
    return m


@prob("hs066")
def _():
    m, x = mk(3, [0, 1.05, 2.9], [0, 0, 0], [100, 100, 10])
    m.f = Objective(expr=0.2 * x[3] - 0.8 * x[1])
    m.c.add(x[2] - exp(x[1]) >= 0)
    m.c.add(x[3] - exp(x[2]) >= 0)
    return m


@prob("hs072")
def _():
    m, x = mk(4, [1] * 4, [0.001] * 4, [4e5, 3e5, 2e5, 1e5])
    m.f = Objective(expr=1 + x[1] + x[2] + x[3] + x[4])
    m.c.add(0.0401 - 4 / x[1] - 2.25 / x[2] - 1 / x[3] - 0.25 / x[4] >= 0)
    m.c.add(0.010085 - 0.16 / x[1] - 0.36 / x[2] - 0.64 / x[3] - 0.64 / x[4] >= 0)
    return m


@prob("hs073")
def _():
    m, x = mk(4, [1] * 4, [0] * 4, [N] * 4)
    m.f = Objective(expr=24.55 * x[1] + 26.75 * x[2] + 39 * x[3] + 40.5 * x[4])
    m.c.add(2.3 * x[1] + 5.6 * x[2] + 11.1 * x[3] + 1.3 * x[4] - 5 >= 0)
    m.c.add(12 * x[1] + 11.9 * x[2] + 41.8 * x[3] + 52.1 * x[4] - 21
            - 1.645 * sqrt(0.28 * x[1] ** 2 + 0.19 * x[2] ** 2 + 20.5 * x[3] ** 2 + 0.62 * x[4] ** 2) >= 0)
    m.c.add(x[1] + x[2] + x[3] + x[4] - 1 == 0)
    return m


@prob("hs075")
def _():
    a = 0.48
    m, x = mk(4, [0] * 4, [0, 0, -a, -a], [1200, 1200, a, a])
    m.f = Objective(expr=3 * x[1] + 1e-6 * x[1] ** 3 + 2 * x[2] + (2e-6 / 3) * x[2] ** 3)
    m.c.add(x[4] - x[3] + a >= 0)
    m.c.add(x[3] - x[4] + a >= 0)
    m.c.add(1000 * sin(-x[3] - 0.25) + 1000 * sin(-x[4] - 0.25) + 894.8 - x[1] == 0)
    m.c.add(1000 * sin(x[3] - 0.25) + 1000 * sin(x[3] - x[4] - 0.25) + 894.8 - x[2] == 0)
    m.c.add(1000 * sin(x[4] - 0.25) + 1000 * sin(x[4] - x[3] - 0.25) + 1294.8 == 0)
    return m


@prob("hs078")
def _():
    m, x = mk(5, [-2, 1.5, 2, -1, -1])
    m.f = Objective(expr=x[1] * x[2] * x[3] * x[4] * x[5])
    m.c.add(sum(x[i] ** 2 for i in range(1, 6)) - 10 == 0)
    m.c.add(x[2] * x[3] - 5 * x[4] * x[5] == 0)
    m.c.add(x[1] ** 3 + x[2] ** 3 + 1 == 0)
    return m


@prob("hs079")
def _():
    m, x = mk(5, [2] * 5)
    m.f = Objective(expr=(x[1] - 1) ** 2 + (x[1] - x[2]) ** 2 + (x[2] - x[3]) ** 2 + (x[3] - x[4]) ** 4 + (x[4] - x[5]) ** 4)
    m.c.add(x[1] + x[2] ** 2 + x[3] ** 3 - 2 - 3 * math.sqrt(2) == 0)
    m.c.add(x[2] - x[3] ** 2 + x[4] + 2 - 2 * math.sqrt(2) == 0)
    m.c.add(x[1] * x[5] - 2 == 0)
    return m


@prob("hs081")
def _():
    m, x = mk(5, [-2, 2, 2, -1, -1], [-2.3, -2.3, -3.2, -3.2, -3.2], [2.3, 2.3, 3.2, 3.2, 3.2])
    m.f = Objective(expr=exp(x[1] * x[2] * x[3] * x[4] * x[5]) - 0.5 * (x[1] ** 3 + x[2] ** 3 + 1) ** 2)
    m.c.add(sum(x[i] ** 2 for i in range(1, 6)) - 10 == 0)
    m.c.add(x[2] * x[3] - 5 * x[4] * x[5] == 0)
    m.c.add(x[1] ** 3 + x[2] ** 3 + 1 == 0)
    return m


@prob("hs083")
def _():
    m, x = mk(5, [78, 33, 27, 27, 27], [78, 33, 27, 27, 27], [102, 45, 45, 45, 45])
    m.f = Objective(expr=5.3578547 * x[3] ** 2 + 0.8356891 * x[1] * x[5] + 37.293239 * x[1] - 40792.141)
    m.c.add((0, 85.334407 + 0.0056858 * x[2] * x[5] + 0.0006262 * x[1] * x[4] - 0.0022053 * x[3] * x[5], 92))
    m.c.add((90, 80.51249 + 0.0071317 * x[2] * x[5] + 0.0029955 * x[1] * x[2] + 0.0021813 * x[3] ** 2, 110))
    m.c.add((20, 9.300961 + 0.0047026 * x[3] * x[5] + 0.0012547 * x[1] * x[3] + 0.0019085 * x[3] * x[4], 25))
    return m


def hs95like(name, b):
    @prob(name)
    def _():
        m, x = mk(6, [0] * 6, [0] * 6, [0.31, 0.046, 0.068, 0.042, 0.028, 0.0134])
        m.f = Objective(expr=4.3 * x[1] + 31.8 * x[2] + 63.3 * x[3] + 15.8 * x[4] + 68.5 * x[5] + 4.7 * x[6])
        m.c.add(17.1 * x[1] + 38.2 * x[2] + 204.2 * x[3] + 212.3 * x[4] + 623.4 * x[5] + 1495.5 * x[6]
                - 169 * x[1] * x[3] - 3580 * x[3] * x[5] - 3810 * x[4] * x[5] - 18500 * x[4] * x[6]
                - 24300 * x[5] * x[6] >= b[0])
        m.c.add(17.9 * x[1] + 36.8 * x[2] + 113.9 * x[3] + 169.7 * x[4] + 337.8 * x[5] + 1385.2 * x[6]
                - 139 * x[1] * x[3] - 2450 * x[4] * x[5] - 16600 * x[4] * x[6] - 17200 * x[5] * x[6] >= b[1])
        m.c.add(-273 * x[2] - 70 * x[4] - 819 * x[5] + 26000 * x[4] * x[5] >= b[2])
        m.c.add(159.9 * x[1] - 311 * x[2] + 587 * x[4] + 391 * x[5] + 2198 * x[6] - 14000 * x[1] * x[6] >= b[3])
        return m


hs95like("hs095", [4.97, -1.88, -29.08, -78.02])
hs95like("hs096", [4.97, -1.88, -69.08, -118.02])
hs95like("hs097", [32.97, 25.12, -29.08, -78.02])
hs95like("hs098", [32.97, 25.12, -124.08, -173.03])


@prob("hs106")
def _():
    m, x = mk(8, [5000, 5000, 5000, 200, 350, 150, 225, 425],
              [100, 1000, 1000, 10, 10, 10, 10, 10], [10000, 10000, 10000, 1000, 1000, 1000, 1000, 1000])
    m.f = Objective(expr=x[1] + x[2] + x[3])
    m.c.add(1 - 0.0025 * (x[4] + x[6]) >= 0)
    m.c.add(1 - 0.0025 * (x[5] + x[7] - x[4]) >= 0)
    m.c.add(1 - 0.01 * (x[8] - x[5]) >= 0)
    m.c.add(x[1] * x[6] - 833.33252 * x[4] - 100 * x[1] + 83333.333 >= 0)
    m.c.add(x[2] * x[7] - 1250 * x[5] - x[2] * x[4] + 1250 * x[4] >= 0)
    m.c.add(x[3] * x[8] - 1250000 - x[3] * x[5] + 2500 * x[5] >= 0)
    return m


@prob("hs108")
def _():
    m, x = mk(9, [1] * 9, [N] * 8 + [0], [N] * 9)
    m.f = Objective(expr=-0.5 * (x[1] * x[4] - x[2] * x[3] + x[3] * x[9] - x[5] * x[9] + x[5] * x[8] - x[6] * x[7]))
    m.c.add(1 - x[3] ** 2 - x[4] ** 2 >= 0)
    m.c.add(1 - x[9] ** 2 >= 0)
    m.c.add(1 - x[5] ** 2 - x[6] ** 2 >= 0)
    m.c.add(1 - x[1] ** 2 - (x[2] - x[9]) ** 2 >= 0)
    m.c.add(1 - (x[1] - x[5]) ** 2 - (x[2] - x[6]) ** 2 >= 0)
    m.c.add(1 - (x[1] - x[7]) ** 2 - (x[2] - x[8]) ** 2 >= 0)
    m.c.add(1 - (x[3] - x[5]) ** 2 - (x[4] - x[6]) ** 2 >= 0)
    m.c.add(1 - (x[3] - x[7]) ** 2 - (x[4] - x[8]) ** 2 >= 0)
    m.c.add(1 - x[7] ** 2 - (x[8] - x[9]) ** 2 >= 0)
    m.c.add(x[1] * x[4] - x[2] * x[3] >= 0)
    m.c.add(x[3] * x[9] >= 0)
    m.c.add(-x[5] * x[9] >= 0)
    m.c.add(x[5] * x[8] - x[6] * x[7] >= 0)
    return m


@prob("hs110")
def _():
    m, x = mk(10, [9] * 10, [2.001] * 10, [9.999] * 10)
    prod = 1
    for i in range(1, 11):
        prod = prod * x[i]
    m.f = Objective(expr=sum(log(x[i] - 2) ** 2 + log(10 - x[i]) ** 2 for i in range(1, 11)) - prod ** 0.2)
    return m


C111 = [-6.089, -17.164, -34.054, -5.914, -24.721, -14.986, -24.1, -10.708, -26.662, -22.179]


@prob("hs111")
def _():
    m, x = mk(10, [-2.3] * 10, [-100] * 10, [100] * 10)
    S = sum(exp(x[k]) for k in range(1, 11))
    m.f = Objective(expr=sum(exp(x[j]) * (C111[j - 1] + x[j] - log(S)) for j in range(1, 11)))
    e = lambda j: exp(x[j])
    m.c.add(e(1) + 2 * e(2) + 2 * e(3) + e(6) + e(10) - 2 == 0)
    m.c.add(e(4) + 2 * e(5) + e(6) + e(7) - 1 == 0)
    m.c.add(e(3) + e(7) + e(8) + 2 * e(9) + e(10) - 1 == 0)
    return m


@prob("hs112")
def _():
    m, x = mk(10, [0.1] * 10, [1e-6] * 10, [N] * 10)
    S = sum(x[k] for k in range(1, 11))
    m.f = Objective(expr=sum(x[j] * (C111[j - 1] + log(x[j] / S)) for j in range(1, 11)))
    m.c.add(x[1] + 2 * x[2] + 2 * x[3] + x[6] + x[10] - 2 == 0)
    m.c.add(x[4] + 2 * x[5] + x[6] + x[7] - 1 == 0)
    m.c.add(x[3] + x[7] + x[8] + 2 * x[9] + x[10] - 1 == 0)
    return m


@prob("hs114")
def _():
    lo = [1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 85, 90, 3, 1.2, 145]
    hi = [2000, 16000, 120, 5000, 2000, 93, 95, 12, 4, 162]
    m, x = mk(10, [1745, 12000, 110, 3048, 1974, 89.2, 92.8, 8, 3.6, 145], lo, hi)
    a, b = 0.99, 0.9
    m.f = Objective(expr=5.04 * x[1] + 0.035 * x[2] + 10 * x[3] + 3.36 * x[5] - 0.063 * x[4] * x[7])
    g1 = 35.82 - 0.222 * x[10] - b * x[9]
    g2 = -133 + 3 * x[7] - a * x[10]
    g5 = 1.12 * x[1] + 0.13167 * x[1] * x[8] - 0.00667 * x[1] * x[8] ** 2 - a * x[4]
    g6 = 57.425 + 1.098 * x[8] - 0.038 * x[8] ** 2 + 0.325 * x[6] - a * x[7]
    m.c.add(g1 >= 0)
    m.c.add(g2 >= 0)
    m.c.add(-g1 + x[9] * (1 / b - b) >= 0)
    m.c.add(-g2 + (1 / a - a) * x[10] >= 0)
    m.c.add(g5 >= 0)
    m.c.add(g6 >= 0)
    m.c.add(-g5 + (1 / a - a) * x[4] >= 0)
    m.c.add(-g6 + (1 / a - a) * x[7] >= 0)
    m.c.add(1.22 * x[4] - x[1] - x[5] == 0)
    m.c.add(98000 * x[3] / (x[4] * x[9] + 1000 * x[3]) - x[6] == 0)
    m.c.add((x[2] + x[5]) / x[1] - x[8] == 0)
    return m


@prob("hs118")
def _():
    lo = [8, 43, 3] + [0] * 12
    hi = [21, 57, 16] + [90, 120, 60] * 4
    x0 = [20, 55, 15] + [20, 60, 20] * 4
    m, x = mk(15, x0, lo, hi)
    m.f = Objective(expr=sum(2.3 * x[3 * k + 1] + 0.0001 * x[3 * k + 1] ** 2 + 1.7 * x[3 * k + 2]
                             + 0.0001 * x[3 * k + 2] ** 2 + 2.2 * x[3 * k + 3] + 0.00015 * x[3 * k + 3] ** 2
                             for k in range(5)))
    for j in range(1, 5):
        m.c.add((0, x[3 * j + 1] - x[3 * j - 2] + 7, 13))
        m.c.add((0, x[3 * j + 2] - x[3 * j - 1] + 7, 14))
        m.c.add((0, x[3 * j + 3] - x[3 * j] + 7, 13))
    for k, d in enumerate([60, 50, 70, 85, 100]):
        m.c.add(x[3 * k + 1] + x[3 * k + 2] + x[3 * k + 3] - d >= 0)
    return m


# ---------------- CUTEst-style ----------------

@prob("x_rosenbr")
def _():
    m, x = mk(2, [-1.2, 1])
    m.f = Objective(expr=rosen(x))
    return m


@prob("x_chainrosen100")
def _():
    n = 100
    m, x = mk(n, [-1.2 if i % 2 == 0 else 1.0 for i in range(n)])
    m.f = Objective(expr=sum(100 * (x[i + 1] - x[i] ** 2) ** 2 + (1 - x[i]) ** 2 for i in range(1, n)))
    return m


@prob("x_brownden")
def _():
    m, x = mk(4, [25, 5, -5, -1])
    terms = []
    for i in range(1, 21):
        t = i / 5.0
        terms.append(((x[1] + t * x[2] - math.exp(t)) ** 2 + (x[3] + x[4] * math.sin(t) - math.cos(t)) ** 2) ** 2)
    m.f = Objective(expr=sum(terms))
    return m


@prob("x_chaineq50")
def _():
    # min sum (1-x_i)^2  s.t. 10 (x_{i+1} - x_i^2) = 0 ; solution x = 1
    n = 50
    m, x = mk(n, [-1.2] + [1.0] * (n - 1))
    m.f = Objective(expr=sum((1 - x[i]) ** 2 for i in range(1, n + 1)))
    for i in range(1, n):
        m.c.add(10 * (x[i + 1] - x[i] ** 2) == 0)
    return m


@prob("x_lukvle_trigexp")
def _():
    # chained Rosenbrock objective with trigonometric-exponential constraints (Luksan-Vlcek style)
    n = 20
    m, x = mk(n, [-1.2 if i % 2 == 0 else 1.0 for i in range(n)])
    m.f = Objective(expr=sum(100 * (x[i] ** 2 - x[i + 1]) ** 2 + (x[i] - 1) ** 2 for i in range(1, n)))
    for k in range(1, n - 1):
        m.c.add(3 * x[k + 1] ** 3 + 2 * x[k + 2] - 5 + sin(x[k + 1] - x[k + 2]) * sin(x[k + 1] + x[k + 2])
                + 4 * x[k + 1] - x[k] * exp(x[k] - x[k + 1]) - 3 == 0)
    return m


@prob("x_degen_lp_transport")
def _():
    # 3x4 transportation LP, balanced (rank-deficient by 1) plus a duplicated demand row
    S = [20, 30, 25]
    D = [15, 25, 20, 15]
    cost = [[4, 6, 9, 5], [2, 8, 3, 7], [5, 4, 6, 2]]
    m = ConcreteModel()
    m.x = Var(range(3), range(4), bounds=(0, None), initialize=0)
    x = m.x
    m.c = ConstraintList()
    m.f = Objective(expr=sum(cost[i][j] * x[i, j] for i in range(3) for j in range(4)))
    for i in range(3):
        m.c.add(sum(x[i, j] for j in range(4)) == S[i])
    for j in range(4):
        m.c.add(sum(x[i, j] for i in range(3)) == D[j])
    m.c.add(sum(x[i, 0] for i in range(3)) == D[0])  # duplicate row
    m.c.add(2 * sum(x[i, 1] for i in range(3)) == 2 * D[1])  # scaled duplicate
    return m


@prob("x_degen_qp_redundant")
def _():
    # convex QP, equality rows linearly dependent (row3 = row1 + row2), degenerate active bounds
    m, x = mk(5, [1] * 5, [0] * 5, [N] * 5)
    m.f = Objective(expr=0.5 * sum(x[i] ** 2 for i in range(1, 6)) - x[1] - 2 * x[2] + 3 * x[5])
    m.c.add(x[1] + x[2] + x[3] == 2)
    m.c.add(x[3] + x[4] - x[5] == 1)
    m.c.add(x[1] + x[2] + 2 * x[3] + x[4] - x[5] == 3)
    return m


@prob("x_qp_free_fixed")
def _():
    # QP with free vars, fixed vars (lb == ub), bounded vars and a general inequality
    n = 8
    lb = [N, N, 2.0, -1.0, 0.0, 0.5, N, -3.0]
    ub = [N, N, 2.0, 1.0, N, 0.5, 4.0, -3.0]
    m, x = mk(n, [0, 0, 2, 0, 1, 0.5, 0, -3], lb, ub)
    m.f = Objective(expr=sum((i) * (x[i] - (-1) ** i * 1.5) ** 2 for i in range(1, n + 1))
                    + x[1] * x[2] + 0.5 * x[2] * x[7] - x[3] * x[4] + x[5] * x[8])
    m.c.add(x[1] + x[2] + x[3] + x[4] + x[5] == 3)
    m.c.add(x[1] - x[7] + x[6] >= 1)
    m.c.add(x[2] + 2 * x[5] + x[8] <= 2)
    return m


@prob("x_mgh_powell_singular")
def _():
    m, x = mk(4, [3, -1, 0, 1])
    m.f = Objective(expr=(x[1] + 10 * x[2]) ** 2 + 5 * (x[3] - x[4]) ** 2 + (x[2] - 2 * x[3]) ** 4 + 10 * (x[1] - x[4]) ** 4)
    return m


@prob("x_mgh_wood")
def _():
    m, x = mk(4, [-3, -1, -3, -1])
    m.f = Objective(expr=100 * (x[2] - x[1] ** 2) ** 2 + (1 - x[1]) ** 2 + 90 * (x[4] - x[3] ** 2) ** 2
                    + (1 - x[3]) ** 2 + 10.1 * ((x[2] - 1) ** 2 + (x[4] - 1) ** 2) + 19.8 * (x[2] - 1) * (x[4] - 1))
    return m


@prob("hs084")
def _():
    a = [-24345, -8720288.849, 150512.5253, -156.6950325, 476470.3222, 729482.8271,
         -145421.402, 2931.1506, -40.427932, 5106.192, 15711.36,
         -155011.1084, 4360.53352, 12.9492344, 10236.884, 13176.786,
         -326669.5104, 7390.68412, -27.8986976, 16643.076, 30988.146]
    m, x = mk(5, [2.52, 2, 37.5, 9.25, 6.8], [0, 1.2, 20, 9, 6.5], [1000, 2.4, 60, 9.3, 7])
    m.f = Objective(expr=-a[0] - a[1] * x[1] - a[2] * x[1] * x[2] - a[3] * x[1] * x[3] - a[4] * x[1] * x[4] - a[5] * x[1] * x[5])
    for k, ub in [(6, 294000), (11, 294000), (16, 277200)]:
        m.c.add((0, a[k] * x[1] + a[k + 1] * x[1] * x[2] + a[k + 2] * x[1] * x[3] + a[k + 3] * x[1] * x[4] + a[k + 4] * x[1] * x[5], ub))
    return m


@prob("hs086")
def _():
    e = [-15, -27, -36, -18, -12]
    c = [[30, -20, -10, 32, -10], [-20, 39, -6, -31, 32], [-10, -6, 10, -6, -10], [32, -31, -6, 39, -20], [-10, 32, -10, -20, 30]]
    d = [4, 8, 10, 6, 2]
    A = [[-16, 2, 0, 1, 0], [0, -2, 0, 0.4, 2], [-3.5, 0, 2, 0, 0], [0, -2, 0, -4, -1], [0, -9, -2, 1, -2.8],
         [2, 0, -4, 0, 0], [-1, -1, -1, -1, -1], [-1, -2, -3, -2, -1], [1, 2, 3, 4, 5], [1, 1, 1, 1, 1]]
    b = [-40, -2, -0.25, -4, -4, -1, -40, -60, 5, 1]
    m, x = mk(5, [0, 0, 0, 0, 1], [0] * 5, [N] * 5)
    m.f = Objective(expr=sum(e[j] * x[j + 1] for j in range(5)) + sum(c[i][j] * x[i + 1] * x[j + 1] for i in range(5) for j in range(5))
                    + sum(d[j] * x[j + 1] ** 3 for j in range(5)))
    for i in range(10):
        m.c.add(sum(A[i][j] * x[j + 1] for j in range(5)) - b[i] >= 0)
    return m


@prob("x_arwhead100")
def _():
    n = 100
    m, x = mk(n, [1.0] * n)
    m.f = Objective(expr=sum(-4 * x[i] + 3 + (x[i] ** 2 + x[n] ** 2) ** 2 for i in range(1, n)))
    return m


@prob("x_broydn_tridiag_feas100")
def _():
    n = 100
    m, x = mk(n, [-1.0] * n)
    m.f = Objective(expr=0 * x[1])
    for i in range(1, n + 1):
        xm = x[i - 1] if i > 1 else 0
        xp = x[i + 1] if i < n else 0
        m.c.add((3 - 2 * x[i]) * x[i] - xm - 2 * xp + 1 == 0)
    return m


def hanging(Nl, y0):
    # chain of Nl links of length 1.5/Nl between fixed ends (0,0) and (1,0): min potential
    L = 1.5 / Nl
    m = ConcreteModel()
    m.I = RangeSet(0, Nl)
    def xb(mm, i):
        return (0.0, 0.0) if i == 0 else ((1.0, 1.0) if i == Nl else (None, None))
    def yb(mm, i):
        return (0.0, 0.0) if i in (0, Nl) else (None, None)
    m.x = Var(m.I, bounds=xb, initialize=lambda mm, i: i / Nl)
    m.y = Var(m.I, bounds=yb, initialize=lambda mm, i: 0.0 if i in (0, Nl) else y0)
    m.f = Objective(expr=sum((m.y[i] + m.y[i + 1]) / 2 for i in range(Nl)))
    m.c = ConstraintList()
    for i in range(Nl):
        m.c.add((m.x[i + 1] - m.x[i]) ** 2 + (m.y[i + 1] - m.y[i]) ** 2 == L ** 2)
    return m


for _nl, _y0, _nm in [(40, 0.0, "x_hanging_chain40"), (20, 0.0, "x_hanging_chain20"), (60, 0.0, "x_hanging_chain60"),
                      (40, -0.1, "x_hanging_chain40_y0neg")]:
    PROBS[_nm] = (lambda a, b: (lambda: hanging(a, b)))(_nl, _y0)


@prob("x_elec8")
def _():
    # Thomson problem: 8 charges on the unit sphere
    k = 8
    m = ConcreteModel()
    m.I = RangeSet(1, k)
    import math as _m
    def init(mm, i, d):
        th = _m.acos(1 - 2 * (i - 0.5) / k); ph = i * _m.pi * (3 - _m.sqrt(5))
        return [_m.sin(th) * _m.cos(ph), _m.sin(th) * _m.sin(ph), _m.cos(th)][d]
    m.p = Var(m.I, [0, 1, 2], initialize=init)
    p = m.p
    m.f = Objective(expr=sum(1 / sqrt(sum((p[i, d] - p[j, d]) ** 2 for d in range(3))) for i in range(1, k + 1) for j in range(i + 1, k + 1)))
    m.c = ConstraintList()
    for i in range(1, k + 1):
        m.c.add(sum(p[i, d] ** 2 for d in range(3)) == 1)
    return m


@prob("x_portfolio50")
def _():
    n = 50
    mu = [0.02 + 0.1 * ((i * 37) % 50) / 50 for i in range(n)]
    sig = [0.05 + 0.3 * ((i * 13) % 50) / 50 for i in range(n)]
    m, x = mk(n, [1.0 / n] * n, [0] * n, [0.2] * n)
    m.f = Objective(expr=sum(sig[i] ** 2 * x[i + 1] ** 2 for i in range(n))
                    + 0.3 * sum(sig[i] * sig[i + 1] * x[i + 1] * x[i + 2] for i in range(n - 1)))
    m.c.add(sum(x[i] for i in range(1, n + 1)) == 1)
    m.c.add(sum(mu[i] * x[i + 1] for i in range(n)) >= 0.09)
    return m


@prob("x_obstacle12")
def _():
    # discretized obstacle problem: min 0.5 u'Au - f'u, u >= psi, u=0 on boundary (implicit), 12x12 interior
    k = 12
    h = 1.0 / (k + 1)
    m = ConcreteModel()
    m.I = RangeSet(1, k)
    def psi(i, j):
        xx, yy = i * h, j * h
        return 0.3 - 4 * ((xx - 0.5) ** 2 + (yy - 0.5) ** 2)
    m.u = Var(m.I, m.I, bounds=lambda mm, i, j: (psi(i, j), None), initialize=1.0)
    u = lambda i, j: m.u[i, j] if 1 <= i <= k and 1 <= j <= k else 0.0
    m.f = Objective(expr=0.5 * sum((u(i + 1, j) - u(i, j)) ** 2 + (u(i, j + 1) - u(i, j)) ** 2 for i in range(0, k + 1) for j in range(0, k + 1))
                    - h * h * sum(-1.0 * u(i, j) for i in range(1, k + 1) for j in range(1, k + 1)))
    return m


@prob("x_mccormck100")
def _():
    n = 100
    m, x = mk(n, [0.0] * n, [-1.5] * n, [3.0] * n)
    m.f = Objective(expr=sum(-1.5 * x[i] + 2.5 * x[i + 1] + 1 + (x[i] - x[i + 1]) ** 2 + sin(x[i] + x[i + 1]) for i in range(1, n)))
    return m


@prob("x_bratu2d_8")
def _():
    # Bratu feasibility problem on 8x8 interior grid, lambda = 5, zero objective
    k, lam = 8, 5.0
    h = 1.0 / (k + 1)
    m = ConcreteModel()
    m.I = RangeSet(1, k)
    m.u = Var(m.I, m.I, initialize=0.0)
    u = lambda i, j: m.u[i, j] if 1 <= i <= k and 1 <= j <= k else 0.0
    m.f = Objective(expr=0 * m.u[1, 1])
    m.c = ConstraintList()
    for i in range(1, k + 1):
        for j in range(1, k + 1):
            m.c.add(4 * u(i, j) - u(i + 1, j) - u(i - 1, j) - u(i, j + 1) - u(i, j - 1) - h * h * lam * exp(u(i, j)) == 0)
    return m


@prob("x_mpcc_degenerate")
def _():
    # complementarity as inequality: MFCQ fails at every feasible point
    m, x = mk(3, [1.0, 1.0, 0.5], [0, 0, N], [N, N, N])
    m.f = Objective(expr=(x[1] - 1) ** 2 + (x[2] - 2) ** 2 + (x[3] - 0.5) ** 2)
    m.c.add(x[1] * x[2] <= 0)
    m.c.add(x[1] + x[2] + x[3] >= 1)
    return m


@prob("x_infeasible_disk")
def _():
    m, x = mk(2, [0.0, 0.0])
    m.f = Objective(expr=x[1] ** 2 + x[2])
    m.c.add(x[1] ** 2 + x[2] ** 2 <= 1)
    m.c.add(x[1] + x[2] >= 3)
    return m


@prob("x_ocp_doubleint60")
def _():
    # min-energy double integrator, Euler, |u|<=1.5, move from 0 to 1 at rest in T=2
    K, T = 60, 2.0
    dt = T / K
    m = ConcreteModel()
    m.k = RangeSet(0, K)
    m.p = Var(m.k, initialize=lambda mm, i: i / K, bounds=lambda mm, i: (0, 0) if i == 0 else ((1, 1) if i == K else (None, None)))
    m.v = Var(m.k, initialize=0.0, bounds=lambda mm, i: (0, 0) if i in (0, K) else (None, 0.9))
    m.u = Var(range(K), initialize=0.0, bounds=(-1.5, 1.5))
    m.f = Objective(expr=dt * sum(m.u[i] ** 2 for i in range(K)) + sum(0.01 * (m.v[i] ** 4) for i in range(K + 1)))
    m.c = ConstraintList()
    for i in range(K):
        m.c.add(m.p[i + 1] == m.p[i] + dt * m.v[i])
        m.c.add(m.v[i + 1] == m.v[i] + dt * m.u[i])
    return m


@prob("x_hs016_alt")
def _():
    # hs016 data but a start far outside the box (gradient scaling evaluated at the unprojected x0 in Ipopt)
    m, x = mk(2, [-3, 4], [-0.5, N], [0.5, 1])
    m.f = Objective(expr=rosen(x))
    m.c.add(x[1] + x[2] ** 2 >= 0)
    m.c.add(x[1] ** 2 + x[2] >= 0)
    return m


@prob("x_hs020_chain30")
def _():
    # 15 copies of hs020 in a chain (coupled by x_{2k+1} linking), start outside bounds
    K = 15
    n = 2 * K
    lb = []; ub = []; x0 = []
    for k in range(K):
        lb += [-0.5, N]; ub += [0.5, N]; x0 += [-2, 1]
    m, x = mk(n, x0, lb, ub)
    m.f = Objective(expr=sum(100 * (x[2 * k + 2] - x[2 * k + 1] ** 2) ** 2 + (1 - x[2 * k + 1]) ** 2 for k in range(K))
                    + sum((x[2 * k + 2] - x[2 * k + 3]) ** 2 for k in range(K - 1)))
    for k in range(K):
        a, b = x[2 * k + 1], x[2 * k + 2]
        m.c.add(a + b ** 2 >= 0)
        m.c.add(a ** 2 + b >= 0)
        m.c.add(a ** 2 + b ** 2 - 1 >= 0)
    return m


@prob("x_circle_zero_start")
def _():
    # min -x2 s.t. x1^2 + x2^2 = 1 from x0 = 0 (zero Jacobian and zero Lagrangian Hessian at the start)
    m, x = mk(2, [0.0, 0.0])
    m.f = Objective(expr=-x[2] - 0.1 * x[1])
    m.c.add(x[1] ** 2 + x[2] ** 2 == 1)
    return m


@prob("x_hanging_chain30_eqends")
def _():
    # hanging chain, ends fixed by equality rows instead of bounds, flat start
    Nl = 30; L = 1.5 / Nl
    m = ConcreteModel()
    m.I = RangeSet(0, Nl)
    m.x = Var(m.I, initialize=lambda mm, i: i / Nl)
    m.y = Var(m.I, initialize=0.0)
    m.f = Objective(expr=sum((m.y[i] + m.y[i + 1]) / 2 for i in range(Nl)))
    m.c = ConstraintList()
    m.c.add(m.x[0] == 0); m.c.add(m.y[0] == 0); m.c.add(m.x[Nl] == 1); m.c.add(m.y[Nl] == 0)
    for i in range(Nl):
        m.c.add((m.x[i + 1] - m.x[i]) ** 2 + (m.y[i + 1] - m.y[i]) ** 2 == L ** 2)
    return m


if __name__ == "__main__":
    names = sys.argv[1:] or list(PROBS)
    for nm in names:
        mdl = PROBS[nm]()
        mdl.write(f"{OUT}/{nm}.nl", format="nl", io_options={"symbolic_solver_labels": False})
        print("wrote", nm)
