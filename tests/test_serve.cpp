// `rayster serve`'s request handlers, through httplib's client against the real program on a
// free loopback port: every class of bad request gets its 4xx and the command line's
// message, scenes are named by listed id only (never a path), the limits hold, a full
// render pool answers 503 with Retry-After, and the server keeps serving and stops cleanly.
#include <fmt/core.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

using nlohmann::json;

namespace {

// The server as a child process: started on port 0 (a free one, printed on its first line),
// stopped with SIGINT like Ctrl-C.
class Server {
 public:
  explicit Server(const std::vector<std::string>& args) {
    int out[2];
    REQUIRE(pipe(out) == 0);
    pid_ = fork();
    REQUIRE(pid_ >= 0);
    if (pid_ == 0) {
      dup2(out[1], 1);
      close(out[0]);
      close(out[1]);
      std::vector<std::string> words{RAYSTER_BINARY, "serve", "--port", "0", "-q", "--jobs", "2"};
      words.insert(words.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (std::string& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    std::string line;
    char c = 0;
    while (read(out[0], &c, 1) == 1 && c != '\n') line += c;
    out_ = out[0];
    const auto at = line.find("http://127.0.0.1:");
    INFO(line);
    REQUIRE(at != std::string::npos);
    port_ = std::stoi(line.substr(at + 17));
  }
  ~Server() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) close(out_);
  }
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  // Ctrl-C: the exit status (0 = clean stop).
  int stop() {
    kill(pid_, SIGINT);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  int port_ = 0;
};

std::string scene(const char* name) {
  return std::string(RAYSTER_TEST_DIR) + "/../scenes/" + name;
}

struct Answer {
  int status = -1;
  std::string failure;  // the client's error when there is no answer
  json body;
  std::string retry_after;
};

Answer post(int port, const std::string& path, const std::string& body) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(60, 0);
  const auto r = client.Post(path.c_str(), body, "application/json");
  Answer a;
  if (!r) {
    a.failure = httplib::to_string(r.error());
    return a;
  }
  a.status = r->status;
  a.body = json::parse(r->body, nullptr, false);
  a.retry_after = r->get_header_value("Retry-After");
  return a;
}

Answer post(int port, const std::string& path, const json& body) {
  return post(port, path, body.dump());
}

long rss_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long value = 0;
  while (in >> key)
    if (key == "VmRSS:" && in >> value) return value;
  return -1;
}

}  // namespace

TEST_CASE("rayster serve answers the page, the scene list, a render and an explanation",
          "[serve]") {
  Server server({scene("default.json"), scene("overlap.json")});
  httplib::Client client("127.0.0.1", server.port());
  const auto page = client.Get("/");
  REQUIRE(page);
  CHECK(page->status == 200);
  CHECK(page->body.find("<script type=\"module\" src=\"/app.js\">") != std::string::npos);
  const auto listing = client.Get("/api/scenes");
  REQUIRE(listing);
  const json scenes = json::parse(listing->body);
  REQUIRE(scenes["scenes"].size() == 2);
  CHECK(scenes["scenes"][0]["id"] == "default");
  CHECK(scenes["scenes"][1]["id"] == "overlap");
  CHECK(scenes["mutations"].size() > 3);

  const Answer r = post(server.port(), "/api/render",
                        json{{"scene", "default"}, {"size", "160x120"}, {"shading", "gouraud"}});
  REQUIRE(r.status == 200);
  CHECK(r.body["verdict"] == "agree");
  CHECK(r.body["width"] == 160);
  CHECK(r.body["images"]["raycast"].get<std::string>().rfind("data:image/png;base64,", 0) == 0);
  CHECK(r.body["commands"]["raster"].get<std::string>().find("--shading gouraud --size 160x120") !=
        std::string::npos);

  const Answer e = post(server.port(), "/api/explain",
                        json{{"scene", "default"}, {"size", "160x120"}, {"x", 80}, {"y", 60}});
  REQUIRE(e.status == 200);
  CHECK(e.body["raycast"]["pixel"] == json::array({80, 60}));
  CHECK(e.body["raster"]["hit"]["object"] == e.body["raycast"]["render_hit"]["object"]);
  // The same pixel in warped space, as `raycast --warped --explain` explains it.
  CHECK(e.body["raycast_warped"]["warped"] == true);
  CHECK(e.body["raycast_warped"]["pixel"] == json::array({80, 60}));
  CHECK(e.body["raycast_warped"]["ray"]["direction"] == json::array({0.0, 0.0, 1.0}));
  CHECK(e.body["commands"]["raycast_warped"].get<std::string>().find(
            "--robust --warped --explain 80,60 --json") != std::string::npos);
  CHECK(server.stop() == 0);
}

TEST_CASE("rayster serve refuses each class of bad request with a 4xx and one message", "[serve]") {
  Server server({scene("default.json")});
  const int port = server.port();
  struct Case {
    std::string path, body;
    int status;
    std::string phrase;
  };
  const json ok{{"scene", "default"}, {"size", "64x48"}};
  const std::vector<Case> cases{
      {"/api/render", "{not json", 400, "the body is not JSON"},
      {"/api/render", "[1, 2]", 400, "expected a JSON object, got an array"},
      {"/api/render", json{{"scene", "default"}, {"colour", 1}}.dump(), 400,
       "unknown field \"colour\""},
      {"/api/render", json{{"scene", 3}}.dump(), 400, "/scene: expected a string"},
      {"/api/render", json{{"scene", "default"}, {"shading", "toon"}}.dump(), 400,
       "--shading: expected flat, gouraud or phong, got \"toon\""},
      {"/api/render", json{{"scene", "default"}, {"interp", "cubic"}}.dump(), 400, "--interp"},
      {"/api/render", json{{"scene", "default"}, {"size", "64"}}.dump(), 400,
       "--size: expected WxH"},
      {"/api/render", json{{"scene", "default"}, {"mutation", "nope"}}.dump(), 400, "nope"},
      {"/api/render", json{{"scene", "default"}, {"set", "/camera/near=1"}}.dump(), 400,
       "/set: expected an array"},
      {"/api/render", json{{"scene", "default"}, {"set", {"/camera/near=-1"}}}.dump(), 400,
       "default.json: /camera/near: expected a positive number, got -1 (--set "
       "/camera/near=-1)"},
      {"/api/render", json{{"scene", "default"}, {"set", {"/lights/7/position=[0,1,0,0]"}}}.dump(),
       400, "index 7 is out of range"},
      {"/api/render", json{{"scene", "default"}, {"set", {"camera/near"}}}.dump(), 400,
       "expected POINTER=VALUE"},
      {"/api/explain", ok.dump(), 400, "missing field \"x\""},
      {"/api/explain", json{{"scene", "default"}, {"size", "64x48"}, {"x", 64}, {"y", 0}}.dump(),
       400, "--explain: pixel 64,0 is outside the 64x48 image"},
      {"/api/render", json{{"scene", "default"}, {"x", 1}}.dump(), 400, "unknown field \"x\""},
      {"/api/render", json{{"scene", "nope"}}.dump(), 404, "unknown scene \"nope\""},
      {"/api/render", json{{"scene", "a\nb\x01" + std::string(100, 'x')}}.dump(), 404,
       "unknown scene \"a\\nb\\x01" + std::string(60, 'x') + "…\""},
      {"/api/render", json{{"scene", "default"}, {"size", "4000x4000"}}.dump(), 413,
       "larger than the viewer's limit"},
      {"/api/render", json{{"scene", "default"}, {"size", "100000x2"}}.dump(), 400,
       "larger than the limit"},
      {"/api/render",
       json{{"scene", "default"}, {"set", std::vector<std::string>(65, "/camera/near=1")}}.dump(),
       413, "at most 64 edits"},
      {"/api/render", std::string(70 * 1024, ' '), 413, "larger than the limit (65536 bytes)"},
  };
  for (const Case& c : cases) {
    INFO(c.path << " " << c.body.substr(0, 120));
    const Answer a = post(port, c.path, c.body);
    CHECK(a.status == c.status);
    REQUIRE(a.body.is_object());
    const std::string message = a.body.value("error", "");
    INFO(message);
    CHECK(message.find(c.phrase) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
  // Unknown paths and methods are 4xx too, with a JSON body.
  httplib::Client client("127.0.0.1", port);
  const auto missing = client.Get("/etc/passwd");
  REQUIRE(missing);
  CHECK(missing->status == 404);
  CHECK(json::parse(missing->body, nullptr, false).contains("error"));
  const auto get_render = client.Get("/api/render");
  REQUIRE(get_render);
  CHECK(get_render->status >= 400);
  CHECK(get_render->status < 500);
  // Still serving.
  CHECK(post(port, "/api/render", ok).status == 200);
  CHECK(server.stop() == 0);
}

TEST_CASE("rayster serve names scenes by listed id only, never by a path", "[serve]") {
  Server server({scene("overlap.json")});
  const std::string secret = std::string(RAYSTER_TEST_DIR) + "/../scenes/default.json";
  for (const std::string& id :
       {std::string("../scenes/default.json"), std::string("../../etc/passwd"), secret,
        std::string("/etc/passwd"), std::string("%2e%2e%2fscenes%2fdefault.json"),
        std::string("..%2F..%2Fetc%2Fpasswd"), std::string("overlap.json"),
        std::string("./overlap"), std::string("overlap/../overlap"), std::string("default")}) {
    INFO(id);
    const Answer a = post(server.port(), "/api/render", json{{"scene", id}, {"size", "32x24"}});
    CHECK(a.status == 404);
    CHECK(a.body.value("error", "").find("unknown scene") != std::string::npos);
  }
  // Path-like URLs reach no file either.
  httplib::Client client("127.0.0.1", server.port());
  for (const char* url : {"/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/app.js/../../x",
                          "/scenes/default.json"}) {
    INFO(url);
    const auto r = client.Get(url);
    REQUIRE(r);
    CHECK((r->status == 404 || r->status == 400));
  }
  CHECK(post(server.port(), "/api/render", json{{"scene", "overlap"}, {"size", "32x24"}}).status ==
        200);
  CHECK(server.stop() == 0);
}

TEST_CASE("rayster serve under load: every answer 200 or 503, memory bounded, still serving",
          "[serve][load]") {
  Server server({scene("default.json")});
  const int port = server.port();
  const json body{{"scene", "default"}, {"size", "160x120"}};
  std::mutex mutex;
  std::string failures;
  const auto hammer = [&](std::chrono::seconds duration, std::atomic<int>& ok,
                          std::atomic<int>& busy, std::atomic<int>& bad) {
    std::vector<std::thread> clients;
    const auto until = std::chrono::steady_clock::now() + duration;
    for (int i = 0; i < 16; ++i)
      clients.emplace_back([&, i] {
        while (std::chrono::steady_clock::now() < until) {
          const Answer a =
              i % 4 == 0
                  ? post(port, "/api/explain",
                         json{{"scene", "default"}, {"size", "160x120"}, {"x", 80 + i}, {"y", 60}})
                  : post(port, "/api/render", body);
          if (a.status == 200 && a.body.is_object() && !a.body.contains("error"))
            ++ok;
          else if (a.status == 503 && a.retry_after == "1" && a.body.contains("error")) {
            ++busy;
            // A real client waits Retry-After; 50 ms keeps the pool full without running
            // the loopback out of ephemeral ports (a new connection per request).
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
          } else {
            ++bad;
            const std::lock_guard<std::mutex> lock(mutex);
            failures +=
                fmt::format("[{} {} {}] ", a.status, a.failure, a.body.dump().substr(0, 100));
          }
        }
      });
    for (std::thread& t : clients) t.join();
  };
  std::atomic<int> ok{0}, busy{0}, bad{0};
  hammer(std::chrono::seconds(3), ok, busy, bad);  // warm up: the allocator's pools fill
  const long warm = rss_kib(server.pid());
  hammer(std::chrono::seconds(12), ok, busy, bad);
  const long after = rss_kib(server.pid());
  INFO("200: " << ok << ", 503: " << busy << ", other: " << bad << "; RSS " << warm << " -> "
               << after << " KiB; " << failures);
  CHECK(bad == 0);
  CHECK(ok > 16);
  CHECK(busy > 0);  // 16 clients, 2 render slots: the pool must have refused some
  CHECK(after < warm + 256 * 1024);
  CHECK(post(port, "/api/render", body).status == 200);
  CHECK(server.stop() == 0);
}

TEST_CASE("rayster serve steps through both algorithms to the one-shot render", "[serve]") {
  Server server({scene("overlap.json")});
  const int port = server.port();
  const json base{{"scene", "overlap"}, {"size", "150x100"}};
  const auto step = [&](const std::string& renderer, int n, int every) {
    json body = base;
    body["renderer"] = renderer;
    body["step"] = n;
    body["every"] = every;
    return post(port, "/api/step", body);
  };
  const Answer render = post(port, "/api/render", base);
  REQUIRE(render.status == 200);
  const int triangles = render.body["triangles"].get<int>();
  REQUIRE(triangles > 100);
  // More than kMaxStepFrames steps are refused, with the --every that would do.
  const Answer many = step("raster", 0, 1);
  CHECK(many.status == 400);
  CHECK(many.body.value("error", "").find("use --every 2 or more") != std::string::npos);

  // The rasterizer: before the first triangle nothing is drawn; `every` triangles a step.
  const int every = (triangles + 49) / 50, steps = (triangles + every - 1) / every;
  const Answer zero = step("raster", 0, every);
  REQUIRE(zero.status == 200);
  CHECK(zero.body["steps"] == steps);
  CHECK(zero.body["done"] == 0);
  CHECK(zero.body["passed"] == 0);
  CHECK(zero.body["drawn"].empty());
  CHECK_FALSE(zero.body.contains("final"));
  const Answer one = step("raster", 1, every);
  REQUIRE(one.status == 200);
  CHECK(one.body["first"] == 0);
  CHECK(one.body["done"] == every);
  CHECK(one.body["passed"].get<int>() > 0);  // the first triangle on screen: nothing in front
  CHECK(one.body["failed"] == 0);
  for (const char* image : {"color", "outlined", "mask", "depth"})
    CHECK(one.body["images"][image].get<std::string>().rfind("data:image/png;base64,", 0) == 0);
  CHECK(one.body["images"]["color"] != one.body["images"]["outlined"]);
  // The last step: every triangle drawn, the image the render's.
  const Answer last = step("raster", steps, every);
  REQUIRE(last.status == 200);
  CHECK(last.body["done"] == triangles);
  REQUIRE(last.body.contains("final"));
  CHECK(last.body["final"]["pixels"] == 150 * 100);
  CHECK(last.body["final"]["differ"] == 0);
  CHECK(last.body["final"]["same_as_render"] == true);
  // In bigger steps the last one is the same image.
  const Answer coarse = step("raster", (triangles + 5 * every - 1) / (5 * every), 5 * every);
  REQUIRE(coarse.status == 200);
  CHECK(coarse.body["final"]["same_as_render"] == true);
  CHECK(coarse.body["images"]["color"] == last.body["images"]["color"]);

  // The ray caster: 3 x 2 tiles of 64x64, a ray per pixel of each traced tile.
  const Answer tile = step("raycast", 1, 1);
  REQUIRE(tile.status == 200);
  CHECK(tile.body["steps"] == 6);
  CHECK(tile.body["rays"] == 64 * 64);
  CHECK(tile.body["tiles"] == json::array({json::array({0, 0, 64, 64})}));
  const Answer traced = step("raycast", 6, 1);
  REQUIRE(traced.status == 200);
  CHECK(traced.body["rays"] == 150 * 100);
  CHECK(traced.body["final"]["same_as_render"] == true);

  // Bad steps: 400 with one message, and the server keeps serving.
  struct Case {
    json body;
    std::string phrase;
  };
  const std::vector<Case> cases{
      {{{"scene", "overlap"}, {"renderer", "raster"}, {"step", steps + 1}, {"every", every}},
       "/step:"},
      {{{"scene", "overlap"}, {"renderer", "raster"}, {"step", -1}, {"every", every}}, "/step:"},
      {{{"scene", "overlap"}, {"renderer", "gl"}, {"step", 0}}, "/renderer"},
      {{{"scene", "overlap"}, {"renderer", "raster"}, {"step", 0}, {"every", 0}}, "--every"},
      {{{"scene", "overlap"}, {"renderer", "raster"}}, "missing field \"step\""},
      {{{"scene", "overlap"}, {"renderer", "raster"}, {"step", "1"}}, "/step: expected an integer"},
  };
  for (const Case& c : cases) {
    INFO(c.body.dump());
    const Answer a = post(port, "/api/step", c.body);
    CHECK(a.status == 400);
    CHECK(a.body.value("error", "").find(c.phrase) != std::string::npos);
  }
  // The step fields belong to /api/step only.
  CHECK(post(port, "/api/render", json{{"scene", "overlap"}, {"step", 1}}).status == 400);
  CHECK(step("raycast", 0, 1).status == 200);
  CHECK(server.stop() == 0);
}

TEST_CASE("rayster serve steps the ray caster pixel by pixel, in its tile order", "[serve]") {
  Server server({scene("overlap.json")});
  const int port = server.port();
  const auto step = [&](const std::string& unit, int n, int every) {
    return post(port, "/api/step",
                json{{"scene", "overlap"},
                     {"size", "150x100"},
                     {"renderer", "raycast"},
                     {"unit", unit},
                     {"step", n},
                     {"every", every}});
  };
  const Answer zero = step("pixel", 0, 1);
  REQUIRE(zero.status == 200);
  CHECK(zero.body["steps"] == 150 * 100);  // no --steps frame cap: nothing is written
  CHECK(zero.body["rays"] == 0);
  CHECK_FALSE(zero.body.contains("current"));
  CHECK_FALSE(zero.body.contains("side"));
  // The order: the first 4x4 packet row by row, then the packet to its right.
  const std::vector<std::pair<int, json>> order{{1, {0, 0}}, {2, {1, 0}},  {5, {0, 1}},
                                                {6, {1, 1}}, {16, {3, 3}}, {17, {4, 0}}};
  for (const auto& [n, pixel] : order) {
    INFO("step " << n);
    const Answer a = step("pixel", n, 1);
    REQUIRE(a.status == 200);
    CHECK(a.body["rays"] == n);
    CHECK(a.body["first"] == n - 1);
    CHECK(a.body["current"] == pixel);
    CHECK(a.body["tiles"] == json::array({json::array({0, 0, 64, 64})}));
    // The side view of the step's last ray.
    REQUIRE(a.body.contains("side"));
    CHECK(a.body["side"]["pixel"] == pixel);
  }
  // A tile's last pixel: the same image as the tile step.
  const Answer by_pixel = step("pixel", 64 * 64, 1);
  const Answer by_tile = step("tile", 1, 1);
  REQUIRE(by_pixel.status == 200);
  REQUIRE(by_tile.status == 200);
  CHECK(by_pixel.body["images"]["color"] == by_tile.body["images"]["color"]);
  CHECK(by_pixel.body["current"] == json::array({63, 63}));
  // Half a tile: not the tile's image (the test can fail).
  CHECK(step("pixel", 2048, 1).body["images"]["color"] != by_tile.body["images"]["color"]);
  // The last step, in steps that do not divide the image: the one-shot render.
  for (int every : {1, 7, 4096}) {
    INFO("every " << every);
    const Answer last = step("pixel", (150 * 100 + every - 1) / every, every);
    REQUIRE(last.status == 200);
    CHECK(last.body["rays"] == 150 * 100);
    CHECK(last.body["current"] == json::array({149, 99}));
    CHECK(last.body["final"]["same_as_render"] == true);
    CHECK(last.body["final"]["differ"] == 0);
  }
  // Bad units: 400 with one message.
  const json bad_unit{{"scene", "overlap"}, {"renderer", "raycast"}, {"unit", "ray"}, {"step", 0}};
  CHECK(post(port, "/api/step", bad_unit).body.value("error", "").find("/unit: expected") !=
        std::string::npos);
  const Answer raster_unit =
      post(port, "/api/step",
           json{{"scene", "overlap"}, {"renderer", "raster"}, {"unit", "pixel"}, {"step", 0}});
  CHECK(raster_unit.status == 400);
  CHECK(raster_unit.body.value("error", "").find("the rasterizer steps by triangles") !=
        std::string::npos);
  CHECK(post(port, "/api/step",
             json{{"scene", "overlap"},
                  {"size", "150x100"},
                  {"renderer", "raycast"},
                  {"unit", "pixel"},
                  {"step", 15001}})
            .status == 400);
  CHECK(server.stop() == 0);
}

TEST_CASE("rayster serve draws the side view: sections, the ray, its crossings", "[serve]") {
  Server server({scene("overlap.json")});
  const int port = server.port();
  const json base{{"scene", "overlap"}, {"size", "150x100"}};
  // Without a pixel: the image's centre.
  const Answer centre = post(port, "/api/side", base);
  REQUIRE(centre.status == 200);
  CHECK(centre.body["pixel"] == json::array({75, 50}));
  json at = base;
  at["x"] = 70;
  at["y"] = 45;
  const Answer side = post(port, "/api/side", at);
  REQUIRE(side.status == 200);
  const json& s = side.body;
  CHECK(s["frustum"]["top"].get<double>() > 0.0);
  CHECK(s["frustum"]["bottom"].get<double>() < 0.0);
  CHECK(s["ray"]["from"][0].get<double>() == Approx(s["frustum"]["near"].get<double>()));
  const double slope = s["ray"]["slope"];
  CHECK(slope < s["frustum"]["top"].get<double>());
  CHECK(slope > s["frustum"]["bottom"].get<double>());
  REQUIRE(s["segments"].size() > 0);
  CHECK(s["segments_total"].get<std::size_t>() == s["segments"].size());
  // The crossings are the explanation's, and each lies on its triangle's section.
  json explain_body = at;
  const Answer e = post(port, "/api/explain", explain_body);
  REQUIRE(e.status == 200);
  const json& crossings = e.body["raycast"]["crossings"];
  REQUIRE(crossings.size() >= 2);  // overlap.json: in and out of the cube, the sphere
  REQUIRE(s["crossings"].size() == crossings.size());
  CHECK(s["nearest"] == e.body["raycast"]["nearest"]);
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    const json& c = s["crossings"][i];
    INFO("crossing " << i << ": " << c.dump());
    CHECK(c["object"] == crossings[i]["object"]);
    CHECK(c["prim"] == crossings[i]["prim"]);
    CHECK(c["t"] == crossings[i]["t"]);
    CHECK(c["at"][0].get<double>() == Approx(c["t"].get<double>()).epsilon(1e-4));
    // On the ray: y = slope d.
    CHECK(c["at"][1].get<double>() == Approx(slope * c["t"].get<double>()).margin(1e-4));
    double nearest_distance = 1e30;
    for (const json& g : s["segments"]) {
      if (g[4] != c["object"] || g[5] != c["prim"]) continue;
      const double ax = g[0], ay = g[1], bx = g[2], by = g[3];
      const double px = c["at"][0], py = c["at"][1];
      const double len2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
      const double u = std::clamp(((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / len2, 0.0, 1.0);
      nearest_distance =
          std::min(nearest_distance, std::hypot(px - ax - u * (bx - ax), py - ay - u * (by - ay)));
    }
    CHECK(nearest_distance < 1e-3);
  }
  // A big mesh: at most kSideMaxSegments (8,000) sections are sent, shared out between the
  // objects (the cube's few all of them), and the crossed triangles'.
  json big = at;
  big["set"] = {"/objects/1/shape/slices=1024", "/objects/1/shape/stacks=1024",
                "/objects/2/shape/rings=512", "/objects/2/shape/sides=1024"};
  const Answer many = post(port, "/api/side", big);
  REQUIRE(many.status == 200);
  const std::size_t total = many.body["segments_total"];
  std::size_t cut = 0, sent = 0;
  for (const json& o : many.body["objects"]) {
    cut += o["cut"].get<std::size_t>();
    sent += o["sent"].get<std::size_t>();
  }
  CHECK(cut == total);
  CHECK(total > 8000);
  CHECK(sent == many.body["segments"].size());
  CHECK(sent <= 8000 + many.body["crossings"].size());
  CHECK(sent > 7900);
  CHECK(many.body["objects"][0]["sent"] == many.body["objects"][0]["cut"]);  // the cube
  for (const json& c : many.body["crossings"]) {
    bool drawn = false;
    for (const json& g : many.body["segments"]) drawn |= g[4] == c["object"] && g[5] == c["prim"];
    CHECK(drawn);
  }
  // Bad requests: 4xx with one message, as /api/explain's.
  struct Case {
    json body;
    int status;
    std::string phrase;
  };
  const std::vector<Case> cases{
      {{{"scene", "overlap"}, {"size", "150x100"}, {"x", 150}, {"y", 0}},
       400,
       "--explain: pixel 150,0 is outside the 150x100 image"},
      {{{"scene", "overlap"}, {"x", 3}}, 400, "missing field \"y\""},
      {{{"scene", "overlap"}, {"x", "3"}, {"y", 1}}, 400, "/x: expected an integer"},
      {{{"scene", "overlap"}, {"step", 1}}, 400, "unknown field \"step\""},
      {{{"scene", "../scenes/overlap.json"}}, 404, "unknown scene"},
      {{{"scene", "overlap"}, {"set", {"/camera/fovy=500"}}}, 400, "/camera/fovy"},
      {{{"scene", "overlap"}, {"size", "3000x3000"}}, 413, "larger than the viewer's limit"},
  };
  for (const Case& c : cases) {
    INFO(c.body.dump());
    const Answer a = post(port, "/api/side", c.body);
    CHECK(a.status == c.status);
    const std::string message = a.body.value("error", "");
    INFO(message);
    CHECK(message.find(c.phrase) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
  CHECK(post(port, "/api/side", std::string("{x")).status == 400);
  CHECK(post(port, "/api/side", base).status == 200);  // still serving
  CHECK(server.stop() == 0);
}

TEST_CASE("rayster serve counts what each renderer did, as --counters --json does", "[serve]") {
  Server server({scene("overlap.json")});
  const Answer c = post(server.port(), "/api/counters",
                        json{{"scene", "overlap"}, {"size", "160x120"}, {"cull", "back"}});
  REQUIRE(c.status == 200);
  CHECK(c.body["raycast"]["rays"] == 160 * 120);
  CHECK(c.body["commands"]["raster"].get<std::string>().find("--cull back") != std::string::npos);
  // The same numbers as the command lines the page shows.
  for (const char* renderer : {"raycast", "raster"}) {
    const std::string command = c.body["commands"][renderer].get<std::string>();
    REQUIRE(command.rfind("rayster ", 0) == 0);
    const std::string line = std::string(RAYSTER_BINARY) + " " + command.substr(8) + " -q";
    INFO(line);
    FILE* pipe = popen(line.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string out;
    char buffer[4096];
    for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    CHECK(pclose(pipe) == 0);
    CHECK(json::parse(out, nullptr, false) == c.body[renderer]);
  }
  CHECK(c.body["raster"]["triangles_culled"].get<int>() > 0);
  CHECK(post(server.port(), "/api/counters", json{{"scene", "overlap"}, {"step", 1}}).status ==
        400);
  CHECK(server.stop() == 0);
}

TEST_CASE("rayster serve renders real OpenGL's image when the build has it", "[serve]") {
  Server server({scene("overlap.json")});
  httplib::Client client("127.0.0.1", server.port());
  const auto listing = client.Get("/api/scenes");
  REQUIRE(listing);
  const bool gl = json::parse(listing->body)["gl"].get<bool>();
  const Answer a = post(server.port(), "/api/gl",
                        json{{"scene", "overlap"}, {"size", "96x72"}, {"cull", "back"}});
  if (!gl) {
    CHECK(a.status == 404);
    CHECK(a.body.value("error", "").find("no OpenGL") != std::string::npos);
    return;
  }
  REQUIRE(a.status == 200);
  CHECK_FALSE(a.body["renderer"].get<std::string>().empty());
  CHECK(a.body["image"].get<std::string>().rfind("data:image/png;base64,", 0) == 0);
  CHECK(a.body["command"].get<std::string>().find("rayster gl") == 0);
  CHECK(a.body["command"].get<std::string>().find("--cull back") != std::string::npos);
  const Answer bad =
      post(server.port(), "/api/gl", json{{"scene", "overlap"}, {"set", {"/camera/near=-1"}}});
  CHECK(bad.status == 400);
  CHECK(bad.body.value("error", "").find("/camera/near") != std::string::npos);
  CHECK(server.stop() == 0);
}
