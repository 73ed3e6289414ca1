#version 450 core
// Dynamic 2D patterns (thesis ch. 4.3): halftone, parallel hatching and paper, in a uv space
// that follows each object's apparent motion (o, u, v per object, render/patterns/), over the
// tone of the toon shading (the tone reference, in grey), with the level-of-detail blend of
// ch. 4.3.3 and a virtual back light near silhouettes.

#include "common/lighting.glsl"
#include "common/noise.glsl"

// PATTERN_KIND: 0 halftone, 1 hatching, 2 paper (set when the program is built).
#ifndef PATTERN_KIND
#define PATTERN_KIND 0
#endif
// PATTERN_BLEND: 1 when some object is in a level-of-detail transition (0 < t < 1), else 0
// (a cheaper program without the second layer; render/patterns/pattern_renderer.cpp).
#ifndef PATTERN_BLEND
#define PATTERN_BLEND 1
#endif
// PATTERN_GRAIN: 1 for the paper effect on halftone and hatching (pattern.paper_contrast > 0).
#ifndef PATTERN_GRAIN
#define PATTERN_GRAIN 0
#endif
// PATTERN_REFERENCE: 1 when a tone reference is drawn first (pattern.shading, or
// pattern.surface shading): the program that reads it.
#ifndef PATTERN_REFERENCE
#define PATTERN_REFERENCE 1
#endif
// MATERIAL_COLOR (common/material.glsl): the paper under the marks from the mesh file's
// materials (1) or tinted by them (2); 0 when the surface is the paper colour alone, or the
// tone reference's colours (which then carry the materials themselves).
#ifndef MATERIAL_COLOR
#define MATERIAL_COLOR 0
#endif
#if MATERIAL_COLOR
#include "common/material.glsl"
#endif
// PATTERN_LAYERS: the number of hatching layers (1 to 8), a constant so the loop over them
// unrolls (on llvmpipe a loop to a uniform count costs more than its layers).
#ifndef PATTERN_LAYERS
#define PATTERN_LAYERS 2
#endif

in vec3 v_position;
in vec3 v_normal;
flat in uint v_object;

uniform sampler2D u_ramp;       // the tone (red) at x = n·l and y = |n·v|: the toon ramp's
                                // luminance as seen (through the sRGB curve), raised to the
                                // tone gamma, lightened by the back light
                                // (render/patterns/pattern_renderer.cpp tone_table)
// The object's pattern frame (shaders/mesh.vert with PATTERN_FRAMES): o in pixels (y down);
// u and v one pattern period at the folded scale, divided by their squared lengths; t the
// blend toward the half-size pattern.
flat in vec4 v_frame_ou;
flat in vec4 v_frame_vt;
uniform float u_height;         // framebuffer height (gl_FragCoord is y up)
uniform vec4 u_ink;             // linear RGB + alpha
uniform vec4 u_paper;           // the colour under the ink
uniform float u_edge;           // halftone antialiasing e
// Hatching: PATTERN_LAYERS layers (render/patterns/pattern_renderer.h HatchLayer), each the
// lines' unit normal in uv (xy), 1 / spacing (z) and width (w); the tone where they begin (x)
// and the gain 1 / (begin − full) (y); the ink, premultiplied.
uniform vec4 u_hatch_dir[8];
uniform vec4 u_hatch_tone[8];
uniform vec4 u_hatch_ink[8];
uniform float u_paper_contrast; // how much the grain modulates the ink
uniform float u_grain_scale;    // the grain's uv per pattern uv: the pattern's period over the
                                // grain's (1 for the paper renderer)
uniform sampler2D u_grain;      // paper: a grain picture (luminance), when u_use_grain is 1
uniform int u_use_grain;
// The tone reference (render/patterns/pattern_renderer.h PatternStyle::shading), drawn first:
// u_tone_source 1 takes the tone from its luminance (through the sRGB curve, then the tone gamma
// and the back light, as the table does for the toon section); u_surface_shading 1 puts its
// colours under the marks; u_multiply 1 multiplies the ink with them.
uniform sampler2D u_reference;
uniform int u_tone_source;
uniform int u_surface_shading;
uniform int u_multiply;
uniform float u_tone_gamma;
uniform vec2 u_backlight;  // power, strength
uniform vec4 u_reference_background;  // the reference's background as drawn (linear)
bool reference_background(vec4 r) {
    return r.a < 0.5 || all(lessThan(abs(r - u_reference_background), vec4(1.0 / 1024.0)));
}
uniform sampler2D u_halftone_lut;  // halftone morph: the two layers' thresholds (r, g) at tone x
                                   // and transition y (render/patterns/pattern_renderer.cpp)

layout(location = 0) out vec4 o_color;
// Passes (render/passes.h), where the frame has the targets (render --passes): the paper under
// the marks and the marks alone, premultiplied (marks over surface gives o_color), and the tone
// reference the marks follow (grey).
layout(location = 1) out vec4 o_surface;
layout(location = 2) out vec4 o_marks;
layout(location = 3) out vec4 o_tone;

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }
float linear_to_srgb(float c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

// The fractal sum of value noise: the procedural paper grain, periodic with period 1 in uv.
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
// The screen from the sines and cosines of 2πu and 2πv (sc.xy sines, sc.zw cosines) —
// so the half-size layer's come from the doubled-angle formulas, not four more calls; duv:
// fwidth(uv), taken outside the branches (derivatives need uniform control flow).
float halftone_sc(vec4 sc, vec2 duv, float tone) {
    float h = 0.5 + 0.2 * (sc.x + sc.y);
    // fwidth(h) from the derivative of the sinusoids.
    float fw = 0.2 * 6.2831853 * (abs(sc.z) * duv.x + abs(sc.w) * duv.y);
    float e = max(u_edge, 0.5 * fw);
    return smoothstep(-e, e, h - tone);
}
vec4 screen_trig(vec2 uv) {
    vec2 a = 6.2831853 * uv;
    return vec4(sin(a), cos(a));
}
vec4 doubled(vec4 sc) { return vec4(2.0 * sc.xy * sc.zw, 1.0 - 2.0 * sc.xy * sc.xy); }
float halftone(vec2 uv, vec2 duv, float tone) { return halftone_sc(screen_trig(uv), duv, tone); }

// Parallel lines of constant v: ink within a half-width that grows with darkness.
float hatch(float v, float dv, float darkness) {
    float d = abs(fract(v) - 0.5) * 2.0;  // 0 on a line, 1 between lines
    float w = darkness;                   // covered fraction of the period
    float aa = max(dv * 2.0, 1e-4);
    // A line thinner than the pixel footprint is drawn at the footprint's width and lighter in
    // proportion (its coverage), not as a broken line of dots; none where the width vanishes.
    float wd = max(w, aa);
    return (1.0 - smoothstep(wd - aa, wd + aa, d)) * (w / wd) * smoothstep(0.0, 0.5 * aa, w);
}

// The paper's grain in uv (it moves with the pattern): a picture's luminance or the procedural
// grain. gx, gy: the derivatives of uv.
float grain(vec2 uv, vec2 gx, vec2 gy) {
    return u_use_grain == 1 ? luminance(textureGrad(u_grain, uv, gx, gy).rgb) : paper_grain(uv);
}

// The paper effect on halftone and hatching (PATTERN_GRAIN): the marks' opacity remapped by
// the grain h, a · clamp(1 − c (1 − 2h), 0, 1) — the ink takes on the grain's high points
// (h ≥ ½) and fails in its hollows, by up to c; never more ink than the mark has.
// on_paper(a) = a · paper(uv, gx, gy): the factor is the same for every mark at this uv.
float paper(vec2 uv, vec2 gx, vec2 gy) {
#if PATTERN_GRAIN
    float s = u_grain_scale;
    return clamp(1.0 - u_paper_contrast * (1.0 - 2.0 * grain(s * uv, s * gx, s * gy)), 0.0, 1.0);
#else
    return 1.0;
#endif
}
float on_paper(float a, vec2 uv, vec2 gx, vec2 gy) {
#if PATTERN_GRAIN
    return a * paper(uv, gx, gy);
#else
    return a;
#endif
}

// The ink of one colour at opacity a, premultiplied.
vec4 inked(float a) { return vec4(u_ink.rgb * (a * u_ink.a), a * u_ink.a); }

// The marks, premultiplied (the ink's colour times its cover, and the cover). gx, gy: the
// derivatives of uv, taken outside the branches.
vec4 marks(vec2 uv, vec2 gx, vec2 gy, float tone) {
    vec2 duv = abs(gx) + abs(gy);
#if PATTERN_KIND == 0
    return inked(on_paper(halftone(uv, duv, tone), uv, gx, gy));
#elif PATTERN_KIND == 1
    // Each layer's lines over the layers before (each its own ink), the paper effect on each
    // (the grain at this uv once: four octaves of noise are the costliest part of the mark).
#if PATTERN_GRAIN
    float grain_here = paper(uv, gx, gy);
#endif
    vec4 m = vec4(0.0);
    for (int k = 0; k < PATTERN_LAYERS; ++k) {
        vec4 d = u_hatch_dir[k];
        float s = dot(uv, d.xy) * d.z;
        float ds = (abs(dot(gx, d.xy)) + abs(dot(gy, d.xy))) * d.z;
        float w = clamp((u_hatch_tone[k].x - tone) * u_hatch_tone[k].y, 0.0, 1.0) * d.w;
#if PATTERN_GRAIN
        float a = hatch(s, ds, w) * grain_here;
#else
        float a = hatch(s, ds, w);
#endif
        m = u_hatch_ink[k] * a + m * (1.0 - u_hatch_ink[k].a * a);
    }
    return m;
#else
    float h = grain(uv, gx, gy);
    float darkness = 1.0 - tone;
    // Kalnins et al.'s paper effect: ink settles where the grain is low.
    return inked(
        clamp(darkness + u_paper_contrast * (darkness - h) * (1.0 - darkness) * 2.0, 0.0, 1.0));
#endif
}

void main() {
    vec3 n = shading_normal(v_normal);
    // The tone at n·l, lightened by the virtual back light toward silhouettes (small n·v) so
    // that marks stop short of them: one lookup in the table of both.
    float ndl = clamp(dot(n, light_direction(0, v_position)), 0.0, 1.0) * light_reach(0, v_position);
    float ndv = abs(dot(n, toward_viewer(v_position)));
    float tone;
    vec3 surface = u_paper.rgb;
#if PATTERN_REFERENCE
    if (u_tone_source == 1 || u_surface_shading == 1) {
        // The reference is one sample a pixel: a multisampled fragment at the silhouette whose
        // pixel centre missed the object finds its background there, and takes a neighbour
        // that is not (else a fringe of the background's tone and colour).
        ivec2 q0 = ivec2(gl_FragCoord.xy);
        vec4 r = texelFetch(u_reference, q0, 0);
        for (int k = 0; k < 8 && reference_background(r); ++k) {
            ivec2 o = ivec2(k < 3 ? k - 1 : k < 5 ? 2 * (k - 3) - 1 : k - 6,
                            k < 3 ? -1 : k < 5 ? 0 : 1);
            vec4 n = texelFetch(u_reference,
                                clamp(q0 + o, ivec2(0), textureSize(u_reference, 0) - 1), 0);
            if (!reference_background(n)) r = n;
        }
        vec3 c = r.rgb;
        if (u_surface_shading == 1) surface = c;
        if (u_tone_source == 1) {
            tone = pow(linear_to_srgb(clamp(luminance(c), 0.0, 1.0)), u_tone_gamma);
            tone += (1.0 - tone) * u_backlight.y * pow(1.0 - ndv, u_backlight.x);
        }
    }
    if (u_tone_source == 0) tone = texture(u_ramp, vec2(ndl, ndv)).r;
#else
    tone = texture(u_ramp, vec2(ndl, ndv)).r;
#endif
#if MATERIAL_COLOR
    surface = with_material(vec4(surface, 1.0), material_color()).rgb;
#endif
    vec2 q = vec2(gl_FragCoord.x, u_height - gl_FragCoord.y);
    vec2 d = q - v_frame_ou.xy;
    vec2 uv = vec2(dot(d, v_frame_ou.zw), dot(d, v_frame_vt.xy));
    float t = v_frame_vt.z;
    vec2 gx = dFdx(uv), gy = dFdy(uv), duv = abs(gx) + abs(gy);
    vec4 ink;  // premultiplied
#if PATTERN_BLEND == 0
    // No object of this frame is in a level-of-detail transition (t = 0 or 1 for each): one
    // layer, at the object's scale or at half its size.
    float m = t >= 1.0 ? 2.0 : 1.0;
    ink = marks(m * uv, m * gx, m * gy, tone);
#elif PATTERN_KIND == 0
    // Halftone: the tone is split between the two layers (the morph of ch. 4.3.3), with tone
    // correction: the screen's coverage C at this tone (its own response) is split so that
    // the two layers together cover C — layer a covers 1 − (1 − C)^(1−t), layer b
    // 1 − (1 − C)^t, their union 1 − (1 − a)(1 − b) = C for independent layers — and each
    // layer's threshold is the screen's quantile for its share: the two thresholds, per tone
    // and t, from a table made once (render/patterns/pattern_renderer.cpp halftone_lut).
    vec2 th = texture(u_halftone_lut, vec2(tone, t)).rg;
    vec4 sc = screen_trig(uv);
    float a = halftone_sc(sc, duv, th.x);
    float b = halftone_sc(doubled(sc), 2.0 * duv, th.y);
    ink = inked(on_paper(1.0 - (1.0 - a) * (1.0 - b), uv, gx, gy));
#else
    // Hatching and paper: alpha blending (the mean ink is the same in both layers).
    ink = mix(marks(uv, gx, gy, tone), marks(2.0 * uv, 2.0 * gx, 2.0 * gy, tone), t);
#endif
    // Multiplied ink: its colour times the surface's (linear in the premultiplied colour, so
    // the layers' composite multiplies as each would); the marks pass holds it so, and marks
    // over surface still gives the picture.
    if (u_multiply == 1) ink.rgb *= surface;
    o_color = vec4(surface * (1.0 - ink.a) + ink.rgb, 1.0);
    o_surface = vec4(surface, 1.0);
    o_marks = ink;
    o_tone = vec4(vec3(tone), 1.0);
}
