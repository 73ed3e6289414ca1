// X-Toon detail maps (thesis §2.2.1, §2.2.2, §2.4): D ∈ [0, 1], 1 = full detail.
const int MAP_NONE = 0;
const int MAP_DEPTH = 1;       // D = 1 − log(z / zmin) / log(r), z along the focal axis
const int MAP_FOCUS = 2;       // two-sided depth of field around zc, z = distance to the eye
const int MAP_SILHOUETTE = 3;  // D = |n·v|^r
const int MAP_HIGHLIGHT = 4;   // D = max(v·r, 0)^s, r the reflected light vector
const int MAP_MOTION = 5;      // D = 1 − motion / vmax, motion in pixels since the last frame
const int MAP_ATTRIBUTE = 6;   // D = attribute / amax (curvature magnitude, a user map)
const int MAP_IMAGE = 7;       // D = the red channel of a screen-space image

struct Detail {
    int map;
    float zmin;    // depth maps: start of the fall-off
    float r;       // depth maps: zmax = r zmin; silhouette: the exponent
    float zc;      // focus: distance of the focus point to the eye
    float s;       // highlight: shininess
    float vmax;    // motion: pixels at which D reaches 0; attribute: value at which D is 1
    int invert;    // 1: D -> 1 − D
};

float detail_value(Detail d, vec3 p, vec3 n, vec3 l, float attr, float motion, float image_d) {
    float D = 1.0;
    if (d.map == MAP_DEPTH) {
        D = 1.0 - log(max(-p.z, 1e-6) / d.zmin) / log(d.r);
    } else if (d.map == MAP_FOCUS) {
        float z = length(p);
        if (z < d.zc) {
            float zmin_m = d.zc - d.zmin, zmax_m = d.zc - d.r * d.zmin;
            D = zmax_m > 0.0 ? 1.0 - log(z / zmin_m) / log(zmax_m / zmin_m)
                             : 1.0 - (zmin_m - z) / max(zmin_m, 1e-6);
        } else {
            float zmin_p = d.zc + d.zmin, zmax_p = d.zc + d.r * d.zmin;
            D = log(z / zmax_p) / log(zmin_p / zmax_p);
        }
    } else if (d.map == MAP_SILHOUETTE) {
        D = pow(abs(dot(n, normalize(-p))), d.r);
    } else if (d.map == MAP_HIGHLIGHT) {
        vec3 r = reflect(-l, n);
        D = pow(max(dot(normalize(-p), r), 0.0), d.s);
    } else if (d.map == MAP_MOTION) {
        D = 1.0 - motion / d.vmax;
    } else if (d.map == MAP_ATTRIBUTE) {
        D = attr / d.vmax;
    } else if (d.map == MAP_IMAGE) {
        D = image_d;
    }
    D = clamp(D, 0.0, 1.0);
    return d.invert == 1 ? 1.0 - D : D;
}
