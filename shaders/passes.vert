#version 450 core
// The data passes of a frame (render/passes.h): the mesh as mesh.vert places it, and where each
// vertex was in the previous frame (the previous camera and object poses) for the motion vectors.

#include "common/objects.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_object;

uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;
uniform mat4 u_projection;
uniform mat4 u_prev_view_projection;  // the previous frame's world-to-clip matrix

out vec3 v_position;  // view space
out vec3 v_normal;    // view space, not normalised
out vec4 v_clip;      // this frame's clip position
out vec4 v_prev_clip; // the previous frame's
flat out uint v_object;

void main() {
    vec4 p = u_model_view * (object_model(a_object) * vec4(a_position, 1.0));
    v_position = p.xyz;
    v_normal = u_normal_matrix * (mat3(object_model(a_object)) * a_normal);
    v_object = a_object;
    v_clip = u_projection * p;
    v_prev_clip = u_prev_view_projection * (object_prev_model(a_object) * vec4(a_position, 1.0));
    gl_Position = v_clip;
}
