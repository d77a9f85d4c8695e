"""Pyramid vs control-curve de Casteljau (Ch.9 §2, exercise 1): operation counts and measured times.

    .venv/bin/python bench/pyramid.py [--points 2000] [--repeat 7] [--max-degree 20] [--out docs/benchmarks.md]

For bi-n nets, n = 1 .. --max-degree (and a few m != n nets), both algorithms of
``surfbridge.converters.ops.pyramid`` evaluate the same random net at the same --points random parameters
(vectorized over the points, float64, 3 coordinates); each time is the median of --repeat runs,
the two algorithms alternating within a repeat. The exact per-point counts come from
``pyramid_counts`` / ``control_curve_counts`` (tests check them against counted runs). The markdown
section "Pyramid vs control-curve de Casteljau" of --out is replaced (the file and the section are
created when missing; other sections are kept). BLAS is pinned to one thread (it is not used here).
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from surfbridge.converters.ops.pyramid import (  # noqa: E402
    control_curve_counts,
    control_curve_de_casteljau,
    pyramid_counts,
    pyramid_de_casteljau,
)

HEADING = "## Pyramid vs control-curve de Casteljau"
ROOT = Path(__file__).resolve().parents[1]


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def timings(fns: list[Callable[[], object]], repeat: int) -> list[list[float]]:
    """Seconds per run of each function, the functions alternating within every repeat."""
    times: list[list[float]] = [[] for _ in fns]
    for _ in range(repeat):
        for i, fn in enumerate(fns):
            t = time.perf_counter()
            fn()
            times[i].append(time.perf_counter() - t)
    return times


def measure(m: int, n: int, points: int, repeat: int, rng: np.random.Generator) -> tuple[float, float, float, float]:
    """(median pyramid time, median control-curve time, median of the per-repeat ratios, disagreement)."""
    net = rng.normal(size=(m + 1, n + 1, 3))
    u, v = rng.uniform(size=points), rng.uniform(size=points)
    a = pyramid_de_casteljau(net, u, v)
    b = control_curve_de_casteljau(net, u, v)
    agree = float(np.abs(a - b).max() / max(1.0, float(np.abs(b).max())))
    t_pyr, t_cc = timings(
        [lambda: pyramid_de_casteljau(net, u, v), lambda: control_curve_de_casteljau(net, u, v)], repeat
    )
    ratio = statistics.median(p / c for p, c in zip(t_pyr, t_cc, strict=True))
    return statistics.median(t_pyr), statistics.median(t_cc), ratio, agree


def row(m: int, n: int, t_pyr: float, t_cc: float, ratio: float, points: int) -> str:
    p, c = pyramid_counts(m, n, 3), control_curve_counts(m, n, 3)
    us = 1e6 / points
    return (
        f"| {m} | {n} | {p.bilinear} | {p.lerps} | {c.lerps} | {p.multiplications} | {c.multiplications} | "
        f"{p.additions} | {c.additions} | {p.flops / c.flops:.3f} | {t_pyr * us:.3f} | {t_cc * us:.3f} | "
        f"{ratio:.2f} |"
    )


def section(args: argparse.Namespace) -> str:
    load = os.getloadavg()[0]
    rng = np.random.default_rng(20261213)
    head = (
        "| m | n | pyramid bilinear | pyramid lerps | control-curve lerps | pyramid mult | control-curve mult | "
        "pyramid add | control-curve add | flop ratio | pyramid µs/pt | control-curve µs/pt | time ratio |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    )
    square, worst, faster = [], 0.0, []
    for n in range(1, args.max_degree + 1):
        t_pyr, t_cc, ratio, agree = measure(n, n, args.points, args.repeat, rng)
        worst = max(worst, agree)
        square.append(row(n, n, t_pyr, t_cc, ratio, args.points))
        if ratio < 1.0:
            faster.append(str(n))
    mixed = []
    for m, n in ((1, 10), (10, 1), (3, 12), (12, 3), (5, 20), (20, 5)):
        t_pyr, t_cc, ratio, agree = measure(m, n, args.points, args.repeat, rng)
        worst = max(worst, agree)
        mixed.append(row(m, n, t_pyr, t_cc, ratio, args.points))
    return "\n".join(
        [
            HEADING,
            "",
            "Ch.9 §2 exercise 1: `surfbridge.converters.ops.pyramid.pyramid_de_casteljau`",
            "(bilinear interpolation of every 2×2 cell, min(m, n) times, then univariate de Casteljau) against",
            "`control_curve_de_casteljau`",
            "(`bezier.de_casteljau` on every column along u, then along v, as `BezierSurface` evaluates). Counts are",
            "exact, per evaluation point, for 3 coordinates (`pyramid_counts`, `control_curve_counts`, checked against",
            "counted runs in `tests/test_pyramid.py`): pyramid multiplications `4 + 3(4B + 2L)`, additions",
            "`3(3B + L)`, 2 subtractions,",
            "with B = Σ_{s<k}(m−s)(n−s), k = min(m, n), L = d(d+1)/2, d = |m−n|; control curve `6L'` multiplications,",
            "`3L'` additions and m + n subtractions with L' = (n+1)m(m+1)/2 + n(n+1)/2. Flop ratio = pyramid / control",
            "curve (multiplications + additions + subtractions). Times: numpy, vectorized over the points, median of",
            f"{args.repeat} runs each, µs per point; time ratio = median over the repeats of pyramid / control curve",
            "(the two alternate within a repeat, so slow drifts of a shared machine cancel).",
            "",
            f"- machine: {cpu_model()}, {os.cpu_count()} logical CPUs; Python {platform.python_version()}, "
            f"numpy {np.__version__}, {platform.system()} {platform.machine()}; load average "
            f"{load:.2f} when the run started (the machine is shared)",
            f"- {args.points} random points per run, random nets (seeded); largest disagreement between the two "
            f"algorithms over all nets: {worst:.2e} (relative)",
            f"- command: `.venv/bin/python bench/pyramid.py --points {args.points} --repeat {args.repeat} "
            f"--max-degree {args.max_degree}`",
            "",
            "Bi-n nets:",
            "",
            head,
            *square,
            "",
            "m ≠ n (the pyramid finishes the longer direction univariately; the control-curve algorithm runs along",
            "u first, so it pays (n+1)·m(m+1)/2 lerps when m > n):",
            "",
            head,
            *mixed,
            "",
            "Reading: per coordinate the pyramid needs (2/3)n(n+1)(2n+1) products for a bi-n net against",
            "n(n+1)(n+2): fewer up to n = 3, equal at n = 4, more beyond (4/3 as many asymptotically), and always",
            "at least as many additions; in flops it wins only for n <= 2. For m > n it wins clearly, because the",
            "control-curve order (u first) is the expensive one there (v first would cost (m+1)·n(n+1)/2 + m(m+1)/2).",
            "Measured in this run, the pyramid was faster for bi-n nets with n in "
            f"{{{', '.join(faster) or 'none'}}}: in",
            "numpy, time follows the number and size of array temporaries (the pyramid makes 4 products and 3 sums of",
            "shrinking 2-D slices per level, the control curve 2 products and 1 sum per level along u, then along v)",
            "as much as the flop count.",
            "",
        ]
    )


def replace_section(path: Path, text: str) -> None:
    """Put ``text`` (starting with HEADING) in place of the file's section of that heading, or append it."""
    sys.path.insert(0, str(ROOT / "bench"))
    from run_all import replace_section as replace

    replace(path, HEADING, text)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--max-degree", type=int, default=20)
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "benchmarks.md")
    a = ap.parse_args()
    text = section(a)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    replace_section(a.out, text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
