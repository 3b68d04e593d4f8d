#version 330 core
// An unlit object's colour: its vertices' current colours, as unlit.vert passes them on.

#ifdef FLAT_SHADING
flat in vec4 v_color;
#else
in vec4 v_color;
#endif

out vec4 frag_color;

void main() {
    frag_color = v_color;
}
