"""Lecture 06, rasterization with colour and Gouraud interpolation: scenes/gouraud_sphere.json
under flat, Gouraud and Phong shading, and one triangle enlarged with the three colours its
vertex shader computed (read from `rayster raster --explain X,Y --json`)."""
from __future__ import annotations

import json

import numpy as np

import figlib
from figlib import plt

SCENE = figlib.SCENES / "gouraud_sphere.json"
PIXEL = (177, 93)  # the pixel the note explains: near the centroid of triangle 49


def three_modes(ctx) -> dict:
    renders = {}
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
    titles = {"flat": "flat: one colour per triangle",
              "gouraud": "gouraud: vertex colours smeared",
              "phong": "phong: lit at every pixel"}
    for ax, mode in zip(axes, ("flat", "gouraud", "phong")):
        renders[mode] = figlib.render_aov(ctx, SCENE, f"sphere_{mode}", "--shading", mode,
                                          renderer="raster")
        figlib.show_image(ax, figlib.rgb(renders[mode]), f"--shading {mode}\n{titles[mode]}")
    fig.suptitle("scenes/gouraud_sphere.json: 12 x 6 segments, a warm light on the left, a cool "
                 "one on the right", fontsize=12)
    ctx.save(fig, "06/three_modes.png")
    return renders


def one_triangle(ctx, renders: dict) -> None:
    explain = json.loads(ctx.rayster("raster", SCENE, "--shading", "gouraud", "--explain",
                                     f"{PIXEL[0]},{PIXEL[1]}", "--json"))
    winner = explain["triangles"][explain["winner"]]
    corners = np.array([v["window"][:2] for v in winner["vertices"]])  # image coordinates
    colors = [v["color"][:3] for v in explain["shading"]["vertices"]]
    weights = explain["shading"]["weights"]
    pixel_color = explain["shading"]["color"][:3]

    margin = 14
    x0, y0 = np.floor(corners.min(axis=0)).astype(int) - margin
    x1, y1 = np.ceil(corners.max(axis=0)).astype(int) + margin
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.4))
    for ax, mode in zip(axes, ("flat", "gouraud")):
        crop = figlib.rgb(renders[mode])[y0:y1, x0:x1]
        # Pixel (x, y) covers [x, x+1] x [y, y+1]: extent puts image coordinates on the axes.
        ax.imshow(np.clip(crop, 0, 1), extent=(x0, x1, y1, y0), interpolation="nearest")
        ax.plot(*np.vstack([corners, corners[:1]]).T, color="white", lw=1.2)
        ax.grid(False)
        ax.set_xlabel("x (image column)")
        ax.set_ylabel("y (image row)")
        if mode == "gouraud":
            for k, (corner, color) in enumerate(zip(corners, colors)):
                ax.scatter(*corner, s=160, color=np.clip(color, 0, 1), edgecolors="white", zorder=3)
                ax.annotate(f"v{k}: ({color[0]:.2f}, {color[1]:.2f}, {color[2]:.2f})", corner,
                            textcoords="offset points", xytext=(8, -14 if k == 1 else 8),
                            color="white", fontsize=10,
                            bbox=dict(boxstyle="round", fc="black", alpha=0.6))
            px, py = PIXEL[0] + 0.5, PIXEL[1] + 0.5
            ax.scatter(px, py, s=60, marker="s", color=np.clip(pixel_color, 0, 1), edgecolors="yellow",
                       zorder=3)
            ax.annotate(f"pixel {PIXEL[0]},{PIXEL[1]}: weights\n({weights[0]:.2f}, {weights[1]:.2f}, "
                        f"{weights[2]:.2f})", (px, py), textcoords="offset points", xytext=(10, 4),
                        color="yellow", fontsize=10, bbox=dict(boxstyle="round", fc="black", alpha=0.6))
            ax.set_title("gouraud: the three vertex colours, blended")
        else:
            ax.set_title("flat: the triangle lit once, at its centroid")
    fig.suptitle(f"Triangle {winner['prim']} of the ball (rayster raster ... --explain "
                 f"{PIXEL[0]},{PIXEL[1]})", fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "06/one_triangle.png")


def main(ctx) -> None:
    one_triangle(ctx, three_modes(ctx))
