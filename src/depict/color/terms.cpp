#include "depict/color/terms.h"

#include <algorithm>
#include <cctype>
#include <vector>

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

// The survey's colours for "dark X" and "light X" beside each term's own: a term spans a range
// of lightness (a dark green is green, though nearer in DIN99o to brown's centroid than to
// green's), so each term is the nearest of its prototypes. Not "light red": in English a light
// red is pink, a basic term of its own (Berlin & Kay), and the survey's "light red" (#ff474c,
// a coral) took the salmon oranges of skin and fabric from orange.
constexpr TermPrototype kPrototypes[] = {
    {BasicTerm::Black, "black", "#000000"},         {BasicTerm::White, "white", "#ffffff"},
    {BasicTerm::Grey, "grey", "#929591"},           {BasicTerm::Grey, "dark grey", "#363737"},
    {BasicTerm::Grey, "light grey", "#d8dcd6"},     {BasicTerm::Red, "red", "#e50000"},
    {BasicTerm::Red, "dark red", "#840000"},        {BasicTerm::Green, "green", "#15b01a"},
    {BasicTerm::Green, "dark green", "#033500"},    {BasicTerm::Green, "light green", "#96f97b"},
    {BasicTerm::Yellow, "yellow", "#ffff14"},       {BasicTerm::Yellow, "dark yellow", "#d5b60a"},
    {BasicTerm::Yellow, "light yellow", "#fffe7a"}, {BasicTerm::Blue, "blue", "#0343df"},
    {BasicTerm::Blue, "dark blue", "#00035b"},      {BasicTerm::Blue, "light blue", "#95d0fc"},
    {BasicTerm::Brown, "brown", "#653700"},         {BasicTerm::Brown, "dark brown", "#341c02"},
    {BasicTerm::Brown, "light brown", "#ad8150"},   {BasicTerm::Orange, "orange", "#f97306"},
    {BasicTerm::Orange, "dark orange", "#c65102"},  {BasicTerm::Orange, "light orange", "#fdaa48"},
    {BasicTerm::Pink, "pink", "#ff81c0"},           {BasicTerm::Pink, "dark pink", "#cb416b"},
    {BasicTerm::Pink, "light pink", "#ffd1df"},     {BasicTerm::Purple, "purple", "#7e1e9c"},
    {BasicTerm::Purple, "dark purple", "#35063e"},  {BasicTerm::Purple, "light purple", "#bf77f6"},
};

// The prototypes in DIN99o, computed once.
const std::vector<dvec3>& prototypes_din99o() {
    static const std::vector<dvec3> c = [] {
        std::vector<dvec3> out;
        for (const auto& p : kPrototypes)
            out.push_back(lab_to_din99(srgb_to_lab(parse_hex(p.hex)), Din99Variant::Din99o));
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

std::span<const TermPrototype> term_prototypes() { return kPrototypes; }

TermMemberships term_memberships(const dvec3& lab) {
    const dvec3 p = lab_to_din99(lab, Din99Variant::Din99o);
    const auto& c = prototypes_din99o();
    TermMemberships mu{};
    // Per term, the squared distance to its nearest prototype.
    std::array<double, kBasicTermCount> d2;
    d2.fill(1e300);
    for (std::size_t k = 0; k < c.size(); ++k) {
        const dvec3 d = p - c[k];
        const auto t = static_cast<std::size_t>(kPrototypes[k].term);
        d2[t] = std::min(d2[t], d.x * d.x + d.y * d.y + d.z * d.z);
    }
    for (int i = 0; i < kBasicTermCount; ++i)
        if (d2[static_cast<std::size_t>(i)] < 1e-18) {  // on a prototype: full membership
            mu.fill(0.0);
            mu[static_cast<std::size_t>(i)] = 1.0;
            return mu;
        }
    // Fuzzy C-means with m = 2: μi = (1/di²) / Σj (1/dj²).
    double sum = 0;
    for (int i = 0; i < kBasicTermCount; ++i) sum += 1.0 / d2[static_cast<std::size_t>(i)];
    for (int i = 0; i < kBasicTermCount; ++i)
        mu[static_cast<std::size_t>(i)] = (1.0 / d2[static_cast<std::size_t>(i)]) / sum;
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
