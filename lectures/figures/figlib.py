"""Shared helpers for the lecture figures (lectures/figures/fig_*.py).

Every figure script defines `main(ctx)`; `make_figures.py` imports each one and calls it with a
`Context`, which knows where the `rayster` program is, where figures go and where scratch
renders go. Images are read with OpenImageIO (Debian's python3-openimageio); plots are drawn
with matplotlib (python3-matplotlib) using one house style, so the figures look alike.
"""
from __future__ import annotations

import os
import shlex
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import OpenImageIO as oiio  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "scenes"

# One style for every plot: readable when projected in a lecture hall.
plt.rcParams.update({
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "font.size": 11,
    "axes.titlesize": 12,
    "axes.labelsize": 11,
    "legend.fontsize": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "savefig.bbox": "tight",
    "savefig.pad_inches": 0.1,
})


class Context:
    """What a figure script needs: the program, the output folder, a scratch folder."""

    def __init__(self, rayster: Path, out: Path, work: Path, verbose: bool = False):
        self.rayster_bin = Path(rayster)
        self.out = Path(out)
        self.work = Path(work)
        self.verbose = verbose
        self.written: list[Path] = []

    def rayster(self, *args: str | os.PathLike) -> str:
        """Runs `rayster ARGS...`; returns its stdout; raises with its stderr on failure."""
        cmd = [str(self.rayster_bin), *map(str, args)]
        if self.verbose:
            print("  $", shlex.join(cmd))
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{shlex.join(cmd)} exited {done.returncode}:\n{done.stderr}")
        return done.stdout

    def scratch(self, name: str) -> Path:
        """A path in the scratch folder (renders that are not figures themselves)."""
        path = self.work / name
        path.parent.mkdir(parents=True, exist_ok=True)
        return path

    def figure_path(self, name: str) -> Path:
        """Where figure NAME (e.g. '01/ray_fan.png') is written."""
        path = self.out / name
        path.parent.mkdir(parents=True, exist_ok=True)
        self.written.append(path)
        return path

    def save(self, fig, name: str) -> Path:
        """Saves a matplotlib figure as figure NAME, without timestamps, and closes it."""
        path = self.figure_path(name)
        fig.savefig(path, metadata={"Software": None})
        plt.close(fig)
        return path

    def save_image(self, pixels: np.ndarray, name: str) -> Path:
        """Saves an HxWxC float array in [0,1] (or uint8) as an 8-bit PNG figure NAME."""
        path = self.figure_path(name)
        write_png(pixels, path)
        return path


def read_image(path: os.PathLike) -> dict[str, np.ndarray]:
    """Reads an image (EXR AOVs or PNG) into {channel name: HxW float32 array}."""
    buf = oiio.ImageBuf(str(path))
    if buf.has_error:
        raise RuntimeError(f"{path}: {buf.geterror()}")
    pixels = buf.get_pixels(oiio.FLOAT)
    names = buf.spec().channelnames
    return {name: pixels[:, :, i] for i, name in enumerate(names)}


def read_rgb(path: os.PathLike) -> np.ndarray:
    """Reads an image's R, G, B channels as an HxWx3 float32 array."""
    ch = read_image(path)
    return np.dstack([ch["R"], ch["G"], ch["B"]])


def write_png(pixels: np.ndarray, path: os.PathLike) -> None:
    """Writes an HxWxC array (float in [0,1], or uint8) as an 8-bit PNG through OIIO."""
    pixels = np.asarray(pixels)
    if pixels.dtype != np.uint8:
        pixels = np.round(np.clip(pixels, 0.0, 1.0) * 255.0).astype(np.uint8)
    if pixels.ndim == 2:
        pixels = pixels[:, :, None]
    h, w, c = pixels.shape
    out = oiio.ImageOutput.create(str(path))
    if out is None:
        raise RuntimeError(f"{path}: {oiio.geterror()}")
    out.open(str(path), oiio.ImageSpec(w, h, c, oiio.UINT8))
    out.write_image(pixels)
    out.close()


# --- Helpers added for the notes (scene files, geometry export, side views). -------------------

def strip_json_comments(text: str) -> str:
    """Removes // line and /* block */ comments from a scene file (JSON with comments)."""
    out, i, n, in_string = [], 0, len(text), False
    while i < n:
        c = text[i]
        if in_string:
            out.append(c)
            if c == "\\" and i + 1 < n:
                out.append(text[i + 1])
                i += 1
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
            out.append(c)
        elif text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            i = n if end < 0 else end + 2
            continue
        else:
            out.append(c)
        i += 1
    return "".join(out)


def load_scene_json(path: os.PathLike) -> dict:
    """Reads a scene file (JSON with comments) into a dict."""
    import json
    return json.loads(strip_json_comments(Path(path).read_text()))


def scene_variant(ctx: "Context", scene: os.PathLike, name: str, **camera) -> Path:
    """Writes a copy of SCENE into the scratch folder with camera fields replaced (e.g.
    near=0.001) and returns its path. Only for scenes without meshes or textures (their paths
    are relative to the scene file)."""
    import json
    data = load_scene_json(scene)
    data.setdefault("camera", {}).update(camera)
    path = ctx.scratch(name)
    path.write_text(json.dumps(data, indent=1))
    return path


def geometry(ctx: "Context", scene: os.PathLike, size: str | None = None) -> dict:
    """Every object's triangles and vertices in every space (`rayster info --geometry`)."""
    import json
    out = ctx.scratch(Path(scene).stem + "-geometry.json")
    args = ["info", str(scene), "--geometry", str(out)]
    if size:
        args += ["--size", size]
    ctx.rayster(*args)
    return json.loads(out.read_text())


def object_colors(n: int) -> list:
    """One distinct matplotlib colour per objectID."""
    cmap = plt.get_cmap("tab10")
    return [cmap(i % 10) for i in range(n)]


# ---- Helpers for scene variants, AOV renders and image panels (lectures 06-10). -----------

def edited_scene(ctx: Context, base: os.PathLike, name: str, edit) -> Path:
    """Writes a temporary variant of scene BASE into the scratch folder as NAME (.json), with
    any fields changed (scene_variant changes only camera fields).

    `edit(scene)` changes the dict in place (or returns a new one). Texture and mesh paths are
    made absolute first, so the variant still finds them from the scratch folder.
    """
    import json
    base = Path(base)
    scene = load_scene_json(base)
    for material in scene.get("materials", {}).values():
        if "texture" in material:
            material["texture"] = str((base.parent / material["texture"]).resolve())
    for obj in scene.get("objects", []):
        if "mesh" in obj:
            obj["mesh"] = str((base.parent / obj["mesh"]).resolve())
    changed = edit(scene)
    if changed is not None:
        scene = changed
    path = ctx.scratch(name if name.endswith(".json") else name + ".json")
    path.write_text(json.dumps(scene, indent=1))
    return path


def render_aov(ctx: Context, scene: os.PathLike | None, name: str, *args,
               renderer: str = "raycast") -> dict[str, np.ndarray]:
    """Renders SCENE (None: the built-in one) with `rayster RENDERER ... --aov` into the scratch
    folder as NAME.exr / NAME.png and returns the AOV channels (read_image)."""
    exr = ctx.scratch(f"{name}.exr")
    png = ctx.scratch(f"{name}.png")
    scene_args = [] if scene is None else [scene]
    ctx.rayster(renderer, *scene_args, "-q", "-o", png, "--aov", exr, *args)
    return read_image(exr)


def render_terms(ctx: Context, scene: os.PathLike, name: str, *args,
                 renderer: str = "raycast") -> dict[str, np.ndarray]:
    """Renders SCENE with `--terms` and returns {layer: HxWx3} (e.g. 'light0_diffuse'), plus
    'color' (the clamped render, HxWx3) and 'mask' (True on surface pixels)."""
    exr = ctx.scratch(f"{name}.exr")
    terms = ctx.scratch(f"{name}.terms.exr")
    png = ctx.scratch(f"{name}.png")
    ctx.rayster(renderer, scene, "-q", "-o", png, "--aov", exr, "--terms", terms, *args)
    aov = read_image(exr)
    ch = read_image(terms)
    layers: dict[str, np.ndarray] = {}
    for key in ch:
        layer = key.rsplit(".", 1)[0]
        if layer not in layers:
            layers[layer] = np.dstack([ch[f"{layer}.R"], ch[f"{layer}.G"], ch[f"{layer}.B"]])
    layers["color"] = np.dstack([aov["R"], aov["G"], aov["B"]])
    layers["mask"] = aov["objectID"] >= 0
    return layers


def rgb(channels: dict[str, np.ndarray]) -> np.ndarray:
    """The R, G, B channels of read_image's dict as an HxWx3 array."""
    return np.dstack([channels["R"], channels["G"], channels["B"]])


def show_image(ax, pixels: np.ndarray, title: str = "", fontsize: float | None = None) -> None:
    """An image in a subplot: no ticks, no grid, the title above; values clipped to [0, 1]."""
    ax.imshow(np.clip(pixels, 0.0, 1.0), interpolation="nearest")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)
    if title:
        ax.set_title(title, fontsize=fontsize)


def show_heat(fig, ax, values: np.ndarray, title: str, label: str, vmax: float | None = None,
              mask: np.ndarray | None = None, cmap: str = "inferno") -> None:
    """A heat map with a labelled colour bar (0 .. vmax); pixels outside `mask` are grey."""
    data = np.ma.masked_where(~mask, values) if mask is not None else values
    colors = plt.get_cmap(cmap).copy()
    colors.set_bad((0.5, 0.5, 0.5))
    top = vmax if vmax is not None else max(float(np.nanmax(values)), 1e-6)
    im = ax.imshow(data, cmap=colors, vmin=0.0, vmax=top, interpolation="nearest")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)
    ax.set_title(title)
    bar = fig.colorbar(im, ax=ax, fraction=0.046, pad=0.03)
    bar.set_label(label)


def triangle_edges(channels: dict[str, np.ndarray]) -> np.ndarray:
    """HxW bool: pixels where the visible triangle (objectID, primID) changes to the right or
    below, i.e. the mesh's edges as the renderer saw them (for wireframe overlays)."""
    ids = channels["objectID"].astype(np.int64) * (1 << 32) + channels["primID"].astype(np.int64)
    edge = np.zeros(ids.shape, dtype=bool)
    edge[:, :-1] |= ids[:, :-1] != ids[:, 1:]
    edge[:-1, :] |= ids[:-1, :] != ids[1:, :]
    return edge & (channels["objectID"] >= 0)


def overlay(pixels: np.ndarray, mask: np.ndarray, color=(1.0, 1.0, 1.0), alpha: float = 0.6) -> np.ndarray:
    """PIXELS (HxWx3) with the pixels of MASK blended towards COLOR."""
    out = np.array(pixels[:, :, :3], dtype=np.float32, copy=True)
    out[mask] = (1.0 - alpha) * out[mask] + alpha * np.asarray(color, dtype=np.float32)
    return out


def material_colors(scene: os.PathLike) -> list:
    """Each object's material diffuse RGB (OpenGL's default 0.8 grey without a material), so
    that plots use the colours the renders show."""
    data = load_scene_json(scene)
    materials = data.get("materials", {})
    colors = []
    for obj in data["objects"]:
        diffuse = materials.get(obj.get("material", "default"), {}).get("diffuse", [0.8, 0.8, 0.8])
        colors.append(tuple(float(c) for c in diffuse[:3]))
    return colors
