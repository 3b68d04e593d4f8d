#version 330 core
// An object drawn with GL_LIGHTING off: each vertex has its current colour (glColor), clamped to [0, 1] as GL
// clamps it (GL 2.1 §2.14.8), interpolated across the primitive, or the provoking vertex's under GL_FLAT.

uniform mat4 model_view;     // object → eye
uniform mat4 projection;     // eye → clip

in vec3 in_position;
in vec4 in_color;            // the current colour of the vertex, any real

#ifdef FLAT_SHADING
flat out vec4 v_color;
#else
out vec4 v_color;
#endif

void main() {
    v_color = clamp(in_color, 0.0, 1.0);
    gl_Position = projection * model_view * vec4(in_position, 1.0);
}
