#include "depict/color/difference.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "depict/core/error.h"

namespace depict::color {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
double pow7(double x) {
    double x2 = x * x;
    return x2 * x2 * x2 * x;
}
constexpr double k25pow7 = 6103515625.0;  // 25^7
}  // namespace

double delta_e76(const dvec3& lab1, const dvec3& lab2) {
    dvec3 d = lab1 - lab2;
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

double delta_e94(const dvec3& lab1, const dvec3& lab2, Cie94Application app) {
    const bool textiles = app == Cie94Application::Textiles;
    const double kL = textiles ? 2.0 : 1.0, K1 = textiles ? 0.048 : 0.045,
                 K2 = textiles ? 0.014 : 0.015;
    double C1 = std::sqrt(lab1.y * lab1.y + lab1.z * lab1.z);
    double C2 = std::sqrt(lab2.y * lab2.y + lab2.z * lab2.z);
    double dL = lab1.x - lab2.x, dC = C1 - C2;
    double da = lab1.y - lab2.y, db = lab1.z - lab2.z;
    double dH2 = std::max(0.0, da * da + db * db - dC * dC);
    double SC = 1.0 + K1 * C1, SH = 1.0 + K2 * C1;
    double tL = dL / kL, tC = dC / SC;
    return std::sqrt(tL * tL + tC * tC + dH2 / (SH * SH));
}

// T of CIEDE2000 from cos h̄′ and sin h̄′ by the multiple-angle identities, instead of four
// cosines: cos(kh − φ) = cos(kh) cos φ + sin(kh) sin φ.
static double hue_weight(double c1, double s1) {
    const double c2 = c1 * c1 - s1 * s1, s2 = 2.0 * s1 * c1;
    const double c3 = c2 * c1 - s2 * s1, s3 = s2 * c1 + c2 * s1;
    const double c4 = c2 * c2 - s2 * s2, s4 = 2.0 * s2 * c2;
    constexpr double cos30 = 0.86602540378443865, sin30 = 0.5;
    constexpr double cos6 = 0.99452189536827334, sin6 = 0.10452846326765347;
    constexpr double cos63 = 0.45399049973954675, sin63 = 0.89100652418836787;
    return 1.0 - 0.17 * (c1 * cos30 + s1 * sin30) + 0.24 * c2 + 0.32 * (c3 * cos6 - s3 * sin6) -
           0.20 * (c4 * cos63 + s4 * sin63);
}

Ciede2000Terms ciede2000_terms(const dvec3& lab1, const dvec3& lab2, double kL, double kC,
                               double kH) {
    Ciede2000Terms t;
    const double L1 = lab1.x, a1 = lab1.y, b1 = lab1.z;
    const double L2 = lab2.x, a2 = lab2.y, b2 = lab2.z;
    // Step 1: C′, h′
    // sqrt(x² + y²) rather than std::hypot, which is several times slower; Lab values are far
    // from overflow.
    auto norm = [](double x, double y) { return std::sqrt(x * x + y * y); };
    double Cbar = 0.5 * (norm(a1, b1) + norm(a2, b2));
    double c7 = pow7(Cbar);
    t.G = 0.5 * (1.0 - std::sqrt(c7 / (c7 + k25pow7)));
    t.a1p = (1.0 + t.G) * a1;
    t.a2p = (1.0 + t.G) * a2;
    t.C1p = norm(t.a1p, b1);
    t.C2p = norm(t.a2p, b2);
    auto hue = [](double b, double ap) {
        if (b == 0.0 && ap == 0.0) return 0.0;
        double h = std::atan2(b, ap) / kDeg;
        return h < 0 ? h + 360.0 : h;
    };
    t.h1p = hue(b1, t.a1p);
    t.h2p = hue(b2, t.a2p);
    // Step 2: ΔL′, ΔC′, ΔH′
    t.dLp = L2 - L1;
    t.dCp = t.C2p - t.C1p;
    const double cprod = t.C1p * t.C2p;
    if (cprod == 0.0) {
        t.dhp = 0.0;
    } else {
        double d = t.h2p - t.h1p;
        if (d > 180.0)
            d -= 360.0;
        else if (d < -180.0)
            d += 360.0;
        t.dhp = d;
    }
    t.dHp = 2.0 * std::sqrt(cprod) * std::sin(0.5 * t.dhp * kDeg);
    // Step 3: the weighting functions
    t.Lbar_p = 0.5 * (L1 + L2);
    t.Cbar_p = 0.5 * (t.C1p + t.C2p);
    double hsum = t.h1p + t.h2p;
    if (cprod == 0.0)
        t.hbar_p = hsum;
    else if (std::abs(t.h1p - t.h2p) <= 180.0)
        t.hbar_p = 0.5 * hsum;
    else if (hsum < 360.0)
        t.hbar_p = 0.5 * (hsum + 360.0);
    else
        t.hbar_p = 0.5 * (hsum - 360.0);
    const double hb = t.hbar_p;
    t.T = hue_weight(std::cos(hb * kDeg), std::sin(hb * kDeg));
    double x = (hb - 275.0) / 25.0;
    t.dtheta = 30.0 * std::exp(-x * x);
    double cb7 = pow7(t.Cbar_p);
    t.RC = 2.0 * std::sqrt(cb7 / (cb7 + k25pow7));
    double l50 = (t.Lbar_p - 50.0) * (t.Lbar_p - 50.0);
    t.SL = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
    t.SC = 1.0 + 0.045 * t.Cbar_p;
    t.SH = 1.0 + 0.015 * t.Cbar_p * t.T;
    t.RT = -std::sin(2.0 * t.dtheta * kDeg) * t.RC;
    double tl = t.dLp / (kL * t.SL), tc = t.dCp / (kC * t.SC), th = t.dHp / (kH * t.SH);
    t.dE = std::sqrt(tl * tl + tc * tc + th * th + t.RT * tc * th);
    return t;
}

// ΔE2000 alone, without the hue angles h1′, h2′ (two atan2 calls, the costliest part): the
// unit vectors u = (a′, b) / C′ give ΔH′ = ±√(C1′C2′) |u1 − u2| (the chord is 2 sin(Δh′/2)),
// the sign that of u1 × u2, and h̄′ the direction of u1 + u2 (the mean on the shorter arc,
// as the standard's case analysis chooses it). Where a C′ is 0 or the hues are nearly opposite
// (the standard's tie rules decide there), the terms are computed as written.
double delta_e2000(const dvec3& lab1, const dvec3& lab2, double kL, double kC, double kH) {
    const double L1 = lab1.x, a1 = lab1.y, b1 = lab1.z;
    const double L2 = lab2.x, a2 = lab2.y, b2 = lab2.z;
    const double Cbar = 0.5 * (std::sqrt(a1 * a1 + b1 * b1) + std::sqrt(a2 * a2 + b2 * b2));
    const double c7 = pow7(Cbar);
    const double G = 0.5 * (1.0 - std::sqrt(c7 / (c7 + k25pow7)));
    const double a1p = (1.0 + G) * a1, a2p = (1.0 + G) * a2;
    const double C1p = std::sqrt(a1p * a1p + b1 * b1), C2p = std::sqrt(a2p * a2p + b2 * b2);
    const double cprod = C1p * C2p;
    if (cprod == 0.0) return ciede2000_terms(lab1, lab2, kL, kC, kH).dE;
    const double u1x = a1p / C1p, u1y = b1 / C1p, u2x = a2p / C2p, u2y = b2 / C2p;
    const double mx = u1x + u2x, my = u1y + u2y, m = std::sqrt(mx * mx + my * my);
    if (m < 1e-3) return ciede2000_terms(lab1, lab2, kL, kC, kH).dE;
    const double dx = u2x - u1x, dy = u2y - u1y;
    const double cross = u1x * u2y - u1y * u2x;
    const double dHp = (cross < 0.0 ? -1.0 : 1.0) * std::sqrt(cprod) * std::sqrt(dx * dx + dy * dy);
    const double dLp = L2 - L1, dCp = C2p - C1p;
    const double Lbar_p = 0.5 * (L1 + L2), Cbar_p = 0.5 * (C1p + C2p);
    const double T = hue_weight(mx / m, my / m);  // cos h̄′, sin h̄′
    double hb = std::atan2(my, mx) / kDeg;
    if (hb < 0) hb += 360.0;
    const double x = (hb - 275.0) / 25.0;
    const double dtheta = 30.0 * std::exp(-x * x);
    const double cb7 = pow7(Cbar_p);
    const double RC = 2.0 * std::sqrt(cb7 / (cb7 + k25pow7));
    const double l50 = (Lbar_p - 50.0) * (Lbar_p - 50.0);
    const double SL = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
    const double SC = 1.0 + 0.045 * Cbar_p;
    const double SH = 1.0 + 0.015 * Cbar_p * T;
    const double RT = -std::sin(2.0 * dtheta * kDeg) * RC;
    const double tl = dLp / (kL * SL), tc = dCp / (kC * SC), th = dHp / (kH * SH);
    return std::sqrt(tl * tl + tc * tc + th * th + RT * tc * th);
}

double delta_e99(const dvec3& lab1, const dvec3& lab2, Din99Variant v, double kE, double kCH) {
    return delta_e76(lab_to_din99(lab1, v, kE, kCH), lab_to_din99(lab2, v, kE, kCH));
}

namespace {
struct MetricName {
    Metric metric;
    const char* name;
};
constexpr MetricName kMetricNames[] = {
    {Metric::Cie76, "cie76"},   {Metric::Cie94, "cie94"},   {Metric::Ciede2000, "ciede2000"},
    {Metric::Din99, "din99"},   {Metric::Din99b, "din99b"}, {Metric::Din99c, "din99c"},
    {Metric::Din99d, "din99d"}, {Metric::Din99o, "din99o"},
};
}  // namespace

Metric parse_metric(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (lower == "de2000" || lower == "cie2000") lower = "ciede2000";
    for (const auto& m : kMetricNames)
        if (lower == m.name) return m.metric;
    std::string valid;
    for (const auto& m : kMetricNames) valid += std::string(valid.empty() ? "" : ", ") + m.name;
    throw InputError("unknown colour-difference metric '" + std::string(name) +
                     "' (valid: " + valid + ")");
}

std::string metric_name(Metric m) {
    for (const auto& n : kMetricNames)
        if (n.metric == m) return n.name;
    return "?";
}

double delta_e(Metric m, const dvec3& lab1, const dvec3& lab2, const DeltaParams& p) {
    switch (m) {
        case Metric::Cie76:
            return delta_e76(lab1, lab2);
        case Metric::Cie94:
            return delta_e94(lab1, lab2, p.application);
        case Metric::Ciede2000:
            return delta_e2000(lab1, lab2, p.kL, p.kC, p.kH);
        case Metric::Din99:
            return delta_e99(lab1, lab2, Din99Variant::Din99, p.kE, p.kCH);
        case Metric::Din99b:
            return delta_e99(lab1, lab2, Din99Variant::Din99b, p.kE, p.kCH);
        case Metric::Din99c:
            return delta_e99(lab1, lab2, Din99Variant::Din99c, p.kE, p.kCH);
        case Metric::Din99d:
            return delta_e99(lab1, lab2, Din99Variant::Din99d, p.kE, p.kCH);
        case Metric::Din99o:
            return delta_e99(lab1, lab2, Din99Variant::Din99o, p.kE, p.kCH);
    }
    return 0;
}

}  // namespace depict::color
