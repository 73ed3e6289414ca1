#version 450 core
// Painterly attributes stage (thesis ch. 3.3): the mesh with its principal curvature direction
// and curvature magnitudes, for the G-buffers of painterly_gbuffer.frag. Objects moving on their
// own are placed by their model matrices (common/objects.glsl).

#include "common/objects.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_object;
layout(location = 3) in vec3 a_dir1;       // the direction of largest curvature
layout(location = 4) in vec3 a_curvature;  // (|k1| + |k2|, K) normalised to [0, 1] and [−1, 1]

uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;
uniform mat4 u_projection;

out vec3 v_position;
out vec3 v_normal;
out vec3 v_dir1;
out vec2 v_curvature;
flat out uint v_object;

void main() {
    mat4 model = object_model(a_object);
    mat3 nm = u_normal_matrix * mat3(model);
    vec4 p = u_model_view * (model * vec4(a_position, 1.0));
    v_position = p.xyz;
    v_normal = nm * a_normal;
    v_dir1 = nm * a_dir1;
    v_curvature = a_curvature.xy;
    v_object = a_object;
    gl_Position = u_projection * p;
}
