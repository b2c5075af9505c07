#version 330 core
// Draws each vertex as one point at pixel (id mod width, id div width) of a float framebuffer, with the
// deformed position (and, in a second pass, the normal) as its colour: the GPU side of the GPU == CPU test.
#include "deform.glsl"

in vec3 a_position;
in vec3 a_normal;
in ivec2 a_span;

uniform int u_width;
uniform int u_height;
uniform bool u_output_normal;

out vec3 v_value;

void main() {
    vec3 p;
    vec3 n;
    deform(a_position, a_normal, a_span, p, n);
    v_value = u_output_normal ? n : p;
    int x = gl_VertexID % u_width;
    int y = gl_VertexID / u_width;
    gl_Position = vec4((float(x) + 0.5) / float(u_width) * 2.0 - 1.0,
                       (float(y) + 0.5) / float(u_height) * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
}
