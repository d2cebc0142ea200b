# The viewer's server time for a control change (docs/performance.md, "Viewer"):
# python3 tests/browser/bench_serve.py PORT, against `rayster serve --port PORT --threads 2`.
import json, statistics, sys, urllib.request
port = sys.argv[1]
def post(body):
    req = urllib.request.Request(f"http://127.0.0.1:{port}/api/render", json.dumps(body).encode(), {"Content-Type": "application/json"})
    return json.load(urllib.request.urlopen(req))
times = {k: [] for k in ("total", "render", "compare", "maps")}
for i in range(30):
    r = post({"scene": "default", "shading": ["phong", "gouraud", "flat"][i % 3]})
    for k in times: times[k].append(r["server_ms"][k])
for k, v in times.items():
    v.sort(); print(f"{k:8} median {statistics.median(v):7.1f} ms  p95 {v[int(0.95 * (len(v) - 1))]:7.1f} ms")
