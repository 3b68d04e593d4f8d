#version 330 core
// Per-pixel lighting: the same equation with the interpolated position and renormalised normal.
#include "lighting.glsl"

in vec3 v_position_eye;
in vec3 v_normal_eye;

out vec4 frag_color;

void main() {
    vec3 n = safe_normalize(v_normal_eye);  // eye space, unit (0 where the interpolated normal vanishes)
    vec4 primary;
    vec4 secondary;
    if (gl_FrontFacing || !TWO_SIDE) {
        lit_colors(v_position_eye, n, front_material, primary, secondary);
    } else {  // a back face, two-sided: the back material with −n
        lit_colors(v_position_eye, -n, back_material, primary, secondary);
    }
    frag_color = color_sum(primary, secondary);
}
