#version 330 core
// Per-pixel lighting: passes the eye-space position, normal and vertex colour on; the equation runs per fragment.

uniform mat4 model_view;     // object → eye: the view times the object transform
uniform mat4 projection;     // eye → clip
uniform mat3 normal_matrix;  // (M⁻¹)ᵀ of model_view's 3×3

in vec3 in_position;  // object space
in vec3 in_normal;    // object space, unit
in vec4 in_color;     // the vertex's current colour (glColor), which ColorMaterial tracks

out vec3 v_position_eye;
out vec3 v_normal_eye;     // (M⁻¹)ᵀn: its direction is interpolated and renormalised per fragment
out float v_normal_length; // ‖(M⁻¹)ᵀn‖, interpolated: the length GL's normal rule starts from
out vec4 v_color;

void main() {
    vec4 position_eye = model_view * vec4(in_position, 1.0);
    v_position_eye = position_eye.xyz;
    v_normal_eye = normal_matrix * in_normal;
    v_normal_length = length(v_normal_eye);
    v_color = in_color;
    gl_Position = projection * position_eye;
}
