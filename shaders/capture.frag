#version 330 core
in vec3 v_value;
out vec4 frag_colour;

void main() {
    frag_colour = vec4(v_value, 1.0);
}
