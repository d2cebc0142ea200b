"""Lecture 09, texture mapping and the z-buffer: the receding checkerboard of
scenes/checker_plane.json rendered perspective-correctly and with `--interp affine`, the
difference map, and how subdividing the floor shrinks the affine error."""
from __future__ import annotations

import numpy as np

import figlib
from figlib import plt

SCENE = figlib.SCENES / "checker_plane.json"


def color_difference(a: dict, b: dict) -> np.ndarray:
    """max over R, G, B of |a - b|, in 8-bit levels (what the PNGs store)."""
    return np.max(np.abs(figlib.rgb(a) - figlib.rgb(b)), axis=2) * 255.0


def side_by_side(ctx) -> None:
    perspective = figlib.render_aov(ctx, SCENE, "checker_perspective", renderer="raster")
    affine = figlib.render_aov(ctx, SCENE, "checker_affine", "--interp", "affine", renderer="raster")
    raycast = figlib.render_aov(ctx, SCENE, "checker_raycast")
    diff = color_difference(perspective, affine)
    mask = perspective["objectID"] >= 0
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    figlib.show_image(axes[0], figlib.rgb(perspective), "rayster raster (perspective-correct)")
    figlib.show_image(axes[1], figlib.rgb(affine), "rayster raster --interp affine")
    figlib.show_heat(fig, axes[2], diff, "|perspective - affine|",
                     "max over R, G, B (8-bit levels)", vmax=255.0, mask=mask)
    wrong = float(np.mean(diff[mask] > 0.5)) * 100.0
    fig.suptitle(f"The floor is two triangles: affine interpolation bends the squares along the "
                 f"diagonal; {wrong:.0f}% of the floor's pixels change", fontsize=12)
    ctx.save(fig, "09/affine_vs_perspective.png")
    # The ray caster interpolates with the hit's barycentrics: perspective-correct by nature.
    same = float(np.mean(color_difference(perspective, raycast)[mask] > 0.5)) * 100.0
    if same > 1.0:
        raise RuntimeError(f"ray caster and perspective-correct rasterizer differ on {same:.1f}% of pixels")


def subdivision(ctx) -> None:
    counts = (1, 3, 9, 27)
    shown = (1, 3, 9)
    fractions = []
    fig = plt.figure(figsize=(13, 3.8))
    grid = fig.add_gridspec(1, 4, width_ratios=(1, 1, 1, 1.1))
    panel = 0
    for divisions in counts:
        def edit(scene, d=divisions):
            scene["objects"][0]["shape"]["divisions"] = d
        scene = figlib.edited_scene(ctx, SCENE, f"checker_d{divisions}", edit)
        perspective = figlib.render_aov(ctx, scene, f"sub_p_{divisions}", renderer="raster")
        affine = figlib.render_aov(ctx, scene, f"sub_a_{divisions}", "--interp", "affine",
                                   renderer="raster")
        mask = perspective["objectID"] >= 0
        fractions.append(float(np.mean(color_difference(perspective, affine)[mask] > 0.5)) * 100.0)
        if divisions in shown:
            ax = fig.add_subplot(grid[0, panel])
            image = figlib.overlay(figlib.rgb(affine), figlib.triangle_edges(affine),
                                   color=(1.0, 0.1, 0.1), alpha=0.7)
            figlib.show_image(ax, image, f"affine, divisions {divisions}\n"
                                         f"({2 * divisions * divisions} triangles, red edges)")
            panel += 1
    ax = fig.add_subplot(grid[0, 3])
    ax.plot(counts, fractions, "o-", color="tab:red")
    ax.set_xscale("log")
    ax.set_xticks(counts, [str(c) for c in counts])
    ax.minorticks_off()
    ax.set_xlabel("plane divisions (quads per edge)")
    ax.set_ylabel("floor pixels that change (%)")
    ax.set_title("affine error vs tessellation")
    fig.suptitle("Smaller triangles shrink the affine error (the old trick) but do not remove it; "
                 "perspective-correct interpolation does", fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "09/subdivision.png")


def main(ctx) -> None:
    side_by_side(ctx)
    subdivision(ctx)
