#pragma once
//! \file The clustering stage of line-drawing simplification (thesis ch. 7.2–7.3): pairs of
//! ε-lines that form an ε-group are merged greedily, least error first, by edge collapse on
//! the graph of ε-groups, keeping every merge as a history tree.

#include <functional>
#include <optional>
#include <vector>

#include "depict/simplify/epsilon_line.h"

namespace depict::simplify {

enum class Attribute { None, Color, Width, Custom };

//! \brief A per-point attribute distance in [0, 1] between two lines' samples (CIELAB colour,
//! width): the plug for Attribute::Custom.
using AttributeDistance = std::function<float(const glm::vec3& lab_a, float width_a,
                                              const glm::vec3& lab_b, float width_b)>;

struct ClusterOptions {
    float eps = 10.0f;
    Attribute attribute = Attribute::Color;
    //! ΔE76 (CIELAB) at which two colours count as completely different (e_a = 1).
    float color_range = 50.0f;
    //! Attribute::Custom: the distance to use (values are clamped to [0, 1]).
    AttributeDistance custom;
    //! Lines that meet end to end (their zone one point of each, Fig. 7.4b) merge only when
    //! the second turns from the first by at most this much (degrees): good continuation, as
    //! the thesis favours it. 180 takes every such path, as the thesis' definition alone.
    float junction_turn = 20.0f;
    //! Lines that overlap end to end (one goes on before the zone, the other after it) merge
    //! only when, at each end of the zone, the line that starts or ends there runs within this
    //! many degrees of the other (their tangents over 1.2 ε): a stroke that continues another
    //! does, two sides meeting at a corner do not. 180 takes every such path, as the thesis.
    float overlap_turn = 180.0f;
    //! A merge whose new line turns by more than this (degrees, between chords of 1.2 ε:
    //! corners() in epsilon_line.h) is refused, so the blend makes no kink. The simplification
    //! sets it kKinkMargin above the corner angle its input lines were cut at. 180: any turn,
    //! as the thesis.
    float max_turn = 180.0f;
    //! A line may cross itself where its branches meet at more than this (degrees, crosses()
    //! in epsilon_line.h): the merged line of a loop drawn in pieces is not refused as a fold
    //! there, a transversal crossing of the lines inside a line is not an overlap, and the
    //! branch crossing a sample's normal does not widen its hull. 90: every return within ε
    //! is a fold, as the thesis.
    float crossing_angle = 90.0f;
    //! After the merges, an open line that lies within ε of a longer line over its whole
    //! length, every sample's direction within this many degrees of the nearest sample's of
    //! the longer one, joins that line's cluster (the longer line unchanged): an over-drawn
    //! copy the ε-group rules could not merge is not left as a line of its own. 0: never, as
    //! the thesis.
    float cover_angle = 0.0f;
    //! The new lines of the ε-groups waiting in the queue are kept up to this many bytes; the
    //! others are made again when collapsed (the same lines: the result does not depend on
    //! it), so that many overlapping lines need memory for their errors only.
    std::size_t kept_bytes = std::size_t{256} << 20;
    //! Over-sketching: edges only between ε-lines of different sets (ch. 7.4, Fig. 7.12).
    bool between_sets_only = false;
};

//! \brief Merge two ε-lines when they form an ε-group (ch. 7.2.1): their overlapping zone (the
//! portions closer than ε, distances taken over the four hull-point pairs) must be a path —
//! an extremity of one of them at each end, one of the five configurations of Fig. 7.4 — the
//! new line (the parts outside the path, an interpolation inside) must not fold, and its error
//! E = 1 − (1 − Es)(1 − Ea) must be < 1. Returns the new ε-line with its hull (ch. 7.2.2) and
//! sets `error`; nullopt when the pair is not an ε-group.
std::optional<EpsLine> merge_pair(const EpsLine& a, const EpsLine& b, const ClusterOptions& o,
                                  float* error = nullptr);

struct Clustering {
    std::vector<EpsLine> nodes;  //!< inputs first, then every merge (history: left/right)
    std::vector<int> roots;      //!< the clusters: nodes never merged further, in order
    std::size_t merges = 0, pairs_tested = 0;
};

//! \brief Greedy edge collapse until no pair is an ε-group (ch. 7.3.2–7.3.3). Deterministic:
//! ties are broken by node index.
Clustering cluster(std::vector<EpsLine> inputs, const ClusterOptions& o);

}  // namespace depict::simplify
