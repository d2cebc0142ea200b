"""Lecture 01, ray casting: a side view of the real camera of scenes/warp_row.json, its image
plane and a fan of rays through pixel centres of one image column, each ending at the nearest
hit the ray caster found (the Z AOV); and the render with that column and the explained pixel."""
from __future__ import annotations

import math

import numpy as np

import figlib
from figlib import plt

SCENE = figlib.SCENES / "warp_row.json"
COLUMN = 200          # the image column whose rays are drawn (through the middle box)
ROWS = range(6, 240, 19)  # the rays drawn: every 19th pixel row
EXPLAIN = (200, 130)  # the pixel the note explains (on the middle box)


def slice_segments(eye_vertices, triangles, k):
    """Cuts each triangle with the plane x_eye = k * d (d = -z_eye, the plane holding the rays of
    one image column); returns the segments as ((d0, y0), (d1, y1))."""
    segments = []
    for tri in triangles:
        p = [eye_vertices[i] for i in tri]
        s = [v[0] - k * (-v[2]) for v in p]
        points = []
        for a in range(3):
            b = (a + 1) % 3
            if (s[a] > 0) != (s[b] > 0):
                t = s[a] / (s[a] - s[b])
                q = [p[a][c] + t * (p[b][c] - p[a][c]) for c in range(3)]
                points.append((-q[2], q[1]))
        if len(points) == 2:
            segments.append(points)
    return segments


def main(ctx):
    geo = figlib.geometry(ctx, SCENE)
    cam = geo["camera"]
    w, h = geo["image"]["width"], geo["image"]["height"]
    tan_half = math.tan(math.radians(cam["fovy"]) / 2)
    aspect = w / h
    colors = figlib.material_colors(SCENE)

    exr = ctx.scratch("warp_row.exr")
    png = ctx.scratch("warp_row.png")
    ctx.rayster("raycast", SCENE, "-o", png, "--aov", exr, "-q")
    aov = figlib.read_image(exr)
    depth, ids = aov["Z"], aov["objectID"]

    # --- the side view -------------------------------------------------------------------------
    fig, ax = plt.subplots(figsize=(9, 4.2))
    k = (2 * (COLUMN + 0.5) / w - 1) * tan_half * aspect
    for obj, color in zip(geo["objects"], colors):
        eye = obj["vertices"]["eye"]
        for tri in obj["triangles"]:  # the whole object, seen from the side, pale
            pts = [(-eye[i][2], eye[i][1]) for i in tri]
            ax.fill(*zip(*pts), color=color, alpha=0.06, lw=0)
        segments = list(slice_segments(eye, obj["triangles"], k))  # what the column's rays can hit
        for (a, b) in segments:
            ax.plot([a[0], b[0]], [a[1], b[1]], color=color, lw=2.2, solid_capstyle="round")
        if segments:  # the legend lists only what is drawn
            ax.plot([], [], color=color, lw=2.2, label=f"{obj['name']} (its cut by the rays' plane)")
    far, near = cam["far"], cam["near"]
    dmax = 12.5
    ax.plot([0, dmax], [0, dmax * tan_half], "k--", lw=0.8)
    ax.plot([0, dmax], [0, -dmax * tan_half], "k--", lw=0.8, label="view frustum (fovy)")
    ax.axvline(near, color="0.3", lw=1.5)
    ax.text(near + 0.1, -2.45, f"image plane = near plane (d = {near:g})", fontsize=9, va="bottom")
    misses = 0
    for row in ROWS:
        ndc_y = 1 - 2 * (row + 0.5) / h
        d = depth[row, COLUMN]
        hit = np.isfinite(d)
        misses += not hit
        d_end = d if hit else dmax
        color = colors[int(ids[row, COLUMN])] if hit else "0.6"
        ax.plot([0, d_end], [0, ndc_y * tan_half * d_end], color=color, lw=0.9, ls="-" if hit else ":")
        ax.plot([near], [ndc_y * tan_half * near], "k.", ms=4)
        if hit:
            ax.plot([d], [ndc_y * tan_half * d], "o", color=color, ms=5, mec="k", mew=0.6)
    ax.fill([], [], color="0.5", alpha=0.15, lw=0, label="pale: every object seen from the side")
    ax.plot([0], [0], "k^", ms=9, label="eye (COP), C")
    ax.plot([], [], "k.", label="pixel centres P_ij")
    ax.plot([], [], "o", color="w", mec="k", label="nearest hit")
    if misses:
        ax.plot([], [], ":", color="0.6", label="ray that hits nothing")
    ax.set_xlim(-0.3, dmax)
    ax.set_ylim(-2.6, 2.6)
    ax.set_aspect("equal")
    ax.set_xlabel("eye depth d = -z_eye  (= ray parameter t)")
    ax.set_ylabel("y_eye")
    ax.set_title(f"Side view of scenes/warp_row.json's camera: rays through the pixel centres of column {COLUMN}"
                 f" (every {ROWS.step}th row)", fontsize=11)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9)
    ctx.save(fig, "01/side_view.png")

    # --- the render, with the column and the explained pixel --------------------------------------
    img = figlib.read_rgb(png)
    fig, ax = plt.subplots(figsize=(4.6, 3.6))
    ax.imshow(img, extent=(0, w, h, 0), interpolation="nearest")
    ax.axvline(COLUMN + 0.5, color="w", lw=0.6, alpha=0.7)
    for row in ROWS:
        ax.plot([COLUMN + 0.5], [row + 0.5], "w.", ms=3)
    ax.plot([EXPLAIN[0] + 0.5], [EXPLAIN[1] + 0.5], "o", mfc="none", mec="yellow", ms=10, mew=1.5)
    ax.annotate(f"--explain {EXPLAIN[0]},{EXPLAIN[1]}", (EXPLAIN[0], EXPLAIN[1]),
                xytext=(EXPLAIN[0] - 60, EXPLAIN[1] + 85), color="yellow", fontsize=9, bbox=dict(fc="black", alpha=0.6, lw=0),
                arrowprops=dict(arrowstyle="->", color="yellow"))
    ax.set_xlabel("image x (column)")
    ax.set_ylabel("image y (row, from the top)")
    ax.grid(False)
    ax.set_title("rayster raycast scenes/warp_row.json", fontsize=10)
    ctx.save(fig, "01/render.png")
