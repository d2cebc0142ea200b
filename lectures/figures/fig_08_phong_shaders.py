"""Lecture 08, Phong interpolation and the programmable pipeline: scenes/gouraud_phong.json
under the two shader programs (gouraud: light per vertex, phong: light per fragment), the
difference map, and which lighting terms the difference comes from (`--terms`)."""
from __future__ import annotations

import numpy as np

import figlib
from figlib import plt

SCENE = figlib.SCENES / "gouraud_phong.json"


def layer_sum(terms: dict, kind: str) -> np.ndarray:
    """The sum over lights of one kind of term ('diffuse', 'specular', 'ambient'), HxWx3."""
    keys = [k for k in terms if k.startswith("light") and k.endswith("_" + kind)]
    return sum(terms[k] for k in keys)


def main(ctx) -> None:
    gouraud = figlib.render_terms(ctx, SCENE, "gp_gouraud", "--shading", "gouraud")
    phong = figlib.render_terms(ctx, SCENE, "gp_phong", "--shading", "phong")
    mask = phong["mask"]

    diff = np.max(np.abs(gouraud["color"] - phong["color"]), axis=2) * 255.0
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    figlib.show_image(axes[0], gouraud["color"], "--shading gouraud (lit per vertex)")
    figlib.show_image(axes[1], phong["color"], "--shading phong (lit per fragment)")
    figlib.show_heat(fig, axes[2], diff, "|Gouraud - Phong|",
                     "max over R, G, B (8-bit levels)", mask=mask)
    fig.suptitle(f"Same scene, same lighting code, two shader programs: largest difference "
                 f"{diff[mask].max():.0f}/255", fontsize=12)
    ctx.save(fig, "08/gouraud_vs_phong.png")

    # Where does the difference come from? The terms, unclamped, before the clamp.
    fig, axes = plt.subplots(1, 2, figsize=(9.5, 3.6))
    parts = (("diffuse", "diffuse, all lights"), ("specular", "specular, all lights"))
    top = max(float(np.max(np.abs(layer_sum(gouraud, k) - layer_sum(phong, k)))) for k, _ in parts)
    for ax, (kind, label) in zip(axes, parts):
        d = np.max(np.abs(layer_sum(gouraud, kind) - layer_sum(phong, kind)), axis=2)
        figlib.show_heat(fig, ax, d, f"{label}: max {d[mask].max():.3f}", "|Gouraud - Phong| (0..1)",
                         vmax=top, mask=mask)
    fig.suptitle("The difference term by term (rayster raycast --terms):\n"
                 "the specular term, the most sharply varying one, differs most", fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "08/difference_by_term.png")
