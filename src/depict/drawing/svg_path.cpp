#include "depict/drawing/svg_path.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <string>

#include "depict/core/error.h"

namespace depict::drawing::svg {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxPieces = 1 << 16;  // per Bézier
constexpr std::size_t kMaxArcPoints = 1u << 16;

bool is_space(char ch) { return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f'; }
bool is_digit(char ch) { return ch >= '0' && ch <= '9'; }

void skip_separators(std::string_view s, std::size_t& pos) {
    while (pos < s.size() && is_space(s[pos])) ++pos;
    if (pos < s.size() && s[pos] == ',') ++pos;
    while (pos < s.size() && is_space(s[pos])) ++pos;
}

// Wang's formula: n uniform pieces keep a degree-3 Bézier within tol of its polyline when
// n ≥ sqrt(3·2/8 · L / tol), L the largest second difference of the control points.
void flatten_cubic(std::vector<glm::dvec2>& out, glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2,
                   glm::dvec2 p3, double tol) {
    const double l = std::max(glm::length(p0 - 2.0 * p1 + p2), glm::length(p1 - 2.0 * p2 + p3));
    const double pieces = std::ceil(std::sqrt(0.75 * l / tol));
    const int n = static_cast<int>(
        std::clamp(std::isfinite(pieces) ? pieces : 1.0, 1.0, static_cast<double>(kMaxPieces)));
    for (int i = 1; i < n; ++i) {
        const double t = static_cast<double>(i) / n, u = 1.0 - t;
        out.push_back(u * u * u * p0 + 3.0 * u * u * t * p1 + 3.0 * u * t * t * p2 +
                      t * t * t * p3);
    }
    out.push_back(p3);
}

// Angle between two vectors, signed (SVG F.6.5.4).
double vector_angle(glm::dvec2 u, glm::dvec2 v) {
    return std::atan2(u.x * v.y - u.y * v.x, glm::dot(u, v));
}

}  // namespace

Affine Affine::operator*(const Affine& n) const {
    return {a * n.a + c * n.b, b * n.a + d * n.b,     a * n.c + c * n.d,
            b * n.c + d * n.d, a * n.e + c * n.f + e, b * n.e + d * n.f + f};
}

double Affine::length_scale() const { return std::sqrt(std::abs(a * d - b * c)); }

double Affine::max_stretch() const {
    // Largest singular value of [[a c], [b d]].
    double s1 = a * a + b * b + c * c + d * d;
    double det = a * d - b * c;
    double disc = std::sqrt(std::max(0.0, s1 * s1 - 4.0 * det * det));
    return std::sqrt(0.5 * (s1 + disc));
}

bool parse_number(std::string_view s, std::size_t& pos, double& value) {
    std::size_t i = pos;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < s.size() && is_digit(s[i])) ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && is_digit(s[i])) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        if (j < s.size() && is_digit(s[j])) {
            while (j < s.size() && is_digit(s[j])) ++j;
            i = j;
        }
    }
    std::size_t start = pos + (s[pos] == '+' ? 1 : 0);
    double v = 0.0;
    auto r = std::from_chars(s.data() + start, s.data() + i, v);
    if (r.ec != std::errc() || r.ptr != s.data() + i || !std::isfinite(v)) return false;
    value = v;
    pos = i;
    return true;
}

Affine parse_transform(std::string_view s) {
    Affine m;
    std::size_t pos = 0;
    auto fail = [&](const std::string& why) {
        throw InputError(
            fmt::format("transform \"{}\": {} at character {}", std::string(s), why, pos + 1));
    };
    while (true) {
        while (pos < s.size() && (is_space(s[pos]) || s[pos] == ',')) ++pos;
        if (pos >= s.size()) break;
        std::size_t name_start = pos;
        while (pos < s.size() && std::isalpha(static_cast<unsigned char>(s[pos]))) ++pos;
        std::string name(s.substr(name_start, pos - name_start));
        while (pos < s.size() && is_space(s[pos])) ++pos;
        if (name.empty() || pos >= s.size() || s[pos] != '(') fail("expected NAME(...)");
        ++pos;
        std::vector<double> v;
        while (true) {
            while (pos < s.size() && is_space(s[pos])) ++pos;
            if (pos < s.size() && s[pos] == ')') break;
            double x = 0.0;
            if (!parse_number(s, pos, x)) fail("expected a number or ')'");
            v.push_back(x);
            skip_separators(s, pos);
            if (v.size() > 6) fail("too many arguments");
        }
        ++pos;
        auto nargs = [&](std::initializer_list<std::size_t> ok) {
            for (auto k : ok)
                if (v.size() == k) return;
            fail(fmt::format("{} takes {} arguments, got {}", name,
                             ok.size() == 1 ? fmt::format("{}", *ok.begin())
                                            : fmt::format("{}", fmt::join(ok, " or ")),
                             v.size()));
        };
        Affine t;
        if (name == "matrix") {
            nargs({6});
            t = {v[0], v[1], v[2], v[3], v[4], v[5]};
        } else if (name == "translate") {
            nargs({1, 2});
            t = Affine::translate(v[0], v.size() > 1 ? v[1] : 0.0);
        } else if (name == "scale") {
            nargs({1, 2});
            t = Affine::scale(v[0], v.size() > 1 ? v[1] : v[0]);
        } else if (name == "rotate") {
            nargs({1, 3});
            double r = v[0] * kPi / 180.0, cs = std::cos(r), sn = std::sin(r);
            t = {cs, sn, -sn, cs, 0, 0};
            if (v.size() == 3)
                t = Affine::translate(v[1], v[2]) * t * Affine::translate(-v[1], -v[2]);
        } else if (name == "skewX") {
            nargs({1});
            t = {1, 0, std::tan(v[0] * kPi / 180.0), 1, 0, 0};
        } else if (name == "skewY") {
            nargs({1});
            t = {1, std::tan(v[0] * kPi / 180.0), 0, 1, 0, 0};
        } else {
            fail("unknown transform '" + name + "'");
        }
        m = m * t;
    }
    return m;
}

void flatten_arc(std::vector<glm::dvec2>& out, glm::dvec2 c, double rx, double ry, double phi,
                 double t0, double t1, const Affine& m, double tol) {
    const double r = std::max(rx, ry) * m.max_stretch();
    const double sweep = t1 - t0;
    // Chord of angle da on radius r has sagitta r (1 − cos(da/2)) ≤ tol.
    double da = r > tol ? 2.0 * std::acos(std::max(-1.0, 1.0 - tol / r)) : kPi / 2.0;
    da = std::min(da, kPi / 4.0);
    std::size_t n = static_cast<std::size_t>(std::ceil(std::abs(sweep) / std::max(da, 1e-9)));
    n = std::clamp<std::size_t>(n, 1, kMaxArcPoints);
    const double cp = std::cos(phi), sp = std::sin(phi);
    for (std::size_t i = 1; i <= n; ++i) {
        double t = t0 + sweep * static_cast<double>(i) / static_cast<double>(n);
        double x = rx * std::cos(t), y = ry * std::sin(t);
        out.push_back(m.apply({c.x + cp * x - sp * y, c.y + sp * x + cp * y}));
    }
}

std::vector<Subpath> flatten_path(std::string_view s, const Affine& m, double tol) {
    std::vector<Subpath> result;
    std::size_t pos = 0;
    auto fail = [&](const std::string& why) {
        throw InputError(fmt::format("path data: {} at character {}", why, pos + 1));
    };
    glm::dvec2 cur(0.0), start(0.0), last_ctrl(0.0);
    char prev = 0;  // previous command (upper case), for S and T reflections
    char cmd = 0;
    Subpath sub;
    bool drawn = false;  // the current subpath has a drawing command
    auto flush = [&]() {
        if (drawn && !sub.points.empty()) result.push_back(std::move(sub));
        sub = Subpath{};
        drawn = false;
    };
    auto number = [&]() {
        skip_separators(s, pos);
        double v = 0.0;
        if (!parse_number(s, pos, v)) fail("expected a number");
        return v;
    };
    auto flag = [&]() {
        skip_separators(s, pos);
        if (pos >= s.size() || (s[pos] != '0' && s[pos] != '1'))
            fail("expected an arc flag 0 or 1");
        return s[pos++] == '1';
    };
    auto line_to = [&](glm::dvec2 p) {
        if (sub.points.empty()) sub.points.push_back(m.apply(cur));
        sub.points.push_back(m.apply(p));
        drawn = true;
        cur = p;
    };
    auto cubic_to = [&](glm::dvec2 c1, glm::dvec2 c2, glm::dvec2 p) {
        if (sub.points.empty()) sub.points.push_back(m.apply(cur));
        flatten_cubic(sub.points, m.apply(cur), m.apply(c1), m.apply(c2), m.apply(p), tol);
        drawn = true;
        cur = p;
    };
    while (true) {
        while (pos < s.size() && is_space(s[pos])) ++pos;
        if (pos >= s.size()) break;
        char ch = s[pos];
        if (std::isalpha(static_cast<unsigned char>(ch)) && ch != 'e' && ch != 'E') {
            cmd = ch;
            ++pos;
            if (std::string_view("MmLlHhVvCcSsQqTtAaZz").find(cmd) == std::string_view::npos)
                fail(fmt::format("unknown command '{}'", cmd));
        } else if (cmd == 0) {
            fail("path data must start with a moveto (M or m)");
        } else if (cmd == 'Z' || cmd == 'z') {
            fail("expected a command after Z");
        } else if (ch == ',') {
            fail("unexpected ','");
        }
        // else: an implicit repeat of the previous command; a moveto repeats as lineto.
        if (prev == 0 && cmd != 'M' && cmd != 'm')
            fail("path data must start with a moveto (M or m)");
        const bool rel = std::islower(static_cast<unsigned char>(cmd)) != 0;
        const glm::dvec2 base = rel ? cur : glm::dvec2(0.0);
        const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
        switch (up) {
            case 'M': {
                double x = number(), y = number();
                flush();
                cur = start = base + glm::dvec2(x, y);
                sub.points.push_back(m.apply(cur));
                cmd = rel ? 'l' : 'L';  // following pairs are linetos
                break;
            }
            case 'L': {
                double x = number(), y = number();
                line_to(base + glm::dvec2(x, y));
                break;
            }
            case 'H': {
                double x = number();
                line_to({rel ? cur.x + x : x, cur.y});
                break;
            }
            case 'V': {
                double y = number();
                line_to({cur.x, rel ? cur.y + y : y});
                break;
            }
            case 'C': {
                double v[6];
                for (double& x : v) x = number();
                glm::dvec2 c1 = base + glm::dvec2(v[0], v[1]), c2 = base + glm::dvec2(v[2], v[3]);
                cubic_to(c1, c2, base + glm::dvec2(v[4], v[5]));
                last_ctrl = c2;
                break;
            }
            case 'S': {
                double v[4];
                for (double& x : v) x = number();
                glm::dvec2 c1 = (prev == 'C' || prev == 'S') ? 2.0 * cur - last_ctrl : cur;
                glm::dvec2 c2 = base + glm::dvec2(v[0], v[1]);
                cubic_to(c1, c2, base + glm::dvec2(v[2], v[3]));
                last_ctrl = c2;
                break;
            }
            case 'Q':
            case 'T': {
                glm::dvec2 q, p;
                if (up == 'Q') {
                    double v[4];
                    for (double& x : v) x = number();
                    q = base + glm::dvec2(v[0], v[1]);
                    p = base + glm::dvec2(v[2], v[3]);
                } else {
                    double x = number(), y = number();
                    q = (prev == 'Q' || prev == 'T') ? 2.0 * cur - last_ctrl : cur;
                    p = base + glm::dvec2(x, y);
                }
                // Degree elevation: the cubic with controls p0 + 2/3 (q − p0), p + 2/3 (q − p).
                glm::dvec2 p0 = cur;
                cubic_to(p0 + (2.0 / 3.0) * (q - p0), p + (2.0 / 3.0) * (q - p), p);
                last_ctrl = q;
                break;
            }
            case 'A': {
                double rx = std::abs(number()), ry = std::abs(number());
                double rot = number();
                bool large = flag(), sweep = flag();
                double x = number(), y = number();
                glm::dvec2 p = base + glm::dvec2(x, y);
                if (p == cur) break;  // no arc at all (SVG F.6.2)
                if (rx == 0.0 || ry == 0.0) {
                    line_to(p);
                    break;
                }
                // Endpoint to centre parameterisation (SVG 1.1 F.6.5), radii scaled up when
                // too small (F.6.6).
                double phi = rot * kPi / 180.0, cp = std::cos(phi), sp = std::sin(phi);
                glm::dvec2 h = 0.5 * (cur - p);
                glm::dvec2 q(cp * h.x + sp * h.y, -sp * h.x + cp * h.y);
                double lambda = (q.x * q.x) / (rx * rx) + (q.y * q.y) / (ry * ry);
                if (lambda > 1.0) rx *= std::sqrt(lambda), ry *= std::sqrt(lambda);
                double num = rx * rx * ry * ry - rx * rx * q.y * q.y - ry * ry * q.x * q.x;
                double den = rx * rx * q.y * q.y + ry * ry * q.x * q.x;
                double k = den > 0.0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
                if (large == sweep) k = -k;
                glm::dvec2 cq(k * rx * q.y / ry, -k * ry * q.x / rx);
                glm::dvec2 mid = 0.5 * (cur + p);
                glm::dvec2 c(cp * cq.x - sp * cq.y + mid.x, sp * cq.x + cp * cq.y + mid.y);
                glm::dvec2 u((q.x - cq.x) / rx, (q.y - cq.y) / ry);
                glm::dvec2 w((-q.x - cq.x) / rx, (-q.y - cq.y) / ry);
                double t0 = vector_angle({1.0, 0.0}, u);
                double dt = vector_angle(u, w);
                if (!sweep && dt > 0.0) dt -= 2.0 * kPi;
                if (sweep && dt < 0.0) dt += 2.0 * kPi;
                if (sub.points.empty()) sub.points.push_back(m.apply(cur));
                flatten_arc(sub.points, c, rx, ry, phi, t0, t0 + dt, m, tol);
                sub.points.back() = m.apply(p);  // land exactly on the endpoint
                drawn = true;
                cur = p;
                break;
            }
            case 'Z': {
                if (!sub.points.empty()) {
                    sub.closed = true;
                    // A final point equal to the first is the same vertex.
                    if (sub.points.size() > 1 && sub.points.back() == sub.points.front())
                        sub.points.pop_back();
                    drawn = drawn || sub.points.size() > 1;
                }
                flush();
                cur = start;
                // A command other than M after Z starts a new subpath at the start point.
                sub.points.push_back(m.apply(cur));
                break;
            }
        }
        prev = up;
        skip_separators(s, pos);
    }
    flush();
    for (const auto& sp : result)
        for (const auto& p : sp.points)
            if (!std::isfinite(p.x) || !std::isfinite(p.y))
                throw InputError("path data: a coordinate is not finite after transforms");
    return result;
}

}  // namespace depict::drawing::svg
