// Objects moving on their own (scene/object_motion.h): per object two model matrices, this
// frame's and the previous frame's, in a shader storage buffer (render/frame.h ObjectPoses).
// With none bound (u_object_count 0) every object stays where the mesh has it.
layout(std430, binding = 1) readonly buffer ObjectModels { mat4 u_object_models[]; };
uniform int u_object_count;

mat4 object_model(uint k) {
    if (u_object_count == 0) return mat4(1.0);
    return u_object_models[2 * min(int(k), u_object_count - 1)];
}
mat4 object_prev_model(uint k) {
    if (u_object_count == 0) return mat4(1.0);
    return u_object_models[2 * min(int(k), u_object_count - 1) + 1];
}
