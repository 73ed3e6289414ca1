#include "depict/palette/recolor.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

#include "depict/core/check.h"
#include "depict/core/error.h"
#include "depict/core/parallel.h"

namespace depict::palette {
namespace {

Eigen::Matrix3d to_eigen(const glm::dmat3& m) {
    Eigen::Matrix3d e;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) e(r, c) = m[c][r];
    return e;
}
glm::dmat3 to_glm(const Eigen::Matrix3d& e) {
    glm::dmat3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[c][r] = e(r, c);
    return m;
}

// Symmetric square root (power p) of a symmetric positive semi-definite matrix, eigenvalues
// floored at `floor`.
Eigen::Matrix3d sym_pow(const Eigen::Matrix3d& m, double p, double floor) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (m + m.transpose()));
    Eigen::Vector3d l = es.eigenvalues();
    for (int i = 0; i < 3; ++i) l(i) = std::pow(std::max(l(i), floor), p);
    return es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
}

// Cap the stretch of a symmetric map: eigenvalues into [0, gain].
Eigen::Matrix3d cap_symmetric(const Eigen::Matrix3d& a, double gain) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (a + a.transpose()));
    Eigen::Vector3d l = es.eigenvalues();
    for (int i = 0; i < 3; ++i) l(i) = std::clamp(l(i), 0.0, gain);
    return es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
}

double parse_number(const std::string& s, const std::string& op) {
    try {
        std::size_t used = 0;
        const double v = std::stod(s, &used);
        if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
        return v;
    } catch (const std::exception&) {
        throw InputError("edit '" + op + "': '" + s + "' is not a number");
    }
}

}  // namespace

GaussianMap axes_map(const Prototype& from, const Prototype& to, const RecolorOptions& o) {
    GaussianMap m;
    m.from_mean = from.mean;
    m.to_mean = to.mean;
    glm::dmat3 a(0);
    for (int k = 0; k < 3; ++k) {
        const double s0 = std::sqrt(std::max(from.variances[k], o.min_variance));
        const double s1 = std::sqrt(std::max(to.variances[k], o.min_variance));
        a += std::min(o.max_gain, s1 / s0) * glm::outerProduct(to.axes[k], from.axes[k]);
    }
    m.A = a;
    return m;
}

GaussianMap transport_map(const Prototype& from, const Prototype& to, const RecolorOptions& o) {
    GaussianMap m;
    m.from_mean = from.mean;
    m.to_mean = to.mean;
    const Eigen::Matrix3d s1 = to_eigen(from.covariance), s2 = to_eigen(to.covariance);
    const Eigen::Matrix3d h = sym_pow(s1, 0.5, o.min_variance);
    const Eigen::Matrix3d hi = sym_pow(s1, -0.5, o.min_variance);
    const Eigen::Matrix3d inner = h * (s2 + o.min_variance * Eigen::Matrix3d::Identity()) * h;
    const Eigen::Matrix3d a = hi * sym_pow(inner, 0.5, 0.0) * hi;
    m.A = to_glm(cap_symmetric(a, o.max_gain));
    return m;
}

std::vector<int> match_prototypes(const Palette& src, const Palette& ref, Matching m) {
    DEPICT_CHECK(!ref.prototypes.empty());
    const std::size_t n = src.prototypes.size();
    std::vector<int> partner(n, 0);
    if (m == Matching::Nearest) {
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec3 lab = src.prototypes[i].lab;
            double best = 1e300;
            for (std::size_t j = 0; j < ref.prototypes.size(); ++j) {
                const double d = glm::length(ref.prototypes[j].lab - lab);
                if (d < best) {
                    best = d;
                    partner[i] = static_cast<int>(j);
                }
            }
        }
        return partner;
    }
    // Share: sort both by lightness; the source prototype whose cumulative-share interval has
    // midpoint s takes the reference prototype whose interval contains s.
    auto by_lightness = [](const Palette& p) {
        std::vector<int> idx(p.prototypes.size());
        std::iota(idx.begin(), idx.end(), 0);
        std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
            return p.prototypes[a].lab.x < p.prototypes[b].lab.x;
        });
        return idx;
    };
    auto total = [](const Palette& p) {
        double t = 0;
        for (const auto& q : p.prototypes) t += q.share;
        return t > 0 ? t : 1.0;
    };
    const auto si = by_lightness(src), ri = by_lightness(ref);
    const double st = total(src), rt = total(ref);
    double acc = 0;
    for (int i : si) {
        const double mid = (acc + 0.5 * src.prototypes[i].share) / st;
        acc += src.prototypes[i].share;
        double racc = 0;
        int pick = ri.back();
        for (int j : ri) {
            racc += ref.prototypes[j].share / rt;
            if (mid <= racc) {
                pick = j;
                break;
            }
        }
        partner[i] = pick;
    }
    return partner;
}

namespace {

struct Assoc {
    glm::dmat3 inv;
    double log_norm;  // log share − ½ log det
};

std::vector<Assoc> prepare(const Palette& p, const RecolorOptions& o) {
    std::vector<Assoc> out;
    for (const auto& q : p.prototypes) {
        const glm::dmat3 c = q.covariance + glm::dmat3(o.min_variance);
        const double det = std::max(1e-300, glm::determinant(c));
        out.push_back({glm::inverse(c), std::log(std::max(q.share, 1e-12)) - 0.5 * std::log(det)});
    }
    return out;
}

void weights_into(const Palette& p, const std::vector<Assoc>& a, const glm::dvec3& c,
                  const RecolorOptions& o, std::vector<double>& w) {
    const std::size_t n = p.prototypes.size();
    w.assign(n, 0.0);
    if (o.association == Association::Hard) {
        double best = 1e300;
        std::size_t pick = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec3 d = c - p.prototypes[i].mean;
            const double m2 = glm::dot(d, a[i].inv * d);
            if (m2 < best) {
                best = m2;
                pick = i;
            }
        }
        w[pick] = 1.0;
        return;
    }
    double top = -1e300;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 d = c - p.prototypes[i].mean;
        w[i] = (a[i].log_norm - 0.5 * glm::dot(d, a[i].inv * d)) / o.softness;
        top = std::max(top, w[i]);
    }
    double sum = 0;
    for (auto& v : w) sum += (v = std::exp(v - top));
    for (auto& v : w) v /= sum;
}

}  // namespace

std::vector<double> associate(const Palette& p, const glm::dvec3& c, const RecolorOptions& o) {
    std::vector<double> w;
    weights_into(p, prepare(p, o), c, o, w);
    return w;
}

image::Image recolor(const image::Image& img, const Palette& from,
                     const std::vector<GaussianMap>& maps, const RecolorOptions& o) {
    if (maps.size() != from.prototypes.size())
        throw InputError(fmt::format("the target palette has {} prototypes, the source {}",
                                     maps.size(), from.prototypes.size()));
    if (!(o.softness > 0 && o.softness <= 1000))
        throw InputError("--softness must be in (0, 1000]");
    if (!(o.min_variance > 0 && o.min_variance <= 1e4))
        throw InputError("--min-variance must be in (0, 1e4]");
    if (!(o.max_gain >= 1 && o.max_gain <= 100)) throw InputError("--max-gain must be in [1, 100]");
    const auto a = prepare(from, o);
    image::Image out = img;
    parallel_for(0, static_cast<std::size_t>(img.height()), [&](std::size_t y) {
        std::vector<double> w;
        for (int x = 0; x < img.width(); ++x) {
            glm::vec4& px = out.at(x, static_cast<int>(y));
            if (px.a < o.alpha_threshold || px.a <= 0.0f) continue;
            const glm::dvec3 lin =
                glm::clamp(glm::dvec3(px.r, px.g, px.b), glm::dvec3(0), glm::dvec3(1));
            const glm::dvec3 c = linear_to_space(lin, from.space);
            weights_into(from, a, c, o, w);
            glm::dvec3 r(0);
            for (std::size_t i = 0; i < w.size(); ++i)
                if (w[i] > 1e-6) r += w[i] * maps[i].apply(c);
            const glm::dvec3 res = space_to_linear(r, from.space);
            px = glm::vec4(glm::vec3(res), px.a);
        }
    });
    return out;
}

void apply_edit(Prototype& p, color::Space space, const std::string& op) {
    const auto eq = op.find('=');
    if (eq == std::string::npos)
        throw InputError("edit '" + op +
                         "': expected NAME=VALUE (hex, lightness, chroma, hue, scale, shift)");
    const std::string name = op.substr(0, eq), value = op.substr(eq + 1);
    if (name == "hex") {
        p.mean = lab_to_space(color::srgb_to_lab(color::parse_hex(value)), space);
    } else if (name == "lightness") {
        p.mean.x += parse_number(value, op);
    } else if (name == "chroma") {
        const double k = parse_number(value, op);
        if (!(k >= 0 && k <= 100))
            throw InputError("edit '" + op + "': chroma factor must be in [0, 100]");
        p.mean.y *= k;
        p.mean.z *= k;
    } else if (name == "hue") {
        const double t = parse_number(value, op) * 3.14159265358979323846 / 180.0;
        const double c = std::cos(t), s = std::sin(t);
        // Rotation about the lightness axis (columns of glm matrices).
        const glm::dmat3 r(glm::dvec3(1, 0, 0), glm::dvec3(0, c, s), glm::dvec3(0, -s, c));
        const glm::dmat3 axes = p.axes;
        p.mean = r * p.mean;
        p.covariance = r * p.covariance * glm::transpose(r);
        refresh_prototype(p, space);
        for (int k = 0; k < 3; ++k) p.axes[k] = r * axes[k];  // keep the axes' order and signs
        return;
    } else if (name == "scale") {
        const double k = parse_number(value, op);
        if (!(k >= 0 && k <= 100)) throw InputError("edit '" + op + "': scale must be in [0, 100]");
        p.covariance *= k * k;
        const glm::dmat3 axes = p.axes;
        refresh_prototype(p, space);
        p.axes = axes;  // same axes, scaled spread
        return;
    } else if (name == "shift") {
        double v[3];
        std::size_t start = 0;
        for (int k = 0; k < 3; ++k) {
            const std::size_t comma = value.find(',', start);
            if ((k < 2) != (comma != std::string::npos))
                throw InputError("edit '" + op + "': shift takes three numbers dL,da,db");
            v[k] = parse_number(value.substr(start, comma - start), op);
            start = comma + 1;
        }
        p.mean += glm::dvec3(v[0], v[1], v[2]);
    } else {
        throw InputError("edit '" + op + "': unknown edit '" + name +
                         "' (valid: hex, lightness, chroma, hue, scale, shift)");
    }
    const glm::dmat3 axes = p.axes;
    const glm::dvec3 var = p.variances;
    refresh_prototype(p, space);
    p.axes = axes;
    p.variances = var;
}

RecolorPlan plan_to(const Palette& from, const Palette& to, const RecolorOptions& o,
                    const std::string& to_name) {
    if (to.space != from.space)
        throw InputError(to_name, 0,
                         fmt::format("space {} differs from the source palette's {}",
                                     palette_space_name(to.space), palette_space_name(from.space)));
    if (to.prototypes.size() != from.prototypes.size())
        throw InputError(to_name, 0,
                         fmt::format("{} prototypes, the source palette has {} (one target "
                                     "per source prototype, in the same order)",
                                     to.prototypes.size(), from.prototypes.size()));
    RecolorPlan plan;
    plan.target = to;
    for (std::size_t i = 0; i < from.prototypes.size(); ++i)
        plan.maps.push_back(axes_map(from.prototypes[i], to.prototypes[i], o));
    return plan;
}

RecolorPlan plan_edits(const Palette& from, const std::vector<std::string>& edits,
                       const RecolorOptions& o) {
    RecolorPlan plan;
    plan.target = from;
    Palette& target = plan.target;
    for (const auto& e : edits) {
        const auto colon = e.find(':');
        if (colon == std::string::npos || colon == 0)
            throw InputError("--edit '" + e +
                             "': expected K:NAME=VALUE, K a prototype number "
                             "or a basic colour term");
        const std::string sel = e.substr(0, colon);
        std::vector<std::size_t> which;
        if (std::isdigit(static_cast<unsigned char>(sel[0]))) {
            int k = 0;
            try {
                std::size_t used = 0;
                k = std::stoi(sel, &used);
                if (used != sel.size()) throw std::invalid_argument(sel);
            } catch (const std::exception&) {
                throw InputError("--edit '" + e + "': '" + sel + "' is not a prototype number");
            }
            if (k < 1 || k > static_cast<int>(target.prototypes.size()))
                throw InputError(fmt::format("--edit '{}': prototype {} does not exist (1..{})", e,
                                             k, target.prototypes.size()));
            which.push_back(static_cast<std::size_t>(k - 1));
        } else {
            color::BasicTerm term;
            try {
                term = color::parse_term(sel);
            } catch (const InputError& err) {
                throw InputError("--edit '" + e + "': " + err.reason());
            }
            for (std::size_t i = 0; i < target.prototypes.size(); ++i)
                if (from.prototypes[i].term == term) which.push_back(i);
            if (which.empty())
                plan.warnings.push_back(
                    fmt::format("--edit '{}': no prototype is named {}", e, sel));
        }
        for (std::size_t i : which)
            apply_edit(target.prototypes[i], target.space, e.substr(colon + 1));
    }
    for (std::size_t i = 0; i < from.prototypes.size(); ++i)
        plan.maps.push_back(axes_map(from.prototypes[i], target.prototypes[i], o));
    return plan;
}

RecolorPlan plan_like(const Palette& from, const Palette& reference, Matching m,
                      const RecolorOptions& o) {
    RecolorPlan plan;
    plan.target = from;
    const auto partner = match_prototypes(from, reference, m);
    for (std::size_t i = 0; i < from.prototypes.size(); ++i) {
        const auto& r = reference.prototypes[static_cast<std::size_t>(partner[i])];
        plan.maps.push_back(transport_map(from.prototypes[i], r, o));
        auto& t = plan.target.prototypes[i];
        t.mean = r.mean;
        t.covariance = r.covariance;
        refresh_prototype(t, plan.target.space);
    }
    return plan;
}

}  // namespace depict::palette
