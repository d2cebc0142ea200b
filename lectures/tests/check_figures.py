#!/usr/bin/python3
"""The test `lecture figures match the committed ones`: regenerates every lecture figure into a
temporary folder (make_figures.py --out TMP) and compares each PNG with the committed one in
lectures/figures/*/ (NN/ for the notes, scenes/ for the scene thumbnails).

Tolerance, per figure (both must hold, and the sizes must be equal):
  - at most 0.2% of the pixels may differ by more than 16/255 in any channel, and
  - the mean absolute difference over all pixels and channels must be at most 0.5/255.
Why: the renders are bit-identical for any thread count and matplotlib draws the same pixels
from the same numbers, so a regenerated figure normally matches exactly. The slack only absorbs
what a harmless change elsewhere can do: a float-rounding change in a renderer that flips an
edge-tie pixel or moves a colour by one 8-bit level, or a plotted point that moves by a fraction
of a pixel and changes a few antialiased pixels. A real change (a moved object, another colour,
a different curve, a changed label layout) changes far more than 0.2% of a figure's pixels
and fails. A figure that is committed but no longer produced ("missing") or produced but not
committed ("extra") fails too.

    /usr/bin/python3 lectures/tests/check_figures.py --rayster build/release/rayster [--keep DIR]
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
FIGURES = HERE.parent / "figures"
sys.path.insert(0, str(FIGURES))
import figlib  # noqa: E402

OUTLIER_LEVEL = 16 / 255      # a pixel "differs" when some channel moves by more than this
MAX_OUTLIER_FRACTION = 0.002  # ... and at most this fraction of pixels may
MAX_MEAN_DIFF = 0.5 / 255     # mean |difference| over all pixels and channels


def pngs(root: Path) -> set[str]:
    """Every figure: NN/*.png of the notes and scenes/*.png, the scene thumbnails."""
    return {p.relative_to(root).as_posix() for p in root.glob("*/*.png")}


def load(path: Path) -> np.ndarray:
    ch = figlib.read_image(path)
    return np.dstack([ch[name] for name in sorted(ch)])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rayster", required=True, type=Path)
    parser.add_argument("--keep", type=Path, help="regenerate into DIR (kept) instead of a temporary folder")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="rayster-figcheck-") as tmp:
        out = args.keep or Path(tmp)
        run = subprocess.run([sys.executable, str(FIGURES / "make_figures.py"), "--rayster", str(args.rayster),
                              "--out", str(out), "--jobs", "2"], capture_output=True, text=True)
        print(run.stdout, end="")
        if run.returncode != 0:
            print(run.stderr, end="", file=sys.stderr)
            print(f"FAIL: make_figures.py exited {run.returncode}", file=sys.stderr)
            return 1
        committed, made = pngs(FIGURES), pngs(out)
        failures = []
        for name in sorted(committed - made):
            failures.append(f"{name}: committed but not produced by any fig_*.py (missing)")
        for name in sorted(made - committed):
            failures.append(f"{name}: produced but not committed (extra): run the `figures` target and commit it")
        for name in sorted(committed & made):
            a, b = load(FIGURES / name), load(out / name)
            if a.shape != b.shape:
                failures.append(f"{name}: size {a.shape[1]}x{a.shape[0]}x{a.shape[2]} committed, "
                                f"{b.shape[1]}x{b.shape[0]}x{b.shape[2]} regenerated")
                continue
            diff = np.abs(a - b)
            outliers = float(np.mean(diff.max(axis=2) > OUTLIER_LEVEL))
            mean = float(diff.mean())
            verdict = "ok" if outliers <= MAX_OUTLIER_FRACTION and mean <= MAX_MEAN_DIFF else "DIFFERS"
            print(f"{verdict:7} {name}: {outliers * 100:.3f}% of pixels over {OUTLIER_LEVEL * 255:.0f}/255 "
                  f"(limit {MAX_OUTLIER_FRACTION * 100:.1f}%), mean |diff| {mean * 255:.3f}/255 "
                  f"(limit {MAX_MEAN_DIFF * 255:.1f}/255)")
            if verdict != "ok":
                failures.append(f"{name}: differs from the committed figure (see the line above)")
        print(f"{len(committed & made)} figures compared, {len(committed)} committed, {len(made)} regenerated")
        for f in failures:
            print("FAIL:", f, file=sys.stderr)
        return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
