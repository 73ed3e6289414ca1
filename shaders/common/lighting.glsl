// Lights in view space. u_light[i].xyz is a direction toward the light (w = 0) or a position
// (w = 1); u_light_color[i].rgb is linear colour times intensity. A spot (scene/light.h):
// u_light_spot[i] its aim and the cosine of its cone's half-angle (w = -2 for other lights),
// u_light_color[i].a the cosine where its fade toward the cone's edge ends.
#include "common/view.glsl"

const int MAX_LIGHTS = 8;
uniform int u_light_count;
uniform vec4 u_light[MAX_LIGHTS];
uniform vec4 u_light_color[MAX_LIGHTS];
uniform vec4 u_light_spot[MAX_LIGHTS];

// Unit vector from the view-space point p toward light i.
vec3 light_direction(int i, vec3 p) {
    vec4 l = u_light[i];
    return l.w == 0.0 ? normalize(l.xyz) : normalize(l.xyz - p);
}

// How much of light i reaches p: 1, or for a spot 1 inside its cone, 0 outside, a smooth fade
// across the cone's edge. A program built with LIGHT_SPOTS 0 (its style has no spot: the toon
// renderer's Lambert and Phong, which sum every light) skips it: software rasterisers run both
// sides of a branch, and the sum over lights pays it per light.
#ifndef LIGHT_SPOTS
#define LIGHT_SPOTS 1
#endif
float light_reach(int i, vec3 p) {
#if LIGHT_SPOTS
    vec4 s = u_light_spot[i];
    if (s.w < -1.5) return 1.0;
    return smoothstep(s.w, u_light_color[i].a, dot(normalize(p - u_light[i].xyz), s.xyz));
#else
    return 1.0;
#endif
}

// The shading normal: interpolated, renormalised per fragment, and flipped on back faces so
// that meshes with inconsistent winding still shade from the side the viewer sees.
vec3 shading_normal(vec3 n) {
    n = normalize(n);
    return gl_FrontFacing ? n : -n;
}
