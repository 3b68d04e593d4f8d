#version 330 core
// The surface under one pixel, for the viewport's probe: eye-space position and normal, as the
// per_fragment shader sees them (interpolated), which face is seen, and which triangle is drawn there.

in vec3 v_position_eye;
in vec3 v_normal_eye;
in float v_normal_length;

layout(location = 0) out vec4 position_out;  // xyz: V, eye space; w: 1 where the object covers the pixel
layout(location = 1) out vec4 normal_out;    // xyz: (M⁻¹)ᵀn as per_fragment has it before GL's normal rule
                                             // (unit under an identity transform); w: 1 front, 0 back face
layout(location = 2) out vec4 triangle_out;  // x: gl_PrimitiveID, the row of Mesh.indices (exact below 2^24);
                                             // y: the object's index in the scene

uniform float object_index;

void main() {
    position_out = vec4(v_position_eye, 1.0);
    normal_out = vec4(normalize(v_normal_eye) * v_normal_length, gl_FrontFacing ? 1.0 : 0.0);
    triangle_out = vec4(float(gl_PrimitiveID), object_index, 0.0, 1.0);
}
