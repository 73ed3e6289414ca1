#version 450 core
// An object writes 1 into the channel of its style group (four groups a draw, from
// u_first_group): resolved, each channel is the group's antialiased coverage of the pixel.

layout(std430, binding = 4) readonly buffer ObjectGroups { uint u_object_group[]; };
uniform int u_objects;
uniform int u_first_group;

flat in uint v_object;
out vec4 o_coverage;

void main() {
    int g = int(u_object_group[min(v_object, uint(u_objects - 1))]) - u_first_group;
    vec4 c = vec4(0.0);
    if (g >= 0 && g < 4) c[g] = 1.0;
    o_coverage = c;
}
