// Muscle/zone deformation from the rest pose. The numpy twin is engine/deform/evaluate.py: keep them in step.
// Per vertex: a_span = (offset, count) into u_influence, three RGBA32F texels per entry:
//   (deformer, kind, rotation slot, weight) (D.xyz, 0) (dN.xyz, 0)
// kind 0 ADD: p += c*D;  kind 1 BLEND: p += sum(|c| c D) / sum(|c|)  (thesis eq. 3.1);
// kind 2 ROTATE: p += w * (R (p0 - pivot) + pivot - p0) + vers * D, R = rotation for the current contraction,
//   vers = 1 - cos(angle) = (3 - trace R) / 2, D the arc push (engine/deform/basis.py arc_push; 0 for most).
#define MAX_DEFORMERS 128
#define MAX_ROTATIONS 16

uniform samplerBuffer u_influence;
uniform float u_contraction[MAX_DEFORMERS];
uniform mat3 u_rotation[MAX_ROTATIONS];
uniform vec3 u_pivot[MAX_ROTATIONS];

void deform(vec3 p0, vec3 n0, ivec2 span, out vec3 p, out vec3 n) {
    vec3 add = vec3(0.0);
    vec3 add_n = vec3(0.0);
    vec3 blend = vec3(0.0);
    vec3 blend_n = vec3(0.0);
    float blend_w = 0.0;
    for (int i = 0; i < span.y; ++i) {
        int t = 3 * (span.x + i);
        vec4 head = texelFetch(u_influence, t);
        float c = u_contraction[int(head.x)];
        int kind = int(head.y);
        // most muscles rest in any one frame, and a resting ADD or BLEND entry adds exactly 0: skip its two fetches
        if (c == 0.0 && kind != 2) continue;
        if (kind == 2) {
            int slot = int(head.z);
            vec3 pivot = u_pivot[slot];
            // (R - I)(p0 - pivot): exactly 0 at contraction 0 (R = I), unlike R (p0 - pivot) + pivot - p0
            mat3 r = u_rotation[slot];
            mat3 turn = r - mat3(1.0);
            float vers = 0.5 * (3.0 - (r[0][0] + r[1][1] + r[2][2]));
            add += head.w * (turn * (p0 - pivot)) + vers * texelFetch(u_influence, t + 1).xyz;
            add_n += head.w * (turn * n0);
        } else {
            vec3 d = texelFetch(u_influence, t + 1).xyz;
            vec3 dn = texelFetch(u_influence, t + 2).xyz;
            if (kind == 0) {
                add += c * d;
                add_n += c * dn;
            } else {
                float w = abs(c);
                blend += w * c * d;
                blend_n += w * c * dn;
                blend_w += w;
            }
        }
    }
    if (blend_w > 0.0) {
        add += blend / blend_w;
        add_n += blend_n / blend_w;
    }
    p = p0 + add;
    vec3 m = n0 + add_n;
    float len = length(m);
    n = len > 1e-30 ? m / len : vec3(0.0);
}
