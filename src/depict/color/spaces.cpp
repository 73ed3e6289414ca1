#include "depict/color/spaces.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <glm/mat3x3.hpp>
#include <numbers>

#include "depict/core/error.h"

namespace depict::color {
namespace {

constexpr double kEpsilon = 216.0 / 24389.0;  // (6/29)^3
constexpr double kKappa = 24389.0 / 27.0;     // (29/3)^3
constexpr double kDeg = std::numbers::pi / 180.0;

dvec3 xy_to_xyz(double x, double y) { return {x / y, 1.0, (1.0 - x - y) / y}; }

// Columns are the XYZ of the primaries scaled so that R = G = B = 1 gives the white.
glm::dmat3 rgb_to_xyz_matrix() {
    dvec3 r = xy_to_xyz(0.64, 0.33), g = xy_to_xyz(0.30, 0.60), b = xy_to_xyz(0.15, 0.06);
    glm::dmat3 p(r, g, b);
    dvec3 s = glm::inverse(p) * d65_white();
    return glm::dmat3(r * s.x, g * s.y, b * s.z);
}
const glm::dmat3& m_rgb_to_xyz() {
    static const glm::dmat3 m = rgb_to_xyz_matrix();
    return m;
}
const glm::dmat3& m_xyz_to_rgb() {
    static const glm::dmat3 m = glm::inverse(m_rgb_to_xyz());
    return m;
}

double lab_f(double t) { return t > kEpsilon ? std::cbrt(t) : (kKappa * t + 16.0) / 116.0; }
double lab_f_inv(double f) {
    double f3 = f * f * f;
    return f3 > kEpsilon ? f3 : (116.0 * f - 16.0) / kKappa;
}

// Coefficients of one DIN99 variant: L99 = c1 ln(1 + c2 L); the (e, f) plane rotated by c3
// degrees with f scaled by c4; C99 = c5 ln(1 + c6 G); hue rotated back by c7 degrees.
struct Din99Coefficients {
    double c1, c2, c3, c4, c5, c6, c7;
    double x_mix;  // X' = (1 + x_mix) X − x_mix Z before CIELAB (DIN99c, DIN99d)
    double cos3 = 0, sin3 = 0, cos7 = 0, sin7 = 0;  // of c3 and c7, filled once
};
Din99Coefficients make_coefficients(Din99Variant v) {
    switch (v) {
        case Din99Variant::Din99:
            return {105.509, 0.0158, 16.0, 0.7, 1.0 / 0.045, 0.045, 0.0, 0.0};
        case Din99Variant::Din99b:
            return {303.67, 0.0039, 26.0, 0.83, 23.0, 0.075, 26.0, 0.0};
        case Din99Variant::Din99c:
            return {317.65, 0.0037, 0.0, 0.94, 23.0, 0.066, 0.0, 0.1};
        case Din99Variant::Din99d:
            return {325.22, 0.0036, 50.0, 1.14, 22.5, 0.06, 50.0, 0.12};
        case Din99Variant::Din99o:
            return {303.67, 0.0039, 26.0, 0.83, 1.0 / 0.0435, 0.075, 26.0, 0.0};
    }
    return {};
}
const Din99Coefficients& coefficients(Din99Variant v) {
    static const auto table = [] {
        std::array<Din99Coefficients, 5> t{};
        for (int i = 0; i < 5; ++i) {
            Din99Coefficients c = make_coefficients(static_cast<Din99Variant>(i));
            c.cos3 = std::cos(c.c3 * kDeg);
            c.sin3 = std::sin(c.c3 * kDeg);
            c.cos7 = std::cos(c.c7 * kDeg);
            c.sin7 = std::sin(c.c7 * kDeg);
            t[static_cast<std::size_t>(i)] = c;
        }
        return t;
    }();
    return table[static_cast<std::size_t>(v)];
}

dvec3 modify_x(const dvec3& xyz, double mix) {
    return {(1.0 + mix) * xyz.x - mix * xyz.z, xyz.y, xyz.z};
}

}  // namespace

dvec3 d65_white() { return xy_to_xyz(0.3127, 0.3290); }
dvec3 d50_white() { return xy_to_xyz(0.3457, 0.3585); }

double srgb_to_linear(double v) {
    double a = std::abs(v);
    double r = a <= 0.04045 ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4);
    return std::copysign(r, v);
}
double linear_to_srgb(double v) {
    double a = std::abs(v);
    double r = a <= 0.0031308 ? a * 12.92 : 1.055 * std::pow(a, 1.0 / 2.4) - 0.055;
    return std::copysign(r, v);
}
dvec3 srgb_to_linear(const dvec3& c) {
    return {srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z)};
}
dvec3 linear_to_srgb(const dvec3& c) {
    return {linear_to_srgb(c.x), linear_to_srgb(c.y), linear_to_srgb(c.z)};
}

dvec3 linear_to_xyz(const dvec3& rgb) { return m_rgb_to_xyz() * rgb; }
dvec3 xyz_to_linear(const dvec3& xyz) { return m_xyz_to_rgb() * xyz; }

dvec3 bradford_adapt(const dvec3& xyz, const dvec3& from_white, const dvec3& to_white) {
    // glm is column-major: rows of the Bradford matrix are written as columns, then transposed.
    static const glm::dmat3 m = glm::transpose(glm::dmat3(0.8951, 0.2664, -0.1614,  //
                                                          -0.7502, 1.7135, 0.0367,  //
                                                          0.0389, -0.0685, 1.0296));
    static const glm::dmat3 m_inv = glm::inverse(m);
    dvec3 s = m * from_white, d = m * to_white;
    dvec3 cone = m * xyz;
    return m_inv * (cone * (d / s));
}

dvec3 xyz_to_lab(const dvec3& xyz, const dvec3& white) {
    double fx = lab_f(xyz.x / white.x), fy = lab_f(xyz.y / white.y), fz = lab_f(xyz.z / white.z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}
dvec3 lab_to_xyz(const dvec3& lab, const dvec3& white) {
    double fy = (lab.x + 16.0) / 116.0;
    double fx = fy + lab.y / 500.0;
    double fz = fy - lab.z / 200.0;
    double y = lab.x > kKappa * kEpsilon ? fy * fy * fy : lab.x / kKappa;
    return {lab_f_inv(fx) * white.x, y * white.y, lab_f_inv(fz) * white.z};
}

dvec3 lab_to_lch(const dvec3& lab) {
    double h = std::atan2(lab.z, lab.y) / kDeg;
    if (h < 0) h += 360.0;
    return {lab.x, std::hypot(lab.y, lab.z), h};
}
dvec3 lch_to_lab(const dvec3& lch) {
    return {lch.x, lch.y * std::cos(lch.z * kDeg), lch.y * std::sin(lch.z * kDeg)};
}

dvec3 srgb_to_lab(const dvec3& srgb) { return xyz_to_lab(linear_to_xyz(srgb_to_linear(srgb))); }
dvec3 lab_to_srgb(const dvec3& lab) { return linear_to_srgb(xyz_to_linear(lab_to_xyz(lab))); }

dvec3 lab_to_din99(const dvec3& lab, Din99Variant v, double kE, double kCH) {
    const auto& c = coefficients(v);
    double e = c.cos3 * lab.y + c.sin3 * lab.z;
    double f = c.c4 * (-c.sin3 * lab.y + c.cos3 * lab.z);
    double g = std::sqrt(e * e + f * f);
    double c99 = c.c5 * std::log1p(c.c6 * g) / (kCH * kE);
    double l99 = c.c1 * std::log1p(c.c2 * lab.x) / kE;
    if (g == 0.0) return {l99, 0.0, 0.0};
    // The hue h = atan2(f, e) + c7 enters only through its cosine and sine.
    double ch = e / g, sh = f / g;
    double s = c99;
    return {l99, s * (ch * c.cos7 - sh * c.sin7), s * (sh * c.cos7 + ch * c.sin7)};
}

dvec3 din99_to_lab(const dvec3& lab99, Din99Variant v, double kE, double kCH) {
    const auto& c = coefficients(v);
    const double cs = c.cos3, sn = c.sin3;
    double h = std::atan2(lab99.z, lab99.y) - c.c7 * kDeg;
    double c99 = std::hypot(lab99.y, lab99.z);
    double g = std::expm1(c99 * kCH * kE / c.c5) / c.c6;
    double e = g * std::cos(h), f = g * std::sin(h);
    double a = e * cs - (f / c.c4) * sn;
    double b = e * sn + (f / c.c4) * cs;
    double l = std::expm1(lab99.x * kE / c.c1) / c.c2;
    return {l, a, b};
}

dvec3 xyz_to_din99(const dvec3& xyz, Din99Variant v, const dvec3& white, double kE, double kCH) {
    double mix = coefficients(v).x_mix;
    return lab_to_din99(xyz_to_lab(modify_x(xyz, mix), modify_x(white, mix)), v, kE, kCH);
}

dvec3 din99_to_xyz(const dvec3& lab99, Din99Variant v, const dvec3& white, double kE, double kCH) {
    double mix = coefficients(v).x_mix;
    dvec3 xyz = lab_to_xyz(din99_to_lab(lab99, v, kE, kCH), modify_x(white, mix));
    xyz.x = (xyz.x + mix * xyz.z) / (1.0 + mix);
    return xyz;
}

namespace {
struct SpaceName {
    Space space;
    const char* name;
};
constexpr SpaceName kSpaceNames[] = {
    {Space::Srgb, "srgb"},     {Space::Linear, "linear"}, {Space::Xyz, "xyz"},
    {Space::Lab, "lab"},       {Space::Lch, "lch"},       {Space::Din99, "din99"},
    {Space::Din99b, "din99b"}, {Space::Din99c, "din99c"}, {Space::Din99d, "din99d"},
    {Space::Din99o, "din99o"},
};
bool is_din(Space s, Din99Variant* v) {
    switch (s) {
        case Space::Din99:
            *v = Din99Variant::Din99;
            return true;
        case Space::Din99b:
            *v = Din99Variant::Din99b;
            return true;
        case Space::Din99c:
            *v = Din99Variant::Din99c;
            return true;
        case Space::Din99d:
            *v = Din99Variant::Din99d;
            return true;
        case Space::Din99o:
            *v = Din99Variant::Din99o;
            return true;
        default:
            return false;
    }
}
}  // namespace

Space parse_space(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    for (const auto& s : kSpaceNames)
        if (lower == s.name) return s.space;
    std::string valid;
    for (const auto& s : kSpaceNames) valid += std::string(valid.empty() ? "" : ", ") + s.name;
    throw InputError("unknown colour space '" + std::string(name) + "' (valid: " + valid + ")");
}

std::string space_name(Space s) {
    for (const auto& n : kSpaceNames)
        if (n.space == s) return n.name;
    return "?";
}

dvec3 convert(const dvec3& value, Space from, Space to) {
    if (from == to) return value;
    Din99Variant v{};
    dvec3 xyz;
    switch (from) {
        case Space::Srgb:
            xyz = linear_to_xyz(srgb_to_linear(value));
            break;
        case Space::Linear:
            xyz = linear_to_xyz(value);
            break;
        case Space::Xyz:
            xyz = value;
            break;
        case Space::Lab:
            xyz = lab_to_xyz(value);
            break;
        case Space::Lch:
            xyz = lab_to_xyz(lch_to_lab(value));
            break;
        default:
            is_din(from, &v);
            xyz = din99_to_xyz(value, v);
    }
    switch (to) {
        case Space::Srgb:
            return linear_to_srgb(xyz_to_linear(xyz));
        case Space::Linear:
            return xyz_to_linear(xyz);
        case Space::Xyz:
            return xyz;
        case Space::Lab:
            return xyz_to_lab(xyz);
        case Space::Lch:
            return lab_to_lch(xyz_to_lab(xyz));
        default:
            is_din(to, &v);
            return xyz_to_din99(xyz, v);
    }
}

dvec3 parse_hex(std::string_view hex) {
    std::string_view h = hex;
    if (!h.empty() && h.front() == '#') h.remove_prefix(1);
    auto digit = [&](char ch) -> int {
        if (ch >= '0' && ch <= '9') return ch - '0';
        if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
        if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
        return -1;
    };
    bool ok = h.size() == 6 || h.size() == 3;
    for (char ch : h) ok = ok && digit(ch) >= 0;
    if (!ok)
        throw InputError("'" + std::string(hex) +
                         "' is not a hex colour (expected #rrggbb or #rgb)");
    if (h.size() == 3) return dvec3(digit(h[0]) * 17, digit(h[1]) * 17, digit(h[2]) * 17) / 255.0;
    return dvec3(digit(h[0]) * 16 + digit(h[1]), digit(h[2]) * 16 + digit(h[3]),
                 digit(h[4]) * 16 + digit(h[5])) /
           255.0;
}

std::string to_hex(const dvec3& srgb) {
    static const char* digits = "0123456789abcdef";
    std::string s = "#";
    for (int i = 0; i < 3; ++i) {
        int v = static_cast<int>(std::lround(std::clamp(srgb[i], 0.0, 1.0) * 255.0));
        s += digits[v / 16];
        s += digits[v % 16];
    }
    return s;
}

bool in_gamut(const dvec3& srgb, double tolerance) {
    for (int i = 0; i < 3; ++i)
        if (!(srgb[i] >= -tolerance && srgb[i] <= 1.0 + tolerance)) return false;
    return true;
}

}  // namespace depict::color
