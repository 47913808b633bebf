#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""random_grammar.py SEED — a random grammar in HTK's notation (HParse's) on stdout.

Up to three $variable definitions, then the main expression: the words a-e, sil, sp, x%y and
z%% in alternatives, sequences, ( ), [ ], { } and < >, nested up to four deep. The same seed
gives the same grammar (tests/data/hparse holds some, with HParse's networks of them).
"""
import random
import sys

WORDS = ['a', 'b', 'c', 'd', 'e', 'sil', 'sp', 'x%y', 'z%%']


def main():
    r = random.Random(int(sys.argv[1]))

    def expr(d, names):
        return ' | '.join(seq(d, names) for _ in range(r.choice([1, 1, 1, 2, 3])))

    def seq(d, names):
        return ' '.join(factor(d, names) for _ in range(r.choice([1, 1, 2, 3])))

    def factor(d, names):
        k = r.random()
        if d > 3 or k < 0.4:
            return r.choice(WORDS)
        if k < 0.5 and names:
            return '$' + r.choice(names)
        o, c = r.choice([('(', ')'), ('[', ']'), ('{', '}'), ('<', '>')])
        return o + ' ' + expr(d + 1, names) + ' ' + c

    names, out = [], []
    for i in range(r.choice([0, 0, 1, 2, 3])):
        out.append('$v%d = %s;' % (i, expr(1, names)))
        names.append('v%d' % i)
    out.append('( ' + expr(0, names) + ' )')
    print('\n'.join(out))


if __name__ == '__main__':
    main()
