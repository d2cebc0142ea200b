// shapes.h: the built-in shapes, tessellated once here so both renderers see the same
// triangles. Every parameter has a default (docs/scene-format.md lists them); tessellation is
// deterministic, triangles wind counter-clockwise seen from outside, normals are unit length
// and every vertex has texture coordinates. The triangle order (primID) of each shape is
// documented next to its generator in shapes.cpp.
#pragma once

#include <string>
#include <variant>

#include "common/mesh.h"

namespace rayster {

struct SphereShape {  // centred at the origin; stacks from +y (north pole) to -y
  float radius = 1.0f;
  int slices = 32;  // around the y axis, >= 3
  int stacks = 16;  // pole to pole, >= 2
};
struct CubeShape {    // axis-aligned, centred at the origin
  float size = 1.0f;  // edge length (as glutSolidCube)
  int divisions = 1;  // quads per edge on each face, >= 1
};
struct PlaneShape {   // in the xz plane (y = 0), normal +y, centred at the origin; not closed
  float size = 1.0f;  // edge length
  int divisions = 1;  // quads per edge, >= 1
};
struct CylinderShape {  // axis y, from y = -height/2 to +height/2
  float radius = 1.0f;
  float height = 2.0f;
  int slices = 32;   // >= 3
  int stacks = 1;    // >= 1
  bool caps = true;  // closed with discs at both ends
};
struct ConeShape {  // axis y, base disc at y = -height/2, apex at +height/2
  float radius = 1.0f;
  float height = 2.0f;
  int slices = 32;  // >= 3
  int stacks = 1;   // >= 1
  bool cap = true;  // closed with the base disc
};
struct TorusShape {            // around the y axis, centred at the origin
  float major_radius = 1.0f;   // centre of the tube
  float minor_radius = 0.25f;  // radius of the tube
  int rings = 32;              // around the y axis, >= 3
  int sides = 16;              // around the tube, >= 3
};
struct TeapotShape {     // Newell's Utah teapot from its 32 published Bezier patches
  float size = 1.0f;     // total height, base (y = 0) to the top of the lid knob
  int subdivisions = 8;  // quads per patch edge, >= 1
};

using ShapeSpec = std::variant<SphereShape, CubeShape, PlaneShape, CylinderShape, ConeShape,
                               TorusShape, TeapotShape>;

// Tessellate a shape into a mesh (object space).
Mesh tessellate(const ShapeSpec& shape);

// "sphere", "cube", ...: the scene-file name of the shape.
std::string shape_type_name(const ShapeSpec& shape);
// One line: type and parameters, e.g. "sphere radius=1 slices=32 stacks=16".
std::string to_string(const ShapeSpec& shape);

// Whether the shape is a closed surface (not the plane, the teapot, an uncapped cylinder or cone).
bool is_closed(const ShapeSpec& shape);

}  // namespace rayster
