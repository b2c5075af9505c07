// Muscle/zone deformation from the rest pose. The numpy twin is engine/deform/evaluate.py: keep them in step.
// Per vertex: a_span = (offset, count) into u_influence, three RGBA32F texels per entry:
//   (deformer, kind, rotation slot, weight) (D.xyz, 0) (dN.xyz, 0)
// kind 0 ADD: p += c*D;  kind 1 BLEND: p += sum(|c| c D) / sum(|c|)  (thesis eq. 3.1);
// kind 2 ROTATE: p += w * (R (p0 - pivot) + pivot - p0) + vers * D, R = rotation for the current contraction,
//   vers = 1 - cos(angle) = (3 - trace R) / 2, D the arc push (engine/deform/basis.py arc_push; 0 for most).
// WRINKLES builds (skin lines, engine/deform/strain.py is the twin): a linear entry also carries its strain at
// contraction 1, (e_tt, e_bb, e_tb) in (D.w, dN.w, weight), summed like D; ROTATE entries are rigid.
#define MAX_DEFORMERS 128
#define MAX_ROTATIONS 16

uniform samplerBuffer u_influence;
uniform float u_contraction[MAX_DEFORMERS];
uniform mat3 u_rotation[MAX_ROTATIONS];
uniform vec3 u_pivot[MAX_ROTATIONS];

#ifdef WRINKLES
uniform vec3 u_strain_up;     // the mesh's up and front axes: the strain frame (engine/deform/strain.py)
uniform vec3 u_strain_front;

// The tangent frame the strain numbers are written in, from the rest normal alone: strain.py's strain_frame.
void strain_frame(vec3 n0, out vec3 t, out vec3 b) {
    t = cross(u_strain_up, n0);
    if (dot(t, t) < 0.01) t = cross(u_strain_front, n0);
    float len = length(t);
    t = len > 0.0 ? t / len : vec3(0.0);
    b = cross(n0, t);
}

// Skin lines (face.frag draws them): per vertex, how much each of the 4 line families shows, from the strain
// e = (e_tt, e_bb, e_tb) (strain.py line_weights is the twin). A family is a set of parallel planes of the rest
// space, phase = rest position . a / wavelength (skin_phases): fixed to the skin, and linear in the position, so
// a vertex's phase interpolates exactly across its triangles. The family whose lines run across the most
// compressive principal direction d (a along d) takes the weight; amplitude grows with the compression beyond the
// threshold and saturates, and varies slowly over the skin so the lines are not all alike.
uniform vec3 u_skin_families[4];  // the families' plane normals a (unit, mesh coordinates)
uniform vec3 u_skin_origin;       // the drawn mesh's centre
uniform vec4 u_wrinkle;           // strength, wavelength (scene units), threshold, cavity
const float SATURATION = 0.25;  // compression beyond the threshold for 1 - 1/e of the full effect (chosen by
                                // eye on the bundled head: strain.py SATURATION is the twin's copy)

// the slow irregularity, x = (rest - origin) / wavelength: lines wander by a fraction of a period over ~15-20
// of them, and their depth varies over ~10
float skin_warp(vec3 x) {
    return 0.30 * sin(dot(x, vec3(0.31, 0.23, 0.17))) + 0.20 * sin(dot(x, vec3(-0.17, 0.37, 0.25)) + 1.7);
}

float skin_depth(vec3 x) {
    return 0.6 + 0.4 * sin(dot(x, vec3(0.57, -0.41, 0.49)) + 0.6) * sin(dot(x, vec3(-0.43, 0.61, 0.37)) + 2.3);
}

vec4 skin_phases(vec3 p0) {
    vec3 x = (p0 - u_skin_origin) / u_wrinkle.y;
    return vec4(dot(x, u_skin_families[0]), dot(x, u_skin_families[1]), dot(x, u_skin_families[2]),
                dot(x, u_skin_families[3])) + skin_warp(x);
}

vec4 line_weights(vec3 p0, vec3 n0, vec3 e) {
    float mean = 0.5 * (e.x + e.y);
    float radius = sqrt(0.25 * (e.x - e.y) * (e.x - e.y) + e.z * e.z);
    float lowest = mean - radius;  // the most compressive principal strain
    float over = -lowest - u_wrinkle.z;
    if (over <= 0.0) return vec4(0.0);
    vec3 t;
    vec3 b;
    strain_frame(n0, t, b);
    // its direction: an eigenvector, from whichever row of the 2x2 tensor is better conditioned
    vec2 v1 = vec2(e.z, lowest - e.x);
    vec2 v2 = vec2(lowest - e.y, e.z);
    vec2 v = dot(v1, v1) > dot(v2, v2) ? v1 : v2;
    float vl = length(v);
    v = vl > 1e-20 ? v / vl : vec2(1.0, 0.0);
    vec3 d = v.x * t + v.y * b;
    vec4 an = vec4(dot(u_skin_families[0], n0), dot(u_skin_families[1], n0), dot(u_skin_families[2], n0),
                   dot(u_skin_families[3], n0));
    vec4 c = vec4(dot(u_skin_families[0], d), dot(u_skin_families[1], d), dot(u_skin_families[2], d),
                  dot(u_skin_families[3], d));
    vec4 len2 = 1.0 - an * an;  // |a along the surface|^2: a family seen edge-on has lines far apart
    vec4 cos2 = mix(vec4(0.0), c * c / max(len2, 1e-6), greaterThan(len2, vec4(1e-6)));
    cos2 *= cos2;
    cos2 *= cos2;
    cos2 *= cos2;  // cos^16: a family rules within ~20 degrees of its direction
    vec4 w = cos2 * len2;
    float total = w.x + w.y + w.z + w.w;
    if (total <= 0.0) return vec4(0.0);
    return w * ((1.0 - exp(-over / SATURATION)) * skin_depth((p0 - u_skin_origin) / u_wrinkle.y) / total);
}
#endif

#ifdef WRINKLES
void deform(vec3 p0, vec3 n0, ivec2 span, out vec3 p, out vec3 n, out vec3 strain) {
    vec3 add_e = vec3(0.0);
    vec3 blend_e = vec3(0.0);
#else
void deform(vec3 p0, vec3 n0, ivec2 span, out vec3 p, out vec3 n) {
#endif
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
#ifdef WRINKLES
            vec4 d4 = texelFetch(u_influence, t + 1);
            vec4 dn4 = texelFetch(u_influence, t + 2);
            vec3 d = d4.xyz;
            vec3 dn = dn4.xyz;
            vec3 e = vec3(d4.w, dn4.w, head.w);
#else
            vec3 d = texelFetch(u_influence, t + 1).xyz;
            vec3 dn = texelFetch(u_influence, t + 2).xyz;
#endif
            if (kind == 0) {
                add += c * d;
                add_n += c * dn;
#ifdef WRINKLES
                add_e += c * e;
#endif
            } else {
                float w = abs(c);
                blend += w * c * d;
                blend_n += w * c * dn;
                blend_w += w;
#ifdef WRINKLES
                blend_e += w * c * e;
#endif
            }
        }
    }
    if (blend_w > 0.0) {
        add += blend / blend_w;
        add_n += blend_n / blend_w;
#ifdef WRINKLES
        add_e += blend_e / blend_w;
#endif
    }
#ifdef WRINKLES
    strain = add_e;
#endif
    p = p0 + add;
    vec3 m = n0 + add_n;
    float len = length(m);
    n = len > 1e-30 ? m / len : vec3(0.0);
}
