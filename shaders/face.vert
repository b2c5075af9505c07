#version 330 core
#include "deform.glsl"

// Positions deformed by deform_tf.vert and normals made of them by normals_tf.vert, bound from the buffers they
// were captured into (engine/gl/renderer.py): no deformation runs here.
in vec3 a_position;
in vec3 a_normal;
in vec2 a_uv;
in vec4 a_tangent;
in float a_occlusion;  // baked ambient occlusion of the rest surface (engine/geometry/occlusion.py)

uniform mat4 u_view;
uniform mat4 u_projection;
#ifdef SHADOWS
uniform mat4 u_shadow;  // mesh coordinates -> the key light's shadow map (engine/geometry/shadow.py light_matrix)
uniform float u_shadow_offset;  // looked up this far out along the normal (mesh units): no self-shadowing acne
out vec3 v_shadow;  // where the point falls in the shadow map, and its depth there
#endif
#ifdef WRINKLES
uniform float u_pixels;  // pixels per scene unit at view distance 1 (engine/gl/renderer.py, per draw)
#endif

out vec3 v_view_pos;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;
out float v_occlusion;
#ifdef WRINKLES
// skin lines (face.frag): each family's phase, fixed to the skin by the rest position, and its weight
out vec4 v_phase;
out vec4 v_lines;
in vec3 a_rest;      // the rest position, bound beside the captured buffer
in vec4 a_lines;     // captured with the deformation (deform_tf.vert)
#endif
#ifdef CLASS_IDS
// datasets only (engine/gl/passes.py): a class id per vertex, written by face.frag as a second colour output
in float a_class;
flat out uint v_class;
#endif

void main() {
    vec3 p = a_position;
    vec3 n = a_normal;
#ifdef WRINKLES
    v_phase = skin_phases(a_rest);
    v_lines = a_lines;
#endif
    vec4 view = u_view * vec4(p, 1.0);
#ifdef SHADOWS
    v_shadow = (u_shadow * vec4(p + u_shadow_offset * n, 1.0)).xyz;
#endif
    v_view_pos = view.xyz;
#ifdef WRINKLES
    // lines closer than ~2.5 pixels would alias: they fade out from 4 (the spacing seen face-on)
    v_lines *= smoothstep(2.5, 4.0, u_wrinkle.y * u_pixels / max(-view.z, 1e-6));
#endif
    mat3 rot = mat3(u_view);
    v_normal = rot * n;
    // Keep the tangent perpendicular to the deformed normal (Gram-Schmidt) so the normal map follows the skin.
    vec3 t = a_tangent.xyz - n * dot(n, a_tangent.xyz);
    v_tangent = vec4(rot * t, a_tangent.w);
    v_uv = a_uv;
    v_occlusion = a_occlusion;
#ifdef CLASS_IDS
    v_class = uint(a_class + 0.5);  // flat: each triangle takes its last (provoking) vertex's class
#endif
    gl_Position = u_projection * view;
}
