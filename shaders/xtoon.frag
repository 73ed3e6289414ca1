#version 450 core
// X-Toon (thesis ch. 2): a 2D toon texture indexed by tone n·l and detail D, per fragment,
// with shape detail from abstracted normals, in up to four layers composited in one pass.
// Texture convention: texture(tex, vec2(tone, 1 − D)); row 0 of the image is D = 1.

#include "common/lighting.glsl"
#include "common/detail.glsl"

in vec3 v_position;
in vec3 v_normal;
in vec3 v_shape[4];
in float v_attribute;
in float v_motion;

const int BLEND_NORMAL = 0, BLEND_MULTIPLY = 1, BLEND_SCREEN = 2, BLEND_ADD = 3;

struct Layer {
    Detail detail;
    Detail local;        // shape weight = weight · (1 − D_local) when local.map != MAP_NONE
    float shape_weight;  // blend toward the abstracted normals, [0, 1]
    int blend;
    float opacity;
};

uniform int u_layer_count;
uniform Layer u_layers[4];
uniform sampler2D u_texture[4];
uniform sampler2D u_image[4];    // screen-space detail images (MAP_IMAGE)
uniform vec2 u_viewport;

layout(location = 0) out vec4 o_color;

void main() {
    vec3 p = v_position;
    vec3 n_mesh = shading_normal(v_normal);
    vec3 l = light_direction(0, p);
    vec2 screen = gl_FragCoord.xy / u_viewport;
    vec3 rgb = vec3(0.0);  // premultiplied
    float alpha = 0.0;
    for (int i = 0; i < u_layer_count; ++i) {
        Layer L = u_layers[i];
        float image_d = texture(u_image[i], vec2(screen.x, 1.0 - screen.y)).r;
        vec3 n = n_mesh;
        if (L.shape_weight > 0.0) {
            float w = L.shape_weight;
            if (L.local.map != MAP_NONE)
                w *= 1.0 - detail_value(L.local, p, n_mesh, l, v_attribute, v_motion, image_d);
            vec3 n_abs = shading_normal(v_shape[i]);
            vec3 m = mix(n_mesh, n_abs, w);
            n = dot(m, m) > 1e-8 ? normalize(m) : n_abs;
        }
        float tone = clamp(dot(n, l), 0.0, 1.0);
        float D = detail_value(L.detail, p, n, l, v_attribute, v_motion, image_d);
        vec4 c = texture(u_texture[i], vec2(tone, 1.0 - D));
        float a = c.a * L.opacity;
        vec3 under = alpha > 0.0 ? rgb / alpha : vec3(0.0);
        vec3 mixed = c.rgb;
        if (L.blend == BLEND_MULTIPLY) mixed = under * c.rgb;
        else if (L.blend == BLEND_SCREEN) mixed = 1.0 - (1.0 - under) * (1.0 - c.rgb);
        else if (L.blend == BLEND_ADD) mixed = under + c.rgb;
        if (L.blend == BLEND_NORMAL || i == 0) {
            rgb = mixed * a + rgb * (1.0 - a);
            alpha = a + alpha * (1.0 - a);
        } else {
            // The other modes change the colour under them and keep its coverage.
            rgb = mix(rgb, mixed * alpha, a);
        }
    }
    o_color = alpha > 0.0 ? vec4(rgb / alpha, alpha) : vec4(0.0);
}
