#!/usr/bin/env python3
"""Make data/mandarin/prompts.tsv and recipes/mandarin/conf/lexicon — run once, output committed.

Prompts: couplets of the Three Hundred Tang Poems as Debian's fortunes-zh ships them
(/usr/share/games/fortunes/tang300); the poems are public domain. One couplet per prompt, taken
round-robin over the poems (first couplet of every poem, then every second couplet, ...) so that
many poets and rhymes appear, until 380. Couplets with characters outside CJK are skipped.

Pinyin: pypinyin (PyPI, version printed in the file header), Style.TONE3 with neutral tone 5,
heteronyms resolved by pypinyin's phrase dictionary. Commas and full stops become "," and "."
tokens (pauses). The recipe reads the committed file and never needs pypinyin.

Lexicon: every toneless syllable pypinyin knows, split into the paper's initial + final
(docs/questions-mandarin.md) by the pinyin spelling rules.

Usage: python3 scripts/make-mandarin-prompts.py   (needs: pip install pypinyin; apt install fortunes-zh)
"""
import re
import sys
from pathlib import Path

import pypinyin
from pypinyin import Style, lazy_pinyin, pinyin_dict

ROOT = Path(__file__).resolve().parent.parent
N_PROMPTS = 380
INITIALS = "b p m f d t n l g k h j q x zh ch sh r z c s".split()
FINALS = set("a o e i u v ai ei ao ou an en ang eng ong er ia ie iao iou ian in iang ing iong "
             "ua uo uai uei uan uen uang ueng ve van vn ix iy".split())
ZERO = {"yi": "i", "ya": "ia", "ye": "ie", "yao": "iao", "you": "iou", "yan": "ian", "yin": "in",
        "yang": "iang", "ying": "ing", "yong": "iong", "yo": "io", "yu": "v", "yue": "ve",
        "yuan": "van", "yun": "vn", "wu": "u", "wa": "ua", "wo": "uo", "wai": "uai", "wei": "uei",
        "wan": "uan", "wen": "uen", "wang": "uang", "weng": "ueng"}


def split_syllable(s):
    """Pinyin syllable (toneless, v for ü) -> (initial or '', final) in the paper's phone set."""
    if s in ZERO:
        return "", ZERO[s]
    ini = next((i for i in sorted(INITIALS, key=len, reverse=True) if s.startswith(i) and len(s) > len(i)), "")
    fin = s[len(ini):]
    if ini in ("zh", "ch", "sh", "r") and fin == "i":
        fin = "ix"
    elif ini in ("z", "c", "s") and fin == "i":
        fin = "iy"
    elif ini in ("j", "q", "x") and fin.startswith("u"):
        fin = "v" + fin[1:]
    fin = {"iu": "iou", "ui": "uei", "un": "uen", "vn": "vn", "ue": "ve"}.get(fin, fin)
    if ini and fin == "vn":
        fin = "vn"
    return ini, fin


def tang_couplets():
    text = Path("/usr/share/games/fortunes/tang300").read_text(encoding="utf-8")
    text = re.sub(r"\x1b\[[0-9;]*m", "", text)
    poems = []
    for block in text.split("\n%\n"):
        lines = [l.strip() for l in block.strip().splitlines()]
        body = [l for l in lines if l and not l.startswith("《") and not l.startswith("作者")]
        couplets = []
        for line in body:
            couplets += [c for c in re.findall(r"[^。？！；]+[。？！；]", line)]
        poems.append([c for c in couplets if re.fullmatch(r"[\u4e00-\u9fff，]+[。？！；]", c)])
    return poems


def to_pinyin(hanzi):
    out = []
    for tok in lazy_pinyin(hanzi, style=Style.TONE3, neutral_tone_with_five=True, v_to_u=False):
        if tok == "，":
            out.append(",")
        elif tok in "。？！；":
            out.append(".")
        else:
            if not re.fullmatch(r"[a-z]+[1-5]", tok):
                raise ValueError(f"{hanzi}: no pinyin for {tok!r}")
            out.append(tok)
    return out


def main():
    poems = tang_couplets()
    prompts, rank = [], 0
    while len(prompts) < N_PROMPTS:
        took = False
        for poem in poems:
            if rank < len(poem) and len(prompts) < N_PROMPTS:
                prompts.append(poem[rank])
                took = True
        if not took:
            sys.exit("not enough couplets")
        rank += 1
    out = [f"# glossa Mandarin prompts: {N_PROMPTS} couplets of the Three Hundred Tang Poems (public domain),",
           "# text from Debian fortunes-zh (tang300); pinyin by pypinyin %s (Style.TONE3, neutral = 5)." % pypinyin.__version__,
           "# Made by scripts/make-mandarin-prompts.py. Columns: id <TAB> characters <TAB> tone-numbered pinyin."]
    for i, c in enumerate(prompts, 1):
        out.append(f"cmn_{i:04d}\t{c}\t{' '.join(to_pinyin(c))}")
    (ROOT / "data/mandarin/prompts.tsv").write_text("\n".join(out) + "\n", encoding="utf-8")

    syllables = set()
    for v in pinyin_dict.pinyin_dict.values():
        for p in v.split(","):
            s = re.sub(r"[0-9]", "", pypinyin.contrib.tone_convert.to_normal(p)).replace("ü", "v")
            if re.fullmatch(r"[a-z]+", s):
                syllables.add(s)
    lines = ["# glossa Mandarin lexicon: toneless pinyin syllable -> initial final (HTK dictionary format).",
             "# Made by scripts/make-mandarin-prompts.py from the syllables pypinyin %s knows." % pypinyin.__version__]
    for s in sorted(syllables):
        ini, fin = split_syllable(s)
        if fin not in FINALS:
            continue  # interjections like hm, ng, m, ê
        lines.append(f"{s} {ini} {fin}" if ini else f"{s} {fin}")
    (ROOT / "recipes/mandarin/conf/lexicon").write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
# SPDX-License-Identifier: GPL-3.0-or-later
