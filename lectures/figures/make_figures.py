#!/usr/bin/python3
"""Regenerates every lecture figure: runs each lectures/figures/fig_*.py's main(ctx).

    /usr/bin/python3 lectures/figures/make_figures.py --rayster build/release/rayster \
        [--out lectures/figures] [--only fig_01_ray_casting ...] [--verbose] [--jobs N]

`cmake --build build/release --target figures` runs it with the defaults. The test
`lecture figures match the committed ones` runs it into a temporary folder and compares.
"""
from __future__ import annotations

import argparse
import importlib.util
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import figlib  # noqa: E402


def figure_scripts(only: list[str]) -> list[Path]:
    scripts = sorted(HERE.glob("fig_*.py"))
    if only:
        wanted = {name.removesuffix(".py") for name in only}
        unknown = wanted - {s.stem for s in scripts}
        if unknown:
            sys.exit(f"make_figures: no such figure script: {', '.join(sorted(unknown))}")
        scripts = [s for s in scripts if s.stem in wanted]
    return scripts


def run_script(script: Path, ctx: figlib.Context) -> None:
    spec = importlib.util.spec_from_file_location(script.stem, script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.main(ctx)


def run_one(script: Path, rayster: Path, out: Path, work: Path, verbose: bool) -> tuple[str, int, float, str]:
    """Runs one figure script; returns (name, figures written, seconds, error or "")."""
    start = time.monotonic()
    ctx = figlib.Context(rayster, out, work / script.stem, verbose)
    try:
        run_script(script, ctx)
    except Exception as error:  # one clear line per failing script
        return script.name, len(ctx.written), time.monotonic() - start, str(error)
    return script.name, len(ctx.written), time.monotonic() - start, ""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rayster", required=True, type=Path, help="the rayster program")
    parser.add_argument("--out", type=Path, default=HERE, help="figure folder (default: here)")
    parser.add_argument("--only", nargs="*", default=[], help="figure scripts to run")
    parser.add_argument("--verbose", action="store_true", help="print every rayster command")
    parser.add_argument("--jobs", type=int, default=1, help="figure scripts run at once (default 1)")
    args = parser.parse_args()
    if not args.rayster.is_file():
        sys.exit(f"make_figures: {args.rayster}: no such program (build it first)")
    scripts = figure_scripts(args.only)
    rayster, out = args.rayster.resolve(), args.out.resolve()
    failed = False
    with tempfile.TemporaryDirectory(prefix="rayster-figures-") as work:
        if args.jobs > 1:
            from concurrent.futures import ProcessPoolExecutor
            with ProcessPoolExecutor(max_workers=args.jobs) as pool:
                results = list(pool.map(run_one, scripts, [rayster] * len(scripts), [out] * len(scripts),
                                        [Path(work)] * len(scripts), [args.verbose] * len(scripts)))
        else:
            results = (run_one(s, rayster, out, Path(work), args.verbose) for s in scripts)
        for name, count, seconds, error in results:
            if error:
                print(f"make_figures: {name}: {error}", file=sys.stderr)
                failed = True
                if args.jobs <= 1:
                    return 1
            else:
                print(f"{Path(name).stem}: {count} figures in {seconds:.1f} s")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
