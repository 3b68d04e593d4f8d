#version 330 core
// Gouraud shading, as GL 1.x does: the equation at each vertex, front and back colours interpolated; with
// FLAT_SHADING (lighting.glsl) each triangle takes its last vertex's colours instead, as glShadeModel(GL_FLAT).
#include "lighting.glsl"

uniform mat4 model_view;     // object → eye
uniform mat4 projection;     // eye → clip
uniform mat3 normal_matrix;  // inverse transpose of model_view's 3×3

in vec3 in_position;  // object space
in vec3 in_normal;    // object space, unit

VERTEX_COLOR_INTERPOLATION out vec4 v_front_primary;
VERTEX_COLOR_INTERPOLATION out vec4 v_front_secondary;
VERTEX_COLOR_INTERPOLATION out vec4 v_back_primary;
VERTEX_COLOR_INTERPOLATION out vec4 v_back_secondary;

void main() {
    vec4 position_eye = model_view * vec4(in_position, 1.0);
    vec3 V = position_eye.xyz;                       // eye space
    vec3 n = safe_normalize(normal_matrix * in_normal);  // eye space, unit
    lit_colors(V, n, front_material, v_front_primary, v_front_secondary);
    if (TWO_SIDE) {  // t_bs: the back material with −n
        lit_colors(V, -n, back_material, v_back_primary, v_back_secondary);
    } else {
        v_back_primary = v_front_primary;
        v_back_secondary = v_front_secondary;
    }
    gl_Position = projection * position_eye;
}
