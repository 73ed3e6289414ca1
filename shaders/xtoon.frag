#version 450 core
// X-Toon (thesis ch. 2): a 2D toon texture indexed by tone n·l and detail D, per fragment,
// with shape detail from abstracted normals, in up to four layers composited in one pass.
// Texture convention: texture(tex, vec2(tone, 1 − D)); row 0 of the image is D = 1.
//
// Specialised per style (render/toon/xtoon.cpp): XT_LAYERS, and for each layer i XT_MAPi,
// XT_LOCALi (detail map kinds), XT_EXPi, XT_LEXPi (whole exponents 1-4, or 0), XT_FOLDi (0: the
// map's formula; 1, 2: folded into the texture, looked up at its proxy; 3: a row linear in the
// motion or attribute value), XT_SHAPEi (0 none, 1 blended here by a local weight, 2 blended
// per vertex by the global weight), XT_BLENDi; the branches they decide fold away at compile
// time, which keeps X-Toon within a few percent of plain toon shading.

#include "common/lighting.glsl"
#include "common/detail.glsl"

#ifndef XT_LAYERS
#define XT_LAYERS 1
#define XT_MAP0 0
#define XT_EXP0 0
#define XT_LOCAL0 0
#define XT_LEXP0 0
#define XT_FOLD0 0
#define XT_SHAPE0 0
#define XT_BLEND0 0
#define XT_NEEDS_ATTRIBUTE 0
#define XT_NEEDS_MOTION 0
#define XT_NEEDS_IMAGE 0
#endif

#ifndef MATERIAL_COLOR
#define MATERIAL_COLOR 0
#endif
#if MATERIAL_COLOR
#include "common/material.glsl"
#endif

in vec3 v_position;
in vec3 v_normal;
#if XT_SHAPE0
in vec3 v_shape0;
#endif
#if XT_LAYERS > 1 && XT_SHAPE1
in vec3 v_shape1;
#endif
#if XT_LAYERS > 2 && XT_SHAPE2
in vec3 v_shape2;
#endif
#if XT_LAYERS > 3 && XT_SHAPE3
in vec3 v_shape3;
#endif
#if XT_NEEDS_ATTRIBUTE
in float v_attribute;
#else
const float v_attribute = 0.0;
#endif
#if XT_NEEDS_MOTION
in float v_motion;
#else
const float v_motion = 0.0;
#endif

const int BLEND_NORMAL = 0, BLEND_MULTIPLY = 1, BLEND_SCREEN = 2, BLEND_ADD = 3;

struct Layer {
    Detail detail;
    Detail local;        // shape weight = weight · (1 − D_local) when a local map is set
    float shape_weight;  // blend toward the abstracted normals, [0, 1]
    float opacity;
    vec2 fold;           // folded map: texture row = fold.x · proxy + fold.y
};

uniform Layer u_layers[4];
uniform sampler2D u_texture[4];
uniform sampler2D u_image[4];    // screen-space detail images (MAP_IMAGE)
uniform vec2 u_viewport;

layout(location = 0) out vec4 o_color;
// Passes (render/passes.h), where the frame has the targets (render --passes): the same colour
// blended over nothing (premultiplied), and with XT_PASSES each layer's detail value D.
layout(location = 1) out vec4 o_surface;
#ifndef XT_PASSES
#define XT_PASSES 0
#endif
#if XT_PASSES
layout(location = 2) out vec4 o_detail;
vec4 g_detail = vec4(0.0);
#endif

vec3 g_p, g_n_mesh, g_l;
float g_reach;  // how much of the key light reaches the fragment (a spot's cone)
vec3 g_rgb = vec3(0.0);  // premultiplied
float g_alpha = 0.0;
vec3 texture_colour0;     // layer 0's colour, straight (the whole answer with one layer)

void layer(const int i, const int map, const int exponent, const int fold, const int local_map,
           const int local_exponent, const int shape, vec3 shape_n, const int blend) {
    float image_d = 1.0;
#if XT_NEEDS_IMAGE
    image_d = texture(u_image[i], vec2(gl_FragCoord.x / u_viewport.x,
                                       1.0 - gl_FragCoord.y / u_viewport.y)).r;
#endif
    vec3 n = g_n_mesh;
    if (shape == 2) {  // blended per vertex (xtoon.vert)
        n = shading_normal(shape_n);
    } else if (shape == 1) {
        float w = u_layers[i].shape_weight;
        if (local_map != MAP_NONE)
            w *= 1.0 - detail_value(local_map, local_exponent, u_layers[i].local, g_p, g_n_mesh,
                                    g_l, v_attribute, v_motion, image_d);
        vec3 n_abs = shading_normal(shape_n);
        vec3 m = mix(g_n_mesh, n_abs, w);
        n = dot(m, m) > 1e-8 ? normalize(m) : n_abs;
    }
    float tone = clamp(dot(n, g_l), 0.0, 1.0) * g_reach;
    // The texture row: linear in the map's proxy when folded, else 1 − D from the formula.
    vec2 fold_row = u_layers[i].fold;
    float row = fold != 0
        ? detail_proxy(map, fold, g_p, n, g_l, v_attribute, v_motion) * fold_row.x + fold_row.y
        : 1.0 - detail_value(map, exponent, u_layers[i].detail, g_p, n, g_l, v_attribute,
                             v_motion, image_d);
#if XT_PASSES
    g_detail[i] = detail_value(map, exponent, u_layers[i].detail, g_p, n, g_l, v_attribute,
                               v_motion, image_d);
#endif
    vec4 c = texture(u_texture[i], vec2(tone, row));
    float a = c.a * u_layers[i].opacity;
    if (i == 0) {  // over nothing: straight colour and its coverage
        texture_colour0 = c.rgb;
        g_rgb = c.rgb * a;
        g_alpha = a;
        return;
    }
    if (blend == BLEND_NORMAL) {
        g_rgb = c.rgb * a + g_rgb * (1.0 - a);
        g_alpha = a + g_alpha * (1.0 - a);
        return;
    }
    // The other modes change the colour under them and keep its coverage.
    vec3 under = g_alpha > 0.0 ? g_rgb / g_alpha : vec3(0.0);
    vec3 mixed = blend == BLEND_MULTIPLY ? under * c.rgb
               : blend == BLEND_SCREEN   ? 1.0 - (1.0 - under) * (1.0 - c.rgb)
                                         : under + c.rgb;
    g_rgb = mix(g_rgb, mixed * g_alpha, a);
}

void main() {
    g_p = v_position;
    g_n_mesh = shading_normal(v_normal);
    g_l = light_direction(0, g_p);
    g_reach = light_reach(0, g_p);
#if XT_SHAPE0
    layer(0, XT_MAP0, XT_EXP0, XT_FOLD0, XT_LOCAL0, XT_LEXP0, XT_SHAPE0, v_shape0, XT_BLEND0);
#else
    layer(0, XT_MAP0, XT_EXP0, XT_FOLD0, XT_LOCAL0, XT_LEXP0, 0, g_n_mesh, XT_BLEND0);
#endif
#if XT_LAYERS > 1
#if XT_SHAPE1
    layer(1, XT_MAP1, XT_EXP1, XT_FOLD1, XT_LOCAL1, XT_LEXP1, XT_SHAPE1, v_shape1, XT_BLEND1);
#else
    layer(1, XT_MAP1, XT_EXP1, XT_FOLD1, XT_LOCAL1, XT_LEXP1, 0, g_n_mesh, XT_BLEND1);
#endif
#endif
#if XT_LAYERS > 2
#if XT_SHAPE2
    layer(2, XT_MAP2, XT_EXP2, XT_FOLD2, XT_LOCAL2, XT_LEXP2, XT_SHAPE2, v_shape2, XT_BLEND2);
#else
    layer(2, XT_MAP2, XT_EXP2, XT_FOLD2, XT_LOCAL2, XT_LEXP2, 0, g_n_mesh, XT_BLEND2);
#endif
#endif
#if XT_LAYERS > 3
#if XT_SHAPE3
    layer(3, XT_MAP3, XT_EXP3, XT_FOLD3, XT_LOCAL3, XT_LEXP3, XT_SHAPE3, v_shape3, XT_BLEND3);
#else
    layer(3, XT_MAP3, XT_EXP3, XT_FOLD3, XT_LOCAL3, XT_LEXP3, 0, g_n_mesh, XT_BLEND3);
#endif
#endif
#if XT_LAYERS == 1
    o_color = vec4(texture_colour0, g_alpha);
#else
    o_color = g_alpha > 0.0 ? vec4(g_rgb / g_alpha, g_alpha) : vec4(0.0);
#endif
#if MATERIAL_COLOR
    o_color = with_material(o_color, material_color());
#endif
    o_surface = o_color;
#if XT_PASSES
    o_detail = g_detail;
#endif
}
