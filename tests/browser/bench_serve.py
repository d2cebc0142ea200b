# The viewer's server time per request (docs/performance.md, "Viewer"):
# python3 tests/browser/bench_serve.py PORT [N], against `rayster serve --port PORT --threads 2`.
# Each kind of request N times (default 30) on the default scene at its 640x480; the server's
# own `server_ms` (the work, not the network), median and p95.
import json, statistics, sys, urllib.request
port = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 30
def post(path, body):
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", json.dumps(body).encode(), {"Content-Type": "application/json"})
    return json.load(urllib.request.urlopen(req))
def report(name, values):
    values.sort()
    print(f"{name:24} median {statistics.median(values):7.1f} ms  p95 {values[int(0.95 * (len(values) - 1))]:7.1f} ms")
shading = ["phong", "gouraud", "flat"]
times = {k: [] for k in ("total", "render", "compare", "maps")}
for i in range(n):  # a control change: both renders, the compare, the maps
    r = post("/api/render", {"scene": "default", "shading": shading[i % 3]})
    for k in times: times[k].append(r["server_ms"][k])
for k, v in times.items(): report(f"render: {k}", v)
report("explain (click)", [post("/api/explain", {"scene": "default", "shading": shading[i % 3], "x": 320, "y": 240 + i})["server_ms"] for i in range(n)])
report("counters", [post("/api/counters", {"scene": "default", "shading": shading[i % 3]})["server_ms"] for i in range(n)])
# One step of each algorithm (the page's default: 13 triangles a step, 394 steps; 80 tiles).
report("step: raster", [post("/api/step", {"scene": "default", "renderer": "raster", "every": 13, "step": 1 + (i * 37) % 394})["server_ms"] for i in range(n)])
report("step: raycast", [post("/api/step", {"scene": "default", "renderer": "raycast", "step": 1 + (i * 7) % 80})["server_ms"] for i in range(n)])
report("side view", [post("/api/side", {"scene": "default", "x": 320, "y": 200 + i})["server_ms"] for i in range(n)])
# A pixel step (one ray a step) at pixels spread over the image; its answer holds its side view.
report("step: raycast pixel", [post("/api/step", {"scene": "default", "renderer": "raycast", "unit": "pixel", "step": 1 + (i * 10007) % 307200})["server_ms"] for i in range(n)])
