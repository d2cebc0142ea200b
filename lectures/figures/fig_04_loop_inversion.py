"""Lecture 04, the loop inversion in numbers: what each renderer counted (`--path reference
--counters --json`, the numbers the viewer's "Cost of this view" table shows) for several
scenes at one image size. The ray caster's outer loop is over pixels (one ray each, whatever
the scene holds); the rasterizer's is over triangles (each set up, its fragments tested
against the z-buffer, some written, some failing)."""
from __future__ import annotations

import json

import numpy as np

import figlib
from figlib import plt

SIZE = "320x240"
SCENES = ["warp_row", "overlap", "teapot", "dense_mesh", "cornell_box"]
BARS = [  # (renderer, counter, label, colour)
    ("raycast", "rays", "rays cast (ray caster)", "tab:blue"),
    ("raster", "triangles_setup", "triangles set up", "tab:gray"),
    ("raster", "fragments_tested", "fragments tested", "tab:orange"),
    ("raster", "fragments_passed", "fragments written", "tab:green"),
    ("raster", "fragments_failed", "depth-test failures", "tab:red"),
    ("raster", "pixels_shaded", "pixels shaded (rasterizer)", "tab:purple"),
]


def counters(ctx, renderer, scene):
    extra = ["--robust"] if renderer == "raycast" else []
    out = ctx.rayster(renderer, figlib.SCENES / f"{scene}.json", "--size", SIZE, *extra,
                      "--path", "reference", "--counters", "--json", "-q")
    return json.loads(out)


def main(ctx):
    data = {s: {r: counters(ctx, r, s) for r in ("raycast", "raster")} for s in SCENES}
    fig, ax = plt.subplots(figsize=(8.6, 4.2))
    width = 0.8 / len(BARS)
    x = np.arange(len(SCENES))
    for k, (renderer, key, label, color) in enumerate(BARS):
        values = [max(data[s][renderer][key], 0.8) for s in SCENES]  # 0 would vanish on a log axis
        ax.bar(x + (k - (len(BARS) - 1) / 2) * width, values, width, label=label, color=color)
    ax.set_yscale("log")
    ax.set_ylim(1, 2e7)
    ax.set_xticks(x)
    ax.set_xticklabels([f"{s}\n{data[s]['raster']['triangles_in']:,} triangles\n"
                        f"overdraw {data[s]['raster']['overdraw']:.2f}" for s in SCENES], fontsize=9)
    ax.set_ylabel("count (log scale)")
    ax.set_title(f"Per pixel over objects vs per object over pixels ({SIZE}, --path reference --counters)",
                 fontsize=10)
    ax.legend(fontsize=8, ncol=3, loc="upper left")
    fig.tight_layout()
    ctx.save(fig, "04/loop_inversion.png")
