#version 450 core
// Painterly strokes, one invocation each (thesis ch. 3.3.2, 3.5): the stroke's attributes at
// its anchor from the G-buffers (orientation from a global angle, the projected normal or the
// projected principal curvature direction; thickness global, from slant or from Gaussian
// curvature, never above ε; length shrinking to the thickness where the projected vector
// vanishes; per-stroke jitter of Lab colour, size, angle, length, thickness, bending and the
// wiggle's amplitude, each changing only its attribute), the fuzzy visibility test against
// the depth under the anchor, and true stroke marching: the backbone grown from the anchor in
// both directions, along its bend, until the blurred colour differs from the anchor's by more
// than a ΔE threshold or the blurred depth by more than a depth threshold.

#include "common/lab.glsl"
#include "common/stroke.glsl"

layout(local_size_x = 64) in;

struct StrokeIn {
    vec4 anchor;  // x, y (pixels, y up), eye depth, unused
    vec4 rand;    // jitter of L, a, b and size, each in [−1, 1]
    vec4 rand2;   // jitter of the angle in [−1, 1], the brush's noise seed (its fraction the
                  // wiggle's phase), unused, unused
    vec4 rand3;   // jitter of length, thickness, bending and wiggle, each in [−1, 1]
};
layout(std430, binding = 0) readonly buffer Inputs { StrokeIn strokes_in[]; };
layout(std430, binding = 1) writeonly buffer Outputs { StrokeOut strokes_out[]; };

uniform sampler2D u_gbuffer;    // depth, normal (view space)
uniform sampler2D u_curvature;  // projected direction, magnitude, Gaussian
uniform sampler2D u_object;     // object id + 1, |n·v| (the true view vector)
uniform sampler2D u_blurred_color;  // (rgb·w, w) blurred over ε, w = 1 on a surface
uniform sampler2D u_blurred_depth;  // depth blurred over ε (the background far)
uniform ivec2 u_size;
uniform int u_count;
uniform float u_epsilon;        // the painting scale: the largest thickness (pixels)
uniform float u_length;         // the stroke's full length (pixels)
uniform float u_thickness;      // the global thickness as a fraction of ε
uniform int u_thickness_mode;   // 0 global, 1 slant, 2 Gaussian curvature, 3 its magnitude
uniform float u_thickness_weight;
uniform int u_orientation_mode; // 0 global angle, 1 along the silhouettes, 2 curvature
uniform float u_angle;          // global angle (radians)
uniform float u_rotation;       // added to every orientation (radians)
uniform float u_bending;        // the tangent's turn over the full length (radians)
uniform float u_jitter_color;   // ΔE
uniform int u_visibility_only;  // 1: replaying a sequence's state; only the visibility is needed
uniform float u_jitter_size;    // fraction
uniform float u_jitter_angle;   // radians
uniform float u_jitter_length;  // fraction
uniform float u_jitter_thickness;  // fraction
uniform float u_jitter_bending;    // radians
uniform float u_wiggle;         // the wiggle's amplitude (thicknesses)
uniform float u_jitter_wiggle;  // thicknesses
uniform float u_color_threshold;  // ΔE (< 0: no colour cut-off)
uniform float u_depth_threshold;  // eye units (< 0: no depth cut-off)
uniform float u_visibility;       // eye units (< 0: no visibility test)


// The blurred colour (the surface's only) and depth at a pixel position.
vec4 blurred_at(vec2 p) {
    vec2 q = p / vec2(u_size);
    vec4 c = texture(u_blurred_color, q);
    return vec4(c.a > 1e-4 ? c.rgb / c.a : vec3(0.0), texture(u_blurred_depth, q).x);
}

// How far the stroke can grow in one direction (sign ±1) before the scene changes too much.
float march(vec2 origin, vec2 dir, float kappa, float half_length, float step_px, vec3 ref_lab,
            float ref_depth, float sgn) {
    float s = 0.0;
    while (s < half_length) {
        float next = min(s + step_px, half_length);
        vec4 b = blurred_at(backbone(origin, dir, kappa, sgn * next));
        if (u_color_threshold >= 0.0 && distance(linear_to_lab(b.rgb), ref_lab) > u_color_threshold)
            break;
        if (u_depth_threshold >= 0.0 && abs(b.a - ref_depth) > u_depth_threshold) break;
        s = next;
    }
    return s;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(u_count)) return;
    StrokeIn si = strokes_in[i];
    vec2 p = si.anchor.xy;
    StrokeOut so;
    so.frame = vec4(p, 1.0, 0.0);
    so.shape = vec4(0.0);
    so.color = vec4(0.0);
    so.extra = vec4(si.anchor.z, 0.0, si.rand2.y, 0.0);
    ivec2 px = ivec2(floor(p));
    bool on_screen = all(greaterThanEqual(px, ivec2(0))) && all(lessThan(px, u_size));
    vec4 g = on_screen ? texelFetch(u_gbuffer, px, 0) : vec4(0.0);
    // Fuzzy visibility (Fig. 3.9): kept when its depth is near the depth under its anchor.
    bool visible = on_screen && g.x > 0.0 &&
                   (u_visibility < 0.0 || abs(si.anchor.z - g.x) <= u_visibility);
    if (u_visibility_only != 0) {
        so.color.a = visible ? 1.0 : 0.0;
        strokes_out[i] = so;
        return;
    }
    vec3 n = g.yzw;
    // Orientation, and how much of the oriented vector the picture shows.
    float angle = u_angle, shown = 1.0;
    if (u_orientation_mode == 1) {
        float len = length(n.xy);
        angle = len > 1e-6 ? atan(n.x, -n.y) : 0.0;  // perpendicular to the projected normal
        shown = clamp(len, 0.0, 1.0);
    } else if (u_orientation_mode == 2) {
        vec4 c = on_screen ? texelFetch(u_curvature, px, 0) : vec4(0.0);
        float len = length(c.xy);
        angle = len > 1e-6 ? atan(c.y, c.x) : 0.0;
        shown = clamp(len, 0.0, 1.0);  // the image-plane part of the unit direction
    }
    angle += u_rotation + u_jitter_angle * si.rand2.x;
    vec2 dir = vec2(cos(angle), sin(angle));
    // Thickness, never above ε.
    float t = u_thickness;
    // Slant: n·v toward the eye from the surface point (in perspective the view vector turns
    // across the picture; n.z, the view axis, would thin strokes at the edges of a plane seen
    // head on).
    if (u_thickness_mode == 1) {
        float ndv = on_screen ? texelFetch(u_object, px, 0).y : 1.0;
        t *= mix(1.0, ndv, u_thickness_weight);
    }
    if (u_thickness_mode >= 2) {
        vec4 c = on_screen ? texelFetch(u_curvature, px, 0) : vec4(0.0);
        float k = u_thickness_mode == 2 ? abs(c.w) : c.z;  // Gaussian, or the magnitude
        t *= mix(1.0, 1.0 - clamp(k, 0.0, 1.0), u_thickness_weight);
    }
    // Jitter: size scales length and thickness together, the others one attribute each.
    float size = 1.0 + u_jitter_size * si.rand.w;
    float thickness =
        clamp(t * size * (1.0 + u_jitter_thickness * si.rand3.y), 0.05, 1.0) * u_epsilon;
    float len = u_length * size * (1.0 + u_jitter_length * si.rand3.x);
    float full = max(thickness, mix(thickness, len, shown));
    // The bending is the turn over the full length, whatever that length.
    float kappa = (u_bending + u_jitter_bending * si.rand3.z) / max(full, 1.0);
    float wiggle = max(0.0, u_wiggle + u_jitter_wiggle * si.rand3.w) * thickness;
    // The reference under the anchor, and the colour with its Lab jitter.
    vec4 ref = blurred_at(p);
    vec3 lab = linear_to_lab(ref.rgb);
    vec3 color = lab_to_linear(lab + u_jitter_color * si.rand.xyz);
    float half_length = max(0.0, 0.5 * (full - thickness));
    float step_px = max(1.0, 0.25 * thickness);
    float back = visible ? march(p, dir, kappa, half_length, step_px, lab, ref.a, -1.0) : 0.0;
    float fwd = visible ? march(p, dir, kappa, half_length, step_px, lab, ref.a, 1.0) : 0.0;
    so.frame = vec4(p, dir);
    so.shape = vec4(thickness, back, fwd, kappa);
    so.color = vec4(max(color, vec3(0.0)), visible ? 1.0 : 0.0);
    so.extra.y = full;
    so.extra.w = wiggle;
    strokes_out[i] = so;
}
