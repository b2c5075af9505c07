#version 330 core
#include "deform.glsl"
// The deformation alone, captured by transform feedback into a buffer (engine/gl/renderer.py): a face that holds
// still is drawn from that buffer with face.vert's PRE_DEFORMED variant instead of re-running the loop per frame.
in vec3 a_position;
in vec3 a_normal;
in ivec2 a_span;

out vec3 tf_position;
out vec3 tf_normal;
#ifdef WRINKLES
out vec4 tf_lines;  // the skin-line weights (deform.glsl line_weights), for face.vert's PRE_DEFORMED
#endif

void main() {
#ifdef WRINKLES
    vec3 strain;
    deform(a_position, a_normal, a_span, tf_position, tf_normal, strain);
    tf_lines = line_weights(a_position, a_normal, strain);
#else
    deform(a_position, a_normal, a_span, tf_position, tf_normal);
#endif
}
