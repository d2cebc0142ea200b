#include "gl/mesh_buffers.h"

#include <cstddef>
#include <vector>

namespace rayster::gl {

void encode_id(std::uint32_t g, std::uint8_t out[4]) {
  for (int i = 0; i < 4; ++i) out[i] = std::uint8_t(g >> (8 * i));
}

std::uint32_t decode_id(const std::uint8_t in[4]) {
  std::uint32_t g = 0;
  for (int i = 0; i < 4; ++i) g |= std::uint32_t(in[i]) << (8 * i);
  return g;
}

namespace {

GLuint upload(GLenum target, const void* data, std::size_t bytes) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(target, b);
  glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
  glBindBuffer(target, 0);
  return b;
}

// The face normal in object space, pointing as docs/conventions.md's flat shading's does in eye
// space: n_eye = normalize((v1 - v0) x (v2 - v0)) from the eye-space vertices. GL turns a normal
// into eye space with the inverse transpose of the model-view's 3x3 (M) and renormalizes
// (GL_NORMALIZE), so hand it M^T n_eye: (M^-T)(M^T n_eye) = n_eye.
vec3 face_normal_object(const ShadedObject& o, const uvec3& t) {
  const vec3 v0 = o.varyings[t.x].p_eye, v1 = o.varyings[t.y].p_eye, v2 = o.varyings[t.z].p_eye;
  const vec3 n_eye = normalize_or_zero(glm::cross(v1 - v0, v2 - v0));
  return glm::transpose(mat3(o.uniforms.model_view)) * n_eye;
}

}  // namespace

MeshBuffers::MeshBuffers(const ShadedObject& object, std::uint32_t first_id)
    : object_(&object), first_id_(first_id) {
  const Mesh& mesh = object.object->mesh;
  std::vector<Vertex> vertices(mesh.vertex_count());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    vertices[i].position = mesh.positions[i];
    vertices[i].normal = i < mesh.normals.size() ? mesh.normals[i] : vec3(0.0f);
    vertices[i].texcoord = i < mesh.texcoords.size() ? mesh.texcoords[i] : vec2(0.0f);
  }
  static_assert(sizeof(uvec3) == 3 * sizeof(std::uint32_t));
  vbo_ = upload(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(Vertex));
  ibo_ =
      upload(GL_ELEMENT_ARRAY_BUFFER, mesh.triangles.data(), mesh.triangles.size() * sizeof(uvec3));
  index_count_ = GLsizei(mesh.triangles.size() * 3);
}

MeshBuffers::~MeshBuffers() {
  const GLuint buffers[] = {vbo_, ibo_, soup_};
  glDeleteBuffers(3, buffers);
}

void MeshBuffers::make_soup() {
  const Mesh& mesh = object_->object->mesh;
  std::vector<Vertex> soup(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const uvec3& tri = mesh.triangles[t];
    const vec3 n = face_normal_object(*object_, tri);
    for (int k = 0; k < 3; ++k) {
      Vertex& v = soup[3 * t + std::size_t(k)];
      const std::uint32_t i = tri[k];
      v.position = mesh.positions[i];
      v.normal = n;
      v.texcoord = i < mesh.texcoords.size() ? mesh.texcoords[i] : vec2(0.0f);
      encode_id(first_id_ + std::uint32_t(t), v.id);
    }
  }
  soup_ = upload(GL_ARRAY_BUFFER, soup.data(), soup.size() * sizeof(Vertex));
  soup_count_ = GLsizei(soup.size());
}

void MeshBuffers::bind(GLuint vbo, bool with_color) const {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex),
                  reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glNormalPointer(GL_FLOAT, sizeof(Vertex),
                  reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex),
                    reinterpret_cast<const void*>(offsetof(Vertex, texcoord)));
  if (with_color) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex),
                   reinterpret_cast<const void*>(offsetof(Vertex, id)));
  } else {
    glDisableClientState(GL_COLOR_ARRAY);
  }
}

void MeshBuffers::draw_indexed() const {
  if (index_count_ == 0) return;
  bind(vbo_, false);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshBuffers::draw_soup() {
  if (object_->object->mesh.triangles.empty()) return;
  if (!soup_) make_soup();
  bind(soup_, true);
  glDrawArrays(GL_TRIANGLES, 0, soup_count_);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace rayster::gl
