#pragma once
//! \file Colour spaces: sRGB, linear RGB, CIE XYZ, CIELAB, CIE LCh(ab), and the DIN99 family.
//!
//! Conventions: sRGB and linear RGB components in [0, 1]; XYZ scaled so that the white has
//! Y = 1; L* in [0, 100]; hue angles in degrees in [0, 360). The white is D65 (CIE 1931 2°,
//! chromaticity x = 0.3127, y = 0.3290, the one sRGB is defined with) unless a function takes
//! another; D50 is there for chromatic adaptation (Bradford).

#include <glm/vec3.hpp>
#include <string>
#include <string_view>

namespace depict::color {

using glm::dvec3;

//! \brief D65 white, Y = 1 (from its xy chromaticity, as sRGB defines it).
dvec3 d65_white();

//! \brief Relative luminance Y of a linear RGB colour (Rec. 709 / sRGB primaries).
inline float luminance(float r, float g, float b) {
    return 0.2126f * r + 0.7152f * g + 0.0722f * b;
}
//! \brief D50 white, Y = 1 (ICC profile connection space).
dvec3 d50_white();

// sRGB transfer function (IEC 61966-2-1)
double srgb_to_linear(double v);
double linear_to_srgb(double v);
dvec3 srgb_to_linear(const dvec3& srgb);
dvec3 linear_to_srgb(const dvec3& linear);

// Linear sRGB <-> XYZ (D65), matrices derived from the sRGB primaries and white.
dvec3 linear_to_xyz(const dvec3& rgb);
dvec3 xyz_to_linear(const dvec3& xyz);

//! \brief Bradford chromatic adaptation of XYZ from one white to another.
dvec3 bradford_adapt(const dvec3& xyz, const dvec3& from_white, const dvec3& to_white);

// CIELAB (CIE 15:2004, with the exact constants 216/24389 and 24389/27).
dvec3 xyz_to_lab(const dvec3& xyz, const dvec3& white = d65_white());
dvec3 lab_to_xyz(const dvec3& lab, const dvec3& white = d65_white());

// LCh(ab): lightness, chroma, hue angle in degrees [0, 360).
dvec3 lab_to_lch(const dvec3& lab);
dvec3 lch_to_lab(const dvec3& lch);

// Convenience
dvec3 srgb_to_lab(const dvec3& srgb);
dvec3 lab_to_srgb(const dvec3& lab);

//! \brief The DIN99 family of uniform colour spaces.
//! DIN99: DIN 6176 / ASTM D2244-07. DIN99b, DIN99c, DIN99d: Cui, Luo, Rigg, Roesler & Witt,
//! "Uniform colour spaces based on the DIN99 colour-difference formula", CR&A 27(4), 2002.
//! DIN99o: the DIN 6176:2001 formula with the DIN99b structure (C99o = ln(1 + 0.075 G) / 0.0435).
enum class Din99Variant { Din99, Din99b, Din99c, Din99d, Din99o };

//! \brief The Lab stage of a DIN99 variant: log-compressed lightness, rotated and stretched
//! (e, f) plane, log-compressed chroma. For DIN99c and DIN99d the published definition also
//! modifies X before CIELAB is computed: use xyz_to_din99 for that.
//! kE, kCH are the parametric factors (L99 / kE, C99 / (kCH kE)), 1 for reference conditions.
dvec3 lab_to_din99(const dvec3& lab, Din99Variant v, double kE = 1.0, double kCH = 1.0);
dvec3 din99_to_lab(const dvec3& lab99, Din99Variant v, double kE = 1.0, double kCH = 1.0);

//! \brief Full published definition from XYZ: for DIN99c X' = 1.1 X − 0.1 Z and for DIN99d
//! X' = 1.12 X − 0.12 Z (white modified alike) before CIELAB, then the Lab stage.
dvec3 xyz_to_din99(const dvec3& xyz, Din99Variant v, const dvec3& white = d65_white(),
                   double kE = 1.0, double kCH = 1.0);
dvec3 din99_to_xyz(const dvec3& lab99, Din99Variant v, const dvec3& white = d65_white(),
                   double kE = 1.0, double kCH = 1.0);

//! \brief Every space `convert` knows, by the names the CLI uses.
enum class Space { Srgb, Linear, Xyz, Lab, Lch, Din99, Din99b, Din99c, Din99d, Din99o };

//! \brief Parse a space name (srgb, linear, xyz, lab, lch, din99, din99b, din99c, din99d,
//! din99o; case-insensitive). \throw InputError naming the valid names.
Space parse_space(std::string_view name);
std::string space_name(Space s);

//! \brief Convert a colour between any two spaces (through XYZ D65).
dvec3 convert(const dvec3& value, Space from, Space to);

//! \brief Parse "#rrggbb", "rrggbb", "#rgb" into sRGB [0, 1]. \throw InputError if malformed.
dvec3 parse_hex(std::string_view hex);
//! \brief Format sRGB [0, 1] as "#rrggbb", clamping out-of-gamut components.
std::string to_hex(const dvec3& srgb);
//! \brief True when every component of sRGB lies in [0, 1] (within `tolerance`).
bool in_gamut(const dvec3& srgb, double tolerance = 1e-9);

}  // namespace depict::color
