#pragma once
//! \file Line-drawing simplification by geometric clustering (thesis ch. 7): the drawing's lines
//! are grouped into ε-groups (simplify/cluster.h), then one new line is drawn per group by a
//! strategy (ch. 7.4): the average line, or the group's most significant line. Clustering
//! happens within categories (layer, colour, nature), each with its own ε and strategy;
//! level-of-detail series and over-sketching build on it.

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "depict/drawing/drawing.h"
#include "depict/simplify/cluster.h"

namespace depict::simplify {

enum class Strategy {
    Average,  //!< the merged ε-line: a weighted interpolation of the group's lines
    Longest,  //!< the group's most significant line: by nature priority, then length
};
enum class CategoryBy { None, Layer, Color, Nature, List };

//! \brief What makes a cluster's line the most significant (Strategy::Longest).
enum class Significance {
    Nature,    //!< silhouette > crease > border > suggestive > hatching > user, then length
    Length,    //!< the longest
    Priority,  //!< the highest per-stroke priority (SimplifyOptions::priority), then length
};
Significance parse_significance(const std::string& s);

Strategy parse_strategy(const std::string& s);
CategoryBy parse_category_by(const std::string& s);
Attribute parse_attribute(const std::string& s);

//! How much more than the corner angle a merged line may turn (ClusterOptions::max_turn).
constexpr float kKinkMargin = 25.0f;

struct SimplifyOptions {
    float eps = 10.0f;
    Strategy strategy = Strategy::Average;
    CategoryBy category_by = CategoryBy::None;
    Attribute attribute = Attribute::Color;
    float color_range = 50.0f;  //!< ΔE76 counted as a full attribute error
    //! Lines meeting end to end merge when the second turns by at most this (degrees,
    //! ClusterOptions::junction_turn).
    float junction_turn = 20.0f;
    //! Lines overlapping end to end merge when they run within this many degrees of each other
    //! at the ends of their overlap (ClusterOptions::overlap_turn).
    float overlap_turn = 60.0f;
    //! Input lines are cut where they turn by more than this over 1.2 ε of arc (degrees,
    //! corners() in epsilon_line.h), so an outline's sides cluster apart; 180 keeps every
    //! corner, as the thesis.
    float corner_angle = 85.0f;
    //! A line may cross itself where its branches meet at more than this (degrees,
    //! ClusterOptions::crossing_angle): a loop drawn in pieces becomes one looping line; 90
    //! takes every return within ε as a fold, as the thesis.
    float crossing_angle = 35.0f;
    //! After the merges, an open line within ε of a longer one over its whole length, running
    //! within this many degrees of it, joins its cluster (ClusterOptions::cover_angle): an
    //! over-drawn copy left unmerged. 0: never, as the thesis.
    float cover_angle = 35.0f;
    AttributeDistance custom;      //!< Attribute::Custom
    bool width_from_hull = false;  //!< each new line as wide as its group's mean hull thickness
    int smooth = 0;                //!< Laplacian smoothing passes on the new lines
    std::map<std::string, float> eps_for;          //!< per category
    std::map<std::string, Strategy> strategy_for;  //!< per category
    Significance significance = Significance::Nature;
    std::map<int, float> priority;             //!< stroke id → priority (Significance::Priority)
    std::map<int, std::string> category_list;  //!< stroke id → category (CategoryBy::List)
};

struct SimplifyResult {
    drawing::Drawing drawing;         //!< one stroke per cluster (cluster = its index)
    std::vector<int> stroke_cluster;  //!< per input stroke: its cluster (its longest piece's)
    std::vector<std::vector<int>> cluster_strokes;  //!< per cluster: input stroke indices
    std::size_t eps_lines = 0, merges = 0, pairs_tested = 0;
    double length_in = 0.0, length_out = 0.0;
    //! The output strokes' user lists (by their id, the cluster index): each line's category
    //! under CategoryBy::List and the highest priority among its input strokes, so the lines
    //! keep both when simplified again (simplify_levels).
    std::map<int, std::string> category_list;
    std::map<int, float> priority;
};

//! \brief The category of a stroke under `by` ("" for CategoryBy::None; for List, the
//! stroke id's entry in `list`, "" when it has none).
std::string category_of(const drawing::Stroke& s, CategoryBy by,
                        const std::map<int, std::string>& list = {});

//! \brief Most ε-line samples a simplification makes (the strokes' total length over 0.3·ε):
//! about 5 s of work on one core. More is an InputError before any work.
constexpr std::size_t kMaxEpsSamples = 1'000'000;

//! \brief Simplify `d` at the scale ε. \throw InputError for an empty drawing, ε ≤ 0, ε
//! larger than the drawing's diagonal, or more than kMaxEpsSamples ε-line samples.
SimplifyResult simplify(const drawing::Drawing& d, const SimplifyOptions& o);

//! \brief Called after each level of simplify_levels with the level's index, its input and
//! its result.
using LevelDone = std::function<void(std::size_t level, const drawing::Drawing& input,
                                     const SimplifyResult& result)>;

//! \brief A level-of-detail series (ch. 7.4, Fig. 7.11): level i simplifies level i − 1's
//! lines at scale `eps[i]` (increasing). Every new line carries its layer, nature and colour,
//! and its user list and priority (SimplifyResult::category_list, priority), so categories
//! hold at every level. \throw InputError as simplify(), or when the scales do not increase.
std::vector<SimplifyResult> simplify_levels(const drawing::Drawing& d,
                                            const std::vector<float>& eps, const SimplifyOptions& o,
                                            const LevelDone& done = {});

//! \brief The previous level's work reused: `previous` (a simplification of `input`, at a
//! scale below o.eps) simplified again at o.eps, as a level-of-detail series goes from one
//! level to the next, its clusters given in `input`'s strokes (stroke_cluster and
//! cluster_strokes composed through the previous level). An approximation of simplify(input,
//! o): lines merged at the smaller scale stay merged, and the new lines are fitted to the
//! previous ones rather than to the strokes; tens of lines are clustered instead of hundreds
//! of strokes, so it is a live preview while the exact result is computed (the studio's
//! canvas). \throw InputError as simplify(), or when `previous` does not describe `input`.
SimplifyResult coarsen(const drawing::Drawing& input, const SimplifyResult& previous,
                       const SimplifyOptions& o);

//! \brief Over-sketching (ch. 7.4, Fig. 7.12): the strokes of `sketch` are clustered with the
//! lines of `base`, edges only between the two sets, the sketch weighted `sketch_weight` times.
SimplifyResult oversketch(const drawing::Drawing& base, const drawing::Drawing& sketch,
                          const SimplifyOptions& o, float sketch_weight = 2.0f);

//! \brief The input drawing with each stroke coloured by its cluster (Fig. 7.1 left).
drawing::Drawing color_by_cluster(const drawing::Drawing& d,
                                  const std::vector<int>& stroke_cluster);

//! \brief What a simplification did, as `depict simplify --report` and the studio's canvas
//! write it: ε, line counts, merges, lengths, and per output line the ids of its input strokes.
//! With `ground_truth`, when every input stroke has a cluster id (.scap), also how close the
//! clusters come to the artist's: adjusted_rand_index and purity.
nlohmann::json summary_json(const drawing::Drawing& input, const SimplifyResult& r, float eps,
                            bool ground_truth = false);

//! \brief Adjusted Rand index of two labellings of the same items (Hubert & Arabie 1985).
double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b);
//! \brief Purity of `predicted` against `truth`: the share of items in their cluster's
//! majority true class.
double purity(const std::vector<int>& predicted, const std::vector<int>& truth);

}  // namespace depict::simplify
