// obj_loader.h: Wavefront OBJ meshes and their MTL materials, through tinyobjloader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/material.h"
#include "common/mesh.h"

namespace rayster {

// One material of an OBJ file's MTL library, mapped onto the OpenGL material (material.h).
struct ObjMaterial {
  Material material;                 // name = the newmtl name; no texture loaded (see texture_path)
  std::string mtl_path;              // the .mtl file it was read from
  std::string texture_path;          // map_Kd resolved against the .mtl's folder; "" for none
  std::vector<std::string> used;     // MTL statements that made the material ("Kd", "map_Kd")
  std::vector<std::string> ignored;  // statements read but not part of the OpenGL model
  std::vector<std::string> warnings;  // what changes the look, or could not be used
};

// The faces of an OBJ file that share one usemtl material: one draw call's worth.
struct ObjGroup {
  std::string material_name;         // the usemtl name; "" for faces without a known material
  int material = -1;                 // index into ObjModel::materials; -1 for none
  Mesh mesh;                         // the group's triangles, in file order; its own vertices
  std::vector<std::uint32_t> faces;  // per triangle: its face's index among all faces of the
                                     // file (0 = the first 'f' line)
  std::string summary;  // for `rayster info`: usemtl "red": faces 0-3, 8 of 12 (lines 9-12, 20)
};

struct ObjModel {
  std::vector<ObjGroup> groups;        // in the order their first face appears in the file
  std::vector<ObjMaterial> materials;  // every material of every mtllib file, in file order
  std::vector<std::string> warnings;   // "line 7: ..." : what was read but not drawn
  std::size_t face_count = 0;          // 'f' lines
  std::vector<int> face_lines;         // line of each face
};

// Loads the file's faces, triangulated (polygon.h: ear clipping, so concave polygons come out
// right and a convex one as the fan from its first vertex), grouped by usemtl material, with
// the materials of its mtllib files. Normals and texture coordinates are kept when the file has
// them; smooth normals are computed over the whole file when it has none. Throws InputError
// naming the file (and line) when the file is missing, unreadable, not text, empty, has no faces
// or is malformed; a missing .mtl or texture is a warning.
ObjModel load_obj_model(const std::string& path);

// Every face of the file in one mesh (primID = the triangle's index in file order), no
// materials: the geometry alone.
Mesh load_obj(const std::string& path);

}  // namespace rayster
