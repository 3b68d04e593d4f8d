#version 330 core
// The picture's texel under each pixel, unblended (the picture is opaque and drawn 1:1, nearest).

uniform sampler2D picture;

in vec2 v_uv;

out vec4 frag_color;

void main() {
    frag_color = texture(picture, v_uv);
}
