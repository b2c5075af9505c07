#version 330 core
// Zone outlines and fills: plain positions in mesh space, no deformation.
in vec3 a_position;
uniform mat4 u_view;
uniform mat4 u_projection;

void main() {
    gl_Position = u_projection * u_view * vec4(a_position, 1.0);
    gl_PointSize = 4.0;
}
