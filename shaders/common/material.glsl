// The mesh file's materials, fragment side: the object's material (passed flat by
// common/material_vertex.glsl) times its texture at the fragment's coordinate. Included where
// a program is built with MATERIAL_COLOR (scene/style.h ColorSource): 1 the material's colour
// shaded by the style (the style's colour's luminance over u_style_peak, its lightest colour),
// 2 the style's colour tinted (multiplied) by the material's.
uniform sampler2DArray u_material_textures;
uniform float u_style_peak;  // the luminance of the style's lightest colour
in vec2 v_uv;
flat in vec4 v_material;
flat in vec4 v_material_texture;

// A coordinate continued outside [0, 1] as the material's sampler says (the layers of one
// array share one sampler state, so each material's wrap is applied here).
vec2 wrapped(vec2 uv, vec2 mode) {
    vec2 r = fract(uv), m = 1.0 - abs(mod(uv, 2.0) - 1.0), c = clamp(uv, 0.0, 1.0);
    return mix(mix(r, m, step(0.5, mode)), c, step(1.5, mode));
}

// The colour of the fragment's material (t = 0 the image's top row).
vec4 material_color() {
    // The level of detail from the unwrapped coordinate, so the wrap's seams stay sharp; the
    // derivatives taken before any branch (they are undefined in non-uniform control flow).
    vec2 gx = dFdx(v_uv), gy = dFdy(v_uv);
    vec4 c = v_material, t = v_material_texture;
    if (t.x >= 0.0) c *= textureGrad(u_material_textures, vec3(wrapped(v_uv, t.yz), t.x), gx, gy);
    return c;
}

// The style's colour `s` with the material's `m`, as MATERIAL_COLOR says.
vec4 with_material(vec4 s, vec4 m) {
#if MATERIAL_COLOR == 1
    float l = dot(s.rgb, vec3(0.2126, 0.7152, 0.0722));
    return vec4(m.rgb * clamp(l / max(u_style_peak, 1e-4), 0.0, 1.0), s.a * m.a);
#else
    return s * m;
#endif
}
