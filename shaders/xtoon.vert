#version 450 core
// X-Toon vertex stage: view-space position and normals (mesh and up to four abstracted shapes,
// thesis §2.3), a per-vertex attribute (curvature or a user map), and the screen-space motion
// of the vertex since the previous frame in pixels (§2.4, Fig. 2.4).

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_object;
layout(location = 3) in vec3 a_shape0;
layout(location = 4) in vec3 a_shape1;
layout(location = 5) in vec3 a_shape2;
layout(location = 6) in vec3 a_shape3;
layout(location = 7) in float a_attribute;

uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;
uniform mat4 u_projection;
uniform mat4 u_prev_view_projection;  // last frame's world-to-clip (this frame's without one)
uniform vec2 u_viewport;

out vec3 v_position;
out vec3 v_normal;
out vec3 v_shape[4];
out float v_attribute;
out float v_motion;

vec2 to_pixels(vec4 clip) { return (clip.xy / clip.w * 0.5 + 0.5) * u_viewport; }

void main() {
    vec4 p = u_model_view * vec4(a_position, 1.0);
    v_position = p.xyz;
    v_normal = u_normal_matrix * a_normal;
    v_shape[0] = u_normal_matrix * a_shape0;
    v_shape[1] = u_normal_matrix * a_shape1;
    v_shape[2] = u_normal_matrix * a_shape2;
    v_shape[3] = u_normal_matrix * a_shape3;
    v_attribute = a_attribute;
    vec4 clip = u_projection * p;
    vec4 prev = u_prev_view_projection * vec4(a_position, 1.0);
    v_motion = length(to_pixels(clip) - to_pixels(prev));
    gl_Position = clip;
}
