// fixed_function.h: the common scene's camera, lights and materials as OpenGL state, one GL
// call per field (the seed's glMaterialfv / glLightfv blocks, read back the other way).
#pragma once

#include <span>
#include <string>

#include "common/camera.h"
#include "common/light.h"
#include "common/material.h"
#include "gl/gl_api.h"

namespace rayster::gl {

// glViewport, the projection and the orientation: the common camera's glm::perspective with
// clip y negated, glClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE) and glFrontFace(GL_CW).
// The two flips cancel in the image, but make llvmpipe's fill rule top-left in image
// coordinates (its native rule keeps left and bottom edges) and keep GL's depth range; the
// winding seen by GL flips once, hence GL_CW for docs/conventions.md's counter-clockwise front
// faces.
void load_camera(const Camera& camera);

// glLightModel (ambient, local viewer, two side) and glLight for every light: position and
// spot direction given with the view matrix loaded (frame "world") or identity (frame
// "eye"), exactly as docs/conventions.md says a scene's light is meant. Directional lights get
// cutoff 180: OpenGL applies the spot cone to them, the seed (and docs/conventions.md) do not; with
// `spot_on_directional` they keep the scene's cutoff, so GL does what real OpenGL code would
// (`rayster gl --spot-on-directional`, lecture 10).
// Leaves GL_MODELVIEW current. Throws InputError naming `scene_path` when there are more
// lights than GL has.
void load_lights(const LightModel& model, std::span<const Light> lights, const mat4& view,
                 int max_lights, const std::string& scene_path, bool spot_on_directional = false);

// glMaterial for both faces (GL_FRONT_AND_BACK: the scene has one material per object).
void load_material(const Material& m);

}  // namespace rayster::gl
