#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The VocalTractLab speaker (SYNTHETIC): Mandarin prompts spoken by VocalTractLab's JD3 vocal
# tract, with the virtual EMA of that same tract.
#
# This script imports vocaltractlab-cython (GPL-3.0; VocalTractLab by Peter Birkholz), so it runs
# as its own process and exchanges files only: glossa's C++ programs read what it writes and
# never link VocalTractLab. It is GPL-3.0-or-later like the rest of glossa.
#
#   vtl_speaker.py --lexicon LEX --map MAP --prompts PROMPTS --lab-dir DIR --wav-dir DIR
#                  --ema-dir DIR --cache-dir DIR
#   vtl_speaker.py --map MAP --check-units UNITS
#
# For each prompt (id <TAB> [characters <TAB>] tone-numbered pinyin) the phone labels in
# LAB-DIR/<id>.lab (HTK, 100 ns; the espeak-ng timings pinyin2wav wrote) give the durations:
# every unit becomes the VTL segments MAP names, sharing its duration; each syllable's tone
# becomes a target on the gestural score's f0 tier. VocalTractLab turns the score into 44.1 kHz
# speech (resampled to 16 kHz by libsamplerate's sndfile-resample) and into 200 Hz EMA of tongue
# tip, middle and back, both lips and the jaw, written to EMA-DIR/<id>.tsv in glossa's frame
# (mm, origin at the upper incisor edge, x anterior, y up): T1 = TT, T2 = TM, T3 = TB, and
# UL, LL, JAW as extra columns. Audio and EMA are cut or padded to the labels' end.
#
# An utterance whose gestural score, rendering (RENDERING below) and VocalTractLab version have
# not changed since its outputs were written (CACHE-DIR/<id>.key) is skipped. --check-units makes a score for every unit of UNITS and fails
# unless VocalTractLab gave each non-pause unit a gesture (an unknown symbol is silently a pause
# in VocalTractLab, so this is how a mapping is proven).
import argparse
import ctypes
import hashlib
import os
import subprocess
import sys
import tempfile
import wave
import xml.etree.ElementTree as ET

import numpy as np
import vocaltractlab_cython as vtl

PROG = "vtl_speaker.py"
EMA_RATE = 200          # Hz, VocalTractLab's EMA frame rate (5 ms tract states)
VTL_RATE = 44100        # Hz, VocalTractLab's audio rate
OUT_RATE = 16000        # Hz, the corpus's audio rate
GAIN = 4.0              # VTL's speech peaks near 0.13; this puts it near -6 dB full scale
HTK_UNIT = 1e-7         # seconds per HTK label time unit
MAX_SLOPE = 75.0        # st/s: VocalTractLab refuses an f0 slope beyond 80
# What the outputs are made from besides the gestural score (which holds the segments, the f0
# and the pressure): bump when the audio or EMA rendering below changes, so the cache knows.
RENDERING = "1: gain 4, 16 kHz by sndfile-resample -c 0, EMA in mm from the incisor edge, cut to the labels"

# VocalTractLab's SAMPA symbols (its Sampa.cpp): anything else it silently takes as a pause.
VTL_SYMBOLS = set("""a: e: i: o: u: E: 2: y: a e i o u E 2 y I O U 9 Y @ 6
    aI aU OY i:6 i6 I6 y:6 y6 Y6 e:6 e6 E6 E:6 2:6 26 96 a:6 a6 u:6 u6 U6 o:6 o6 O6
    ? p b t d k g f v T D s z S Z C j x r R h pf ts tS dZ m n N l""".split())
PAUSE = "-"

# Tones as target-approximation f0 targets (semitones re 1 Hz; slope in st/s over the
# syllable): Chao's five levels on 76..88 st (81..162 Hz). Tone 3 is the low target it has in
# connected speech; tone 5 (neutral) a mid level. Slopes are kept within VocalTractLab's
# range (a very short falling syllable falls less).
def tone_target(tone, duration):
    value, slope = _tone_target(tone, duration)
    return value, max(-MAX_SLOPE, min(MAX_SLOPE, slope))


def _tone_target(tone, duration):
    level = lambda k: 76.0 + 3.0 * (k - 1)
    if tone == 1:
        return level(5), 0.0
    if tone == 2:
        return level(3), (level(5) - level(3)) / duration
    if tone == 3:
        return level(1) + 1.0, 0.0
    if tone == 4:
        return level(5), (level(1) - level(5)) / duration
    return level(3), 0.0


class Failure(Exception):
    pass


def read_map(path):
    units = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            where = f"{path}:{number}"
            unit, parts = words[0], words[1:]
            if not parts:
                raise Failure(f"{where}: unit '{unit}' has no segments")
            if unit in units:
                raise Failure(f"{where}: unit '{unit}' mapped twice")
            segments = []
            for part in parts:
                symbol, _, share = part.partition(":") if part != PAUSE else (PAUSE, "", "")
                if symbol != PAUSE and symbol not in VTL_SYMBOLS:
                    raise Failure(f"{where}: '{symbol}' is not a VocalTractLab SAMPA symbol")
                try:
                    weight = float(share) if share else (1.0 if len(parts) == 1 else None)
                except ValueError:
                    weight = None
                if weight is None or not 0 < weight <= 1:
                    raise Failure(f"{where}: '{part}' needs a share in (0, 1] (SYMBOL:SHARE)")
                segments.append(("" if symbol == PAUSE else symbol, weight))
            if abs(sum(w for _, w in segments) - 1.0) > 1e-6:
                raise Failure(f"{where}: the shares of '{unit}' sum to "
                              f"{sum(w for _, w in segments):g}, not 1")
            units[unit] = segments
    if not units:
        raise Failure(f"{path}: no units")
    return units


def read_lexicon(path):
    lexicon = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            words = line.split()
            if words and not words[0].startswith("#"):
                lexicon[words[0]] = words[1:]
    return lexicon


def read_prompts(path):
    prompts = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.rstrip("\n").split("\t")
            if len(fields) < 2:
                raise Failure(f"{path}:{number}: expected id <TAB> [characters <TAB>] pinyin")
            prompts.append((fields[0], fields[-1]))
    return prompts


def read_labels(path):
    labels = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            words = line.split()
            if not words:
                continue
            try:
                start, end = int(words[0]), int(words[1])
                name = words[2]
            except (ValueError, IndexError):
                raise Failure(f"{path}:{number}: expected 'start end name' (HTK, 100 ns)")
            if end <= start:
                raise Failure(f"{path}:{number}: label ends before it starts")
            labels.append((start * HTK_UNIT, end * HTK_UNIT, name))
    if not labels:
        raise Failure(f"{path}: no labels")
    return labels


def syllable_spans(uid, pinyin, labels, lexicon):
    """(start, end, tone) of each syllable: the prompt's syllables matched to the labels."""
    speech = [(s, e, n) for s, e, n in labels if n not in ("sil", "sp")]
    spans, k = [], 0
    for token in pinyin.split():
        if not token[-1].isdigit() or token[:-1] not in lexicon:
            if any(c.isalpha() for c in token):
                raise Failure(f"{uid}: syllable '{token}' is not in the lexicon")
            continue                                  # punctuation
        units = lexicon[token[:-1]]
        got = [n for _, _, n in speech[k:k + len(units)]]
        if got != units:
            raise Failure(f"{uid}: syllable '{token}' is {' '.join(units)} in the lexicon, "
                          f"but the labels have '{' '.join(got)}' there")
        spans.append((speech[k][0], speech[k + len(units) - 1][1], int(token[-1])))
        k += len(units)
    if k != len(speech):
        raise Failure(f"{uid}: the labels have {len(speech) - k} units beyond the prompt's syllables")
    return spans


def segment_sequence(uid, labels, units):
    lines = []
    for start, end, name in labels:
        if name not in units:
            raise Failure(f"{uid}: unit '{name}' has no VocalTractLab mapping")
        for symbol, share in units[name]:
            lines.append(f"name = {symbol}; duration_s = {share * (end - start):.6f};")
    return "\n".join(lines) + "\n"


def set_f0_tier(tree, spans, end):
    """Replace the score's default f0 tier by one target per syllable (pauses hold a mid level)."""
    tier = tree.getroot().find("gesture_sequence[@type='f0-gestures']")
    for g in list(tier):
        tier.remove(g)

    def add(value, slope, duration):
        if duration > 0:
            ET.SubElement(tier, "gesture", value=f"{value:.6f}", slope=f"{slope:.6f}",
                          duration_s=f"{duration:.6f}", time_constant_s="0.015000", neutral="0")

    t = 0.0
    for start, stop, tone in spans:
        add(82.0, 0.0, start - t)
        add(*tone_target(tone, stop - start), stop - start)
        t = stop
    add(80.0, 0.0, end - t)


def set_pressure_tier(tree, labels, units, end):
    """Lung pressure per phrase, by VocalTractLab's own rule for a whole utterance (on 50 ms
    before a first plosive, else 20 ms; off 90 ms before a last p or k, 70 before t, else 120
    ms): without it the tract would phonate a schwa through every pause inside a sentence."""
    phrases, current = [], None
    for start, stop, name in labels:
        symbols = [sym for sym, _ in units[name] if sym]
        if not symbols:
            current = None
            continue
        if current is None:
            current = [start, stop, symbols[0], symbols[-1]]
            phrases.append(current)
        current[1], current[3] = stop, symbols[-1]
    tier = tree.getroot().find("gesture_sequence[@type='lung-pressure-gestures']")
    for g in list(tier):
        tier.remove(g)
    t = 0.0

    def hold(value, until, tau):
        nonlocal t
        if until - t > 0.001:
            ET.SubElement(tier, "gesture", value=f"{value:.6f}", slope="0.000000",
                          duration_s=f"{until - t:.6f}", time_constant_s=f"{tau:.6f}", neutral="0")
            t = until

    for start, stop, first, last in phrases:
        on = start - (0.050 if first in "bpdtgk?" else 0.020)
        off = stop - {"p": 0.090, "k": 0.090, "t": 0.070}.get(last, 0.120)
        hold(0.0, max(on, t), 0.012)
        hold(8000.0, max(off, t + 0.01), 0.005)
    hold(0.0, max(end, t + 0.17), 0.012)


def incisor_origin():
    """The upper incisor edge in the model's midsagittal plane (cm): the lowest midline vertex of
    the front of the upper teeth, which do not move."""
    teeth = vtl.get_surface_vertices(np.asarray(vtl.get_shape("a", "tract")), 0).reshape(-1, 3)
    midline = teeth[np.abs(teeth[:, 2]) <= np.abs(teeth[:, 2]).min() + 1e-9]
    front = midline[midline[:, 0] >= midline[:, 0].max() - 0.5]
    tip = front[np.argmin(front[:, 1])]
    return tip[0], tip[1]


def read_vtl_ema(path):
    with open(path) as f:
        rows = [line.split() for line in f if line.strip() and not line.startswith("#")]
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name.split("[")[0]: data[:, i] for i, name in enumerate(header)}


def write_atomically(path, write):
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path) or ".", prefix=".tmp-")
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_wav16(path, samples, rate):
    pcm = np.clip(np.round(samples * 32767.0), -32768, 32767).astype("<i2")
    with wave.open(path, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes(pcm.tobytes())


def speak(uid, pinyin, args, units, lexicon, api, origin):
    labels = read_labels(os.path.join(args.lab_dir, uid + ".lab"))
    end = labels[-1][1]
    spans = syllable_spans(uid, pinyin, labels, lexicon)
    with tempfile.TemporaryDirectory(prefix="vtl-") as tmp:
        seg, score = os.path.join(tmp, "seg.txt"), os.path.join(tmp, "score.ges")
        with open(seg, "w") as f:
            f.write(segment_sequence(uid, labels, units))
        vtl.phoneme_file_to_gesture_file(seg, score)
        tree = ET.parse(score)
        set_f0_tier(tree, spans, end)
        set_pressure_tier(tree, labels, units, end)
        tree.write(score, encoding="unicode")
        with open(score, "rb") as f:
            score_bytes = f.read()
        key = hashlib.sha256(b"\0".join([RENDERING.encode(), vtl.get_version().encode(), score_bytes,
                                         f"{end:.7f}".encode()])).hexdigest()
        wav_path = os.path.join(args.wav_dir, uid + ".wav")
        ema_path = os.path.join(args.ema_dir, uid + ".tsv")
        key_path = os.path.join(args.cache_dir, uid + ".key")
        if (os.path.exists(wav_path) and os.path.exists(ema_path) and os.path.exists(key_path)
                and open(key_path).read().strip() == key):
            return False

        # speech: 44.1 kHz, cut or padded to the labels' end, then 16 kHz
        audio = vtl.gesture_file_to_audio(score) * GAIN
        n = int(round(end * VTL_RATE))
        audio = np.concatenate([audio[:n], np.zeros(max(0, n - len(audio)))])
        if np.abs(audio).max() >= 1.0:
            raise Failure(f"{uid}: the speech clips (peak {np.abs(audio).max():.2f} after gain {GAIN})")
        hi = os.path.join(tmp, "speech44k.wav")
        write_wav16(hi, audio, VTL_RATE)

        def resample(path):
            r = subprocess.run(["sndfile-resample", "-to", str(OUT_RATE), "-c", "0", hi, path],
                               capture_output=True, text=True)
            if r.returncode != 0:
                raise Failure(f"{uid}: sndfile-resample failed: {r.stderr.strip() or r.stdout.strip()}")

        # EMA: 200 Hz from the same score, in glossa's frame and mm
        ema_txt = os.path.join(tmp, "ema.txt")
        if api.vtlGesturalScoreToEma(score.encode(), ema_txt.encode()) != 0:
            raise Failure(f"{uid}: VocalTractLab could not compute the EMA of its gestural score")
        ema = read_vtl_ema(ema_txt)
        frames = int(round(end * EMA_RATE))
        columns = [("T1", "TT"), ("T2", "TM"), ("T3", "TB"), ("UL", "UL"), ("LL", "LL"), ("JAW", "JAW")]
        table = []
        for _, point in columns:
            for axis, zero in (("x", origin[0]), ("y", origin[1])):
                track = (ema[f"{point}-{axis}"] - zero) * 10.0
                track = np.concatenate([track[:frames], np.full(max(0, frames - len(track)), track[-1])])
                table.append(track)

        def write_ema(path):
            names = ["time"] + [f"{c}{a}" if c.startswith("T") else f"{c}_{a}"
                                for c, _ in columns for a in ("x", "y")]
            with open(path, "w") as f:
                f.write("# SYNTHETIC: VocalTractLab JD3 virtual EMA (mm; origin upper incisors, "
                        "x anterior, y up)\n")
                f.write("\t".join(names) + "\n")
                for i in range(frames):
                    f.write(f"{i / EMA_RATE:.3f}\t" + "\t".join(f"{c[i]:.4f}" for c in table) + "\n")

        write_atomically(wav_path, resample)
        write_atomically(ema_path, write_ema)
        write_atomically(key_path, lambda p: open(p, "w").write(key + "\n"))
    return True


def check_units(path, units):
    """A score per unit (pause, the unit's segments over 200 ms, pause): a non-pause unit must get
    a gesture on a vowel or consonant tier while it lasts, else VocalTractLab took it as a pause
    (the schwa VocalTractLab appends after the last sound ends after 0.35 s)."""
    tiers = ("vowel-gestures", "lip-gestures", "tongue-tip-gestures", "tongue-body-gestures")
    with open(path) as f:
        names = [w for line in f for w in line.split()[:1] if not w.startswith("#")]
    bad = []
    with tempfile.TemporaryDirectory(prefix="vtl-") as tmp:
        seg, score = os.path.join(tmp, "seg.txt"), os.path.join(tmp, "score.ges")
        for name in names:
            if name not in units:
                bad.append(f"{name}: no mapping")
                continue
            with open(seg, "w") as f:
                f.write(segment_sequence(name, [(0, 0.2, "sil"), (0.2, 0.4, name), (0.4, 0.6, "sil")], units))
            vtl.phoneme_file_to_gesture_file(seg, score)
            root = ET.parse(score).getroot()
            got = set()
            for t in tiers:                           # gestures active inside 0.2..0.35 s
                begin = 0.0
                for g in root.findall(f"gesture_sequence[@type='{t}']/gesture"):
                    end = begin + float(g.get("duration_s"))
                    if g.get("neutral") == "0" and g.get("value") and begin < 0.35 and end > 0.2:
                        got.add(g.get("value"))
                    begin = end
            got = sorted(got)
            pause = all(s == "" for s, _ in units[name])
            if pause != (not got):
                bad.append(f"{name}: {'a pause, but VTL made' if pause else 'VTL made no gesture'} {got}")
            print(f"{name}\t{' '.join(s or PAUSE for s, _ in units[name])}\t{' '.join(got) or PAUSE}")
    if bad:
        raise Failure(f"{path}: " + "; ".join(bad))


def main():
    p = argparse.ArgumentParser(prog=PROG, description="Mandarin prompts spoken by VocalTractLab, with its EMA (SYNTHETIC).")
    p.add_argument("--map", required=True, help="unit -> VTL segments (recipes/mandarin/conf/vtl.map)")
    p.add_argument("--lexicon", help="syllable -> initial final")
    p.add_argument("--prompts", help="id <TAB> [characters <TAB>] pinyin")
    p.add_argument("--lab-dir", help="where <id>.lab are (the durations)")
    p.add_argument("--wav-dir", help="where <id>.wav go (16 kHz)")
    p.add_argument("--ema-dir", help="where <id>.tsv go (200 Hz, mm)")
    p.add_argument("--cache-dir", help="where <id>.key go (what each output was made from)")
    p.add_argument("--check-units", metavar="UNITS", help="prove every unit of this list maps")
    args = p.parse_args()
    try:
        units = read_map(args.map)
        if args.check_units:
            check_units(args.check_units, units)
            return 0
        needed = ("lexicon", "prompts", "lab_dir", "wav_dir", "ema_dir", "cache_dir")
        missing = [f"--{n.replace('_', '-')}" for n in needed if getattr(args, n) is None]
        if missing:
            p.error("missing " + " ".join(missing))
        lexicon = read_lexicon(args.lexicon)
        prompts = read_prompts(args.prompts)
        for d in (args.wav_dir, args.ema_dir, args.cache_dir):
            os.makedirs(d, exist_ok=True)
        api = ctypes.CDLL(os.path.join(os.path.dirname(vtl.__file__), "libVocalTractLabApi.so"))
        origin = incisor_origin()
        made = sum(speak(uid, pinyin, args, units, lexicon, api, origin)
                   for uid, pinyin in prompts)
        print(f"{PROG}: {made} utterances made, {len(prompts) - made} unchanged", file=sys.stderr)
    except (Failure, OSError, vtl.VtlApiError if hasattr(vtl, "VtlApiError") else Failure) as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
