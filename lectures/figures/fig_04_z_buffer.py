"""Lecture 04, the z-buffer: depth precision. scenes/zfight.json (a red stripe 0.005 above a
floor) rendered with the near plane moved towards 0, the window depth curve z(d) for those near
planes, and the z-buffer's own values for the two surfaces along the centre column, read from
`rayster raster --explain X,Y --json` (the z-buffer float each triangle's fragment tests)."""
from __future__ import annotations

import json

import numpy as np

import figlib
from figlib import plt

SCENE = figlib.SCENES / "zfight.json"
NEARS = [0.5, 1e-4, 1e-5]           # the scene's own near first
COLUMN = 160
ULP = 2.0 ** -24                    # spacing of float values in [0.5, 1): the z-buffer's resolution there
NEAR_COLORS = {0.5: "tab:green", 1e-4: "tab:orange", 1e-5: "tab:red"}


def window_depth(d, near, far):
    """glm::perspective + viewport: depth in [0, 1] for eye depth d."""
    z_ndc = (far + near) / (far - near) - 2 * far * near / ((far - near) * d)
    return 0.5 * z_ndc + 0.5


def main(ctx):
    far = figlib.load_scene_json(SCENE)["camera"]["far"]
    scenes = {n: (SCENE if n == NEARS[0] else figlib.scene_variant(ctx, SCENE, f"zfight-near-{n:g}.json", near=n))
              for n in NEARS}

    # --- renders -------------------------------------------------------------------------------
    images = []
    for n in NEARS:
        png = ctx.scratch(f"raster-{n:g}.png")
        ctx.rayster("raster", scenes[n], "-o", png, "-q")
        images.append((figlib.read_rgb(png), f"raster, near = {n:g}"))
    png = ctx.scratch(f"raycast-{NEARS[-1]:g}.png")
    ctx.rayster("raycast", scenes[NEARS[-1]], "-o", png, "-q")
    images.append((figlib.read_rgb(png), f"raycast, near = {NEARS[-1]:g}"))
    fig, axes = plt.subplots(2, 2, figsize=(7.4, 5.9))
    for ax, (img, title) in zip(axes.flat, images):
        ax.imshow(img, interpolation="nearest")
        ax.set_title(title, fontsize=11)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.grid(False)
    fig.suptitle("scenes/zfight.json: a stripe 0.005 above the floor, far = 200", fontsize=11)
    fig.tight_layout()
    ctx.save(fig, "04/near_sweep.png")

    # --- the z-buffer's values along the centre column -------------------------------------------
    exr = ctx.scratch("near-0.5.exr")
    ctx.rayster("raycast", SCENE, "-o", ctx.scratch("ids.png"), "--aov", exr, "-q")
    ids = figlib.read_image(exr)["objectID"][:, COLUMN]
    stripe_rows = np.flatnonzero(ids == 1)
    rows = np.unique(np.geomspace(stripe_rows.min() + 1, stripe_rows.max() + 1, 9).astype(int) - 1)
    measured = {}
    for n in NEARS:
        points = []
        for row in rows:
            doc = json.loads(ctx.rayster("raster", scenes[n], "--explain", f"{COLUMN},{row}", "--json",
                                         "--threads", "1"))
            z, d = {}, {}
            for tri in doc["triangles"]:
                for piece in tri["pieces"]:
                    if piece.get("covered"):
                        z[tri["object_name"]] = piece["zbuffer_depth"]
                        d[tri["object_name"]] = piece["eye_depth"]
            if "floor" in z and "stripe" in z:
                points.append((d["stripe"], (z["floor"] - z["stripe"]) / ULP))
        measured[n] = np.array(points)

    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(11, 4.3))
    d = np.geomspace(1e-5, far, 2000)
    for n in NEARS:
        dd = d[d >= n]
        ax0.plot(dd, window_depth(dd, n, far), color=NEAR_COLORS[n], label=f"near = {n:g}" + (" (the scene)" if n == NEARS[0] else ""))
    ax0.set_xscale("log")
    ax0.set_xlabel("eye depth d (log scale)")
    ax0.set_ylabel("window depth z in [0, 1] (what the z-buffer stores)")
    ax0.set_title(f"window depth (1 + A + B / d) / 2, far = {far:g}: a small\nnear plane crowds every distant depth just below 1")
    ax0.legend(loc="lower right")

    for n in NEARS:
        pts = measured[n]
        if len(pts) == 0:
            continue
        gap = pts[:, 1]
        ok = gap > 0
        ax1.plot(pts[ok, 0], gap[ok], "o-", color=NEAR_COLORS[n], label=f"near = {n:g}" + (" (the scene)" if n == NEARS[0] else ""))
        if np.any(~ok):
            ax1.plot(pts[~ok, 0], np.full(np.sum(~ok), 0.5), "x", color=NEAR_COLORS[n], ms=9, mew=2)
    ax1.axhline(1, color="k", lw=0.8, ls="--")
    ax1.plot([], [], "kx", ms=8, mew=2, label="0 or less: the floor wins")
    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_ylim(0.3, 3e5)
    ax1.set_xlabel("eye depth d of the stripe at the pixel (log scale)")
    ax1.set_ylabel("z_floor - z_stripe  in units of 2^-24")
    ax1.set_title(f"The z-buffer's values, column {COLUMN}: how many float\nsteps separate stripe and floor")
    ax1.legend(loc="upper right", fontsize=9)
    fig.tight_layout()
    ctx.save(fig, "04/depth_values.png")
