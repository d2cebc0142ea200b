#include "common/frame.h"

namespace rayster {

namespace {
// The inverse transpose of the model-view's upper 3x3: transforms normals so they stay
// perpendicular to the surface under non-uniform scale.
mat3 normal_matrix(const mat4& model_view) {
  return glm::transpose(glm::inverse(mat3(model_view)));
}
}  // namespace

Frame::Frame(const Scene& s, const RenderOptions& o)
    : scene(&s), options(o), camera(s.camera, s.image.width, s.image.height) {
  update();
}

void Frame::update() {
  const Scene& s = *scene;
  camera = Camera(s.camera, s.image.width, s.image.height);
  lights = lights_to_eye(s.lights, camera.view());
  objects.resize(s.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const Object& object = s.objects[i];
    const Material& material = s.materials.at(std::size_t(object.material));
    Uniforms u;
    u.model_view = camera.view() * object.model;
    u.projection = camera.projection();
    u.normal_matrix = normal_matrix(u.model_view);
    u.material = &material;
    u.light_model = &s.light_model;
    u.lights = lights;  // a span over this frame's vector (frame.h: move-only)
    run_vertex_stage(object, material, u, options.shading, options.threads, objects[i]);
  }
}

Frame make_frame(const Scene& scene, const RenderOptions& options) {
  return Frame(scene, options);
}

}  // namespace rayster
