#version 450 core
// Dynamic 2D patterns (thesis ch. 4.3): halftone, parallel hatching and paper, in a uv space
// that follows each object's apparent motion (o, u, v per object, render/patterns/), over the
// tone of the toon shading (the tone reference, in grey), with the level-of-detail blend of
// ch. 4.3.3 and a virtual back light near silhouettes.

#include "common/lighting.glsl"

// PATTERN_KIND: 0 halftone, 1 hatching, 2 paper (set when the program is built).
#ifndef PATTERN_KIND
#define PATTERN_KIND 0
#endif

in vec3 v_position;
in vec3 v_normal;
flat in uint v_object;

uniform sampler2D u_ramp;       // the toon texture: its luminance is the tone
// Per object, two vec4: (o, u) and (v, t, 0): o in pixels (y down); u and v one pattern period
// at the folded scale; t the blend toward the half-size pattern.
layout(std430, binding = 0) readonly buffer PatternFrames { vec4 u_frames[]; };
uniform int u_frame_count;
uniform float u_height;         // framebuffer height (gl_FragCoord is y up)
uniform vec4 u_ink;             // linear RGB + alpha
uniform vec4 u_paper;           // the colour under the ink
uniform float u_edge;           // halftone antialiasing e
uniform float u_backlight_power;
uniform float u_backlight_strength;
uniform int u_layers;           // hatching: 1 parallel, 2 cross-hatching
uniform float u_paper_contrast; // paper: how much the grain modulates the ink
uniform float u_tone_gamma;     // tone^gamma before the marks
uniform sampler2D u_grain;      // paper: a grain picture (luminance), when u_use_grain is 1
uniform int u_use_grain;

layout(location = 0) out vec4 o_color;

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

// Value noise and its fractal sum: the procedural paper grain, periodic with period 1 in uv.
float hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }
float value_noise(vec2 p, float period) {
    vec2 i = floor(p), f = fract(p);
    vec2 w = f * f * (3.0 - 2.0 * f);
    float a = hash(mod(i, period)), b = hash(mod(i + vec2(1, 0), period));
    float c = hash(mod(i + vec2(0, 1), period)), d = hash(mod(i + vec2(1, 1), period));
    return mix(mix(a, b, w.x), mix(c, d, w.x), w.y);
}
float paper_grain(vec2 uv) {
    float h = 0.0, amp = 0.5, freq = 8.0;
    for (int k = 0; k < 4; ++k) {
        h += amp * value_noise(uv * freq, freq);
        amp *= 0.5;
        freq *= 2.0;
    }
    return h / 0.9375;
}

// Halftone screen of period 1: the average of a sinusoid in u and one in v, amplitude 0.4,
// offset 0.5; ink where the screen is above the tone (Freudenberg et al.).
float halftone(vec2 uv, float tone) {
    float h = 0.5 + 0.4 * 0.5 * (sin(6.2831853 * uv.x) + sin(6.2831853 * uv.y));
    float e = max(u_edge, 0.5 * fwidth(h));
    return smoothstep(-e, e, h - tone);
}

// Parallel lines of constant v: ink within a half-width that grows with darkness.
float hatch(float v, float darkness) {
    float d = abs(fract(v) - 0.5) * 2.0;  // 0 on a line, 1 between lines
    float w = darkness;                   // covered fraction of the period
    float aa = max(fwidth(v) * 2.0, 1e-4);
    // A line thinner than the pixel footprint is drawn at the footprint's width and lighter in
    // proportion (its coverage), not as a broken line of dots; none where the width vanishes.
    float wd = max(w, aa);
    return (1.0 - smoothstep(wd - aa, wd + aa, d)) * (w / wd) * smoothstep(0.0, 0.5 * aa, w);
}

float marks(vec2 uv, float tone) {
#if PATTERN_KIND == 0
    return halftone(uv, tone);
#elif PATTERN_KIND == 1
    float a = hatch(uv.y, clamp((1.0 - tone) * (u_layers > 1 ? 1.6 : 1.0), 0.0, 1.0));
    if (u_layers > 1) a = max(a, hatch(uv.x, clamp((0.5 - tone) * 1.6, 0.0, 1.0)));
    return a;
#else
    float h = u_use_grain == 1 ? luminance(texture(u_grain, uv).rgb) : paper_grain(uv);
    float darkness = 1.0 - tone;
    // Kalnins et al.'s paper effect: ink settles where the grain is low.
    return clamp(darkness + u_paper_contrast * (darkness - h) * (1.0 - darkness) * 2.0, 0.0, 1.0);
#endif
}

void main() {
    vec3 n = shading_normal(v_normal);
    float tone = luminance(texture(u_ramp, vec2(clamp(dot(n, light_direction(0, v_position)), 0.0, 1.0), 0.5)).rgb);
    // The tone as it is seen: the luminance through the sRGB transfer curve.
    tone = clamp(tone, 0.0, 1.0);
    tone = tone <= 0.0031308 ? 12.92 * tone : 1.055 * pow(tone, 1.0 / 2.4) - 0.055;
    tone = pow(tone, u_tone_gamma);
    // Virtual back light: lighter toward silhouettes, so marks stop short of them.
    float ndv = abs(dot(n, normalize(-v_position)));
    tone = mix(tone, 1.0, u_backlight_strength * pow(1.0 - ndv, u_backlight_power));
    int k = min(int(v_object), u_frame_count - 1);
    vec4 f0 = u_frames[2 * k], f1 = u_frames[2 * k + 1];
    vec2 q = vec2(gl_FragCoord.x, u_height - gl_FragCoord.y);
    vec2 d = q - f0.xy;
    vec2 uv = vec2(dot(d, f0.zw) / dot(f0.zw, f0.zw), dot(d, f1.xy) / dot(f1.xy, f1.xy));
    float t = f1.z;
    float ink;
#if PATTERN_KIND == 0
    // Halftone: the tone is split between the two layers (the morph of ch. 4.3.3): darkness
    // (1 − t) d in the pattern at its scale, t d in the one at half its size.
    float dark = 1.0 - tone;
    float a = halftone(uv, 1.0 - (1.0 - t) * dark);
    float b = halftone(2.0 * uv, 1.0 - t * dark);
    ink = clamp(a + b, 0.0, 1.0);
#else
    ink = mix(marks(uv, tone), marks(2.0 * uv, tone), t);
#endif
    o_color = vec4(mix(u_paper.rgb, u_ink.rgb, ink * u_ink.a), 1.0);
}
