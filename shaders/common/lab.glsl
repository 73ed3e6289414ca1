// CIE Lab (D65) from and to linear sRGB, for colour differences in shaders (ΔE76 = distance).
vec3 linear_to_lab(vec3 c) {
    vec3 xyz = mat3(0.4124564, 0.2126729, 0.0193339,
                    0.3575761, 0.7151522, 0.1191920,
                    0.1804375, 0.0721750, 0.9503041) * c;
    xyz /= vec3(0.95047, 1.0, 1.08883);
    vec3 f = mix(xyz * (841.0 / 108.0) + 4.0 / 29.0, pow(max(xyz, vec3(0.0)), vec3(1.0 / 3.0)),
                 step(vec3(216.0 / 24389.0), xyz));
    return vec3(116.0 * f.y - 16.0, 500.0 * (f.x - f.y), 200.0 * (f.y - f.z));
}
vec3 lab_to_linear(vec3 lab) {
    float fy = (lab.x + 16.0) / 116.0;
    vec3 f = vec3(fy + lab.y / 500.0, fy, fy - lab.z / 200.0);
    vec3 xyz = mix((f - 4.0 / 29.0) * (108.0 / 841.0), f * f * f, step(vec3(6.0 / 29.0), f));
    xyz *= vec3(0.95047, 1.0, 1.08883);
    return mat3(3.2404542, -0.9692660, 0.0556434,
                -1.5371385, 1.8760108, -0.2040259,
                -0.4985314, 0.0415560, 1.0572252) * xyz;
}
