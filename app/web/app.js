// The viewer's page (docs/viewer.md): one module, no framework. It asks the server's JSON API
// (app/cmd_serve.h) and draws what comes back; every scene edit is a --set POINTER=VALUE,
// so the page can always show the command line that makes the same images.

const $ = (id) => document.getElementById(id);

const VIEWS = [
  ["raycast", "ray caster"],
  ["raster", "rasterizer"],
  ["classes", "compare classes"],
  ["color_diff", "colour difference (log, 1e-8 .. 1)"],
  ["depth_diff", "depth difference (log)"],
];

const state = {
  listing: null,
  scene: null,       // the listing's entry of the chosen scene
  edits: new Map(),  // pointer -> "POINTER=VALUE", in the order made
  result: null,      // the last /api/render answer
  images: {},        // view key -> loaded HTMLImageElement
  pixel: null,       // [x, y] explained
  outline: null,     // [[x, y] x 3] the explained pixel's triangle, in image coordinates
  sequence: 0,       // of render requests, so that a late answer never overwrites a newer one
  flipped: false,
  step: {            // the step-through (POST /api/step)
    answer: null,    // the last answer shown
    images: {},      // its images, loaded
    sequence: 0,
    playing: false,
  },
};

function escapePointer(token) {
  return String(token).replaceAll("~", "~0").replaceAll("/", "~1");
}

function showError(message) {
  const box = $("error");
  box.textContent = message || "";
  box.hidden = !message;
}

async function post(path, body) {
  for (;;) {
    const response = await fetch(path, {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(body),
    });
    if (response.status === 503) {  // the render pool is full: wait as told, then again
      const wait = Number(response.headers.get("Retry-After") || "1");
      await new Promise((r) => setTimeout(r, 1000 * wait));
      continue;
    }
    const answer = await response.json();
    if (!response.ok) throw new Error(answer.error || `${path}: HTTP ${response.status}`);
    return answer;
  }
}

function requestBody() {
  const body = {
    scene: state.scene.id,
    shading: $("shading").value,
    interp: $("interp").value,
    cull: $("cull").value,
    set: [...state.edits.values()],
  };
  if ($("size").value.trim()) body.size = $("size").value.trim();
  if ($("mutation").value) body.mutation = $("mutation").value;
  return body;
}

// ---- controls --------------------------------------------------------------------------

function setEdit(pointer, value, original) {
  const text = JSON.stringify(value);
  if (original !== undefined && text === JSON.stringify(original)) state.edits.delete(pointer);
  else state.edits.set(pointer, `${pointer}=${text}`);
  $("edits").value = [...state.edits.values()].join("\n");
  render();
}

function numberInput(value, onChange, step = "any") {
  const input = document.createElement("input");
  input.type = "number";
  input.step = step;
  input.value = String(Number(value.toPrecision(6)));
  input.addEventListener("change", () => {
    if (input.value !== "") onChange(Number(input.value));
  });
  return input;
}

function labelled(text, ...inputs) {
  const label = document.createElement("label");
  label.append(text + " ", ...inputs);
  return label;
}

// One number per field, or a vector as several inputs (edited as a whole array).
function field(parent, name, pointer, original) {
  if (Array.isArray(original)) {
    const current = [...original];
    const inputs = original.map((v, i) =>
      numberInput(v, (x) => {
        current[i] = x;
        setEdit(pointer, current, original);
      }));
    inputs.forEach((input, i) => (input.dataset.pointer = `${pointer}/${i}`));
    parent.append(labelled(name, ...inputs));
  } else {
    const input = numberInput(original, (x) => setEdit(pointer, x, original));
    input.dataset.pointer = pointer;
    parent.append(labelled(name, input));
  }
}

function buildControls() {
  const s = state.scene;
  const camera = $("camera");
  camera.replaceChildren(camera.querySelector("legend") || document.createElement("legend"));
  camera.firstChild.textContent = "Camera";
  for (const key of ["eye", "center", "fovy", "near", "far"])
    field(camera, key, `/camera/${key}`, s.camera[key]);

  const lights = $("lights");
  lights.replaceChildren();
  s.lights.forEach((light, i) => {
    const box = document.createElement("fieldset");
    const legend = document.createElement("legend");
    legend.textContent = `Light ${i}${light.name ? ": " + light.name : ""}`;
    box.append(legend);
    const on = document.createElement("input");
    on.type = "checkbox";
    on.checked = true;
    on.dataset.light = String(i);
    on.addEventListener("change", () => {
      // Off: no ambient, diffuse or specular contribution (the scene format has no switch).
      for (const term of ["ambient", "diffuse", "specular"]) {
        const pointer = `/lights/${i}/${term}`;
        if (on.checked) state.edits.delete(pointer);
        else state.edits.set(pointer, `${pointer}=[0,0,0,1]`);
      }
      $("edits").value = [...state.edits.values()].join("\n");
      render();
    });
    box.append(labelled("on", on));
    field(box, "position", `/lights/${i}/position`, light.position);
    for (const key of ["constant_attenuation", "linear_attenuation", "quadratic_attenuation",
                       "spot_cutoff", "spot_exponent"])
      field(box, key.replace("_attenuation", " att.").replace("_", " "), `/lights/${i}/${key}`,
            light[key]);
    lights.append(box);
  });

  const materials = $("materials");
  materials.replaceChildren(materials.querySelector("legend"));
  for (const m of s.materials)
    field(materials, m.name, `/materials/${escapePointer(m.name)}/shininess`, m.shininess);
}

function chooseScene(id) {
  state.scene = state.listing.scenes.find((s) => s.id === id);
  state.edits.clear();
  $("edits").value = "";
  $("size").value = "";
  state.pixel = null;
  state.outline = null;
  $("explain").hidden = true;
  $("step-slider").value = "0";
  $("step-every").value = String(Math.max(1, Math.ceil(state.scene.triangles / 400)));
  if (stepRenderer() === "raycast") $("step-every").value = "1";
  buildControls();
  render();
}

// ---- images ----------------------------------------------------------------------------

function zoom() {
  return Number($("zoom").value);
}

function drawOverlay(ctx) {
  const z = 1;  // canvases are in image pixels; CSS scales them
  if (state.outline) {
    ctx.save();
    ctx.strokeStyle = "#00e5ff";
    ctx.lineWidth = 1;
    ctx.beginPath();
    state.outline.forEach(([x, y], i) => (i ? ctx.lineTo(x * z, y * z) : ctx.moveTo(x * z, y * z)));
    ctx.closePath();
    ctx.stroke();
    ctx.restore();
  }
  if (state.pixel) {
    const [x, y] = state.pixel;
    ctx.save();
    ctx.strokeStyle = "#ff2bd6";
    ctx.strokeRect(x - 2.5, y - 2.5, 6, 6);
    ctx.restore();
  }
}

// Draws an image into a canvas at the zoom, pixels kept sharp; returns the canvas's context.
function paintCanvas(canvas, image) {
  canvas.width = image.naturalWidth;
  canvas.height = image.naturalHeight;
  canvas.style.width = `${image.naturalWidth * zoom()}px`;
  const ctx = canvas.getContext("2d");
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(image, 0, 0);
  return ctx;
}

function drawView(key) {
  const canvas = document.querySelector(`canvas[data-view="${key}"]`);
  const image = state.images[key];
  if (!canvas || !image) return;
  drawOverlay(paintCanvas(canvas, image));
}

function drawAB() {
  const a = state.images[$("view-a").value], b = state.images[$("view-b").value];
  const canvas = $("ab");
  if (!a || !b) return;
  canvas.width = a.naturalWidth;
  canvas.height = a.naturalHeight;
  canvas.style.width = `${a.naturalWidth * zoom()}px`;
  const ctx = canvas.getContext("2d");
  ctx.imageSmoothingEnabled = false;
  const mode = document.querySelector('input[name="ab-mode"]:checked').value;
  if (mode === "flip") {
    ctx.drawImage(state.flipped ? b : a, 0, 0);
    $("ab-showing").textContent = `showing ${state.flipped ? "B" : "A"}`;
  } else {
    const split = Math.round((Number($("wipe").value) / 1000) * canvas.width);
    ctx.drawImage(a, 0, 0);
    ctx.drawImage(b, split, 0, canvas.width - split, canvas.height, split, 0,
                  canvas.width - split, canvas.height);
    ctx.fillStyle = "#fff";
    ctx.fillRect(split, 0, 1, canvas.height);
    $("ab-showing").textContent = `A left of the line, B right`;
  }
  drawOverlay(ctx);
}

function redrawAll() {
  for (const [key] of VIEWS) drawView(key);
  drawAB();
  drawSteps();
}

function pixelOf(event) {
  const canvas = event.currentTarget;
  const rect = canvas.getBoundingClientRect();
  const x = Math.floor(((event.clientX - rect.left) / rect.width) * canvas.width);
  const y = Math.floor(((event.clientY - rect.top) / rect.height) * canvas.height);
  return [Math.min(Math.max(x, 0), canvas.width - 1), Math.min(Math.max(y, 0), canvas.height - 1)];
}

function buildViews() {
  if (state.listing.gl) VIEWS.splice(2, 0, ["gl", "real OpenGL"]);
  const box = $("images");
  box.replaceChildren();
  for (const [key, label] of VIEWS) {
    const view = document.createElement("div");
    view.className = "view";
    view.dataset.view = key;
    const title = document.createElement("h3");
    title.textContent = label;
    const scroll = document.createElement("div");
    scroll.className = "scroll";
    const canvas = document.createElement("canvas");
    canvas.dataset.view = key;
    canvas.addEventListener("click", (e) => explain(...pixelOf(e)));
    scroll.append(canvas);
    view.append(title, scroll);
    box.append(view);
  }
  $("ab").addEventListener("click", (e) => explain(...pixelOf(e)));
  for (const id of ["view-a", "view-b"]) {
    const select = $(id);
    for (const [key, label] of VIEWS) select.append(new Option(label, key));
  }
  $("view-b").value = "raster";
}

function loadImage(src) {
  return new Promise((resolve, reject) => {
    const image = new Image();
    image.onload = () => resolve(image);
    image.onerror = () => reject(new Error("an image did not decode"));
    image.src = src;
  });
}

async function render() {
  const sequence = ++state.sequence;
  document.body.dataset.busy = "1";
  try {
    const answer = await post("/api/render", requestBody());
    if (sequence !== state.sequence) return;
    const images = {};
    for (const [key] of VIEWS) if (answer.images[key]) images[key] = await loadImage(answer.images[key]);
    if (state.images.gl) images.gl = state.images.gl;  // until the new one arrives
    if (sequence !== state.sequence) return;
    state.result = answer;
    state.images = images;
    showError("");
    showResult(answer);
    redrawAll();
    if (state.pixel) explain(...state.pixel);
    else loadSide();
    document.body.dataset.rendered = String(sequence);
    loadCounters(sequence);
    if (state.listing.gl) loadGl(sequence);
    loadStep(Math.min(Number($("step-slider").value), stepCount(answer)));
  } catch (error) {
    if (sequence === state.sequence) showError(error.message);
  } finally {
    if (sequence === state.sequence) delete document.body.dataset.busy;
  }
}

function showResult(r) {
  const verdict = $("verdict");
  verdict.textContent = r.verdict === "agree" ? "the renderers agree" : "the renderers disagree";
  verdict.className = `verdict ${r.verdict}`;
  const ms = r.server_ms;
  $("timing").textContent = `${r.width}x${r.height}, ${r.triangles} triangles; server ` +
    `${ms.total.toFixed(0)} ms (renders ${ms.render.toFixed(0)}, compare ${ms.compare.toFixed(0)}, ` +
    `maps ${ms.maps.toFixed(0)})`;
  const legend = $("legend");
  legend.replaceChildren();
  const counts = document.createElement("span");
  counts.textContent = Object.entries(r.counts).map(([k, n]) => `${k.replace("_", " ")}: ${n}`).join(", ");
  counts.dataset.counts = JSON.stringify(r.counts);
  legend.append(counts);
  for (const entry of r.legend) {
    const item = document.createElement("span");
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    if (entry.color) swatch.style.background = entry.color;
    item.append(swatch, `${entry.name} (${entry.class}): ${entry.pixels}`);
    legend.append(item);
  }
  let text = `${r.commands.raycast}\n${r.commands.raster}\n${r.commands.compare}`;
  if (r.mutation)
    text += `\n\nmutation ${r.mutation.name} (${r.mutation.renderer}): ${r.mutation.change}\n` +
      `expected: ${r.mutation.expected}; compare saw: ${r.mutation.observed}`;
  $("commands").textContent = text;
}

// ---- real OpenGL -----------------------------------------------------------------------

// A third image, by OpenGL itself (OSMesa), asked for once the toolkit's images are shown.
async function loadGl(sequence) {
  const title = document.querySelector('.view[data-view="gl"] h3');
  try {
    const g = await post("/api/gl", requestBody());
    const image = await loadImage(g.image);
    if (sequence !== state.sequence) return;
    state.images.gl = image;
    title.textContent = `real OpenGL (${g.renderer}; ${g.server_ms.toFixed(0)} ms): ${g.command}`;
    drawView("gl");
    drawAB();
    document.body.dataset.gl = String(sequence);
  } catch (error) {
    if (sequence === state.sequence) title.textContent = `real OpenGL: ${error.message}`;
  }
}

// ---- cost counters ---------------------------------------------------------------------

// The loop inversion in numbers: per pixel over objects (one ray per pixel) versus per
// object over pixels (every triangle set up, its fragments tested against the z-buffer).
async function loadCounters(sequence) {
  try {
    const c = await post("/api/counters", requestBody());
    if (sequence !== state.sequence) return;
    const a = c.raycast, b = c.raster;
    const n = (x) => (x === undefined ? "" : Number.isInteger(x) ? x.toLocaleString("en") : x.toFixed(3));
    const rows = [
      ["outer loop", "pixels", "triangles"],
      ["rays cast (one per pixel)", n(a.rays), ""],
      ["triangles submitted", "", n(b.triangles_in)],
      ["culled / clipped", "", `${n(b.triangles_culled)} / ${n(b.triangles_clipped)}`],
      ["triangles set up", "", n(b.triangles_setup)],
      ["fragments tested (inside a triangle)", "", n(b.fragments_tested)],
      ["fragments written (passed the depth test)", "", n(b.fragments_passed)],
      ["depth-test failures", "", n(b.fragments_failed)],
      ["pixels shaded (each once)", n(a.pixels_shaded), n(b.pixels_shaded)],
      ["overdraw (written / shaded)", "", n(b.overdraw)],
    ].map(([k, x, y]) => ({ cells: [k, x, y] }));
    const box = $("counters");
    box.replaceChildren(table(["", "ray caster", "rasterizer"], rows));
    box.firstChild.dataset.counters = JSON.stringify({ raycast: a, raster: b });
    box.append(el("p", `${n(c.pixels)} pixels, ${c.objects} objects, ${n(c.triangles)} triangles; ` +
      `counted by the reference loops (server ${c.server_ms.toFixed(0)} ms):`, { class: "muted" }),
      el("pre", `${c.commands.raycast}\n${c.commands.raster}`));
    document.body.dataset.counted = String(sequence);
  } catch (error) {
    if (sequence === state.sequence) $("counters").replaceChildren(el("p", error.message, { class: "muted" }));
  }
}

// ---- step through ----------------------------------------------------------------------

const STEP_VIEWS = {
  raster: [["color", "colour buffer so far (the shared fragment stage on the visibility buffer)"],
           ["mask", "this step's fragments: green passed the depth test, red failed"],
           ["depth", "z-buffer (eye depth, scale fitted to the visible depths)"]],
  raycast: [["color", "the image so far (checkerboard: no ray yet; yellow: the step's tile, cross: its last ray)"]],
};

function stepRenderer() {
  return document.querySelector('input[name="step-renderer"]:checked').value;
}

function stepUnit() {
  return stepRenderer() === "raycast" ? $("step-unit").value : "triangle";
}

function buildStepViews() {
  const box = $("step-images");
  box.replaceChildren();
  for (const [key, label] of STEP_VIEWS[stepRenderer()]) {
    const view = el("div", undefined, { class: "view" });
    const scroll = el("div", undefined, { class: "scroll" });
    const canvas = el("canvas", undefined, { "data-step-view": key });
    canvas.addEventListener("click", (e) => explain(...pixelOf(e)));
    scroll.append(canvas);
    view.append(el("h3", label), scroll);
    box.append(view);
  }
}

function drawSteps() {
  const outline = $("step-outline").checked;
  for (const [key] of STEP_VIEWS[stepRenderer()]) {
    const canvas = document.querySelector(`canvas[data-step-view="${key}"]`);
    const image = state.step.images[key === "color" && outline ? "outlined" : key];
    if (!canvas || !image) continue;
    const ctx = paintCanvas(canvas, image);
    if (key !== "depth") drawOverlay(ctx);
    const current = state.step.answer && state.step.answer.current;
    if (current && outline && stepRenderer() === "raycast") {  // the step's last ray: a cross
      const [x, y] = current;
      ctx.save();
      ctx.strokeStyle = "#ffd24d";
      ctx.beginPath();
      ctx.moveTo(x + 0.5, y - 5); ctx.lineTo(x + 0.5, y + 6);
      ctx.moveTo(x - 5, y + 0.5); ctx.lineTo(x + 6, y + 0.5);
      ctx.stroke();
      ctx.fillStyle = "#ff2bd6";
      ctx.fillRect(x, y, 1, 1);
      ctx.restore();
    }
  }
}

// The steps of the current view (the server says the same in each /api/step answer).
function stepCount(r) {
  const every = Math.max(1, Math.floor(Number($("step-every").value) || 1));
  const items = stepRenderer() === "raster" ? r.triangles
    : stepUnit() === "pixel" ? r.width * r.height
    : Math.ceil(r.width / state.listing.limits.raycast_tile_size) *
      Math.ceil(r.height / state.listing.limits.raycast_tile_size);
  return Math.ceil(items / every);
}

function defaultEvery(renderer) {
  // About 400 steps at most for a big scene; every triangle (tile) for a small one.
  if (renderer === "raycast" || !state.result) return 1;
  return Math.max(1, Math.ceil(state.result.triangles / 400));
}

function stepText(a) {
  const info = $("step-info");
  info.replaceChildren();
  const range = a.done - a.first > 1 ? `${a.first} .. ${a.done - 1}` : `${a.first}`;
  if (a.step === 0) {
    info.append(a.renderer === "raster"
      ? `Before the first triangle: the z-buffer cleared to FAR, no fragments. ${a.items} triangles to draw.`
      : `Before the first ray: ${a.pixels} pixels in ${a.tile_count} tiles of ${a.tile_size}x${a.tile_size} pixels to trace.`);
  } else if (a.renderer === "raster") {
    const names = a.drawn.map((t) => `${t.object_name || "object " + t.object} prim ${t.prim}`);
    info.append(`Triangle${a.done - a.first > 1 ? "s" : ""} ${range} of ${a.items} (submission order)` +
      (names.length ? `: ${names.slice(0, 6).join(", ")}${names.length > 6 ? ", ..." : ""}. ` :
        ": culled or off screen, no fragments. "));
    info.append(el("span", `${a.passed} pixels passed`, { class: "pass" }), " the depth test, ",
                el("span", `${a.failed} failed`, { class: "fail-text" }), ". ");
    info.append(`Depth colour scale: eye depth ${fmt(a.depth_range[0])} (bright) .. ` +
      `${fmt(a.depth_range[1])} (dark), the depths visible in the final image; grey: FAR.`);
  } else if (a.unit === "pixel") {
    const t = a.tiles[a.tiles.length - 1];
    const c = a.current;
    info.append(`Pixel${a.done - a.first > 1 ? "s" : ""} ${range} of ${a.items} in the ray caster's order` +
      (c ? ` (last: pixel ${c[0]}, ${c[1]}` : "") +
      (t ? `, in the tile x ${t[0]}..${t[2] - 1}, y ${t[1]}..${t[3] - 1})` : c ? ")" : "") +
      `: ${a.rays} rays cast so far, one per pixel, each intersected with every object. ` +
      `Tile by tile; in a tile by 4x4 blocks, row by row; in a block row by row. The 16 rays of a block ` +
      `go to Embree as one packet; the page hands their answers out one by one.` +
      (a.every === 1 && a.items > 64 * 64 ? ` (To watch every ray fill the image, set Size to 64x48.)` : ""));
  } else {
    const t = a.tiles[a.tiles.length - 1];
    info.append(`Tile${a.tiles.length > 1 ? "s" : ""} ${range} of ${a.items}` +
      (t ? ` (last: x ${t[0]}..${t[2] - 1}, y ${t[1]}..${t[3] - 1})` : "") +
      `: ${a.rays} rays cast so far, one per pixel, each intersected with every object.`);
  }
  const final = $("step-final");
  if (a.final) {
    final.textContent = a.final.same_as_render
      ? `Last step: the image equals the one-shot render (all ${a.final.pixels} pixels identical).`
      : `Last step: the image differs from the one-shot render in ${a.final.differ} of ${a.final.pixels} pixels.`;
    final.className = a.final.same_as_render ? "same" : "differ";
  } else {
    final.textContent = "";
    final.className = "";
  }
}

async function loadStep(step) {
  if (!state.scene) return;
  const sequence = ++state.step.sequence;
  const renderer = stepRenderer();
  const every = Math.max(1, Math.floor(Number($("step-every").value) || 1));
  try {
    const body = { ...requestBody(), renderer, step, every };
    if (renderer === "raycast") body.unit = stepUnit();
    const a = await post("/api/step", body);
    if (sequence !== state.step.sequence) return false;
    const images = {};
    for (const [key, src] of Object.entries(a.images)) images[key] = await loadImage(src);
    if (sequence !== state.step.sequence) return false;
    state.step.answer = a;
    state.step.images = images;
    const slider = $("step-slider");
    slider.max = String(a.steps);
    slider.value = String(a.step);
    const unit = a.renderer === "raster" ? "triangle" : a.unit;
    $("step-label").textContent = `step ${a.step} of ${a.steps}` +
      ` (${a.every} ${unit}${a.every > 1 ? "s" : ""} a step; server ${a.server_ms.toFixed(0)} ms)`;
    stepText(a);
    drawSteps();
    const sideBox = $("step-side");
    sideBox.hidden = !a.side;
    if (a.side) drawSide($("step-side-view"), $("step-side-legend"), $("step-side-caption"), a.side);
    document.body.dataset.stepped = `${a.renderer}${a.renderer === "raycast" ? "-" + a.unit : ""}:${a.step}:${a.steps}`;
    return true;
  } catch (error) {
    if (sequence === state.step.sequence) {
      showError(error.message);
      stopPlaying();
    }
    return false;
  }
}

function stopPlaying() {
  state.step.playing = false;
  $("step-play").textContent = "play";
}

async function play() {
  if (state.step.playing) return stopPlaying();
  state.step.playing = true;
  $("step-play").textContent = "pause";
  const slider = $("step-slider");
  if (Number(slider.value) >= Number(slider.max)) await loadStep(0);
  while (state.step.playing && Number(slider.value) < Number(slider.max)) {
    if (!(await loadStep(Number(slider.value) + 1))) break;
    await new Promise((r) => setTimeout(r, 200));
  }
  stopPlaying();
}

function setupSteps() {
  buildStepViews();
  $("step-unit").disabled = stepRenderer() !== "raycast";  // the rasterizer steps by triangles
  const slider = $("step-slider");
  const go = (n) => {
    stopPlaying();
    loadStep(Math.min(Math.max(n, 0), Number(slider.max)));
  };
  $("step-first").addEventListener("click", () => go(0));
  $("step-prev").addEventListener("click", () => go(Number(slider.value) - 1));
  $("step-next").addEventListener("click", () => go(Number(slider.value) + 1));
  $("step-last").addEventListener("click", () => go(Number(slider.max)));
  $("step-play").addEventListener("click", play);
  slider.addEventListener("change", () => go(Number(slider.value)));
  $("step-every").addEventListener("change", () => go(0));
  $("step-unit").addEventListener("change", () => {
    $("step-every").value = "1";
    if (stepRenderer() === "raycast") go(0);
  });
  $("step-outline").addEventListener("change", drawSteps);
  for (const r of document.querySelectorAll('input[name="step-renderer"]'))
    r.addEventListener("change", () => {
      $("step-every").value = String(defaultEvery(stepRenderer()));
      $("step-unit").disabled = stepRenderer() !== "raycast";
      buildStepViews();
      go(0);
    });
}

// ---- side view -------------------------------------------------------------------------

// Lecture 01's picture, live (POST /api/side; the server computes it, cmd_serve.cpp's
// side_view): the plane through the eye and the pixel's image column, eye depth d across, eye
// y up, in one scale (angles are true). Only what the answer holds is drawn, and the legend
// lists only what is drawn.
const SVG = "http://www.w3.org/2000/svg";
const OBJECT_COLOURS = ["#7fb2ff", "#ffb36b", "#9be08a", "#e58fe0", "#f0e070", "#74d7d0", "#ff8a8a", "#b9a4ff"];

function svgEl(tag, attrs = {}, text) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

function drawSide(svg, legendBox, caption, side) {
  const W = 720, H = 360, margin = 24;
  svg.replaceChildren();
  svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
  svg.setAttribute("width", W);
  svg.setAttribute("height", H);
  svg.dataset.pixel = side.pixel.join(",");
  svg.dataset.crossings = String(side.crossings.length);
  const f = side.frustum;
  // The extent: the eye, the image plane, the geometry and the crossings, centred; the far
  // plane only when it is near them (a far of 100 would squash the scene to a few pixels).
  // The frustum's edges run on to the edge of the picture.
  let dhi = f.near * 1.5, dlo = 0, yhi = f.top * f.near, ylo = f.bottom * f.near;
  const grow = (d, y) => {
    dhi = Math.max(dhi, d); dlo = Math.min(dlo, d); yhi = Math.max(yhi, y); ylo = Math.min(ylo, y);
  };
  for (const s of side.segments) { grow(s[0], s[1]); grow(s[2], s[3]); }
  for (const c of side.crossings) grow(c.at[0], c.at[1]);
  dhi = Math.min(f.far, dhi);
  if (f.far <= dhi * 1.25) grow(f.far, 0);
  dlo = Math.max(dlo, -dhi * 0.5);
  const k = Math.min((W - 2 * margin) / (dhi - dlo), (H - 2 * margin) / ((yhi - ylo) || 1));
  const d0 = (dlo + dhi) / 2 - W / 2 / k, y0 = (ylo + yhi) / 2;  // d at the left edge; y at the middle
  const X = (d) => (d - d0) * k;
  const Y = (y) => H / 2 - (y - y0) * k;
  const dright = d0 + W / k;  // d at the right edge
  const legend = [];
  const line = (da, ya, db, yb, attrs) => svg.append(svgEl("line", { x1: X(da), y1: Y(ya), x2: X(db), y2: Y(yb), ...attrs }));

  // The frustum: the column's top and bottom rays from the eye, near to far.
  const end = Math.min(f.far, dright);
  svg.append(svgEl("polygon", {
    points: [[f.near, f.top * f.near], [end, f.top * end], [end, f.bottom * end], [f.near, f.bottom * f.near]]
      .map(([d, y]) => `${X(d)},${Y(y)}`).join(" "),
    fill: "#2c3340", "data-kind": "frustum",
  }));
  line(0, 0, end, f.top * end, { stroke: "#6d7a90", "stroke-dasharray": "4 3" });
  line(0, 0, end, f.bottom * end, { stroke: "#6d7a90", "stroke-dasharray": "4 3" });
  const fovy = side.camera.fovy;
  legend.push(["frustum: the top and bottom rows' rays (fovy " + fmt(fovy) + "°), near to far", "#2c3340", "box"]);
  // The near plane, where the image plane is drawn, and the far plane when it is in view.
  line(f.near, f.bottom * f.near, f.near, f.top * f.near, { stroke: "#e4e4e4", "stroke-width": 2, "data-kind": "image-plane" });
  legend.push([`image plane, on the near plane (d = near = ${fmt(f.near)})`, "#e4e4e4", "line"]);
  if (f.far <= dright) {
    line(f.far, f.bottom * f.far, f.far, f.top * f.far, { stroke: "#aab", "stroke-width": 2, "data-kind": "far" });
    legend.push([`far plane (d = far = ${fmt(f.far)})`, "#aab", "line"]);
  } else {
    svg.append(svgEl("text", { x: W - margin, y: margin - 8, "text-anchor": "end" }, `far = ${fmt(f.far)}: beyond the right edge`));
  }

  // The scene's real geometry: each triangle's section with the plane.
  const drawn = new Map();
  for (const s of side.segments) {
    const colour = OBJECT_COLOURS[s[4] % OBJECT_COLOURS.length];
    line(s[0], s[1], s[2], s[3], { stroke: colour, "stroke-width": 1.5, "data-kind": "segment" });
    drawn.set(s[4], colour);
  }
  for (const o of side.objects)
    if (drawn.has(o.object))
      legend.push([`object ${o.object} ${o.name}: ${o.cut} of its ${o.triangles} triangles cut by the plane` +
                   (o.sent < o.cut ? ` (${o.sent} drawn)` : ""), drawn.get(o.object), "line"]);

  // The pixel's ray: from the eye to the near plane (not searched), then near to far.
  const r = side.ray;
  line(0, 0, r.from[0], r.from[1], { stroke: "#ff2bd6", "stroke-dasharray": "2 3" });
  line(r.from[0], r.from[1], r.to[0], r.to[1], { stroke: "#ff2bd6", "stroke-width": 2, "data-kind": "ray" });
  legend.push([`the ray of pixel (${side.pixel.join(", ")}), searched for t in [near, far] (dotted: eye to near)`, "#ff2bd6", "line"]);
  svg.append(svgEl("circle", { cx: X(r.from[0]), cy: Y(r.from[1]), r: 3, fill: "#ff2bd6" }));
  legend.push(["where the ray leaves the pixel on the image plane", "#ff2bd6", "dot"]);

  // The crossings (the ray caster's explanation), the nearest marked.
  let any = false, culled = false;
  side.crossings.forEach((c) => {
    if (c.nearest) return;
    any = true;
    culled ||= c.culled;
    svg.append(svgEl("circle", { cx: X(c.at[0]), cy: Y(c.at[1]), r: 4, fill: c.culled ? "none" : "#ffd24d",
                                 stroke: "#ffd24d", "data-kind": "crossing", "data-t": c.t }));
  });
  const nearest = side.crossings.find((c) => c.nearest);
  if (any) legend.push(["a crossing of the ray with a triangle" + (culled ? " (hollow: culled, --cull back)" : ""), "#ffd24d", "dot"]);
  if (nearest) {
    svg.append(svgEl("circle", { cx: X(nearest.at[0]), cy: Y(nearest.at[1]), r: 7, fill: "none", stroke: "#4ddc60",
                                 "stroke-width": 3, "data-kind": "nearest", "data-t": nearest.t }));
    // The label goes on the side of the ring with more room, so that it is never cut off.
    const right = X(nearest.at[0]) < W / 2;
    svg.append(svgEl("text", { x: X(nearest.at[0]) + (right ? 9 : -9), y: Y(nearest.at[1]) - 9,
                               "text-anchor": right ? "start" : "end", "data-kind": "nearest-label" },
                     `nearest: object ${nearest.object} prim ${nearest.prim}, t = ${fmt(nearest.t)}`));
    legend.push(["the nearest crossing: what the pixel shows", "#4ddc60", "dot"]);
  }
  // The eye.
  svg.append(svgEl("circle", { cx: X(0), cy: Y(0), r: 4, fill: "#fff", "data-kind": "eye" }));
  svg.append(svgEl("text", { x: X(0) - 4, y: Y(0) + 16, "text-anchor": "middle" }, "eye"));
  legend.push([`the eye (${vec(side.camera.eye)})`, "#fff", "dot"]);
  svg.append(svgEl("text", { x: W - margin, y: H - 6, "text-anchor": "end" }, "d: eye depth (= the ray's t) →"));
  svg.append(svgEl("text", { x: 4, y: 12 }, "↑ y (eye space, up)"));

  legendBox.replaceChildren();
  for (const [text, colour, kind] of legend) {
    const item = el("span");
    const swatch = el("span", undefined, { class: `swatch ${kind}` });
    swatch.style.background = colour;
    item.append(swatch, text);
    legendBox.append(item);
  }
  const shown = side.segments.length < side.segments_total
    ? ` Showing ${side.segments.length} of ${side.segments_total} sections: the viewer sends at most ${side.segments_max}, ` +
      `shared out between the objects and spread evenly over each, and those of the triangles the ray crosses.`
    : "";
  caption.textContent = `In ${side.plane}: eye depth d across, eye y up, one scale (angles are true). ` +
    `${side.crossings.length} crossing${side.crossings.length === 1 ? "" : "s"} between near and far.` + shown;
}

async function loadSide(x, y) {
  try {
    const body = requestBody();
    if (x !== undefined) Object.assign(body, { x, y });
    const side = await post("/api/side", body);
    if (x !== undefined && (!state.pixel || state.pixel[0] !== x || state.pixel[1] !== y)) return;
    drawSide($("side-view"), $("side-legend"), $("side-caption"), side);
    document.body.dataset.side = side.pixel.join(",");
  } catch (error) {
    $("side-caption").textContent = `side view: ${error.message}`;
  }
}

// ---- explain ---------------------------------------------------------------------------

const fmt = (x) => (typeof x === "number" ? Number(x.toPrecision(6)).toString() : String(x));
const vec = (v) => (Array.isArray(v) ? `(${v.map(fmt).join(", ")})` : fmt(v));

function el(tag, text, attrs = {}) {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}

function table(headers, rows) {
  const t = el("table");
  const head = el("tr");
  for (const h of headers) head.append(el("th", h));
  t.append(head);
  for (const { cells, className } of rows) {
    const tr = el("tr");
    if (className) tr.className = className;
    for (const c of cells) tr.append(el("td", c));
    t.append(tr);
  }
  return t;
}

function facts(pairs) {
  const dl = el("dl");
  for (const [k, v, attrs] of pairs) dl.append(el("dt", k), el("dd", v, attrs));
  return dl;
}

function shadingPanel(s) {
  const box = el("div");
  box.append(el("h4", "Shading (shared: common/shading_explain)"));
  if (!s) {
    box.append(el("p", "background: nothing to shade"));
    return box;
  }
  box.append(facts([
    ["mode", s.mode],
    ["facing", s.front_facing ? "front" : "back"],
    ["weights", vec(s.weights)],
    ["point (eye)", vec(s.lit_point_eye)],
    ["normal (eye)", vec(s.lit_normal_eye)],
    ["colour", vec(s.color)],
    ["8-bit", vec(s.color8), { "data-field": "color8" }],
  ]));
  const l = s.lighting;
  const rows = [
    { cells: ["emission", "", vec(l.emission), "", "", "", ""] },
    { cells: ["global ambient", "", vec(l.global_ambient), "", "", "", ""] },
  ];
  for (const j of l.lights)
    rows.push({ cells: [`light ${j.light}${j.name ? " " + j.name : ""}`, fmt(j.attenuation) + " / " + fmt(j.spot),
                        vec(j.ambient), vec(j.diffuse), vec(j.specular), fmt(j.n_dot_vp), fmt(j.n_dot_h)] });
  rows.push({ cells: ["sum", "", vec(l.sum), "", "", "", ""], className: "winner" });
  box.append(table(["term", "atten. / spot", "ambient", "diffuse", "specular", "N.VP", "N.H"], rows));
  return box;
}

function raycastPanel(e, command) {
  const box = $("panel-raycast");
  box.replaceChildren(el("h3", "Ray caster: per pixel, over every object"));
  const nearest = e.nearest === null || e.nearest === undefined ? null : e.crossings[e.nearest];
  box.append(facts([
    ["1. ray origin", vec(e.ray.origin)],
    ["direction", vec(e.ray.direction)],
    ["t range", `[${fmt(e.ray.tnear)}, ${fmt(e.ray.tfar)}]`],
    ["objectID", nearest ? String(nearest.object) : "background", { "data-field": "object" }],
    ["primID", nearest ? String(nearest.prim) : "background", { "data-field": "prim" }],
    ["depth", nearest ? fmt(nearest.t) : "-", { "data-field": "depth" }],
    ["render's hit", e.render_hit ? `object ${e.render_hit.object}, prim ${e.render_hit.prim}, Z ${fmt(e.render_hit.depth)}` : "background",
     { "data-field": "render_hit" }],
    ["matches the render", String(e.matches_render)],
    ["tie", e.tie ? "yes: another crossing at the nearest t (a shared edge or vertex); the render keeps the one Embree reported first" : "no",
     { "data-field": "tie" }],
  ]));
  box.append(el("h4", "2. every crossing, by t   3. the nearest is kept"));
  const crossings = table(["#", "t", "object", "prim", "b1", "b2", "point (world)", "facing", "culled", ""],
    e.crossings.map((c, i) => ({
      cells: [String(i + 1), fmt(c.t), `${c.object} ${c.object_name}`, String(c.prim), fmt(c.b1), fmt(c.b2), vec(c.point),
              c.facing, c.culled ? "yes" : "", i === e.nearest ? "nearest" : ""],
      className: i === e.nearest ? "nearest" : "",
    })));
  crossings.dataset.table = "crossings";
  box.append(crossings);
  box.append(el("h4", "2. intersect ray with each object: what the ray does with every object of the scene"));
  const objects = table(["object", "name", "triangles", "crossings (#)", "the ray"],
    e.objects.map((o) => ({
      cells: [String(o.object), o.object_name, String(o.triangles),
              o.crossings.map((i) => `#${i + 1}`).join(", "),
              o.missed ? "missed" : `crossed ${o.crossings.length}x, nearest t = ${fmt(e.crossings[o.crossings[0]].t)}`],
      className: o.missed ? "missed" : "",
    })));
  objects.dataset.table = "objects";
  box.append(objects);
  box.append(shadingPanel(e.shading));
  box.append(el("pre", command));
}

// The same pixel in warped space (`rayster raycast --warped`, raycast/warped.h): the scene
// moved into NDC, where the perspective has become parallel rays along +z.
function warpedPanel(w, command) {
  const box = el("details");
  box.dataset.panel = "warped";
  box.append(el("summary", "The same pixel in warped space (--warped): a parallel ray in NDC"));
  const nearest = w.nearest === null || w.nearest === undefined ? null : w.crossings[w.nearest];
  box.append(facts([
    ["1. ray origin (NDC)", vec(w.ray.origin)],
    ["direction", vec(w.ray.direction) + " (every pixel's: the eye is at infinity)"],
    ["t range", `[${fmt(w.ray.tnear)}, ${fmt(w.ray.tfar)}] (near plane z = -1 to far plane z = 1)`],
    ["objectID", nearest ? String(nearest.object) : "background", { "data-field": "warped-object" }],
    ["primID", nearest ? String(nearest.prim) : "background", { "data-field": "warped-prim" }],
    ["eye depth", nearest ? fmt(nearest.t) : "-", { "data-field": "warped-depth" }],
    ["matches the warped render", String(w.matches_render)],
  ]));
  const t = table(["#", "eye depth t", "t_ndc = z_ndc + 1", "object", "prim", "point (NDC)", "facing", "culled", ""],
    w.crossings.map((c, i) => ({
      cells: [String(i + 1), fmt(c.t), fmt(c.t_ndc), `${c.object} ${c.object_name}`, String(c.prim), vec(c.point),
              c.facing, c.culled ? "yes" : "", i === w.nearest ? "nearest" : ""],
      className: i === w.nearest ? "nearest" : "",
    })));
  t.dataset.table = "warped-crossings";
  box.append(t, el("pre", command));
  return box;
}

function rasterPanel(e, command) {
  const box = $("panel-raster");
  box.replaceChildren(el("h3", "Rasterizer: per triangle, over its pixels"));
  const hit = e.hit;
  const bg = hit.object < 0;
  box.append(facts([
    ["pixel centre", vec(e.centre)],
    ["fill rule", e.fill_rule],
    ["depth test", String(e.depth_test)],
    ["objectID", bg ? "background" : String(hit.object), { "data-field": "object" }],
    ["primID", bg ? "background" : String(hit.prim), { "data-field": "prim" }],
    ["depth", bg ? "-" : fmt(hit.depth), { "data-field": "depth" }],
    ["z-buffer at the end", fmt(e.final_zbuffer)],
    ["matches the render", String(e.matches_render)],
  ]));
  box.append(el("h4", "Pixel history: every triangle whose box covers the pixel, in submission order"));
  const rows = [];
  e.triangles.forEach((t, i) => {
    for (const p of t.pieces) {
      const test = p.depth_test;
      const verdict = t.culled ? "culled" : !p.covered ? "-" : test ? (test.passed ? "pass" : "fail") : "drawn";
      const c = t.clipping;
      const clipping = c.trivially_accepted ? "inside" :
        c.cut_by ? `cut at ${c.cut_by}: ${c.pieces} piece${c.pieces === 1 ? "" : "s"}` :
        c.outside ? `outside ${c.outside}, not cut` : `${c.pieces} pieces`;
      rows.push({
        cells: [String(t.sequence), `${t.object} ${t.object_name}`, String(t.prim), clipping,
                (p.edges || []).map((x) => fmt(x.value) + (x.inside ? "" : "✗")).join(" "),
                p.covered ? "inside" : "outside", fmt(p.window_depth),
                test ? fmt(test.stored) : "", verdict, i === e.winner ? "winner" : ""],
        className: i === e.winner ? "winner" : verdict === "fail" ? "fail" : "",
      });
    }
  });
  const history = table(["#", "object", "prim", "clipping", "edge values e0 e1 e2", "fill rule", "depth",
                         "z-buffer before", "depth test", ""], rows);
  history.dataset.table = "history";
  box.append(history);
  // The z plane of each piece that reached the pixel: its steps per pixel, and the incremental
  // step to the next pixel right against the plane evaluated there directly.
  const planes = [];
  e.triangles.forEach((t) => {
    for (const p of t.pieces) {
      if (!p.z_plane) continue;
      const z = p.z_plane;
      planes.push({
        cells: [String(t.sequence), `${t.object} ${t.object_name}`, String(t.prim), fmt(p.window_depth),
                fmt(z.dzdx), fmt(z.dzdy), z.right_stepped.toPrecision(10), z.right_direct.toPrecision(10),
                z.equal ? "equal" : "differ", z.equal_as_float ? "equal" : "differ"],
        className: z.equal_as_float ? "" : "fail",
      });
    }
  });
  if (planes.length) {
    box.append(el("h4", "The depth plane: z(x + 1, y) = z + dz/dx, one pixel right, stepped and direct"));
    const t = table(["#", "object", "prim", "z (window)", "dz/dx", "dz/dy", "z + dz/dx", "plane at x + 1",
                     "in double", "as float"], planes);
    t.dataset.table = "z_plane";
    box.append(t);
  }
  box.append(shadingPanel(e.shading));
  box.append(el("pre", command));
}

async function explain(x, y) {
  state.pixel = [x, y];
  loadSide(x, y);
  try {
    const e = await post("/api/explain", { ...requestBody(), x, y });
    if (state.pixel[0] !== x || state.pixel[1] !== y) return;
    $("explain").hidden = false;
    $("explain-title").textContent = `Pixel ${x}, ${y}`;
    raycastPanel(e.raycast, e.commands.raycast);
    if (e.raycast_warped) $("panel-raycast").append(warpedPanel(e.raycast_warped, e.commands.raycast_warped));
    rasterPanel(e.raster, e.commands.raster);
    const winner = e.raster.winner === null || e.raster.winner === undefined ? null : e.raster.triangles[e.raster.winner];
    state.outline = winner ? winner.vertices.filter((v) => v.window).map((v) => [v.window[0], v.window[1]]) : null;
    if (state.outline && state.outline.length < 3) state.outline = null;
    showError("");
    redrawAll();
    document.body.dataset.explained = `${x},${y}`;
  } catch (error) {
    showError(error.message);
  }
}

// ---- start -----------------------------------------------------------------------------

async function start() {
  const response = await fetch("/api/scenes");
  state.listing = await response.json();
  for (const s of state.listing.scenes) $("scene").append(new Option(`${s.id} (${s.label})`, s.id));
  for (const m of state.listing.mutations)
    $("mutation").append(new Option(`${m.name} (${m.renderer})`, m.name));
  buildViews();
  setupSteps();
  $("scene").addEventListener("change", () => chooseScene($("scene").value));
  for (const id of ["shading", "interp", "cull", "size"]) $(id).addEventListener("change", render);
  $("mutation").addEventListener("change", () => {
    const m = state.listing.mutations.find((x) => x.name === $("mutation").value);
    $("mutation-text").textContent = m ? `${m.change}. ${m.lesson}` : "";
    render();
  });
  $("zoom").addEventListener("change", redrawAll);
  for (const id of ["view-a", "view-b", "wipe"]) $(id).addEventListener("input", drawAB);
  for (const r of document.querySelectorAll('input[name="ab-mode"]')) r.addEventListener("change", drawAB);
  $("flip").addEventListener("click", () => {
    state.flipped = !state.flipped;
    drawAB();
  });
  $("apply-edits").addEventListener("click", () => {
    state.edits.clear();
    for (const line of $("edits").value.split("\n").map((l) => l.trim()).filter(Boolean)) {
      const eq = line.indexOf("=");
      state.edits.set(eq < 0 ? line : line.slice(0, eq), line);
    }
    render();
  });
  $("reset").addEventListener("click", () => chooseScene(state.scene.id));
  chooseScene(state.listing.scenes[0].id);
}

start();
