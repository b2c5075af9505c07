#version 330 core
// The key light's shadow map (engine/gl/shadow.py): the deformed positions (the renderer's captured buffer) seen
// from the light, depth only. engine/geometry/shadow.py depth_map is the twin.
in vec3 a_position;
uniform mat4 u_light;  // mesh coordinates -> the map's clip space (engine/geometry/shadow.py light_matrix, in NDC)

void main() {
    gl_Position = u_light * vec4(a_position, 1.0);
}
