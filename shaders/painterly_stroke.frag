#version 450 core
// A painterly stroke's marks: the brush's alpha texture (procedural pencil, thick paint, wash,
// round, square, or a picture) across and along the stroke, the ends fading over their caps,
// premultiplied for back-to-front "over" blending.

// BRUSH: 0 square, 1 round, 2 pencil, 3 paint, 4 wash, 5 picture (set when built).
#ifndef BRUSH
#define BRUSH 1
#endif

in vec2 v_uv;
in float v_along;
flat in float v_extent;
flat in float v_cap;
flat in vec4 v_color;
flat in float v_seed;

uniform sampler2D u_brush;  // BRUSH 5: alpha in .a
uniform float u_end_fade;   // 1: the ends fade over their caps; 0: hard ends

layout(location = 0) out vec4 o_color;
// Passes (render --passes): the layer being drawn alone, over nothing (a second target).
layout(location = 1) out vec4 o_layer;

#include "common/noise.glsl"

// Not periodic: a period far beyond any stroke.
float noise(vec2 p) { return value_noise(p, 65536.0); }

void main() {
    float across = v_uv.y;  // 0 … 1
    float edge = abs(across - 0.5) * 2.0;  // 0 on the backbone, 1 at the sides
    // The ends: distance into the cap at either end, 0 … 1.
    float into_cap = max(v_cap - v_along, v_along - (v_extent - v_cap)) / max(v_cap, 1e-3);
    float ends = 1.0 - u_end_fade * smoothstep(0.0, 1.0, clamp(into_cap, 0.0, 1.0));
    // A round end: the cap as a half disc.
    float along_px = v_along;
    vec2 seedp = vec2(v_seed * 17.0, v_seed * 5.0);
    float a = 1.0, shade = 1.0;
#if BRUSH == 0
    a = 1.0;
#elif BRUSH == 1
    a = 1.0 - smoothstep(0.7, 1.0, edge);
#elif BRUSH == 2
    // Pencil: thin streaks along the stroke, grainy, lighter at the sides.
    float streak = noise(vec2(across * 14.0, along_px * 0.08) + seedp);
    float grain = noise(vec2(across * 40.0, along_px * 0.9) + seedp.yx);
    a = (0.35 + 0.65 * smoothstep(0.25, 0.75, streak)) * (0.6 + 0.4 * grain) * (1.0 - smoothstep(0.6, 1.0, edge));
#elif BRUSH == 3
    // Thick paint: an opaque body with bristle ridges that catch the light.
    float bristle = noise(vec2(across * 10.0, along_px * 0.05) + seedp);
    a = 1.0 - smoothstep(0.8, 1.0, edge + 0.15 * (bristle - 0.5));
    shade = 0.85 + 0.3 * bristle;
#elif BRUSH == 4
    // Wash: thin, transparent, the pigment gathered at the rim.
    float flow = noise(vec2(across * 3.0, along_px * 0.04) + seedp);
    a = (0.35 + 0.3 * smoothstep(0.5, 0.95, edge) + 0.15 * flow) * (1.0 - smoothstep(0.9, 1.0, edge));
#else
    a = texture(u_brush, vec2(v_along / max(v_extent, 1e-3), across)).a;
#endif
    float alpha = clamp(a * ends, 0.0, 1.0) * v_color.a;
    o_color = vec4(v_color.rgb * shade * alpha, alpha);
    o_layer = o_color;
}
