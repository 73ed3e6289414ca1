#version 450 core
// The painting scale (thesis ch. 3.3.1): colour and depth box-blurred over ε, as two passes of a
// running sum, one invocation per row (horizontal) or column (vertical). The colour is blurred
// over the surface only (normalised: rgb·w and w, w = 1 where there is a surface), so strokes
// by a silhouette keep the object's colour; the depth is blurred with the background's (u_far),
// so the depth cut-off stops strokes at silhouettes. The first pass packs the shading's colour
// (u_color) and the linear depth (u_gbuffer.x, 0: no surface).

layout(local_size_x = 64) in;

uniform sampler2D u_color;          // pass 0: the shading's colour
uniform sampler2D u_gbuffer;        // pass 0: depth, normal
uniform sampler2D u_source_color;   // pass 1: the horizontal pass (rgb·w, w)
uniform sampler2D u_source_depth;   // pass 1: (depth, 0, 0, 0)
uniform float u_far;                // the depth given to pixels with no surface
uniform int u_radius;
uniform int u_pass;                 // 0: horizontal (packing), 1: vertical
uniform ivec2 u_size;
layout(rgba32f, binding = 0) uniform writeonly image2D u_out_color;
layout(rgba32f, binding = 1) uniform writeonly image2D u_out_depth;

void fetch(ivec2 p, out vec4 color, out float depth) {
    p = clamp(p, ivec2(0), u_size - 1);
    if (u_pass == 1) {
        color = texelFetch(u_source_color, p, 0);
        depth = texelFetch(u_source_depth, p, 0).x;
        return;
    }
    float d = texelFetch(u_gbuffer, p, 0).x;
    float w = d > 0.0 ? 1.0 : 0.0;
    color = vec4(texelFetch(u_color, p, 0).rgb * w, w);
    depth = d > 0.0 ? d : u_far;
}

void main() {
    int line = int(gl_GlobalInvocationID.x);
    int n = u_pass == 0 ? u_size.x : u_size.y;
    if (line >= (u_pass == 0 ? u_size.y : u_size.x)) return;
    ivec2 step = u_pass == 0 ? ivec2(1, 0) : ivec2(0, 1);
    ivec2 origin = u_pass == 0 ? ivec2(0, line) : ivec2(line, 0);
    vec4 csum = vec4(0.0), c;
    float dsum = 0.0, d;
    for (int i = -u_radius; i <= u_radius; ++i) {
        fetch(origin + i * step, c, d);
        csum += c;
        dsum += d;
    }
    float inv = 1.0 / float(2 * u_radius + 1);
    for (int i = 0; i < n; ++i) {
        imageStore(u_out_color, origin + i * step, csum * inv);
        imageStore(u_out_depth, origin + i * step, vec4(dsum * inv, 0.0, 0.0, 1.0));
        fetch(origin + (i + u_radius + 1) * step, c, d);
        csum += c;
        dsum += d;
        fetch(origin + (i - u_radius) * step, c, d);
        csum -= c;
        dsum -= d;
    }
}
