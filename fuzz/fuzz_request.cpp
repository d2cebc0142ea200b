// fuzz_request.cpp: the viewer's request bodies (app/serve_request.h) from arbitrary bytes.
// The bytes are the body of a POST to each API in turn, against one served scene (the
// built-in default scene, id "default"). parse_request must give a request or an HttpError
// with a 4xx status and a one-line message of readable length; anything else is a finding.
// A request's edits then go where cmd_serve.cpp's prepare_job sends them (parse_overrides and
// the loader), where only an InputError (the server's 400) is clean.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/serve_request.h"
#include "common/scene_overrides.h"
#include "fuzz/fuzz_support.h"

namespace {

using rayster::app::Api;

const std::vector<rayster::app::SceneEntry>& served() {
  static const std::vector<rayster::app::SceneEntry> scenes = [] {
    rayster::app::SceneEntry e;
    e.id = "default";
    e.label = "built-in default scene";
    e.document = rayster::read_scene_document("");
    e.scene = rayster::scene_from_document(e.document, {}, "");
    std::vector<rayster::app::SceneEntry> v;
    v.push_back(std::move(e));
    return v;
  }();
  return scenes;
}

void check_refusal(const rayster::app::HttpError& e) {
  bool one_line = e.message.size() <= 1024;
  for (char c : e.message)
    if (static_cast<unsigned char>(c) < 0x20) one_line = false;
  if (e.status >= 400 && e.status < 500 && one_line) return;
  std::fprintf(stderr, "bad refusal: status %d, message \"%s\"\n", e.status, e.message.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string body(reinterpret_cast<const char*>(data), size);
  const auto& scenes = served();
  std::vector<std::string> edits;
  for (Api api : {Api::Render, Api::Explain, Api::Step, Api::Counters, Api::Gl, Api::Side}) {
    rayster::fuzz::expect_clean([&] {
      try {
        const rayster::app::RenderRequest r = rayster::app::parse_request(body, scenes, api);
        if (r.scene != &scenes[0]) {
          std::fprintf(stderr, "a request without a served scene\n");
          std::abort();
        }
        if (api == Api::Render) edits = r.set;
      } catch (const rayster::app::HttpError& e) {
        check_refusal(e);
      }
    });
  }
  if (!edits.empty())
    rayster::fuzz::expect_clean([&] {
      (void)rayster::scene_from_document(scenes[0].document, rayster::parse_overrides(edits),
                                         scenes[0].path);
    });
  return 0;
}
