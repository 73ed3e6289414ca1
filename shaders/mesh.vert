#version 450 core
// Transforms a mesh for the per-fragment shaders: view-space position and normal, each object
// by its own model matrix when objects move (common/objects.glsl).

#include "common/objects.glsl"

#ifndef PATTERN_FRAMES
#define PATTERN_FRAMES 0
#endif
#ifndef MATERIAL_COLOR
#define MATERIAL_COLOR 0
#endif

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_object;

uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;
uniform mat4 u_projection;

out vec3 v_position;  // view space
out vec3 v_normal;    // view space, not normalised
flat out uint v_object;
#if MATERIAL_COLOR
#include "common/material_vertex.glsl"
#endif

#if PATTERN_FRAMES
// Dynamic patterns: the object's pattern frame, read once per vertex rather than per fragment
// (flat: one frame per object), with u and v pre-divided by their squared lengths so the
// fragment's uv is two dot products. Per object two vec4 in u_frames: (o, u) and (v, t, 0).
layout(std430, binding = 0) readonly buffer PatternFrames { vec4 u_frames[]; };
uniform int u_frame_count;
flat out vec4 v_frame_ou;  // o, u / |u|²
flat out vec4 v_frame_vt;  // v / |v|², t
#endif

void main() {
    mat4 model = object_model(a_object);
    vec4 p = u_model_view * (model * vec4(a_position, 1.0));
    v_position = p.xyz;
    v_normal = u_normal_matrix * (mat3(model) * a_normal);  // rigid motions and uniform scales
    v_object = a_object;
#if MATERIAL_COLOR
    pass_material(a_object);
#endif
#if PATTERN_FRAMES
    int k = min(int(a_object), u_frame_count - 1);
    vec4 f0 = u_frames[2 * k], f1 = u_frames[2 * k + 1];
    v_frame_ou = vec4(f0.xy, f0.zw / dot(f0.zw, f0.zw));
    v_frame_vt = vec4(f1.xy / dot(f1.xy, f1.xy), f1.z, 0.0);
#endif
    gl_Position = u_projection * p;
}
