#version 450 core
// X-Toon vertex stage: view-space position and normals, the abstracted shapes' normals
// (thesis §2.3), a per-vertex attribute (curvature or a user map), and the screen-space motion
// of the vertex since the previous frame in pixels (§2.4, Fig. 2.4). Compiled per style with
// XT_SHAPE0..3, XT_NEEDS_ATTRIBUTE, XT_NEEDS_MOTION (render/toon/xtoon.cpp), so a style pays
// only for the varyings it uses. A layer shaped by its global weight alone (XT_SHAPEi 2) gets
// its normal blended here, once per vertex: one varying and one normalisation per fragment,
// as for the mesh's own normals.

#include "common/objects.glsl"

#ifndef MATERIAL_COLOR
#define MATERIAL_COLOR 0
#endif
#ifndef XT_SHAPE0
#define XT_SHAPE0 0
#define XT_SHAPE1 0
#define XT_SHAPE2 0
#define XT_SHAPE3 0
#define XT_NEEDS_ATTRIBUTE 0
#define XT_NEEDS_MOTION 0
#endif

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_object;
layout(location = 3) in vec3 a_shape0;
layout(location = 4) in vec3 a_shape1;
layout(location = 5) in vec3 a_shape2;
layout(location = 6) in vec3 a_shape3;
layout(location = 7) in float a_attribute;
#if MATERIAL_COLOR
#include "common/material_vertex.glsl"
#endif

uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;
uniform mat4 u_projection;
uniform mat4 u_prev_view_projection;  // last frame's world-to-clip (this frame's without one)
uniform vec2 u_viewport;
uniform float u_shape_weight[4];  // XT_SHAPEi == 2: the layer's global blend weight

out vec3 v_position;
out vec3 v_normal;
#if XT_SHAPE0
out vec3 v_shape0;
#endif
#if XT_SHAPE1
out vec3 v_shape1;
#endif
#if XT_SHAPE2
out vec3 v_shape2;
#endif
#if XT_SHAPE3
out vec3 v_shape3;
#endif
#if XT_NEEDS_ATTRIBUTE
out float v_attribute;
#endif
#if XT_NEEDS_MOTION
out float v_motion;
vec2 to_pixels(vec4 clip) { return (clip.xy / clip.w * 0.5 + 0.5) * u_viewport; }
#endif

// The mesh normal n blended toward the abstracted normal a by w (both unit first, as the thesis
// blends directions); where they cancel, the abstracted normal.
vec3 blended(vec3 n, vec3 a, float w) {
    vec3 m = mix(normalize(n), normalize(a), w);
    return dot(m, m) > 1e-8 ? m : a;
}
vec3 shape_normal(int shape, vec3 n, vec3 a, float w) { return shape == 2 ? blended(n, a, w) : a; }

// A model-space normal in view space, as mesh.vert transforms it (a matrix-vector product each,
// not a matrix product per vertex); rigid motions and uniform scales.
vec3 normal_to_view(mat4 model, vec3 n) { return u_normal_matrix * (mat3(model) * n); }

void main() {
    mat4 model = object_model(a_object);
    vec4 p = u_model_view * (model * vec4(a_position, 1.0));
    v_position = p.xyz;
    v_normal = normal_to_view(model, a_normal);
#if MATERIAL_COLOR
    pass_material(a_object);
#endif
#if XT_SHAPE0
    v_shape0 = shape_normal(XT_SHAPE0, v_normal, normal_to_view(model, a_shape0),
                            u_shape_weight[0]);
#endif
#if XT_SHAPE1
    v_shape1 = shape_normal(XT_SHAPE1, v_normal, normal_to_view(model, a_shape1),
                            u_shape_weight[1]);
#endif
#if XT_SHAPE2
    v_shape2 = shape_normal(XT_SHAPE2, v_normal, normal_to_view(model, a_shape2),
                            u_shape_weight[2]);
#endif
#if XT_SHAPE3
    v_shape3 = shape_normal(XT_SHAPE3, v_normal, normal_to_view(model, a_shape3),
                            u_shape_weight[3]);
#endif
#if XT_NEEDS_ATTRIBUTE
    v_attribute = a_attribute;
#endif
    vec4 clip = u_projection * p;
#if XT_NEEDS_MOTION
    vec4 prev = u_prev_view_projection * (object_prev_model(a_object) * vec4(a_position, 1.0));
    v_motion = length(to_pixels(clip) - to_pixels(prev));
#endif
    gl_Position = clip;
}
