#version 450 core
// Which style covers each pixel (render/scene_renderer.h): the mesh as mesh.vert places it,
// each vertex with its object for the fragment to look its group up.

#include "common/objects.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 2) in uint a_object;

uniform mat4 u_model_view;
uniform mat4 u_projection;

flat out uint v_object;

void main() {
    v_object = a_object;
    gl_Position = u_projection * (u_model_view * (object_model(a_object) * vec4(a_position, 1.0)));
}
