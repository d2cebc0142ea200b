// obj_loader.h: Wavefront OBJ meshes through tinyobjloader.
#pragma once

#include <string>

#include "common/mesh.h"

namespace rayster {

// Loads every shape in the file into one mesh, faces triangulated in file order (so primID is
// the triangle's index in file order). Normals and texture coordinates are kept when the file
// has them; smooth normals are computed when it has none. Throws InputError naming the file
// (and line where tinyobjloader reports one) when the file is missing, unreadable or empty.
Mesh load_obj(const std::string& path);

}  // namespace rayster
