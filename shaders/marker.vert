#version 330 core
// Light markers in the viewport (not lit by the lesson's equation): a sphere, arrow or cone.

uniform mat4 model_view;     // marker → eye
uniform mat4 projection;     // eye → clip
uniform mat3 normal_matrix;  // inverse transpose of model_view's 3×3

in vec3 in_position;
in vec3 in_normal;

out vec3 v_normal_eye;

void main() {
    v_normal_eye = normal_matrix * in_normal;
    gl_Position = projection * model_view * vec4(in_position, 1.0);
}
