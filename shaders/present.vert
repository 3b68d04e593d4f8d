#version 330 core
// The 3D view's picture put on the window's framebuffer as it is, before ImGui draws over it: one quad
// covering the viewport set for it, from gl_VertexID (no vertex buffer).

out vec2 v_uv;

void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);  // (0,0) (1,0) (0,1) (1,1): a triangle strip
    v_uv = corner;  // GL's rows are bottom-up in the texture and in the framebuffer alike
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
