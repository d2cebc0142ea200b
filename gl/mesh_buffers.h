// mesh_buffers.h: one object's triangles in OpenGL buffer objects, uploaded once (as an
// application with static geometry would), drawn with glDrawElements / glDrawArrays.
//
//   indexed  the mesh as it is: one vertex per mesh vertex (position, normal, texcoord) and
//            the triangles as indices, in mesh order: the colour pass of gouraud and phong
//   soup     three vertices per triangle, in mesh order, each carrying a per-triangle value:
//            the face normal (flat shading: GL_FLAT takes the provoking vertex's colour, so
//            every vertex of a triangle must light alike) and a unique colour (the ID pass)
//
// Both hold the very same position floats, so every pass rasterizes the same fragments.
#pragma once

#include <cstdint>

#include "common/vertex_stage.h"
#include "gl/gl_api.h"

namespace rayster::gl {

struct Vertex {
  vec3 position;  // object space
  vec3 normal;    // object space
  vec2 texcoord;
  std::uint8_t id[4];  // soup only: the triangle's ID colour (see encode_id)
};

class MeshBuffers {
 public:
  // Uploads the indexed buffers; the soup is made on first use (it is 3x the vertices).
  // `first_id`: the global ID of the object's triangle 0 (see encode_id).
  MeshBuffers(const ShadedObject& object, std::uint32_t first_id);
  ~MeshBuffers();
  MeshBuffers(const MeshBuffers&) = delete;
  MeshBuffers& operator=(const MeshBuffers&) = delete;

  // Every triangle, indexed (smooth vertex normals).
  void draw_indexed() const;
  // Every triangle as a soup with face normals and ID colours (glColorPointer).
  void draw_soup();

 private:
  void bind(GLuint vbo, bool with_color) const;
  void make_soup();

  const ShadedObject* object_;
  std::uint32_t first_id_;
  GLuint vbo_ = 0, ibo_ = 0, soup_ = 0;
  GLsizei index_count_ = 0, soup_count_ = 0;
};

// Triangle IDs as flat colours: global ID g (1 + the triangle's index over all objects in
// scene order; 0 is the background) as RGBA bytes, R the lowest.
void encode_id(std::uint32_t g, std::uint8_t out[4]);
std::uint32_t decode_id(const std::uint8_t in[4]);

}  // namespace rayster::gl
