// Value noise: a hash of lattice points, smoothly interpolated; periodic with `period` lattice
// cells (pass a large period for none).
float hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }
float value_noise(vec2 p, float period) {
    vec2 i = floor(p), f = fract(p);
    vec2 w = f * f * (3.0 - 2.0 * f);
    float a = hash(mod(i, period)), b = hash(mod(i + vec2(1, 0), period));
    float c = hash(mod(i + vec2(0, 1), period)), d = hash(mod(i + vec2(1, 1), period));
    return mix(mix(a, b, w.x), mix(c, d, w.x), w.y);
}
