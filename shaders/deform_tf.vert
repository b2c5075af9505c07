#version 330 core
#include "deform.glsl"
// The deformation alone, captured by transform feedback into a buffer (engine/gl/renderer.py): every frame is
// drawn from that buffer by face.vert, with the normals normals_tf.vert makes of the captured positions, and a
// face that holds still is drawn again without deforming anything.
in vec3 a_position;
in vec3 a_normal;
in ivec2 a_span;

out vec3 tf_position;
#ifdef WRINKLES
out vec4 tf_lines;  // the skin-line weights (deform.glsl line_weights), for face.vert
#endif

void main() {
    vec3 n;  // deform.glsl's first-order normal: unused here (normals_tf.vert makes the drawn ones)
#ifdef WRINKLES
    vec3 strain;
    deform(a_position, a_normal, a_span, tf_position, n, strain);
    tf_lines = line_weights(a_position, a_normal, strain);
#else
    deform(a_position, a_normal, a_span, tf_position, n);
#endif
}
