#version 330 core
// The deformed face's own normals, captured by transform feedback after deform_tf.vert (engine/gl/renderer.py):
// per render vertex the area-weighted sum of its welded position's triangle normals, as the rest normals were
// made (engine/geometry/mesh.py smooth_normals is the twin). deform.glsl's first-order normals flatten what a
// fold, a jaw's hinge or a stretched lip makes of the surface: these do not.
uniform samplerBuffer u_deformed;  // R32F over the deformed buffer: u_stride floats per vertex, position first
uniform isamplerBuffer u_fans;     // the other two corners of each triangle around a position, in winding order
uniform int u_stride;

in ivec2 a_fan;     // (offset, count) into u_fans (engine/geometry/mesh.py normal_fans)
in vec3 a_normal;   // the rest normal: kept where a position has no area (a degenerate fan)

out vec3 tf_normal;

vec3 deformed(int vertex) {
    int at = vertex * u_stride;
    return vec3(texelFetch(u_deformed, at).x, texelFetch(u_deformed, at + 1).x, texelFetch(u_deformed, at + 2).x);
}

void main() {
    vec3 p = deformed(gl_VertexID);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < a_fan.y; ++i) {
        ivec2 corners = texelFetch(u_fans, a_fan.x + i).xy;
        sum += cross(deformed(corners.x) - p, deformed(corners.y) - p);
    }
    float len = length(sum);
    tf_normal = len > 1e-30 ? sum / len : a_normal;
}
