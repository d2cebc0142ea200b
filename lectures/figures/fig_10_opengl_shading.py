"""Lecture 10, the OpenGL shading model: the seed's glMaterial/glLight block
(scenes/seed_block.json) split into its terms (`--terms`), sweeps of the attenuation
coefficients and of the spot cutoff and exponent (variants of scenes/spotlight_floor.json),
a directional light beside a positional one (scenes/light_kinds.json) and light frames, world
against eye (scenes/light_frames.json seen from two cameras)."""
from __future__ import annotations

import numpy as np

import figlib
from figlib import plt


def brighten(term: np.ndarray) -> tuple[np.ndarray, float]:
    """A term scaled so its brightest channel is 1 (dark terms stay visible), and the factor."""
    top = float(term.max())
    factor = 1.0 / top if top > 1e-6 else 1.0
    return term * factor, factor


PIXEL = (184, 96)  # where N = H for the seed's light (1, 1, 1) and the viewer at infinity


def seed_terms(ctx) -> None:
    t = figlib.render_terms(ctx, figlib.SCENES / "seed_block.json", "seed_terms")
    panels = (("emission", "emission k_e"), ("global_ambient", "global ambient k_a I_La"),
              ("light0_ambient", "light 0 ambient k_a I_La,0"),
              ("light0_diffuse", "light 0 diffuse k_d I_Ld,0 (N.L)"),
              ("light0_specular", "light 0 specular k_s I_Ls,0 (N.H)^50"))
    fig, axes = plt.subplots(2, 3, figsize=(11, 7.0))
    # One gain for the three constant terms, another for the two that follow the light, so
    # that panels of a group compare: light 0's ambient is visibly half the global one.
    groups = ((0, 1, 2), (3, 4))
    gains = {}
    for group in groups:
        _, factor = brighten(np.maximum.reduce([t[panels[i][0]] for i in group]))
        gains.update({i: factor for i in group})
    for i, (ax, (key, label)) in enumerate(zip(axes.flat, panels)):
        peak = t[key].max(axis=(0, 1))
        same = "emission and both ambients" if i < 3 else "diffuse and specular"
        figlib.show_image(ax, np.clip(t[key] * gains[i], 0, 1),
                          f"{label}\nmax ({peak[0]:.3g}, {peak[1]:.3g}, {peak[2]:.3g}), shown "
                          f"x{gains[i]:.1f}\n(one gain for {same})", fontsize=10)
    ratio = t["light0_ambient"][t["mask"]].max() / t["global_ambient"][t["mask"]].max()
    if abs(ratio - 0.5) > 1e-3:
        raise RuntimeError(f"light 0's ambient is {ratio} of the global one, the note says half")
    total = sum(t[key] for key, _ in panels)
    err = float(np.abs(np.clip(total, 0, 1) - t["color"]).max())
    if err > 1e-5:
        raise RuntimeError(f"the seed's terms do not add up to the render (off by {err})")
    figlib.show_image(axes.flat[5], t["color"], "the sum, clamped: the render\n(shown as is)",
                      fontsize=10)
    fig.suptitle("scenes/seed_block.json, the seed's exact glMaterial / glLight block, term by term "
                 "(rayster raycast --terms)", fontsize=12)
    fig.tight_layout(h_pad=2.0)
    ctx.save(fig, "10/seed_terms.png")

    # One pixel's terms as stacked bars: the same numbers `--explain` prints.
    h, w = t["mask"].shape
    x, y = PIXEL  # on the sphere, in the highlight
    fig, ax = plt.subplots(figsize=(7, 3.6))
    bottom = np.zeros(3)
    colors = ("tab:olive", "tab:gray", "tab:purple", "tab:green", "tab:orange")
    for (key, label), color in zip(panels, colors):
        value = t[key][y, x]
        ax.bar(["R", "G", "B"], value, bottom=bottom, color=color, label=label)
        bottom += value
    ax.set_ylabel("contribution (0..1, before the clamp)")
    ax.set_xlabel("colour channel")
    ax.set_title(f"pixel ({x}, {y}): rayster raycast scenes/seed_block.json --explain {x},{y}")
    ax.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.02, 0.5))
    ctx.save(fig, "10/seed_pixel_terms.png")


SPOT = figlib.SCENES / "spotlight_floor.json"


def sweep(ctx, name: str, settings, titles, edit_light, plot) -> None:
    """Renders one variant of spotlight_floor.json per setting, in a row, then plot(ax)."""
    n = len(settings)
    fig = plt.figure(figsize=(3.1 * n + 3.6, 3.4))
    grid = fig.add_gridspec(1, n + 1, width_ratios=[1] * n + [1.25])
    for i, (setting, title) in enumerate(zip(settings, titles)):
        def edit(scene, s=setting):
            edit_light(scene["lights"][0], s)
        scene = figlib.edited_scene(ctx, SPOT, f"{name}_{i}", edit)
        aov = figlib.render_aov(ctx, scene, f"{name}_{i}", "--size", "240x180")
        figlib.show_image(fig.add_subplot(grid[0, i]), figlib.rgb(aov), title, fontsize=10)
    plot(fig.add_subplot(grid[0, n]))
    fig.tight_layout()
    ctx.save(fig, f"10/{name}.png")


def attenuation_sweep(ctx) -> None:
    settings = ((1, 0, 0), (1, 0.5, 0), (1, 0, 0.25), (1, 0.5, 0.25))
    titles = [f"a={a:g} b={b:g} c={c:g}" for a, b, c in settings]
    titles[-1] += "\n(the seed's a0, b0, c0)"

    def edit(light, s):
        light["constant_attenuation"], light["linear_attenuation"], light["quadratic_attenuation"] = s
        light["spot_cutoff"] = 180  # no cone: attenuation alone

    def plot(ax):
        r = np.linspace(0, 5, 200)
        for (a, b, c), title in zip(settings, titles):
            ax.plot(r, 1 / (a + b * r + c * r * r), label=title.split("\n")[0])
        ax.axvline(2.6, color="black", lw=0.8, ls=":")
        ax.text(2.65, 0.9, "floor below\nthe light", fontsize=9)
        ax.set_xlabel("distance r to the light")
        ax.set_ylabel("1 / (a + b r + c r^2)")
        ax.set_title("attenuation")
        ax.legend(fontsize=8)

    sweep(ctx, "attenuation_sweep", settings, titles, edit, plot)


def plot_spot_factor(ax, curves, title: str) -> None:
    """The spot factor c^e against the angle from the axis, one curve per (cutoff, e, label)."""
    angle = np.linspace(0, 90, 361)
    for cutoff, exponent, label in curves:
        ax.plot(angle, np.where(angle <= cutoff, np.cos(np.radians(angle)) ** exponent, 0.0),
                label=label)
    ax.set(xlabel="angle from the spot axis (degrees)", ylabel="spot factor c^e", title=title)
    ax.legend(fontsize=8)


def spot_sweeps(ctx) -> None:
    cutoffs = (15, 30, 45, 60)

    def edit_cutoff(light, cutoff):
        light["spot_cutoff"], light["spot_exponent"] = cutoff, 2
        light["linear_attenuation"], light["quadratic_attenuation"] = 0.5, 0  # a gentle falloff

    sweep(ctx, "spot_cutoff_sweep", cutoffs, [f"spot_cutoff {c}, exponent 2" for c in cutoffs],
          edit_cutoff,
          lambda ax: plot_spot_factor(ax, [(c, 2, f"cutoff {c}") for c in cutoffs], "exponent 2"))

    exponents = (0, 2, 10, 50)

    def edit_exponent(light, exponent):
        light["spot_cutoff"], light["spot_exponent"] = 40, exponent
        light["linear_attenuation"], light["quadratic_attenuation"] = 0.5, 0

    # Cutoff 40: the cone's edge lies on the visible floor (at 60 it is outside the image).
    sweep(ctx, "spot_exponent_sweep", exponents, [f"spot_exponent {e}, cutoff 40" for e in exponents],
          edit_exponent,
          lambda ax: plot_spot_factor(ax, [(40, e, f"exponent {e}") for e in exponents], "cutoff 40"))


def light_kinds(ctx) -> None:
    t = figlib.render_terms(ctx, figlib.SCENES / "light_kinds.json", "light_kinds")
    directional = t["light0_ambient"] + t["light0_diffuse"] + t["light0_specular"]
    positional = t["light1_ambient"] + t["light1_diffuse"] + t["light1_specular"]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
    figlib.show_image(axes[0], directional, "light 0: directional (w = 0)\nsame direction and strength everywhere")
    figlib.show_image(axes[1], positional, "light 1: positional (w = 1)\ndirection and distance vary")
    figlib.show_image(axes[2], t["color"], "both, with emission and ambient:\nthe render")
    fig.suptitle("scenes/light_kinds.json: each light's terms (diffuse + specular + ambient) from "
                 "rayster raycast --terms", fontsize=12)
    ctx.save(fig, "10/directional_vs_positional.png")


def light_frames(ctx) -> None:
    base = figlib.SCENES / "light_frames.json"
    cameras = (("camera in front", [0, 1.2, 3.2]), ("camera moved to the left", [-2.8, 1.2, 1.6]))
    fig, axes = plt.subplots(2, 3, figsize=(11, 5.8))
    for row, (label, eye) in enumerate(cameras):
        def edit(scene, e=eye):
            scene["camera"]["eye"] = e
        scene = figlib.edited_scene(ctx, base, f"frames_{row}", edit)
        t = figlib.render_terms(ctx, scene, f"frames_{row}")
        world = t["light0_diffuse"] + t["light0_specular"]
        eye_light = t["light1_diffuse"] + t["light1_specular"]
        figlib.show_image(axes[row, 0], t["color"], f"{label}: the render", fontsize=10)
        figlib.show_image(axes[row, 1], world, "light 0, \"frame\": \"world\"", fontsize=10)
        figlib.show_image(axes[row, 2], eye_light, "light 1, \"frame\": \"eye\" (headlight)", fontsize=10)
    fig.suptitle("scenes/light_frames.json from two cameras: the world light (warm) stays on the "
                 "spout's side,\nthe eye light (cool) moves with the camera and lights whatever it sees",
                 fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "10/light_frames.png")


def local_viewer(ctx) -> None:
    """GL_LIGHT_MODEL_LOCAL_VIEWER: scenes/specular_miss.json (true) against a copy with false."""
    base = figlib.SCENES / "specular_miss.json"
    images = []
    for flag in (True, False):
        def edit(scene, f=flag):
            scene["light_model"]["local_viewer"] = f
        scene = figlib.edited_scene(ctx, base, f"local_viewer_{flag}", edit)
        images.append(figlib.rgb(figlib.render_aov(ctx, scene, f"local_viewer_{flag}")))
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    figlib.show_image(axes[0], images[0], "local_viewer true: V = normalize(-v_e)\n(the seed's V; "
                      "scenes/specular_miss.json)", fontsize=10)
    figlib.show_image(axes[1], images[1], "local_viewer false (GL's default): V = (0, 0, 1)\n"
                      "the same V at every point", fontsize=10)
    diff = np.abs(images[0] - images[1]).max(axis=2)
    figlib.show_heat(fig, axes[2], diff, "|difference|", "max over R, G, B")
    fig.suptitle("GL_LIGHT_MODEL_LOCAL_VIEWER on a shiny floor: where the highlight is", fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "10/local_viewer.png")


def two_side(ctx) -> None:
    """GL_LIGHT_MODEL_TWO_SIDE: an open cylinder (mach_bands.json without caps, seen from
    above), its inside being back faces, with two_side false and true."""
    base = figlib.SCENES / "mach_bands.json"
    images = []
    for flag in (False, True):
        def edit(scene, f=flag):
            scene["light_model"]["two_side"] = f
            scene["camera"]["eye"] = [0, 3.2, 3.2]
            scene["lights"][0]["position"] = [-1, 1.5, 0.8, 0]
            scene["objects"][0]["shape"].update({"caps": False, "slices": 32})
        scene = figlib.edited_scene(ctx, base, f"two_side_{flag}", edit)
        images.append(figlib.rgb(figlib.render_aov(ctx, scene, f"two_side_{flag}")))
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
    figlib.show_image(axes[0], images[0], "two_side false (GL's default): the inside (back\n"
                      "faces) lit with the outside's normal", fontsize=10)
    figlib.show_image(axes[1], images[1], "two_side true: back faces lit with -N\n"
                      "(Rayster: the same material on both sides)", fontsize=10)
    fig.suptitle("GL_LIGHT_MODEL_TWO_SIDE: an open cylinder from above, light from the upper left",
                 fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    ctx.save(fig, "10/two_side.png")


def gl_spot_directional(ctx) -> None:
    """The seed's block through real OpenGL: `rayster gl --spot-on-directional` applies the
    45-degree cone to the directional light 0, as OpenGL does; the toolkit ignores it."""
    scene = figlib.SCENES / "seed_block.json"
    raster = figlib.render_aov(ctx, scene, "gl_spot_raster", "--shading", "gouraud", renderer="raster")
    gl = figlib.render_aov(ctx, scene, "gl_spot_gl", "--shading", "gouraud", renderer="gl")
    spot = figlib.render_aov(ctx, scene, "gl_spot_spot", "--shading", "gouraud",
                             "--spot-on-directional", renderer="gl")
    mask = raster["objectID"] >= 0
    base = np.array([0.1 + 0.02, 0.15 + 0.03, 0.05 + 0.02])  # emission + global ambient (the seed's)
    light0 = figlib.rgb(raster) - base
    ratio = np.where(mask & (light0[..., 0] > 0.05),
                     (figlib.rgb(spot)[..., 0] - base[0]) / np.maximum(light0[..., 0], 1e-6), np.nan)
    expected = (2 / np.sqrt(6)) ** 2
    measured = float(np.nanmedian(ratio))
    if abs(measured - expected) > 0.005:
        raise RuntimeError(f"GL's spot factor on light 0 is {measured}, the note says {expected:.3f}")
    if float(np.abs(figlib.rgb(gl) - figlib.rgb(raster))[mask].max()) > 4 / 255:
        raise RuntimeError("rayster gl without --spot-on-directional disagrees with the rasterizer")
    fig, axes = plt.subplots(1, 4, figsize=(15, 3.6))
    figlib.show_image(axes[0], figlib.rgb(raster), "rayster raster --shading gouraud\n"
                      "(the seed: spot ignored)", fontsize=10)
    figlib.show_image(axes[1], figlib.rgb(gl), "rayster gl --shading gouraud\n(cutoff 180 given to GL)",
                      fontsize=10)
    figlib.show_image(axes[2], figlib.rgb(spot), "rayster gl --shading gouraud\n--spot-on-directional "
                      "(real OpenGL)", fontsize=10)
    figlib.show_heat(fig, axes[3], ratio, f"light 0's share, GL / seed\nmedian {measured:.4f} = "
                     f"(2/sqrt 6)^2", "ratio (R)", vmax=1.0)
    fig.suptitle("scenes/seed_block.json: real OpenGL applies the 45-degree spot cone to the "
                 "directional light 0", fontsize=12)
    fig.tight_layout()
    ctx.save(fig, "10/gl_spot_directional.png")


def main(ctx) -> None:
    local_viewer(ctx)
    two_side(ctx)
    gl_spot_directional(ctx)
    seed_terms(ctx)
    attenuation_sweep(ctx)
    spot_sweeps(ctx)
    light_kinds(ctx)
    light_frames(ctx)
