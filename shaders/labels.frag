#version 330 core
flat in int v_class;
in vec3 v_normal;

uniform int u_output;  // 0: class id in red (id / 255, exact in an 8-bit target), 1: view-space normal

out vec4 frag_colour;

void main() {
    if (u_output == 0) {
        frag_colour = vec4(float(v_class) / 255.0, 0.0, 0.0, 1.0);
        return;
    }
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    frag_colour = vec4(n * 0.5 + 0.5, 1.0);
}
