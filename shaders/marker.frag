#version 330 core
// A light marker in its light's diffuse colour, shaded by facing so its shape reads on any background.

uniform vec3 color;

in vec3 v_normal_eye;

out vec4 frag_color;

void main() {
    float facing = abs(normalize(v_normal_eye).z);
    frag_color = vec4(color * (0.45 + 0.55 * facing), 1.0);
}
