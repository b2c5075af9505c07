#version 330 core
in vec3 v_view_pos;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;
in float v_occlusion;

uniform sampler2D u_diffuse_map;
uniform sampler2D u_normal_map;
// Every material of the mesh, uploaded once (engine/gl/renderer.py); a draw only says which one it uses.
struct Material {
    vec4 diffuse_opacity;     // MTL Kd, d
    vec4 specular_shininess;  // MTL Ks, Ns
    ivec4 maps;               // has a diffuse map, has a normal map
};
layout(std140) uniform Materials { Material u_materials[MAX_MATERIALS]; };
uniform int u_material;
uniform int u_mode;        // 0 textured + lit, 1 flat wire colour, 2 lit untextured clay
uniform vec4 u_wire_colour;

#ifdef CLASS_IDS
// datasets only: the class id of the surface seen, into an 8-bit integer attachment (the mask), from the same
// draw as the colour; the editor's build has neither the input nor the output
flat in uint v_class;
layout(location = 0) out vec4 frag_colour;
layout(location = 1) out uint class_id;
#else
out vec4 frag_colour;
#endif

// The light rig (engine/gl/renderer.py LightRig): a key light with wrapped diffuse and the specular, a fill,
// and a rim (view space, each direction toward the light, unit length). The editor's default: key from the
// upper left, a cool fill from the right, a rim from behind; datasets draw their own (docs/datasets.md).
uniform vec3 u_key_dir;
uniform vec3 u_key_colour;
uniform float u_key_intensity;
uniform vec3 u_key_specular;   // colour x strength of the key's highlight
uniform vec3 u_fill_dir;
uniform vec3 u_fill_colour;
uniform float u_fill_intensity;
uniform vec3 u_rim_dir;
uniform vec3 u_rim_colour;     // colour x intensity
uniform vec3 u_ambient;
// How far ambient occlusion (engine/geometry/occlusion.py) dims the light that comes from all around: the
// ambient, the fill and the rim; 0 none. The key light has its shadow map instead.
uniform float u_occlusion;
#ifdef SHADOWS
// The key light's shadow map (engine/gl/shadow.py): depth compared in the lookup, bilinear, four lookups a texel
// apart, so a shadow's edge is soft over about three texels as light scattering in skin makes it. Builds without
// SHADOWS (--no-shadows, datasets by default) have neither the lookups nor their cost.
in vec3 v_shadow;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_bias;
uniform float u_shadow_texel;

float key_light() {
    vec3 at = vec3(v_shadow.xy, v_shadow.z - u_shadow_bias);
    float d = u_shadow_texel;
    return 0.25 * (texture(u_shadow_map, at + vec3(-d, -d, 0.0)) + texture(u_shadow_map, at + vec3(d, -d, 0.0))
                   + texture(u_shadow_map, at + vec3(-d, d, 0.0)) + texture(u_shadow_map, at + vec3(d, d, 0.0)));
}
#else
float key_light() {
    return 1.0;
}
#endif

#ifdef WRINKLES
// Skin lines where the skin is compressed (docs/scene-format.md "wrinkles"): grooves across the most compressive
// principal direction. face.vert gives each of the 4 families (deform.glsl line_weights) its phase and weight;
// here only a groove profile per family, one vec4 wide: llvmpipe runs every instruction of a shader for every
// fragment whatever the branches, so this is what every skin pixel pays (docs/benchmarks.md).
in vec4 v_phase;
in vec4 v_lines;  // faded already where the lines would come closer than ~2.5 pixels (face.vert)
uniform vec3 u_skin_view[4];  // the families' directions in view space (engine/gl/renderer.py, per draw)
uniform vec4 u_wrinkle;  // strength, wavelength, threshold, cavity
const float GROOVE = 0.3;  // half the width of a groove, in periods (the rest of a period is flat skin)

// n: the shading normal (view space), tilted in place; returns the factor the base colour is darkened by.
float skin_lines(inout vec3 n) {
    // profile h = -(1 - u^2)^2, u = (fract(phase) - 1/2) / GROOVE inside a groove; its slope 4u(1 - u^2) is at
    // most 1.54 (u = 1/sqrt 3), so u(1 - u^2) / 0.385 is the slope normalised to 1
    vec4 u = clamp((fract(v_phase) - 0.5) * (1.0 / GROOVE), -1.0, 1.0);
    vec4 q = 1.0 - u * u;
    vec4 s = v_lines * u * q * 2.598;
    // the slope along the normal only changes the length of n - g, which normalize takes out
    vec3 g = s.x * u_skin_view[0] + s.y * u_skin_view[1] + s.z * u_skin_view[2] + s.w * u_skin_view[3];
    // untouched where no line is (the rest pose gives the plain shader's pixels to the bit)
    n = dot(g, g) > 0.0 ? normalize(n - u_wrinkle.x * g) : n;
    return 1.0 - u_wrinkle.w * dot(v_lines, q * q);
}
#endif

void main() {
#ifdef CLASS_IDS
    class_id = v_class;
#endif
    if (u_mode == 1) {
        frag_colour = u_wire_colour;
        return;
    }
    Material mat = u_materials[u_material];
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    if (mat.maps.y != 0 && u_mode == 0) {
        vec3 t = v_tangent.xyz;
        float tl = length(t);
        if (tl > 1e-6) {
            t /= tl;
            vec3 b = cross(n, t) * v_tangent.w;
            vec3 m = texture(u_normal_map, v_uv).xyz * 2.0 - 1.0;
            n = normalize(mat3(t, b, n) * m);
        }
    }
#ifdef WRINKLES
    float cavity = skin_lines(n);
#endif
    vec3 base = mat.diffuse_opacity.rgb;
    float alpha = mat.diffuse_opacity.a;
    if (mat.maps.x != 0 && u_mode == 0) {
        vec4 tex = texture(u_diffuse_map, v_uv);
        base *= tex.rgb;
        alpha *= tex.a;
    }
    if (u_mode == 2) base = vec3(0.72, 0.66, 0.62);
#ifdef WRINKLES
    base *= cavity;
#endif
    vec3 v = normalize(-v_view_pos);
    float key = max(dot(n, u_key_dir), 0.0);
    float fill = max(dot(n, u_fill_dir), 0.0);
    // Wrapped diffuse approximates light scattering under skin, so shadow edges stay soft.
    float wrap = max((dot(n, u_key_dir) + 0.3) / 1.3, 0.0);
    vec3 h = normalize(u_key_dir + v);
    float spec = pow(max(dot(n, h), 0.0), max(mat.specular_shininess.a, 1.0));
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * max(dot(n, u_rim_dir) + 0.5, 0.0);
    // (the products of the lights' uniforms are grouped as the compiler grouped the constants they replace, so
    // the editor's rig gives the same pixels to the bit)
    float shadow = key_light();
    float sky = 1.0 - u_occlusion * v_occlusion;
    vec3 colour = base * (u_ambient * sky + u_key_intensity * (mix(key, wrap, 0.5) * shadow * u_key_colour)
                          + fill * sky * (u_fill_intensity * u_fill_colour))
                + mat.specular_shininess.rgb * (spec * shadow) * u_key_specular + u_rim_colour * (rim * sky);
    frag_colour = vec4(pow(colour, vec3(1.0 / 1.1)), alpha);
}
