#version 450 core
// Transforms a mesh for the per-fragment shaders: view-space position and normal.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_object;

uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;
uniform mat4 u_projection;

out vec3 v_position;  // view space
out vec3 v_normal;    // view space, not normalised
flat out uint v_object;

void main() {
    vec4 p = u_model_view * vec4(a_position, 1.0);
    v_position = p.xyz;
    v_normal = u_normal_matrix * a_normal;
    v_object = a_object;
    gl_Position = u_projection * p;
}
