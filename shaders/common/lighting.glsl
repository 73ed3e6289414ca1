// Lights in view space. u_light[i].xyz is a direction toward the light (w = 0) or a position
// (w = 1); u_light_color[i].rgb is linear colour times intensity.
const int MAX_LIGHTS = 8;
uniform int u_light_count;
uniform vec4 u_light[MAX_LIGHTS];
uniform vec4 u_light_color[MAX_LIGHTS];

// Unit vector from the view-space point p toward light i.
vec3 light_direction(int i, vec3 p) {
    vec4 l = u_light[i];
    return l.w == 0.0 ? normalize(l.xyz) : normalize(l.xyz - p);
}

// The shading normal: interpolated, renormalised per fragment, and flipped on back faces so
// that meshes with inconsistent winding still shade from the side the viewer sees.
vec3 shading_normal(vec3 n) {
    n = normalize(n);
    return gl_FrontFacing ? n : -n;
}
