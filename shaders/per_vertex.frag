#version 330 core
// Gouraud (or flat) shading: picks the interpolated (or provoking vertex's) front or back colour by the
// window-space orientation.
#include "lighting.glsl"

VERTEX_COLOR_INTERPOLATION in vec4 v_front_primary;
VERTEX_COLOR_INTERPOLATION in vec4 v_front_secondary;
VERTEX_COLOR_INTERPOLATION in vec4 v_back_primary;
VERTEX_COLOR_INTERPOLATION in vec4 v_back_secondary;

out vec4 frag_color;

void main() {
    // One-sided, the back colours equal the front ones; a one-sided variant reads only the front pair, so
    // the back pair is neither passed on nor interpolated.
    frag_color = gl_FrontFacing || !TWO_SIDE ? color_sum(v_front_primary, v_front_secondary)
                                             : color_sum(v_back_primary, v_back_secondary);
}
