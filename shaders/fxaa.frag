#version 330 core
// FXAA (after Timothy Lottes' FXAA 3.11, "PC console" variant): where the luma contrast around a pixel says it
// lies on an edge, blend along the edge's direction. One pass over the frame, for windows without multisampling.
uniform sampler2D u_colour;
uniform vec2 u_texel;  // 1 / frame size

in vec2 v_uv;
out vec4 frag_colour;

const vec3 LUMA = vec3(0.299, 0.587, 0.114);
const float EDGE_THRESHOLD = 0.0625;   // relative contrast below which a pixel is left alone
const float EDGE_THRESHOLD_MIN = 0.0312;
const float REDUCE_MIN = 1.0 / 128.0;
const float REDUCE_MUL = 1.0 / 8.0;
const float SPAN_MAX = 8.0;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 centre = texelFetch(u_colour, p, 0);
    float lm = dot(centre.rgb, LUMA);
    float lnw = dot(texelFetchOffset(u_colour, p, 0, ivec2(-1, 1)).rgb, LUMA);
    float lne = dot(texelFetchOffset(u_colour, p, 0, ivec2(1, 1)).rgb, LUMA);
    float lsw = dot(texelFetchOffset(u_colour, p, 0, ivec2(-1, -1)).rgb, LUMA);
    float lse = dot(texelFetchOffset(u_colour, p, 0, ivec2(1, -1)).rgb, LUMA);
    float lo = min(lm, min(min(lnw, lne), min(lsw, lse)));
    float hi = max(lm, max(max(lnw, lne), max(lsw, lse)));
    if (hi - lo < max(EDGE_THRESHOLD_MIN, hi * EDGE_THRESHOLD)) {  // flat: most of the frame, 5 fetches
        frag_colour = centre;
        return;
    }
    vec2 dir = vec2(-((lnw + lne) - (lsw + lse)), (lnw + lsw) - (lne + lse));
    float reduce = max((lnw + lne + lsw + lse) * 0.25 * REDUCE_MUL, REDUCE_MIN);
    float scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
    dir = clamp(dir * scale, vec2(-SPAN_MAX), vec2(SPAN_MAX)) * u_texel;
    vec3 a = 0.5 * (texture(u_colour, v_uv + dir * (1.0 / 3.0 - 0.5)).rgb
                  + texture(u_colour, v_uv + dir * (2.0 / 3.0 - 0.5)).rgb);
    vec3 b = a * 0.5 + 0.25 * (texture(u_colour, v_uv - dir * 0.5).rgb + texture(u_colour, v_uv + dir * 0.5).rgb);
    float lb = dot(b, LUMA);
    frag_colour = vec4((lb < lo || lb > hi) ? a : b, centre.a);
}
