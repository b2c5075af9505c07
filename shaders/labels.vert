#version 330 core
// The label pass of datasets (engine/gl/passes.py): positions already deformed on the CPU (the shader's numpy
// twin, engine/deform/evaluate.py), transformed as face.vert transforms them, with a class id per vertex.

in vec3 a_position;
in vec3 a_normal;
in float a_class;

uniform mat4 u_view;
uniform mat4 u_projection;

flat out int v_class;
out vec3 v_normal;

void main() {
    vec4 view = u_view * vec4(a_position, 1.0);
    v_class = int(a_class + 0.5);
    v_normal = mat3(u_view) * a_normal;
    gl_Position = u_projection * view;
}
