"""Thumbnails of every scene in scenes/, for scenes/README.md.

Each scenes/*.json and scenes/*.ray (globbed when this runs, so a new scene gets its thumbnail
without editing this file) is rendered with `rayster raster` at thumbnail size into figure
`scenes/<name>.png`, i.e. lectures/figures/scenes/<name>.png, which scenes/README.md links as
`../lectures/figures/scenes/<name>.png`. The thumbnail keeps the scene's own aspect ratio
(so the field of view is the scene's) and fits in 200 x 150 pixels.
"""
from __future__ import annotations

import os
import re
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import figlib

MAX_WIDTH, MAX_HEIGHT = 200, 150
DEFAULT_SIZE = (640, 480)  # docs/scene-format.md: the image's default width and height


def image_size(ctx: figlib.Context, scene: Path) -> tuple[int, int]:
    """The scene's image width and height (the loader's defaults when not given).

    A .ray scene's size comes from its camera's aspect ratio as the .ray loader reads it, so it
    is asked of `rayster info` (its line "image  W x H, ...") rather than computed again here.
    """
    if scene.suffix == ".ray":
        found = re.search(r"^image\s+(\d+) x (\d+)", ctx.rayster("info", scene), re.MULTILINE)
        if not found:
            raise RuntimeError(f"`rayster info {scene}` printed no image size")
        return int(found.group(1)), int(found.group(2))
    data = figlib.load_scene_json(scene)
    image = data.get("image", {})
    return int(image.get("width", DEFAULT_SIZE[0])), int(image.get("height", DEFAULT_SIZE[1]))


def thumbnail_size(width: int, height: int) -> tuple[int, int]:
    """The largest size with the scene's aspect ratio that fits in MAX_WIDTH x MAX_HEIGHT."""
    scale = min(MAX_WIDTH / width, MAX_HEIGHT / height)
    return max(1, round(width * scale)), max(1, round(height * scale))


def main(ctx: figlib.Context) -> None:
    scenes = sorted([*figlib.SCENES.glob("*.json"), *figlib.SCENES.glob("*.ray")])
    if not scenes:
        raise RuntimeError(f"no scene files in {figlib.SCENES}")
    jobs = []
    for scene in scenes:
        w, h = thumbnail_size(*image_size(ctx, scene))
        jobs.append((scene, f"{w}x{h}", ctx.figure_path(f"scenes/{scene.stem}.png")))
    # Thumbnails are tiny, so a render is mostly loading and tessellating the scene, which is
    # serial: run one render per core at a time instead of one after the other.
    with ThreadPoolExecutor(max_workers=max(1, os.cpu_count() or 1)) as pool:
        futures = [pool.submit(ctx.rayster, "raster", scene, "--size", size, "--threads", "1",
                               "-o", out, "-q") for scene, size, out in jobs]
        for future in futures:
            future.result()  # re-raises the first failure, naming the command
