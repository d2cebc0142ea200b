"""Lecture 07, Gouraud interpolation artifacts: a specular highlight missed on a coarse mesh
(scenes/specular_miss.json at several tessellations, Gouraud against Phong) and Mach banding
(scenes/mach_bands.json: the intensity along one row and its derivative)."""
from __future__ import annotations

import numpy as np

import figlib
from figlib import plt

DIVISIONS = (1, 3, 4, 12)
MIRROR_PIXEL = (159, 156)  # the pixel whose ray hits the floor at the mirror point


def specular_miss(ctx) -> None:
    base = figlib.SCENES / "specular_miss.json"
    fig, axes = plt.subplots(2, len(DIVISIONS), figsize=(14, 5.4))
    for col, divisions in enumerate(DIVISIONS):
        def edit(scene, d=divisions):
            scene["objects"][0]["shape"]["divisions"] = d
        scene = figlib.edited_scene(ctx, base, f"specular_miss_d{divisions}", edit)
        for row, mode in enumerate(("gouraud", "phong")):
            aov = figlib.render_aov(ctx, scene, f"miss_{mode}_{divisions}", "--shading", mode)
            image = figlib.overlay(figlib.rgb(aov), figlib.triangle_edges(aov), alpha=0.35)
            if row == 1 and divisions == 1:
                # The note's claim: Phong's saturated spot is centred on pixel (159, 156), the
                # pixel over the mirror point (z 0.86); the note's test checks its hit point.
                lum = figlib.rgb(aov).sum(axis=2)
                ys, xs = np.nonzero(lum >= lum.max() - 1e-6)
                centre = (float(xs.mean()), float(ys.mean()))
                if abs(centre[0] - MIRROR_PIXEL[0]) > 2 or abs(centre[1] - MIRROR_PIXEL[1]) > 2:
                    raise RuntimeError(f"Phong's highlight is centred at {centre}, the note says "
                                       f"{MIRROR_PIXEL}")
            triangles = 2 * divisions * divisions
            figlib.show_image(axes[row, col], image, f"{mode}, divisions {divisions}\n({triangles} triangles)",
                              fontsize=11)
            axes[row, col].plot(*MIRROR_PIXEL, "+", color="white", ms=10, mew=1.5)
    fig.suptitle("A highlight between the vertices: Gouraud (top) misses it, Phong (bottom) does not\n"
                 "scenes/specular_miss.json; thin lines: the triangles' edges; +: the mirror point (0, 0, 0.86)", fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "07/specular_miss.png")


def mach_bands(ctx) -> None:
    scene = figlib.SCENES / "mach_bands.json"
    gouraud = figlib.render_aov(ctx, scene, "mach_gouraud", "--shading", "gouraud")
    phong = figlib.render_aov(ctx, scene, "mach_phong", "--shading", "phong")
    flat = figlib.render_aov(ctx, scene, "mach_flat", "--shading", "flat")
    affine = figlib.render_aov(ctx, scene, "mach_affine", "--shading", "gouraud", "--interp", "affine",
                               renderer="raster")
    height, width = gouraud["R"].shape
    row = height // 2
    on = gouraud["objectID"][row] >= 0
    xs = np.arange(width)[on]
    # The facet edges this row crosses: where the flat render's colour jumps (the diagonal
    # inside each quad joins two triangles of one facet, with one normal: no jump there).
    flat_row = flat["R"][row]
    edges = [x + 0.5 for x in range(width - 1)
             if on[x] and on[x + 1] and abs(flat_row[x + 1] - flat_row[x]) > 1e-3]

    fig = plt.figure(figsize=(11, 6.4))
    grid = fig.add_gridspec(2, 2, width_ratios=(1, 1.6))
    ax_img = fig.add_subplot(grid[:, 0])
    marked = figlib.rgb(gouraud).copy()
    marked[row, :, :] = (1.0, 0.2, 0.2)
    figlib.show_image(ax_img, marked, f"Gouraud, row y = {row} in red")
    ax_i = fig.add_subplot(grid[0, 1])
    ax_d = fig.add_subplot(grid[1, 1], sharex=ax_i)
    styles = (("flat", flat, "tab:gray", ":"), ("Gouraud", gouraud, "tab:red", "-"),
              ("Gouraud, --interp affine", affine, "tab:orange", "--"), ("Phong", phong, "tab:blue", "--"))
    for label, aov, color, style in styles:
        intensity = aov["R"][row][on]  # a grey material under a white light: R = G = B
        ax_i.plot(xs + 0.5, intensity, style, color=color, label=label, lw=1.6)
        if label != "flat":  # flat's derivative is 0, with a jump of infinite slope at each edge
            ax_d.plot(xs[1:], np.diff(intensity), style, color=color, label=label, lw=1.6)
    for x in edges:
        for ax in (ax_i, ax_d):
            ax.axvline(x, color="black", lw=0.6, alpha=0.35)
    ax_i.set_ylabel("intensity (R channel, 0..1)")
    ax_i.set_title("intensity along the row; grey lines: the facets' edges")
    ax_i.legend(loc="upper right")
    ax_d.set_ylabel("dI/dx (per pixel)")
    ax_d.set_xlabel("x (pixel column)")
    ax_d.set_title("its derivative: jumps at the edges; Gouraud's drifts on a facet (perspective-"
                   "correct blend),\nconstant with --interp affine; Phong's jumps too", fontsize=10)
    ax_d.legend(loc="upper right")
    plt.setp(ax_i.get_xticklabels(), visible=False)
    fig.suptitle("Mach banding: scenes/mach_bands.json, an 8-sided matte cylinder", fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "07/mach_bands.png")


def main(ctx) -> None:
    specular_miss(ctx)
    mach_bands(ctx)
