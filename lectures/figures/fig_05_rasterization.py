"""Lecture 05, rasterization: the z-buffer of scenes/warp_row.json filling triangle by
triangle, from `rayster raster --steps DIR --every 1` (colour and depth buffer after each
triangle), six frames assembled into a strip."""
from __future__ import annotations

import matplotlib as mpl
import numpy as np

import figlib
from figlib import plt

SCENE = figlib.SCENES / "warp_row.json"
# Frames (= triangles drawn so far) shown: the floor, the near box's faces one by one, the
# middle box (drawn behind the near box: the depth test rejects what is hidden), the far box.
FRAMES = [2, 4, 10, 14, 26, 38]
LABELS = {2: "floor (2 triangles)", 4: "near_box's right side:\na back face, passes",
          10: "its bottom, in the floor's\nplane: z-fighting", 14: "its back side:\nfails everywhere",
          26: "+ middle_box (12)", 38: "+ far_box, partly\nbehind middle_box"}


def main(ctx):
    steps = ctx.scratch("steps")
    ctx.rayster("raster", SCENE, "-o", ctx.scratch("final.png"), "--steps", steps, "--every", "1", "-q")
    frames = sorted(steps.glob("color_*.png"))
    if len(frames) != FRAMES[-1]:
        raise RuntimeError(f"expected {FRAMES[-1]} step frames (one per triangle), got {len(frames)}")
    fig, axes = plt.subplots(3, len(FRAMES), figsize=(2.1 * len(FRAMES), 5.6))
    for col, k in enumerate(FRAMES):
        color = figlib.read_rgb(steps / f"color_{k:04d}.png")
        # The depth frame has the image on top and a scale bar under it: keep the image part
        # (the strip is too small for the bar's labels; the note explains the colours).
        depth = figlib.read_rgb(steps / f"depth_{k:04d}.png")[: color.shape[0]]
        mask = figlib.read_rgb(steps / f"mask_{k:04d}.png")
        for row, img in enumerate((color, mask, depth)):
            ax = axes[row, col]
            ax.imshow(img, interpolation="antialiased")
            ax.set_xticks([])
            ax.set_yticks([])
            ax.grid(False)
        axes[0, col].set_title(f"frame {k}: {LABELS[k]}", fontsize=8)
    axes[0, 0].set_ylabel("framebuffer", fontsize=9)
    axes[1, 0].set_ylabel("just drawn (yellow), its\nfragments: green pass, red fail", fontsize=8)
    axes[2, 0].set_ylabel("z-buffer, eye depth\n(bright = near)", fontsize=9)
    fig.suptitle("rayster raster scenes/warp_row.json --steps out/steps --every 1", fontsize=11)
    fig.tight_layout(rect=(0, 0, 0.93, 1))
    # The depth frames' colour scale (raster/steps.cpp): viridis over the eye depths visible in
    # the final image, bright at the nearest; dark grey where nothing was drawn.
    z = figlib.render_aov(ctx, SCENE, "final_aov", renderer="raster")["Z"]
    visible = z[np.isfinite(z)]
    near, far = float(visible.min()), float(visible.max())
    bar_axes = fig.add_axes((0.94, 0.06, 0.012, 0.26))
    bar = fig.colorbar(mpl.cm.ScalarMappable(norm=mpl.colors.Normalize(near, far),
                                             cmap="viridis_r"), cax=bar_axes)
    bar.set_label("eye depth", fontsize=8)
    bar.ax.tick_params(labelsize=7)
    bar.ax.invert_yaxis()  # near at the top, as "bright = near" reads
    ctx.save(fig, "05/zbuffer_strip.png")
