#!/usr/bin/python3
"""docs/scene.schema.json matches the loader (ctest "scene schema ..."; label schema):
every scene in scenes/ (and tests/data/scenes/) is valid against it, and every file in
tests/bad_scenes/ is rejected by it, except the ones whose mistake no JSON Schema can see
(NOT_SCHEMA below: a relation between fields, a file on disk, a name defined elsewhere).

Needs Debian's python3-jsonschema (scripts/bootstrap.sh installs it). Scene files are JSON with
comments: they are stripped first, as an editor's JSON-with-comments mode does."""
import json
import pathlib
import sys

import jsonschema

ROOT = pathlib.Path(__file__).resolve().parent.parent

# Refused by the loader for what a schema cannot express, with why.
NOT_SCHEMA = {
    "directional_zero": "w = 0 with x, y, z all 0 (a relation between elements)",
    "eye_equals_center": "eye == center (two fields)",
    "up_parallel": "up parallel to center - eye (three fields)",
    "near_ge_far": "near >= far (two fields)",
    "image_too_large": "width x height over the limit (a product)",
    "torus_radii": "minor_radius >= major_radius (two fields)",
    "zero_attenuation": "all three attenuations 0 (three fields with defaults)",
    "undefined_material": "a material name defined elsewhere in the file",
    "missing_mesh": "a file that does not exist",
    "mesh_is_folder": "a path that is a folder",
    "unreadable_obj": "a file's content",
    "empty_mesh": "a file's content",
    "missing_texture": "a file that does not exist",
    "unreadable_texture": "a file's content",
    # What numbers give once combined (common/scene_numbers.h): matrices, rays, x/w.
    "camera_eye_huge": "the camera's rays beyond Embree's range (eye, center, fovy together)",
    "camera_up_huge": "the view matrix made from eye, center and up",
    "camera_tiny_distance": "the view matrix made from eye and center",
    "camera_far_overflow": "the projection matrix made from near and far",
    "transform_overflow": "the product of a transform's entries",
    "transform_rotate_axis_huge": "the rotation matrix made from an axis",
    "transform_vertex_far": "the mesh's vertices through the transform",
    "light_w_tiny": "x/w, y/w, z/w of a light's position",
    "light_color_huge": "a colour bound the schema does not repeat (the loader's +-1e6)",
    "material_color_huge": "a colour bound the schema does not repeat (the loader's +-1e6)",
    "light_w_denormal": "denormal numbers (a gap in the number line)",
    "attenuation_denormal": "denormal numbers (a gap in the number line)",
    "newline_in_name": "a material name defined elsewhere in the file",
}


def strip_comments(text):
    """JSON with // and /* */ comments -> JSON (strings kept as they are)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            i = n if end < 0 else end + 2
            out.append(" ")
        else:
            out.append(c)
            i += 1
    return "".join(out)


def no_duplicates(pairs):
    keys = [k for k, _ in pairs]
    dup = {k for k in keys if keys.count(k) > 1}
    if dup:
        raise ValueError(f"duplicate field {sorted(dup)[0]!r}")
    return dict(pairs)


def load(path):
    return json.loads(strip_comments(path.read_text()), object_pairs_hook=no_duplicates)


def main():
    schema = json.loads((ROOT / "docs/scene.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = []
    good = sorted((ROOT / "scenes").glob("*.json")) + sorted((ROOT / "tests/data/scenes").glob("*.json"))
    for path in good:
        errors = list(validator.iter_errors(load(path)))
        for e in errors[:3]:
            failures.append(f"{path.relative_to(ROOT)}: /{'/'.join(map(str, e.absolute_path))}: {e.message}")
    if not failures:
        print(f"{len(good)} scenes valid")
    rejected = 0
    for path in sorted((ROOT / "tests/bad_scenes").glob("*.json")):
        name = path.stem
        try:
            errors = list(validator.iter_errors(load(path)))
            why = errors[0].message if errors else None
        except ValueError as e:  # not JSON at all, or a duplicate field
            why = f"not JSON: {e}"
        if name in NOT_SCHEMA:
            continue
        if why is None:
            failures.append(f"{path.relative_to(ROOT)}: refused by the loader but valid against the schema")
        else:
            rejected += 1
    print(f"{rejected} bad scenes rejected by the schema, {len(NOT_SCHEMA)} left to the loader")
    for f in failures:
        print(f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
