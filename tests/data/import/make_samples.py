#!/usr/bin/env python3
"""Writes the small generic CSV files of tests/data/import (see README.md).

A half-sine force pulse of 1.0 ms after 0.2 ms of rest, sampled every 0.05 ms (40 rows):
F1 = peak * sin(pi * (t - 0.2) / 1.0) kN, F2 = 1.05 * F1; A1 = F1 / 100 g, A2 = 1.02 * A1; zero outside
the pulse. blow_a.csv has peak 800 kN, blow_b.csv peak 650 kN. Values are rounded to 4 decimals.
semicolon_kN_g.csv holds the values of blow_a.csv as a European logger writes them: two metadata lines, the
header "t [ms]; F1 [kN]; F2 [kN]; A1 [g]; A2 [g]", semicolons and a decimal comma (for the autodetection).
"""
import math
import pathlib

HERE = pathlib.Path(__file__).resolve().parent


def samples(peak_kN):
    for i in range(40):
        t = 0.05 * i
        f = peak_kN * math.sin(math.pi * (t - 0.2) / 1.0) if 0.2 <= t <= 1.2 else 0.0
        a = f / 100.0
        yield [f"{v:.4f}" for v in (t, f, 1.05 * f, a, 1.02 * a)]


def write(name, peak_kN):
    rows = ["time_ms,F1_kN,F2_kN,A1_g,A2_g"] + [",".join(r) for r in samples(peak_kN)]
    (HERE / name).write_text("\n".join(rows) + "\n")


def write_semicolon(name, peak_kN):
    rows = ["# logger: PDA-8 export", "Date; 2026-03-14", "t [ms]; F1 [kN]; F2 [kN]; A1 [g]; A2 [g]"]
    rows += ["; ".join(v.replace(".", ",") for v in r) for r in samples(peak_kN)]
    (HERE / name).write_text("\n".join(rows) + "\n")


write("blow_a.csv", 800.0)
write("blow_b.csv", 650.0)
write_semicolon("semicolon_kN_g.csv", 800.0)
