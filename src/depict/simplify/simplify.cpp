#include "depict/simplify/simplify.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <map>

#include "depict/color/spaces.h"
#include "depict/core/error.h"

namespace depict::simplify {
namespace {

int nature_priority(drawing::Nature n) {
    switch (n) {
        case drawing::Nature::Silhouette:
            return 5;
        case drawing::Nature::Crease:
            return 4;
        case drawing::Nature::Border:
            return 3;
        case drawing::Nature::Suggestive:
            return 2;
        case drawing::Nature::Hatching:
            return 1;
        case drawing::Nature::User:
            return 0;
    }
    return 0;
}

glm::vec4 lab_to_linear(const glm::vec3& lab, float alpha) {
    color::dvec3 srgb = glm::clamp(color::lab_to_srgb(color::dvec3(lab)), 0.0, 1.0);
    return glm::vec4(glm::vec3(color::srgb_to_linear(srgb)), alpha);
}

void laplacian(std::vector<glm::vec2>& p, bool closed, int passes) {
    const std::size_t n = p.size();
    if (n < 3) return;
    for (int it = 0; it < passes; ++it) {
        std::vector<glm::vec2> q = p;
        for (std::size_t i = 0; i < n; ++i) {
            if (!closed && (i == 0 || i + 1 == n)) continue;
            const glm::vec2 a = p[(i + n - 1) % n], b = p[(i + 1) % n];
            q[i] = 0.5f * p[i] + 0.25f * (a + b);
        }
        p = std::move(q);
    }
}

// Cluster one category and draw its new lines.
void simplify_category(const drawing::Drawing& d, const std::string& category,
                       const std::vector<int>& strokes, float eps, Strategy strategy,
                       const SimplifyOptions& o, SimplifyResult& r, const std::vector<int>* sets,
                       float sketch_weight) {
    std::vector<EpsLine> lines =
        to_epsilon_lines(d, strokes, eps, o.corner_angle, o.crossing_angle);
    if (sets)
        for (auto& l : lines) {
            l.set = (*sets)[static_cast<std::size_t>(l.stroke)];
            if (l.set == 1) std::fill(l.weight.begin(), l.weight.end(), sketch_weight);
        }
    r.eps_lines += lines.size();
    ClusterOptions co;
    co.eps = eps;
    co.attribute = o.attribute;
    co.color_range = o.color_range;
    co.custom = o.custom;
    co.between_sets_only = sets != nullptr;
    co.junction_turn = o.junction_turn;
    co.overlap_turn = o.overlap_turn;
    co.crossing_angle = o.crossing_angle;
    co.cover_angle = o.cover_angle;
    co.max_turn = std::min(180.0f, o.corner_angle + kKinkMargin);
    Clustering c = cluster(lines, co);
    r.merges += c.merges;
    r.pairs_tested += c.pairs_tested;
    // Each stroke's pieces: the cluster of its longest piece is the stroke's.
    std::map<int, std::pair<float, int>> longest_piece;  // stroke → (length, cluster)
    for (int root : c.roots) {
        const EpsLine& g = c.nodes[static_cast<std::size_t>(root)];
        const int cluster_id = static_cast<int>(r.cluster_strokes.size());
        std::vector<int> members_strokes;
        const EpsLine* best = nullptr;
        float best_rank = -1e30f;
        float best_len = -1.0f;
        for (int mi : g.members) {
            const EpsLine& in = c.nodes[static_cast<std::size_t>(mi)];
            members_strokes.push_back(in.stroke);
            const float len = in.length();
            auto& lp = longest_piece[in.stroke];
            if (len > lp.first || lp.second < 0) lp = {len, cluster_id};
            const drawing::Stroke& src = d.strokes[static_cast<std::size_t>(in.stroke)];
            const auto given = o.priority.find(src.id);
            if (given != o.priority.end()) {
                auto [it, fresh] = r.priority.emplace(cluster_id, given->second);
                if (!fresh) it->second = std::max(it->second, given->second);
            }
            float rank = 0.0f;
            if (o.significance == Significance::Nature)
                rank = static_cast<float>(nature_priority(src.nature));
            if (o.significance == Significance::Priority)
                rank = given != o.priority.end() ? given->second : 0.0f;
            if (rank > best_rank || (rank == best_rank && len > best_len))
                best = &in, best_rank = rank, best_len = len;
        }
        std::sort(members_strokes.begin(), members_strokes.end());
        members_strokes.erase(std::unique(members_strokes.begin(), members_strokes.end()),
                              members_strokes.end());
        r.cluster_strokes.push_back(members_strokes);
        if (o.category_by == CategoryBy::List && !category.empty())
            r.category_list[cluster_id] = category;
        const EpsLine& shape = strategy == Strategy::Average ? g : *best;
        std::vector<glm::vec2> p = shape.p;
        laplacian(p, shape.closed, o.smooth);
        float hull_w = 0.0f;
        for (std::size_t k = 0; k < g.size(); ++k)
            hull_w += glm::distance(g.hull_pos[k], g.hull_neg[k]);
        hull_w /= static_cast<float>(std::max<std::size_t>(g.size(), 1));
        const drawing::Stroke& first = d.strokes[static_cast<std::size_t>(best->stroke)];
        drawing::Stroke s;
        s.category = first.category;
        s.nature = first.nature;
        s.closed = shape.closed;
        s.cluster = cluster_id;
        s.id = cluster_id;
        for (std::size_t k = 0; k < p.size(); ++k) {
            drawing::Sample q;
            q.position = p[k];
            q.width = o.width_from_hull ? std::max(hull_w, shape.width[k]) : shape.width[k];
            q.color = lab_to_linear(shape.lab[k], shape.alpha);
            s.samples.push_back(q);
        }
        r.length_out += s.arc_length();
        r.drawing.strokes.push_back(std::move(s));
    }
    for (const auto& [stroke, lp] : longest_piece)
        r.stroke_cluster[static_cast<std::size_t>(stroke)] = lp.second;
}

SimplifyResult run(const drawing::Drawing& d, const SimplifyOptions& o,
                   const std::vector<int>* sets, float sketch_weight) {
    if (!(o.eps > 0.0f) || !std::isfinite(o.eps))
        throw InputError("ε (--epsilon) must be > 0, got " + std::to_string(o.eps));
    std::size_t samples = 0;
    for (const auto& s : d.strokes) samples += s.samples.size();
    if (d.strokes.empty() || samples == 0)
        throw InputError("the drawing has no strokes to simplify");
    const drawing::Bounds2 b = d.bounds();
    const float diag = glm::distance(b.min, b.max);
    auto check_eps = [&](float e, const std::string& what) {
        if (!(e > 0.0f) || !std::isfinite(e))
            throw InputError(what + " must be > 0, got " + std::to_string(e));
        if (diag > 0.0f && e > diag)
            throw InputError(what + " = " + std::to_string(e) +
                             " is larger than the drawing (its diagonal is " +
                             std::to_string(diag) + ")");
    };
    check_eps(o.eps, "ε (--epsilon)");
    if (!(o.junction_turn >= 0.0f && o.junction_turn <= 180.0f))
        throw InputError("the junction turn (--junction-turn) must be in [0, 180] degrees, got " +
                         std::to_string(o.junction_turn));
    if (!(o.overlap_turn >= 0.0f && o.overlap_turn <= 180.0f))
        throw InputError("the overlap turn (--overlap-turn) must be in [0, 180] degrees, got " +
                         std::to_string(o.overlap_turn));
    if (!(o.crossing_angle >= 0.0f && o.crossing_angle <= 90.0f))
        throw InputError("the crossing angle (--crossing-angle) must be in [0, 90] degrees, got " +
                         std::to_string(o.crossing_angle));
    if (!(o.cover_angle >= 0.0f && o.cover_angle <= 90.0f))
        throw InputError("the cover angle (--cover-angle) must be in [0, 90] degrees, got " +
                         std::to_string(o.cover_angle));
    if (!(o.corner_angle > 0.0f && o.corner_angle <= 180.0f))
        throw InputError("the corner angle (--corner-angle) must be in (0, 180] degrees, got " +
                         std::to_string(o.corner_angle));
    for (const auto& [cat, e] : o.eps_for) check_eps(e, "ε for category '" + cat + "'");
    // The work grows with the ε-lines' samples (one every kStep·ε of length): a few long
    // strokes at a fine ε would take minutes. Refused before any is made.
    float finest = o.eps;
    for (const auto& [cat, e] : o.eps_for) finest = std::min(finest, e);
    double length = 0.0;
    for (const auto& s : d.strokes) length += s.arc_length();
    const double eps_samples = length / (static_cast<double>(kStep) * finest);
    if (eps_samples > static_cast<double>(kMaxEpsSamples))
        throw InputError(fmt::format(
            "the drawing is {:.4g} units of line: {:.3g} samples at ε = {}, over the limit of {}; "
            "simplify it at a larger ε",
            length, eps_samples, finest, kMaxEpsSamples));
    SimplifyResult r;
    r.drawing.width = d.width, r.drawing.height = d.height;
    r.stroke_cluster.assign(d.strokes.size(), -1);
    for (const auto& s : d.strokes) r.length_in += s.arc_length();
    // Categories in order of first appearance.
    std::vector<std::string> order;
    std::map<std::string, std::vector<int>> members;
    for (std::size_t i = 0; i < d.strokes.size(); ++i) {
        if (d.strokes[i].samples.empty()) continue;
        const std::string cat = category_of(d.strokes[i], o.category_by, o.category_list);
        if (!members.count(cat)) order.push_back(cat);
        members[cat].push_back(static_cast<int>(i));
    }
    for (const auto& cat : order) {
        auto e = o.eps_for.find(cat);
        auto st = o.strategy_for.find(cat);
        simplify_category(d, cat, members[cat], e != o.eps_for.end() ? e->second : o.eps,
                          st != o.strategy_for.end() ? st->second : o.strategy, o, r, sets,
                          sketch_weight);
    }
    return r;
}

}  // namespace

Strategy parse_strategy(const std::string& s) {
    if (s == "average") return Strategy::Average;
    if (s == "longest" || s == "significant") return Strategy::Longest;
    throw InputError("strategy must be average or longest, got '" + s + "'");
}

CategoryBy parse_category_by(const std::string& s) {
    if (s == "none") return CategoryBy::None;
    if (s == "layer") return CategoryBy::Layer;
    if (s == "color" || s == "colour") return CategoryBy::Color;
    if (s == "nature") return CategoryBy::Nature;
    if (s == "list") return CategoryBy::List;
    throw InputError("--category-by must be none, layer, color, nature or list, got '" + s + "'");
}

Attribute parse_attribute(const std::string& s) {
    if (s == "none") return Attribute::None;
    if (s == "color" || s == "colour") return Attribute::Color;
    if (s == "width") return Attribute::Width;
    throw InputError("--attribute must be color, width or none, got '" + s + "'");
}

Significance parse_significance(const std::string& s) {
    if (s == "nature") return Significance::Nature;
    if (s == "length") return Significance::Length;
    if (s == "priority") return Significance::Priority;
    throw InputError("--significance must be nature, length or priority, got '" + s + "'");
}

std::string category_of(const drawing::Stroke& s, CategoryBy by,
                        const std::map<int, std::string>& list) {
    switch (by) {
        case CategoryBy::List: {
            auto it = list.find(s.id);
            return it != list.end() ? it->second : "";
        }
        case CategoryBy::None:
            return "";
        case CategoryBy::Layer:
            return s.category;
        case CategoryBy::Color:
            return s.samples.empty() ? ""
                                     : color::to_hex(color::linear_to_srgb(
                                           color::dvec3(glm::vec3(s.samples[0].color))));
        case CategoryBy::Nature:
            return drawing::nature_name(s.nature);
    }
    return "";
}

SimplifyResult simplify(const drawing::Drawing& d, const SimplifyOptions& o) {
    return run(d, o, nullptr, 1.0f);
}

std::vector<SimplifyResult> simplify_levels(const drawing::Drawing& d,
                                            const std::vector<float>& eps, const SimplifyOptions& o,
                                            const LevelDone& done) {
    for (std::size_t i = 1; i < eps.size(); ++i)
        if (!(eps[i] > eps[i - 1]))
            throw InputError("level-of-detail scales must increase, got " +
                             std::to_string(eps[i - 1]) + " then " + std::to_string(eps[i]));
    std::vector<SimplifyResult> levels;
    drawing::Drawing current = d;
    SimplifyOptions level = o;
    for (std::size_t i = 0; i < eps.size(); ++i) {
        level.eps = eps[i];
        levels.push_back(simplify(current, level));
        const SimplifyResult& r = levels.back();
        if (done) done(i, current, r);
        // The next level starts from this one's lines, with their lists and priorities.
        current = r.drawing;
        for (auto& s : current.strokes) s.cluster = -1;
        level.category_list = r.category_list;
        level.priority = r.priority;
    }
    return levels;
}

SimplifyResult coarsen(const drawing::Drawing& input, const SimplifyResult& previous,
                       const SimplifyOptions& o) {
    if (previous.stroke_cluster.size() != input.strokes.size() ||
        previous.cluster_strokes.size() != previous.drawing.strokes.size())
        throw InputError("the previous simplification is not of this drawing");
    drawing::Drawing lines = previous.drawing;
    for (auto& s : lines.strokes) s.cluster = -1;
    SimplifyOptions level = o;
    level.category_list = previous.category_list;
    level.priority = previous.priority;
    SimplifyResult r = simplify(lines, level);
    // Clusters of the previous lines → clusters of the input strokes.
    std::vector<int> line_cluster = std::move(r.stroke_cluster);
    r.stroke_cluster.assign(input.strokes.size(), -1);
    for (std::size_t s = 0; s < input.strokes.size(); ++s) {
        const int line = previous.stroke_cluster[s];
        if (line >= 0 && static_cast<std::size_t>(line) < line_cluster.size())
            r.stroke_cluster[s] = line_cluster[static_cast<std::size_t>(line)];
    }
    for (auto& members : r.cluster_strokes) {
        std::vector<int> strokes;
        for (int line : members)
            for (int s : previous.cluster_strokes[static_cast<std::size_t>(line)])
                strokes.push_back(s);
        std::sort(strokes.begin(), strokes.end());
        members = std::move(strokes);
    }
    r.length_in = previous.length_in;
    return r;
}

SimplifyResult oversketch(const drawing::Drawing& base, const drawing::Drawing& sketch,
                          const SimplifyOptions& o, float sketch_weight) {
    if (!(sketch_weight > 0.0f)) throw InputError("the sketch weight must be > 0");
    if (sketch.strokes.empty()) throw InputError("the new sketch has no strokes");
    drawing::Drawing both = base;
    both.width = std::max(base.width, sketch.width),
    both.height = std::max(base.height, sketch.height);
    std::vector<int> sets(base.strokes.size(), 0);
    for (const auto& s : sketch.strokes) {
        both.strokes.push_back(s);
        sets.push_back(1);
    }
    return run(both, o, &sets, sketch_weight);
}

drawing::Drawing color_by_cluster(const drawing::Drawing& d,
                                  const std::vector<int>& stroke_cluster) {
    drawing::Drawing out = d;
    for (std::size_t i = 0; i < out.strokes.size(); ++i) {
        const int c = i < stroke_cluster.size() ? stroke_cluster[i] : -1;
        const glm::vec4 col = drawing::id_color(c);
        out.strokes[i].cluster = c;
        for (auto& q : out.strokes[i].samples) q.color = col;
    }
    return out;
}

double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b) {
    if (a.size() != b.size()) throw InputError("labellings of different sizes");
    const double n = static_cast<double>(a.size());
    if (a.size() < 2) return 1.0;
    std::map<std::pair<int, int>, double> nij;
    std::map<int, double> ai, bj;
    for (std::size_t k = 0; k < a.size(); ++k) nij[{a[k], b[k]}] += 1, ai[a[k]] += 1, bj[b[k]] += 1;
    auto c2 = [](double x) { return x * (x - 1.0) / 2.0; };
    double index = 0, sa = 0, sb = 0;
    for (const auto& [k, v] : nij) index += c2(v);
    for (const auto& [k, v] : ai) sa += c2(v);
    for (const auto& [k, v] : bj) sb += c2(v);
    const double expected = sa * sb / c2(n), maximum = 0.5 * (sa + sb);
    if (maximum == expected) return 1.0;  // both trivial: identical partitions
    return (index - expected) / (maximum - expected);
}

double purity(const std::vector<int>& predicted, const std::vector<int>& truth) {
    if (predicted.size() != truth.size()) throw InputError("labellings of different sizes");
    if (predicted.empty()) return 1.0;
    std::map<int, std::map<int, int>> table;
    for (std::size_t k = 0; k < predicted.size(); ++k) ++table[predicted[k]][truth[k]];
    double sum = 0;
    for (const auto& [c, row] : table) {
        int best = 0;
        for (const auto& [t, v] : row) best = std::max(best, v);
        sum += best;
    }
    return sum / static_cast<double>(predicted.size());
}

nlohmann::json summary_json(const drawing::Drawing& in, const SimplifyResult& r, float eps,
                            bool ground_truth) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& members : r.cluster_strokes) {
        nlohmann::json ids = nlohmann::json::array();
        for (int i : members) ids.push_back(in.strokes[static_cast<std::size_t>(i)].id);
        lines.push_back(ids);
    }
    nlohmann::json j = {{"epsilon", eps},
                        {"input_lines", in.strokes.size()},
                        {"epsilon_lines", r.eps_lines},
                        {"output_lines", r.drawing.strokes.size()},
                        {"merges", r.merges},
                        {"length_in", r.length_in},
                        {"length_out", r.length_out},
                        {"output_line_input_ids", lines}};
    bool truth = ground_truth && !in.strokes.empty();
    for (const auto& s : in.strokes) truth = truth && s.cluster >= 0;
    if (truth) {
        std::vector<int> t, p;
        for (std::size_t i = 0; i < in.strokes.size(); ++i)
            t.push_back(in.strokes[i].cluster), p.push_back(r.stroke_cluster[i]);
        j["adjusted_rand_index"] = adjusted_rand_index(p, t);
        j["purity"] = purity(p, t);
    }
    return j;
}

}  // namespace depict::simplify
