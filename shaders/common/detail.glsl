// X-Toon detail maps (thesis §2.2.1, §2.2.2, §2.4): D ∈ [0, 1], 1 = full detail.
#include "common/view.glsl"

const int MAP_NONE = 0;
const int MAP_DEPTH = 1;       // D = 1 − log(z / zmin) / log(r), z along the focal axis
const int MAP_FOCUS = 2;       // two-sided depth of field around zc, z = distance to the eye
const int MAP_SILHOUETTE = 3;  // D = |n·v|^r
const int MAP_HIGHLIGHT = 4;   // D = max(v·r, 0)^s, r the reflected light vector
const int MAP_MOTION = 5;      // D = 1 − motion / vmax, motion in pixels since the last frame
const int MAP_ATTRIBUTE = 6;   // D = attribute / amax (curvature magnitude, a user map)
const int MAP_IMAGE = 7;       // D = the red channel of a screen-space image

struct Detail {
    vec4 k;          // depth: D = k.x + k.y log2(z); focus: near side k.x + k.y log2(z) (or
                     // k.x z when linear_near), far side k.z + k.w log2(z): the thesis'
                     // formulas with their constants folded on the CPU (xtoon.cpp)
    float zc;        // focus: distance of the focus point to the eye
    int linear_near; // focus: zc − r zmin ≤ 0, the near side falls off linearly to the eye
    float r;         // silhouette: the exponent
    float s;         // highlight: shininess
    float scale;     // motion: 1 / (pixels at which D reaches 0); attribute: 1 / (value at D = 1)
    int invert;      // 1: D -> 1 − D
};

// x^e for e = `exponent` when it is a small whole number (a compile-time constant in X-Toon's
// specialised shaders: 1 to 4), else the general pow.
float power(float x, float e, int exponent) {
    if (exponent == 1) return x;
    if (exponent == 2) return x * x;
    if (exponent == 3) return x * x * x;
    if (exponent == 4) { float x2 = x * x; return x2 * x2; }
    return pow(x, e);
}

// The quantity each map is a function of — depth along the focal axis, the squared distance to
// the eye (`fold` 1) or the distance (2), |n·v| and v·r with v = −p/|p| (the dot product scaled
// instead of the vector normalised; orthographic: v = +z and the distance is the depth), the
// motion or attribute value. detail_value applies the
// map's formula to it; a folded map (xtoon.cpp fold_plan) instead looks up the layer's texture,
// resampled along it on the CPU, so no logarithm or power is evaluated per fragment. Motion and
// attribute maps are linear in their value (`fold` 3): the original texture's row is linear in
// it, and the texture's clamp is the map's.
float detail_proxy(int map, int fold, vec3 p, vec3 n, vec3 l, float attr, float motion) {
    bool ortho = orthographic_view();
    if (map == MAP_DEPTH) return -p.z;
    if (map == MAP_FOCUS) return ortho ? (fold == 1 ? p.z * p.z : -p.z)
                                       : (fold == 1 ? dot(p, p) : length(p));
    if (map == MAP_SILHOUETTE) return ortho ? abs(n.z) : abs(dot(n, p)) * inversesqrt(dot(p, p));
    if (map == MAP_HIGHLIGHT)
        return ortho ? reflect(-l, n).z : -dot(p, reflect(-l, n)) * inversesqrt(dot(p, p));
    if (map == MAP_MOTION) return motion;
    if (map == MAP_ATTRIBUTE) return attr;
    return 0.0;
}

// `map` is a compile-time constant in X-Toon's specialised shaders, so only one branch remains.
float detail_value(int map, int exponent, Detail d, vec3 p, vec3 n, vec3 l, float attr,
                   float motion, float image_d) {
    if (map == MAP_NONE) return 1.0;
    float x = detail_proxy(map, 1, p, n, l, attr, motion);
    float D = 1.0;
    if (map == MAP_DEPTH) {
        D = d.k.x + d.k.y * log2(max(x, 1e-6));
    } else if (map == MAP_FOCUS) {
        // x = |p|²: log2(|p|) = log2(x) / 2, and |p| < zc ⇔ x < zc²: no square root.
        float lz = 0.5 * log2(x);
        D = x < d.zc * d.zc ? (d.linear_near == 1 ? d.k.x * sqrt(x) : d.k.x + d.k.y * lz)
                            : d.k.z + d.k.w * lz;
    } else if (map == MAP_SILHOUETTE) {
        D = power(x, d.r, exponent);
    } else if (map == MAP_HIGHLIGHT) {
        D = power(max(x, 0.0), d.s, exponent);
    } else if (map == MAP_MOTION) {
        D = 1.0 - x * d.scale;
    } else if (map == MAP_ATTRIBUTE) {
        D = x * d.scale;
    } else if (map == MAP_IMAGE) {
        D = image_d;
    }
    D = clamp(D, 0.0, 1.0);
    return d.invert == 1 ? 1.0 - D : D;
}
