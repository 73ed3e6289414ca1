#pragma once
//! \file Colour differences between CIELAB colours: ΔE*ab (1976), ΔE*94, CIEDE2000 and the
//! DIN99-family ΔE99 (Euclidean distance in a DIN99 space).

#include <string>
#include <string_view>

#include "depict/color/spaces.h"

namespace depict::color {

//! \brief ΔE*ab: Euclidean distance in CIELAB.
double delta_e76(const dvec3& lab1, const dvec3& lab2);

//! \brief Application weights of CIE94.
enum class Cie94Application { GraphicArts, Textiles };
//! \brief ΔE*94 with lab1 as the reference (the formula is not symmetric).
double delta_e94(const dvec3& lab1, const dvec3& lab2,
                 Cie94Application app = Cie94Application::GraphicArts);

//! \brief Every intermediate value of CIEDE2000, named as in Sharma, Wu & Dalal (2005),
//! "The CIEDE2000 color-difference formula: implementation notes, supplementary test data,
//! and mathematical observations", CR&A 30(1). Angles in degrees.
struct Ciede2000Terms {
    double G = 0;
    double a1p = 0, a2p = 0;  // a′
    double C1p = 0, C2p = 0;  // C′
    double h1p = 0, h2p = 0;  // h′ in [0, 360)
    double dLp = 0, dCp = 0, dhp = 0, dHp = 0;
    double Lbar_p = 0, Cbar_p = 0, hbar_p = 0;
    double T = 0, dtheta = 0, RC = 0;
    double SL = 0, SC = 0, SH = 0, RT = 0;
    double dE = 0;
};

//! \brief CIEDE2000 with its intermediate values; kL, kC, kH are the parametric factors.
Ciede2000Terms ciede2000_terms(const dvec3& lab1, const dvec3& lab2, double kL = 1, double kC = 1,
                               double kH = 1);
//! \brief CIEDE2000 colour difference ΔE00.
double delta_e2000(const dvec3& lab1, const dvec3& lab2, double kL = 1, double kC = 1,
                   double kH = 1);

//! \brief ΔE99: Euclidean distance between two CIELAB colours mapped to a DIN99 variant
//! (the Lab stage; see lab_to_din99), with parametric factors kE and kCH.
double delta_e99(const dvec3& lab1, const dvec3& lab2, Din99Variant v = Din99Variant::Din99,
                 double kE = 1, double kCH = 1);

//! \brief The metrics `depict color delta --metric` accepts.
enum class Metric { Cie76, Cie94, Ciede2000, Din99, Din99b, Din99c, Din99d, Din99o };
//! \throw InputError for an unknown name, listing the valid ones.
Metric parse_metric(std::string_view name);
std::string metric_name(Metric m);

//! \brief The parametric factors and weights of every metric (reference conditions by default).
struct DeltaParams {
    double kL = 1, kC = 1, kH = 1;                                 //!< CIEDE2000
    double kE = 1, kCH = 1;                                        //!< DIN99 family
    Cie94Application application = Cie94Application::GraphicArts;  //!< CIE94
};
//! \brief ΔE under metric `m` with its parameters.
double delta_e(Metric m, const dvec3& lab1, const dvec3& lab2, const DeltaParams& p = {});

}  // namespace depict::color
