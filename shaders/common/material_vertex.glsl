// The mesh file's materials, vertex side (gl/mesh_buffer.h): per object two vec4 in the
// buffer, the material's colour (linear RGB, straight alpha) and (its layer of the texture
// array or -1, the wrap in u and in v: 0 repeat, 1 mirrored repeat, 2 clamp), read here once per
// vertex and passed flat (one material per object), so a fragment reads no buffer. The
// fragment side: common/material.glsl.
layout(std430, binding = 3) readonly buffer ObjectMaterials { vec4 u_materials[]; };
uniform int u_material_count;  // 0: none bound, every object white
layout(location = 8) in vec2 a_uv;  // the material's texture coordinates
out vec2 v_uv;
flat out vec4 v_material;          // colour
flat out vec4 v_material_texture;  // layer, wrap u, wrap v

void pass_material(uint k) {
    v_uv = a_uv;
    if (u_material_count == 0) {
        v_material = vec4(1.0);
        v_material_texture = vec4(-1.0);
        return;
    }
    int i = 2 * min(int(k), u_material_count - 1);
    v_material = u_materials[i];
    v_material_texture = u_materials[i + 1];
}
