#version 330 core
// Per-pixel lighting: passes the eye-space position and normal on; the equation runs per fragment.

uniform mat4 model_view;     // object → eye
uniform mat4 projection;     // eye → clip
uniform mat3 normal_matrix;  // inverse transpose of model_view's 3×3

in vec3 in_position;  // object space
in vec3 in_normal;    // object space, unit

out vec3 v_position_eye;
out vec3 v_normal_eye;

void main() {
    vec4 position_eye = model_view * vec4(in_position, 1.0);
    v_position_eye = position_eye.xyz;
    v_normal_eye = normal_matrix * in_normal;
    gl_Position = projection * position_eye;
}
