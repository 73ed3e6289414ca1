#version 450 core
// Lambert, Phong and classic toon shading, evaluated per fragment (thesis ch. 2.1: the tone n·l
// indexes a 1D toon texture; Lake et al. 2000).

#include "common/lighting.glsl"

// TOON_SHADING is set when the program is built (render/toon/toon_renderer.cpp): 1 for toon,
// 0 for Lambert, 2 for Phong (Lambert and the highlight (r·v)^shininess, r the light reflected
// about n); a compile-time switch, since software rasterisers run both sides of branches.
#ifndef TOON_SHADING
#define TOON_SHADING 1
#endif
#ifndef MATERIAL_COLOR
#define MATERIAL_COLOR 0
#endif
#if MATERIAL_COLOR
#include "common/material.glsl"
#endif

in vec3 v_position;
in vec3 v_normal;
flat in uint v_object;

uniform sampler2D u_ramp;     // 1D toon texture (N x 1), x = tone in [0, 1]
uniform vec4 u_base_color;    // Lambert albedo, linear RGB + alpha
uniform float u_ambient;      // Lambert ambient term
uniform float u_specular;     // Phong: the highlight's strength
uniform float u_shininess;    // Phong: its exponent

layout(location = 0) out vec4 o_color;
// Passes (render/passes.h): the same colour over nothing, premultiplied — written only where the
// frame has a second target (render --passes), discarded otherwise.
layout(location = 1) out vec4 o_surface;

void main() {
    vec3 n = shading_normal(v_normal);
#if MATERIAL_COLOR
    vec4 material = material_color();
#endif
#if TOON_SHADING == 1
    // The key light alone sets the tone; the ramp carries the colours.
    float tone = clamp(dot(n, light_direction(0, v_position)), 0.0, 1.0) * light_reach(0, v_position);
    o_color = texture(u_ramp, vec2(tone, 0.5));
#if MATERIAL_COLOR
    o_color = with_material(o_color, material);
#endif
#else
#if MATERIAL_COLOR == 1
    vec4 albedo = material;  // the material is the albedo
#elif MATERIAL_COLOR == 2
    vec4 albedo = u_base_color * material;
#else
    vec4 albedo = u_base_color;
#endif
    vec3 c = u_ambient * albedo.rgb;
    for (int i = 0; i < u_light_count; ++i) {
        vec3 l = light_direction(i, v_position);
        float reach = light_reach(i, v_position);
        c += reach * max(dot(n, l), 0.0) * u_light_color[i].rgb * albedo.rgb;
#if TOON_SHADING == 2
        vec3 r = reflect(-l, n);
        c += dot(n, l) > 0.0 ? reach * u_specular * pow(max(dot(r, toward_viewer(v_position)), 0.0), u_shininess) * u_light_color[i].rgb : vec3(0.0);
#endif
    }
    o_color = vec4(c, albedo.a);
#endif
    o_surface = vec4(o_color.rgb * o_color.a, o_color.a);
}
