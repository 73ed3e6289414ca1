#version 450 core
// Painterly strokes drawn (thesis ch. 3.5): each instance a quad strip of u_segments pieces
// along its marched backbone (an arc of the stroke's bend, displaced sideways by its wiggle: a
// sine wave fixed on the stroke's own arc length, so a growing stroke does not slide its
// waves), as thick as the stroke, with a cap of half its thickness at each end where it fades;
// aged (fade in: held at its thickness while alpha rises, then grown to full length; fade out
// the reverse). Instances come back to front.

#include "common/stroke.glsl"

layout(std430, binding = 1) readonly buffer Outputs { StrokeOut strokes[]; };
// Per drawn stroke, back to front: its index in strokes[] and its age in [0, 1].
layout(std430, binding = 2) readonly buffer Order { vec2 order[]; };

uniform vec2 u_viewport;
uniform float u_opacity;
uniform int u_segments;
uniform float u_wiggle_waves;  // waves over the stroke's full length

out vec2 v_uv;        // along the stroke in [0, 1] (caps included), across in [0, 1]
out float v_along;    // pixels from the start of the drawn stroke
flat out float v_extent;  // the drawn length, caps included (pixels)
flat out float v_cap;     // the cap length (pixels)
flat out vec4 v_color;    // premultiplied later: rgb, alpha
flat out float v_seed;

vec2 tangent(vec2 dir, float kappa, float s) {
    float a = kappa * s;
    return normalize(dir * cos(a) + vec2(-dir.y, dir.x) * sin(a));
}

void main() {
    vec2 o = order[gl_InstanceID];
    StrokeOut st = strokes[int(o.x)];
    float age = o.y;
    float thickness = st.shape.x, full = max(st.extra.y, thickness);
    // Aging: until age = thickness / length the stroke is held at its thickness and fades in;
    // then it grows to its marched length.
    float a0 = clamp(thickness / full, 0.0, 1.0);
    float alpha = a0 > 0.0 ? clamp(age / a0, 0.0, 1.0) : 1.0;
    float grow = a0 < 1.0 ? clamp((age - a0) / (1.0 - a0), 0.0, 1.0) : 1.0;
    float back = st.shape.y * grow, fwd = st.shape.z * grow;
    float cap = 0.5 * thickness;
    float s0 = -(back + cap), s1 = fwd + cap;
    int i = gl_VertexID / 2, side = gl_VertexID % 2;
    float u = float(i) / float(u_segments);
    float s = mix(s0, s1, u);
    vec2 dir = st.frame.zw;
    vec2 c = backbone(st.frame.xy, dir, st.shape.w, s);
    vec2 tng = tangent(dir, st.shape.w, s);
    vec2 nrm = vec2(-tng.y, tng.x);
    float amplitude = st.extra.w;
    if (amplitude > 0.0) {
        // w(s) = A sin(2π waves s / full + 2π phase); the strip follows the displaced curve.
        const float two_pi = 6.28318530718;
        float k = two_pi * u_wiggle_waves / full;
        float arg = k * s + two_pi * fract(st.extra.z);
        c += nrm * (amplitude * sin(arg));
        tng = normalize(tng + nrm * (amplitude * k * cos(arg)));
        nrm = vec2(-tng.y, tng.x);
    }
    vec2 pos = c + nrm * (float(side) - 0.5) * thickness;
    v_uv = vec2(u, float(side));
    v_along = s - s0;
    v_extent = s1 - s0;
    v_cap = cap;
    v_color = vec4(st.color.rgb, alpha * u_opacity);
    v_seed = st.extra.z;
    gl_Position = vec4(pos / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
