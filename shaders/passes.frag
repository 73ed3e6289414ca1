#version 450 core
// The data passes of a frame (render/passes.h), one sample per pixel: the view-space normal,
// the linear depth, the object id, the tone n·l of the key light (the toon texture's x), the
// Phong highlight (r·v)^s, and the motion since the previous frame in pixels (x right, y down).

#include "common/lighting.glsl"

in vec3 v_position;
in vec3 v_normal;
in vec4 v_clip;
in vec4 v_prev_clip;
flat in uint v_object;

uniform vec2 u_viewport;
uniform float u_shininess;

layout(location = 0) out vec4 o_normal;  // xyz, 1
layout(location = 1) out vec4 o_data;    // depth, object id + 1, tone, highlight
layout(location = 2) out vec4 o_motion;  // x, y in pixels, 0, 1

void main() {
    vec3 n = shading_normal(v_normal);
    vec3 l = light_direction(0, v_position);
    vec3 v = toward_viewer(v_position);
    float ndl = dot(n, l);
    float highlight = ndl > 0.0 ? pow(max(dot(reflect(-l, n), v), 0.0), u_shininess) : 0.0;
    o_normal = vec4(n, 1.0);
    o_data = vec4(-v_position.z, float(v_object) + 1.0,
                  clamp(ndl, 0.0, 1.0) * light_reach(0, v_position), highlight);
    vec2 now = v_clip.xy / v_clip.w, before = v_prev_clip.xy / v_prev_clip.w;
    vec2 d = 0.5 * (now - before) * u_viewport;
    o_motion = vec4(d.x, -d.y, 0.0, 1.0);
}
