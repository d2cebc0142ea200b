"""Lecture 02, warping space: scenes/warp_row.json seen from the side before the projective
transform (eye space: rays converge on the eye) and after it (NDC: rays parallel), both drawn
from the vertices the tool computes (`rayster info --geometry`), with the same fan of rays;
and, when `rayster raycast --warped` exists, its image and IDs against the perspective ray
caster's (`rayster compare A.exr B.exr`)."""
from __future__ import annotations

import json
import math

import numpy as np

import figlib
from figlib import plt

SCENE = figlib.SCENES / "warp_row.json"
COLUMN = 200  # the rays of this image column (through the middle box), as in lecture 01
ROWS = range(6, 240, 19)


def z_ndc(d, near, far):
    """glm::perspective's depth after the divide, for eye depth d (-1 at near, +1 at far)."""
    return (far + near) / (far - near) - 2 * far * near / ((far - near) * d)


def draw_objects(ax, geo, space, colors):
    for obj, color in zip(geo["objects"], colors):
        verts = obj["vertices"][space]
        for tri in obj["triangles"]:
            if any(verts[i] is None for i in tri):
                continue
            if space == "eye":
                pts = [(-verts[i][2], verts[i][1]) for i in tri]
            else:
                pts = [(verts[i][2], verts[i][1]) for i in tri]
            ax.fill(*zip(*pts), color=color, alpha=0.3, lw=1.0, ec=color)
        ax.fill([], [], color=color, alpha=0.6, label=obj["name"])


def main(ctx):
    geo = figlib.geometry(ctx, SCENE)
    cam = geo["camera"]
    near, far = cam["near"], cam["far"]
    w, h = geo["image"]["width"], geo["image"]["height"]
    tan_half = math.tan(math.radians(cam["fovy"]) / 2)
    colors = figlib.material_colors(SCENE)

    exr = ctx.scratch("perspective.exr")
    ctx.rayster("raycast", SCENE, "-o", ctx.scratch("perspective.png"), "--aov", exr, "-q")
    aov = figlib.read_image(exr)
    depth, ids = aov["Z"], aov["objectID"]

    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(12, 4.4), gridspec_kw={"width_ratios": [2.3, 1]})
    # Before: eye space.
    draw_objects(ax0, geo, "eye", colors)
    dmax = 13.0
    ax0.plot([0, dmax], [0, dmax * tan_half], "k--", lw=0.8, label="view volume")
    ax0.plot([0, dmax], [0, -dmax * tan_half], "k--", lw=0.8)
    ax0.axvline(near, color="0.3", lw=1.2)
    ax0.text(near + 0.1, -2.05, "near", fontsize=9)
    # After: NDC.
    draw_objects(ax1, geo, "ndc", colors)
    ax1.add_patch(plt.Rectangle((-1, -1), 2, 2, fill=False, ec="k", ls="--", lw=0.8))
    for row in ROWS:
        ndc_y = 1 - 2 * (row + 0.5) / h
        d = depth[row, COLUMN]
        hit = np.isfinite(d)
        color = colors[int(ids[row, COLUMN])] if hit else "0.6"
        style = dict(color=color, lw=0.9, ls="-" if hit else ":")
        d_end = d if hit else dmax
        ax0.plot([0, d_end], [0, ndc_y * tan_half * d_end], **style)
        z_end = z_ndc(d, near, far) if hit else 1.0
        ax1.plot([-1, z_end], [ndc_y, ndc_y], **style)
        if hit:
            ax0.plot([d], [ndc_y * tan_half * d], "o", color=color, ms=4, mec="k", mew=0.5)
            ax1.plot([z_end], [ndc_y], "o", color=color, ms=4, mec="k", mew=0.5)
    ax0.plot([0], [0], "k^", ms=9, label="eye")
    ax0.set(xlim=(-0.3, 12), ylim=(-2.2, 2.2), aspect="equal", xlabel="eye depth d = -z_eye",
            ylabel="y_eye",
            title="Before the warp: eye space\n(rays of one image column converge on the eye)")
    ax0.legend(loc="lower right", fontsize=8, ncol=2)
    ax1.set(xlim=(-1.25, 1.15), ylim=(-1.6, 1.6), aspect="equal",
            xlabel="z_ndc (depth after the divide)", ylabel="y_ndc",
            title="After the warp: NDC = clip / w\n(the same rays are parallel)")
    ctx.save(fig, "02/before_after.png")

    help_text = ctx.rayster("raycast", "--help")
    if "--warped" in help_text:
        warped_compare(ctx, exr)


def warped_compare(ctx, perspective_exr):
    """`rayster raycast --warped` (parallel rays in NDC) against the perspective ray caster and
    the rasterizer, with `rayster compare A.exr B.exr`'s verdicts in the titles."""
    warped_exr, warped_png = ctx.scratch("warped.exr"), ctx.scratch("warped.png")
    ctx.rayster("raycast", SCENE, "--warped", "-o", warped_png, "--aov", warped_exr, "-q")
    raster_exr, raster_png = ctx.scratch("raster.exr"), ctx.scratch("raster.png")
    ctx.rayster("raster", SCENE, "-o", raster_png, "--aov", raster_exr, "-q")

    def agreement(a, b, name):
        out = ctx.scratch(name)
        ctx.rayster("compare", a, b, "--out", out)  # exits non-zero (and fails here) on disagreement
        report = json.loads((out / "report.json").read_text())
        c = report["classes"]
        ties = sum(v for k, v in c.items() if k.endswith("_tie"))
        return f"{c['agree']} of {report['pixels']} agree, {ties} ties, {c['mismatch']} mismatches"

    vs_perspective = agreement(perspective_exr, warped_exr, "compare-perspective")
    vs_raster = agreement(warped_exr, raster_exr, "compare-raster")
    panels = [(ctx.scratch("perspective.png"), "raycast: perspective rays from the eye", ""),
              (warped_png, "raycast --warped: parallel rays in NDC", f"against the perspective rays:\n{vs_perspective}"),
              (raster_png, "raster: z-buffer", f"against --warped:\n{vs_raster}")]
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6))
    for ax, (png, title, verdict) in zip(axes, panels):
        ax.imshow(figlib.read_rgb(png), interpolation="nearest")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel(verdict, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.grid(False)
    fig.tight_layout()
    ctx.save(fig, "02/warped_compare.png")
