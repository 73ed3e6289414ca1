#version 450 core
// Painterly G-buffers (thesis ch. 3.3): (0) linear eye-space depth and the view-space normal
// facing the viewer; (1) the projected principal curvature direction, the curvature magnitude
// and the Gaussian curvature; (2) the object id + 1 (0: no surface) and |n·v| with the true
// view vector (perspective: toward the eye from this point, not the view axis). Cleared to zeros.

#include "common/view.glsl"

in vec3 v_position;
in vec3 v_normal;
in vec3 v_dir1;
in vec2 v_curvature;
flat in uint v_object;

layout(location = 0) out vec4 o_depth_normal;
layout(location = 1) out vec4 o_curvature;
layout(location = 2) out vec4 o_object;

void main() {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    o_depth_normal = vec4(-v_position.z, n);
    // The direction as seen: its image-plane part (x right, y up), not renormalised — its
    // length says how much of it the picture shows.
    vec3 d = v_dir1 - dot(v_dir1, n) * n;
    float len = length(d);
    o_curvature = vec4(len > 0.0 ? d.xy / len : vec2(0.0), v_curvature);
    o_object = vec4(float(v_object) + 1.0, abs(dot(n, toward_viewer(v_position))), 0.0, 1.0);
}
