#include "depict/color/terms.h"

#include <algorithm>
#include <cctype>

#include "depict/core/error.h"

namespace depict::color {
namespace {

struct TermData {
    BasicTerm term;
    const char* name;
    const char* hex;  // xkcd colour survey centroid (see terms.h)
};
constexpr TermData kTerms[kBasicTermCount] = {
    {BasicTerm::Black, "black", "#000000"},   {BasicTerm::White, "white", "#ffffff"},
    {BasicTerm::Grey, "grey", "#929591"},     {BasicTerm::Red, "red", "#e50000"},
    {BasicTerm::Green, "green", "#15b01a"},   {BasicTerm::Yellow, "yellow", "#ffff14"},
    {BasicTerm::Blue, "blue", "#0343df"},     {BasicTerm::Brown, "brown", "#653700"},
    {BasicTerm::Orange, "orange", "#f97306"}, {BasicTerm::Pink, "pink", "#ff81c0"},
    {BasicTerm::Purple, "purple", "#7e1e9c"},
};

// Centroids in DIN99o, computed once.
const std::array<dvec3, kBasicTermCount>& centroids() {
    static const std::array<dvec3, kBasicTermCount> c = [] {
        std::array<dvec3, kBasicTermCount> out{};
        for (int i = 0; i < kBasicTermCount; ++i)
            out[i] = lab_to_din99(srgb_to_lab(parse_hex(kTerms[i].hex)), Din99Variant::Din99o);
        return out;
    }();
    return c;
}

}  // namespace

std::string term_name(BasicTerm t) { return kTerms[static_cast<int>(t)].name; }

std::string_view term_centroid_hex(BasicTerm t) { return kTerms[static_cast<int>(t)].hex; }

BasicTerm parse_term(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (lower == "gray") lower = "grey";
    for (const auto& t : kTerms)
        if (lower == t.name) return t.term;
    throw InputError("unknown basic colour term '" + std::string(name) +
                     "' (valid: black, white, grey, red, green, yellow, blue, brown, orange, "
                     "pink, purple)");
}

TermMemberships term_memberships(const dvec3& lab) {
    const dvec3 p = lab_to_din99(lab, Din99Variant::Din99o);
    const auto& c = centroids();
    TermMemberships mu{};
    std::array<double, kBasicTermCount> d2{};
    for (int i = 0; i < kBasicTermCount; ++i) {
        const dvec3 d = p - c[i];
        d2[i] = d.x * d.x + d.y * d.y + d.z * d.z;
        if (d2[i] < 1e-18) {  // on a centroid: full membership
            mu.fill(0.0);
            mu[i] = 1.0;
            return mu;
        }
    }
    // Fuzzy C-means with m = 2: μi = (1/di²) / Σj (1/dj²).
    double sum = 0;
    for (int i = 0; i < kBasicTermCount; ++i) sum += 1.0 / d2[i];
    for (int i = 0; i < kBasicTermCount; ++i) mu[i] = (1.0 / d2[i]) / sum;
    return mu;
}

BasicTerm dominant_term(const TermMemberships& mu) {
    int best = 0;
    for (int i = 1; i < kBasicTermCount; ++i)
        if (mu[i] > mu[best]) best = i;
    return static_cast<BasicTerm>(best);
}

double term_similarity(const TermMemberships& a, const TermMemberships& b) {
    double s = 0;
    for (int i = 0; i < kBasicTermCount; ++i) s += std::min(a[i], b[i]);
    return s;
}

}  // namespace depict::color
