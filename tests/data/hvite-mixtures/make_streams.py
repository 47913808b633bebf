#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""make_streams.py IN OUT WEIGHTS...: HTK 3.4.1's 4-mixture monophones (USER_D_A, 18 dimensions)
as three streams of 6 (statics, deltas, accelerations) with the given stream weights: each
stream holds every mixture component restricted to its dimensions, with the component's
weight. The marginal of a diagonal Gaussian mixture, so the models stay proper."""
import math, sys

src, dst, weights = sys.argv[1], sys.argv[2], [float(w) for w in sys.argv[3:]]
assert len(weights) == 3
lines = open(src).read().split("\n")
out, i = [], 0


def vec(k):  # the numbers of line k
    return [float(x) for x in lines[k].split()]


def gconst(var):
    return len(var) * math.log(2 * math.pi) + sum(math.log(v) for v in var)


while i < len(lines):
    l = lines[i]
    if l.startswith("<STREAMINFO>"):
        out.append("<STREAMINFO> 3 6 6 6")
        i += 1
        continue
    if l.startswith("<STATE>"):
        out.append(l)
        i += 1
        assert lines[i].startswith("<NUMMIXES>")
        m = int(lines[i].split()[1])
        i += 1
        comps = []
        for _ in range(m):
            w = lines[i].split()[2]
            mean, var = vec(i + 2), vec(i + 4)
            comps.append((w, mean, var))
            i += 6  # <MIXTURE>, <MEAN>, values, <VARIANCE>, values, <GCONST>
        out.append("<NUMMIXES> %d %d %d" % (m, m, m))
        out.append("<SWEIGHTS> 3")
        out.append(" " + " ".join("%e" % w for w in weights))
        for s in range(3):
            out.append("<STREAM> %d" % (s + 1))
            for k, (w, mean, var) in enumerate(comps):
                mu, va = mean[6 * s:6 * s + 6], var[6 * s:6 * s + 6]
                out.append("<MIXTURE> %d %s" % (k + 1, w))
                out.append("<MEAN> 6")
                out.append(" " + " ".join("%e" % x for x in mu))
                out.append("<VARIANCE> 6")
                out.append(" " + " ".join("%e" % x for x in va))
                out.append("<GCONST> %e" % gconst(va))
        continue
    out.append(l)
    i += 1
open(dst, "w").write("\n".join(out))
