#pragma once
//! \file The eleven basic colour terms of Berlin & Kay (1969) and a fuzzy model of them
//! (thesis ch. 11.2.3, 12.1): every colour gets a membership in [0, 1] for each term, summing
//! to 1, and the similarity of Seaborn et al. (1999), S(c1, c2) = Σ min(μi(c1), μi(c2)).
//!
//! The model: fuzzy C-means memberships (Bezdek 1981, fuzzifier m = 2) over the eleven terms,
//! each term's distance being the DIN99o distance to the nearest of its prototypes. The
//! prototypes are the mean sRGB colours that the participants of the xkcd colour survey
//! (R. Munroe, 2010, about 222 000 sessions; the results as distributed in matplotlib's
//! XKCD_COLORS, Debian package python3-matplotlib) gave each of the eleven English basic terms
//! (the term's centroid) and "dark X" and "light X" for the eight chromatic terms and grey (not
//! "light red": a light red is pink, a basic term of its own): a term spans
//! a range of lightness, and with one centroid a term's dark shades fell to a neighbour (dark
//! greens and olives were "brown", dark reds "brown", dark blues "purple"). The `data` tests
//! check the table against that file and the naming against a held-out reference, the CSS
//! Color 4 named colours whose names end in a basic term.

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "depict/color/spaces.h"

namespace depict::color {

enum class BasicTerm { Black, White, Grey, Red, Green, Yellow, Blue, Brown, Orange, Pink, Purple };
constexpr int kBasicTermCount = 11;

//! \brief "black", "white", "grey", ….
std::string term_name(BasicTerm t);
//! \throw InputError for a name that is not one of the eleven ("gray" is accepted).
BasicTerm parse_term(std::string_view name);
//! \brief The survey centroid of a term, as "#rrggbb" sRGB.
std::string_view term_centroid_hex(BasicTerm t);

//! \brief A colour that stands for a term: its survey name ("dark green") and sRGB colour.
struct TermPrototype {
    BasicTerm term;
    const char* survey_name;
    const char* hex;
};
//! \brief Every prototype of the model, each term's centroid first.
std::span<const TermPrototype> term_prototypes();

using TermMemberships = std::array<double, kBasicTermCount>;
//! \brief Membership of a CIELAB colour in each term (indexed by BasicTerm), summing to 1.
TermMemberships term_memberships(const dvec3& lab);
//! \brief The term of largest membership (the first one on ties).
BasicTerm dominant_term(const TermMemberships& mu);
inline BasicTerm dominant_term(const dvec3& lab) { return dominant_term(term_memberships(lab)); }
//! \brief Seaborn et al.'s fuzzy-set intersection, in [0, 1].
double term_similarity(const TermMemberships& a, const TermMemberships& b);

}  // namespace depict::color
