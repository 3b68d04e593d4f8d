#version 330 core
// A light marker in its light's diffuse colour, shaded by facing so its shape reads on any background, with
// a rim in a contrasting grey (light for a dark colour, dark for a light one): a black or negative light's
// marker is still seen against the dark background.

uniform vec3 color;

in vec3 v_normal_eye;

out vec4 frag_color;

const float RIM = 0.4;  // |n_z| below this (the silhouette) is rim

void main() {
    float facing = abs(normalize(v_normal_eye).z);
    float luminance = dot(color, vec3(0.2126, 0.7152, 0.0722));
    vec3 rim_color = luminance < 0.5 ? vec3(0.92) : vec3(0.12);
    vec3 body = color * (0.45 + 0.55 * facing);
    frag_color = vec4(mix(rim_color, body, smoothstep(0.0, RIM, facing)), 1.0);
}
