"""Lecture 03, the 3D geometry pipeline: one vertex of scenes/warp_row.json (near_box, vertex
19: the top right front corner) shown in world, eye, NDC and window space, each panel drawn
from the coordinates `rayster info --geometry` / `--vertex` print."""
from __future__ import annotations

import json
import math

import figlib
from figlib import plt

SCENE = figlib.SCENES / "warp_row.json"
OBJECT, VERTEX = "near_box", 19


def outline(ax, obj, space, ix, iy, color, sign=(1, 1)):
    verts = obj["vertices"][space]
    for tri in obj["triangles"]:
        if any(verts[i] is None for i in tri):
            continue
        pts = [(sign[0] * verts[i][ix], sign[1] * verts[i][iy]) for i in tri]
        ax.fill(*zip(*pts), color=color, alpha=0.25, lw=0.6, ec=color)


def main(ctx):
    geo = figlib.geometry(ctx, SCENE)
    v = json.loads(ctx.rayster("info", SCENE, "--vertex", f"{OBJECT}:{VERTEX}", "--json"))
    cam = geo["camera"]
    w, h = geo["image"]["width"], geo["image"]["height"]
    colors = figlib.material_colors(SCENE)
    png = ctx.scratch("render.png")
    ctx.rayster("raster", SCENE, "-o", png, "-q")

    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    (a_world, a_eye), (a_ndc, a_win) = axes
    mark = dict(marker="*", color="gold", ms=16, mec="k", mew=1.0, ls="none")

    # World, seen from above (x right, z towards the viewer of the plot's bottom).
    for obj, color in zip(geo["objects"], colors):
        outline(a_world, obj, "world", 0, 2, color)
    eye, center = cam["eye"], cam["center"]
    a_world.plot([eye[0]], [eye[2]], "k^", ms=9)
    a_world.annotate("eye", (eye[0], eye[2]), xytext=(6, -4), textcoords="offset points")
    a_world.annotate("", (center[0], center[2]), (eye[0], eye[2]),
                     arrowprops=dict(arrowstyle="->", color="k"))
    a_world.plot([v["world"][0]], [v["world"][2]], **mark)
    a_world.set(xlim=(-5.5, 5.5), ylim=(7, -5.5), aspect="equal", xlabel="x_world",
                ylabel="z_world", title="world space, from above\n(model matrix applied)")

    # Eye space, from the side.
    tan_half = math.tan(math.radians(cam["fovy"]) / 2)
    for obj, color in zip(geo["objects"], colors):
        outline(a_eye, obj, "eye", 2, 1, color, sign=(-1, 1))
    a_eye.plot([0, 13], [0, 13 * tan_half], "k--", lw=0.8)
    a_eye.plot([0, 13], [0, -13 * tan_half], "k--", lw=0.8)
    a_eye.plot([0], [0], "k^", ms=9)
    a_eye.plot([-v["eye"][2]], [v["eye"][1]], **mark)
    a_eye.set(xlim=(-0.3, 13), ylim=(-3, 3), aspect="equal", xlabel="eye depth d = -z_eye",
              ylabel="y_eye",
              title="eye space, from the side\n(view matrix: the eye at the origin, looking down -z)")

    # NDC, seen from the front (what the image will show).
    for obj, color in zip(geo["objects"], colors):
        outline(a_ndc, obj, "ndc", 0, 1, color)
    a_ndc.add_patch(plt.Rectangle((-1, -1), 2, 2, fill=False, ec="k", ls="--"))
    a_ndc.plot([v["ndc"][0]], [v["ndc"][1]], **mark)
    a_ndc.set(xlim=(-1.3, 1.3), ylim=(-1.3, 1.3), aspect="equal", xlabel="x_ndc", ylabel="y_ndc",
              title=f"NDC = clip / w, from the front\n(z_ndc of the star = {v['ndc'][2]:.4f})")

    # Window: the rendered image, y down.
    a_win.imshow(figlib.read_rgb(png), extent=(0, w, h, 0), interpolation="nearest")
    a_win.plot([v["window"][0]], [v["window"][1]], **mark)
    a_win.set_xlabel("window x (pixels)")
    a_win.set_ylabel("window y (pixels, from the top)")
    a_win.grid(False)
    a_win.set_title(f"window = viewport(NDC): ({v['window'][0]:.1f}, {v['window'][1]:.1f}),"
                    f" depth {v['window'][2]:.4f}")
    fig.suptitle(f'{OBJECT}, vertex {VERTEX}: rayster info scenes/warp_row.json --vertex {OBJECT}:{VERTEX}',
                 fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "03/vertex_spaces.png")
