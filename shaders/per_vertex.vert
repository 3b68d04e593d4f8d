#version 330 core
// Gouraud shading, as GL 1.x does: the equation at each vertex, front and back colours interpolated; with
// FLAT_SHADING (lighting.glsl) each triangle takes its last vertex's colours instead, as glShadeModel(GL_FLAT).
#include "lighting.glsl"

uniform mat4 model_view;     // object → eye: the view times the object transform
uniform mat4 projection;     // eye → clip
uniform mat3 normal_matrix;  // (M⁻¹)ᵀ of model_view's 3×3

in vec3 in_position;  // object space
in vec3 in_normal;    // object space, unit
in vec4 in_color;     // the vertex's current colour (glColor), which ColorMaterial tracks

VERTEX_COLOR_INTERPOLATION out vec4 v_front_primary;
VERTEX_COLOR_INTERPOLATION out vec4 v_front_secondary;
VERTEX_COLOR_INTERPOLATION out vec4 v_back_primary;
VERTEX_COLOR_INTERPOLATION out vec4 v_back_secondary;

void main() {
    vec4 position_eye = model_view * vec4(in_position, 1.0);
    vec3 V = position_eye.xyz;                                                      // eye space
    vec3 n = scaled_normal(normal_matrix * in_normal, normal_rule, normal_scale);  // eye space
    MaterialState front = front_material;  // an if, not ?: (GLSL ES 3.00 has no ?: of structs: the web page)
    if (color_material_front) front = tracked_material(front_material, in_color, color_material_mode);
    lit_colors(V, n, front, v_front_primary, v_front_secondary);
    if (TWO_SIDE) {  // t_bs: the back material with −n
        MaterialState back = back_material;
        if (color_material_back) back = tracked_material(back_material, in_color, color_material_mode);
        lit_colors(V, -n, back, v_back_primary, v_back_secondary);
    } else {
        v_back_primary = v_front_primary;
        v_back_secondary = v_front_secondary;
    }
    gl_Position = projection * position_eye;
}
