#version 330 core
// Per-pixel lighting: the same equation with the interpolated position, the renormalised normal direction at
// the interpolated length ‖(M⁻¹)ᵀn‖ (then GL's normal rule), and the interpolated vertex colour.
#include "lighting.glsl"

in vec3 v_position_eye;
in vec3 v_normal_eye;
in float v_normal_length;
in vec4 v_color;

out vec4 frag_color;

void main() {
    // eye space; 0 where the interpolated normal vanishes
    vec3 n = scaled_normal(safe_normalize(v_normal_eye) * v_normal_length, normal_rule, normal_scale);
    vec4 primary;
    vec4 secondary;
    if (gl_FrontFacing || !TWO_SIDE) {
        MaterialState front = front_material;  // an if, not ?: (GLSL ES 3.00 has no ?: of structs: the web page)
        if (color_material_front) front = tracked_material(front_material, v_color, color_material_mode);
        lit_colors(v_position_eye, n, front, primary, secondary);
    } else {  // a back face, two-sided: the back material with −n
        MaterialState back = back_material;
        if (color_material_back) back = tracked_material(back_material, v_color, color_material_mode);
        lit_colors(v_position_eye, -n, back, primary, secondary);
    }
    frag_color = color_sum(primary, secondary);
}
