#pragma once
//! \file "Does it look the same?" — statistics of a stroke pattern and their distances between a
//! reference and a synthesised result: element density, nearest-neighbour distances,
//! orientation, length and thickness distributions (two-sample Kolmogorov–Smirnov distances,
//! in [0, 1]), colour alternation (the share of neighbour links joining elements of different
//! colours), and for 1D patterns the trend of each attribute along the path (Spearman's rank
//! correlation with the position).

#include <nlohmann/json.hpp>
#include <vector>

#include "depict/synth/analysis.h"
#include "depict/synth/synthesis.h"

namespace depict::synth {

struct PatternStatistics {
    std::size_t elements = 0;
    double density = 0;  //!< elements per unit area (2D) or length (1D)
    std::vector<double> nearest, angle, length, thickness;
    double alternation = 0;
    double trend_angle = 0, trend_length = 0, trend_thickness = 0;  //!< 1D only
};

//! \brief Two-sample Kolmogorov–Smirnov statistic: the largest gap between the empirical
//! distribution functions (0 for empty input), values equal to 1/1000 of their mean magnitude
//! counted as equal.
double ks_distance(std::vector<double> a, std::vector<double> b);
//! \brief Spearman's rank correlation (ties averaged), 0 for fewer than 3 values.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

PatternStatistics reference_statistics(const Analysis& a, double sigma_col = 0.15);
//! \brief Statistics of a result, its elements refitted to its strokes. Angles are measured
//! against the same axis as the reference's (`reference_mean_angle`), in [−π/2, π/2).
PatternStatistics result_statistics(const Analysis& ref, const Synthesis& s,
                                    double sigma_col = 0.15);

//! \brief The report: both statistics and their distances.
nlohmann::json compare_statistics(const PatternStatistics& ref, const PatternStatistics& out,
                                  int dimension);

//! \brief What an analysis found (`depict analyze --json`): per element its strokes, centre,
//! angle, length and thickness; the mean length and spacing, the area, the colour alternation.
nlohmann::json analysis_report(const Analysis& a);

}  // namespace depict::synth
