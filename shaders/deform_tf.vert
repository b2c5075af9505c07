#version 330 core
#include "deform.glsl"
// The deformation alone, captured by transform feedback into a buffer (engine/gl/renderer.py): a face that holds
// still is drawn from that buffer with face.vert's PRE_DEFORMED variant instead of re-running the loop per frame.
in vec3 a_position;
in vec3 a_normal;
in ivec2 a_span;

out vec3 tf_position;
out vec3 tf_normal;

void main() {
    deform(a_position, a_normal, a_span, tf_position, tf_normal);
}
