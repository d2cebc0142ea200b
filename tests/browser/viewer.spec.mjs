// The viewer in a real browser (Debian's chromium): the server is started here on a free
// loopback port and stopped at the end. Screenshots of each main view go to
// $RAYSTER_BROWSER_OUT (the build folder under ctest).
import { test, expect } from "@playwright/test";
import { spawn, execFileSync } from "node:child_process";
import path from "node:path";
import fs from "node:fs";

const rayster = process.env.RAYSTER_BINARY || path.resolve("../../build/release/rayster");
const out = process.env.RAYSTER_BROWSER_OUT || "test-results";
const repo = path.resolve(path.dirname(new URL(import.meta.url).pathname), "../..");
const sceneFile = path.join(repo, "scenes/default.json");

let server, url;

test.beforeAll(async () => {
  fs.mkdirSync(out, { recursive: true });
  // From the repository with relative paths, as a user runs it: the page's command lines
  // (and the screenshots) name scenes/default.json, not a path of this machine.
  server = spawn(path.resolve(rayster), ["serve", "--port", "0", "-q", "scenes/default.json", "scenes/overlap.json"],
                 { stdio: ["ignore", "pipe", "inherit"], cwd: repo });
  url = await new Promise((resolve, reject) => {
    let text = "";
    server.stdout.on("data", (d) => {
      text += d;
      const m = text.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) resolve(m[0]);
    });
    server.on("exit", (code) => reject(new Error(`rayster serve exited with ${code}`)));
  });
});

test.afterAll(async () => {
  if (!server) return;
  const stopped = new Promise((resolve) => server.on("exit", (code) => resolve(code)));
  server.kill("SIGINT");  // Ctrl-C
  expect(await stopped).toBe(0);
});

async function rendered(page, after) {
  await page.waitForFunction((n) => Number(document.body.dataset.rendered || 0) > n && !document.body.dataset.busy, after);
  return page.evaluate(() => Number(document.body.dataset.rendered));
}

function cli(args) {
  return JSON.parse(execFileSync(rayster, args, { encoding: "utf8" }));
}

test("load, pick a scene, click a pixel: both panels agree with --explain --json", async ({ page }) => {
  await page.goto(url);
  let n = await rendered(page, 0);
  await expect(page.locator("#verdict")).toHaveText("the renderers agree");
  // The cost counters: the numbers `--path reference --counters --json` prints.
  await page.waitForFunction((k) => Number(document.body.dataset.counted || 0) >= k, n);
  const counted = JSON.parse(await page.locator("#counters table").getAttribute("data-counters"));
  expect(counted.raster).toEqual(cli(["raster", sceneFile, "--path", "reference", "--counters", "--json"]));
  expect(counted.raycast).toEqual(cli(["raycast", sceneFile, "--robust", "--path", "reference", "--counters", "--json"]));
  await page.screenshot({ path: `${out}/viewer-images.png`, fullPage: false });
  await page.locator("#counters").screenshot({ path: `${out}/viewer-counters.png` });

  await page.selectOption("#scene", "overlap");
  n = await rendered(page, n);
  await page.selectOption("#scene", "default");
  n = await rendered(page, n);

  // Click pixel (320, 240) of the ray caster's image at zoom 1.
  const canvas = page.locator('canvas[data-view="raycast"]');
  const box = await canvas.boundingBox();
  await canvas.click({ position: { x: 320.5 * (box.width / 640), y: 240.5 * (box.height / 480) } });
  await page.waitForFunction(() => document.body.dataset.explained);
  // The pixel the page explains (a click lands within a pixel of where it is aimed).
  const at = await page.evaluate(() => document.body.dataset.explained);
  const [x, y] = at.split(",").map(Number);
  expect(Math.abs(x - 320) + Math.abs(y - 240)).toBeLessThanOrEqual(2);
  await expect(page.locator("#explain-title")).toHaveText(`Pixel ${x}, ${y}`);
  const field = (panel, name) => page.locator(`#panel-${panel} dd[data-field="${name}"]`).textContent();
  const a = cli(["raycast", sceneFile, "--robust", "--explain", at, "--json"]);
  const b = cli(["raster", sceneFile, "--explain", at, "--json"]);
  const nearest = a.crossings[a.nearest];
  expect(await field("raycast", "object")).toBe(String(nearest.object));
  expect(await field("raycast", "prim")).toBe(String(nearest.prim));
  expect(await field("raster", "object")).toBe(String(b.hit.object));
  expect(await field("raster", "prim")).toBe(String(b.hit.prim));
  expect(await field("raycast", "object")).toBe(await field("raster", "object"));
  expect(await field("raycast", "prim")).toBe(await field("raster", "prim"));
  const short = (x) => Number(x.toPrecision(6)).toString();
  expect(await field("raycast", "depth")).toBe(short(nearest.t));
  expect(await field("raster", "depth")).toBe(short(b.hit.depth));
  expect(await field("raycast", "color8")).toBe(`(${a.shading.color8.join(", ")})`);
  expect(await field("raster", "color8")).toBe(`(${b.shading.color8.join(", ")})`);
  // Every crossing of the ray is a row, the nearest marked.
  await expect(page.locator('#panel-raycast table[data-table="crossings"] tr.nearest')).toHaveCount(1);
  await expect(page.locator('#panel-raycast table[data-table="crossings"] tr')).toHaveCount(a.crossings.length + 1);
  // The panels' other fields: every object of the scene on the ray ("intersect ray with each
  // object"), the render's hit, the rasterizer's depth plane one pixel right.
  const objects = page.locator('#panel-raycast table[data-table="objects"] tr');
  await expect(objects).toHaveCount(a.objects.length + 1);
  for (const [i, o] of a.objects.entries()) {
    const cells = objects.nth(i + 1).locator("td");
    await expect(cells.nth(0)).toHaveText(String(o.object));
    await expect(cells.nth(3)).toHaveText(o.crossings.map((k) => `#${k + 1}`).join(", "));
    if (o.missed) await expect(cells.nth(4)).toHaveText("missed");
    else await expect(cells.nth(4)).toContainText(`crossed ${o.crossings.length}x, nearest t = ${short(a.crossings[o.crossings[0]].t)}`);
  }
  expect(a.objects.some((o) => o.missed)).toBe(true);  // the default scene: some object is missed
  expect(await field("raycast", "render_hit")).toBe(`object ${a.render_hit.object}, prim ${a.render_hit.prim}, Z ${short(a.render_hit.depth)}`);
  const planes = b.triangles.flatMap((t) => t.pieces.filter((p) => p.z_plane).map((p) => ({ t, p })));
  expect(planes.length).toBeGreaterThan(0);
  const planeRows = page.locator('#panel-raster table[data-table="z_plane"] tr');
  await expect(planeRows).toHaveCount(planes.length + 1);
  for (const [i, { t, p }] of planes.entries()) {
    const cells = planeRows.nth(i + 1).locator("td");
    await expect(cells.nth(0)).toHaveText(String(t.sequence));
    await expect(cells.nth(2)).toHaveText(String(t.prim));
    await expect(cells.nth(4)).toHaveText(short(p.z_plane.dzdx));
    await expect(cells.nth(5)).toHaveText(short(p.z_plane.dzdy));
    await expect(cells.nth(6)).toHaveText(p.z_plane.right_stepped.toPrecision(10));
    await expect(cells.nth(7)).toHaveText(p.z_plane.right_direct.toPrecision(10));
    await expect(cells.nth(9)).toHaveText(p.z_plane.equal_as_float ? "equal" : "differ");
  }
  // The same pixel in warped space: what `rayster raycast --robust --warped --explain` prints.
  const w = cli(["raycast", sceneFile, "--robust", "--warped", "--explain", at, "--json"]);
  expect(w.warped).toBe(true);
  const wn = w.crossings[w.nearest];
  expect(await field("raycast", "warped-object")).toBe(String(wn.object));
  expect(await field("raycast", "warped-prim")).toBe(String(wn.prim));
  expect(await field("raycast", "warped-depth")).toBe(short(wn.t));
  await expect(page.locator('#panel-raycast table[data-table="warped-crossings"] tr')).toHaveCount(w.crossings.length + 1);
  await page.locator('#panel-raycast details[data-panel="warped"] summary').click();  // open it for the screenshot
  // The side view: the clicked pixel's ray, its crossings on it, the nearest marked.
  await page.waitForFunction((p) => document.body.dataset.side === p, at);
  const side = page.locator("#side-view");
  await expect(side.locator('line[data-kind="ray"]')).toHaveCount(1);
  await expect(side.locator('[data-kind="eye"]')).toHaveCount(1);
  await expect(side.locator('[data-kind="image-plane"]')).toHaveCount(1);
  expect(await side.locator('line[data-kind="segment"]').count()).toBeGreaterThan(10);
  await expect(side.locator('circle[data-kind="crossing"]')).toHaveCount(a.crossings.length - 1);
  await expect(side.locator('circle[data-kind="nearest"]')).toHaveAttribute("data-t", String(nearest.t));
  // The nearest crossing's label is inside the picture, not cut off at its edge.
  const [label, picture] = await Promise.all([side.locator('text[data-kind="nearest-label"]').boundingBox(),
                                              side.boundingBox()]);
  expect(label.x).toBeGreaterThanOrEqual(picture.x);
  expect(label.x + label.width).toBeLessThanOrEqual(picture.x + picture.width);
  await expect(page.locator("#side-legend")).toContainText(`the ray of pixel (${x}, ${y})`);
  await page.locator("#side").screenshot({ path: `${out}/viewer-side.png` });
  await page.locator("#explain").screenshot({ path: `${out}/viewer-explain.png` });
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: `${out}/viewer-clicked.png` });
});

test("changing the shading changes the image", async ({ page }) => {
  await page.goto(url);
  let n = await rendered(page, 0);
  const pixels = () => page.evaluate(() => {
    const c = document.querySelector('canvas[data-view="raster"]');
    return Array.from(c.getContext("2d").getImageData(0, 0, c.width, c.height).data);
  });
  const phong = await pixels();
  const t0 = Date.now();
  await page.selectOption("#shading", "flat");
  n = await rendered(page, n);
  // A measurement for docs/performance.md, not an assertion (the machine may be loaded).
  console.log(`browser: shading change to images shown ${Date.now() - t0} ms`);
  const flat = await pixels();
  expect(flat.length).toBe(phong.length);
  let differing = 0;
  for (let i = 0; i < flat.length; i += 4) if (flat[i] !== phong[i] || flat[i + 1] !== phong[i + 1]) ++differing;
  expect(differing).toBeGreaterThan(1000);
  await expect(page.locator("#commands")).toContainText("rayster raster");
  await expect(page.locator("#commands")).toContainText("--shading flat");
  // Real OpenGL's image (when the build has it): the pixels `rayster gl` writes.
  if (await page.evaluate(() => Boolean(document.querySelector('canvas[data-view="gl"]')))) {
    await page.waitForFunction((k) => Number(document.body.dataset.gl || 0) >= k, n);
    execFileSync(rayster, ["gl", sceneFile, "--shading", "flat", "-q", "-o", `${out}/gl-cli.png`]);
    const png = "data:image/png;base64," + fs.readFileSync(`${out}/gl-cli.png`).toString("base64");
    const differ = await page.evaluate(async (src) => {
      const image = new Image();
      image.src = src;
      await image.decode();
      const c = document.createElement("canvas");
      c.width = image.width;
      c.height = image.height;
      const ctx = c.getContext("2d");
      ctx.drawImage(image, 0, 0);
      const a = ctx.getImageData(0, 0, c.width, c.height).data;
      const g = document.querySelector('canvas[data-view="gl"]');
      if (g.width !== c.width || g.height !== c.height) return -1;
      const b = g.getContext("2d").getImageData(0, 0, g.width, g.height).data;
      let n = 0;
      for (let i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) ++n;
      return n;
    }, png);
    expect(differ).toBe(0);
  }
  // A/B wipe between the ray caster and the classes map.
  await page.selectOption("#view-b", "classes");
  await page.locator(".ab").screenshot({ path: `${out}/viewer-ab.png` });
});

test("a bad override shows the loader's message; a good one shows as a command line", async ({ page }) => {
  await page.goto(url);
  let n = await rendered(page, 0);
  await page.fill("#edits", "/camera/near=-1");
  await page.click("#apply-edits");
  await expect(page.locator("#error")).toHaveText(
    "scenes/default.json: /camera/near: expected a positive number, got -1 (--set /camera/near=-1)");
  await page.screenshot({ path: `${out}/viewer-error.png` });
  await page.fill("#edits", "");
  await page.click("#apply-edits");
  n = await rendered(page, n);
  const near = page.locator('input[data-pointer="/camera/fovy"]');
  await near.fill("25");
  await near.dispatchEvent("change");
  n = await rendered(page, n);
  await expect(page.locator("#error")).toBeHidden();
  await expect(page.locator("#commands")).toContainText("--set '/camera/fovy=25'");
});

test("step the rasterizer to the end: the image is the one-shot render", async ({ page }) => {
  await page.goto(url);
  await rendered(page, 0);
  await page.waitForFunction(() => (document.body.dataset.stepped || "").startsWith("raster:0:"));
  const steps = Number((await page.evaluate(() => document.body.dataset.stepped)).split(":")[2]);
  expect(steps).toBeGreaterThan(1);
  // One step on: the first triangle(s) outlined, their fragments coloured by the depth test.
  await page.click("#step-next");
  await page.waitForFunction(() => (document.body.dataset.stepped || "").startsWith("raster:1:"));
  await expect(page.locator("#step-info")).toContainText("passed");
  await page.evaluate((n) => {  // drag the slider half way
    const slider = document.getElementById("step-slider");
    slider.value = String(n);
    slider.dispatchEvent(new Event("change"));
  }, Math.ceil(steps / 2));
  await page.waitForFunction((n) => document.body.dataset.stepped === `raster:${n}`, `${Math.ceil(steps / 2)}:${steps}`);
  await expect(page.locator("#step-final")).toHaveText("");
  await page.locator("#steps").screenshot({ path: `${out}/viewer-steps-raster.png` });
  // To the end, without the outline: the colour buffer equals the rasterizer's image.
  await page.click("#step-last");
  await page.waitForFunction((n) => document.body.dataset.stepped === `raster:${n}:${n}`, steps);
  await expect(page.locator("#step-final")).toContainText("equals the one-shot render");
  await page.locator("#steps").screenshot({ path: `${out}/viewer-steps-raster-end.png` });
  await page.uncheck("#step-outline");
  const same = await page.evaluate(() => {
    const read = (selector) => {
      const c = document.querySelector(selector);
      return { w: c.width, h: c.height, data: c.getContext("2d").getImageData(0, 0, c.width, c.height).data };
    };
    const a = read('canvas[data-step-view="color"]'), b = read('canvas[data-view="raster"]');
    if (a.w !== b.w || a.h !== b.h) return -1;
    let differ = 0;
    for (let i = 0; i < a.data.length; i += 4)
      if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) ++differ;
    return differ;
  });
  expect(same).toBe(0);
  // Before the end the image is not yet the render's (the test could fail).
  await page.click("#step-prev");
  await page.waitForFunction((n) => document.body.dataset.stepped === `raster:${n - 1}:${n}`, steps);
  await page.click("#step-first");
  await page.waitForFunction((n) => document.body.dataset.stepped === `raster:0:${n}`, steps);
  const blank = await page.evaluate(() => {
    const c = document.querySelector('canvas[data-step-view="color"]');
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const r = document.querySelector('canvas[data-view="raster"]');
    const e = r.getContext("2d").getImageData(0, 0, r.width, r.height).data;
    let differ = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] !== e[i] || d[i + 1] !== e[i + 1] || d[i + 2] !== e[i + 2]) ++differ;
    return differ;
  });
  expect(blank).toBeGreaterThan(1000);

  // The ray caster, tile by tile: play a few tiles, then the end.
  await page.check('input[name="step-renderer"][value="raycast"]');
  await page.waitForFunction(() => (document.body.dataset.stepped || "").startsWith("raycast-tile:0:"));
  const tiles = Number((await page.evaluate(() => document.body.dataset.stepped)).split(":")[2]);
  expect(tiles).toBe(10 * 8);  // 640x480 in 64x64 tiles
  await page.click("#step-play");
  await page.waitForFunction(() => Number((document.body.dataset.stepped || "").split(":")[1]) >= 3);
  await page.click("#step-play");  // pause
  await expect(page.locator("#step-play")).toHaveText("play");
  await expect(page.locator("#step-info")).toContainText("rays cast so far");
  await page.locator("#steps").screenshot({ path: `${out}/viewer-steps-raycast.png` });
  await page.click("#step-last");
  await page.waitForFunction((n) => document.body.dataset.stepped === `raycast-tile:${n}:${n}`, tiles);
  await expect(page.locator("#step-final")).toContainText("equals the one-shot render");
});

test("step the ray caster pixel by pixel: the ray in the side view, the end is the render", async ({ page }) => {
  await page.goto(url);
  await rendered(page, 0);
  await page.check('input[name="step-renderer"][value="raycast"]');
  await page.selectOption("#step-unit", "pixel");
  await page.waitForFunction(() => (document.body.dataset.stepped || "").startsWith("raycast-pixel:0:"));
  const steps = Number((await page.evaluate(() => document.body.dataset.stepped)).split(":")[2]);
  expect(steps).toBe(640 * 480);  // one ray a step
  await expect(page.locator("#step-side")).toBeHidden();  // no ray yet
  const goStep = async (n) => {
    await page.evaluate((k) => {
      const slider = document.getElementById("step-slider");
      slider.value = String(k);
      slider.dispatchEvent(new Event("change"));
    }, n);
    await page.waitForFunction((k) => document.body.dataset.stepped === k, `raycast-pixel:${n}:${steps}`);
  };
  await page.click("#step-next");
  await page.waitForFunction((k) => document.body.dataset.stepped === k, `raycast-pixel:1:${steps}`);
  // The order: the first 4x4 packet row by row, then the packet to its right.
  for (const [n, pixel] of [[1, "0, 0"], [2, "1, 0"], [5, "0, 1"], [16, "3, 3"], [17, "4, 0"]]) {
    if (n > 1) await goStep(n);
    await expect(page.locator("#step-info")).toContainText(`last: pixel ${pixel},`);
    await expect(page.locator("#step-side-view")).toHaveAttribute("data-pixel", pixel.replace(" ", ""));
  }
  await expect(page.locator("#step-side")).toBeVisible();
  await expect(page.locator('#step-side-view line[data-kind="ray"]')).toHaveCount(1);
  // In the middle of the image: tile 34 (x 256..319, y 192..255), its pixel 2048: (256, 224).
  const middle = 34 * 64 * 64 + 2049;
  await goStep(middle);
  await expect(page.locator("#step-info")).toContainText("last: pixel 256, 224,");
  await expect(page.locator("#step-final")).toHaveText("");
  await page.locator("#steps").screenshot({ path: `${out}/viewer-steps-raycast-pixel.png` });
  await page.click("#step-last");
  await page.waitForFunction((n) => document.body.dataset.stepped === `raycast-pixel:${n}:${n}`, steps);
  await expect(page.locator("#step-final")).toContainText("equals the one-shot render");
  await page.uncheck("#step-outline");
  const differ = await page.evaluate(() => {
    const read = (selector) => {
      const c = document.querySelector(selector);
      return { w: c.width, h: c.height, data: c.getContext("2d").getImageData(0, 0, c.width, c.height).data };
    };
    const a = read('canvas[data-step-view="color"]'), b = read('canvas[data-view="raycast"]');
    if (a.w !== b.w || a.h !== b.h) return -1;
    let n = 0;
    for (let i = 0; i < a.data.length; i += 4)
      if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) ++n;
    return n;
  });
  expect(differ).toBe(0);
});
