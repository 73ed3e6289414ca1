#pragma once
//! \file The Drawing model: an ordered list of strokes on a canvas (SVG user units, y down).
//! A Stroke is a polyline with per-sample position, width, pressure and colour, and
//! stroke-level id, category (layer), nature and closed flag. Order is drawing order.

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace depict::drawing {

enum class Nature { Silhouette, Crease, Border, Suggestive, Hatching, User };
std::string nature_name(Nature n);

//! \brief A colour per id (cluster, stroke), distinct for neighbouring ids: the golden angle
//! around the LCh wheel at L 55, C 60. Linear RGB, opaque; negative ids get id 0's.
glm::vec4 id_color(int id);

struct Sample {
    glm::vec2 position{0.0f};
    float width = 1.0f;                       //!< stroke width at this sample, canvas units
    float pressure = 0.0f;                    //!< 0 where not recorded
    glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};  //!< linear RGB, straight alpha
};

struct Bounds2 {
    glm::vec2 min{0.0f}, max{0.0f};
    bool empty = true;
    void add(glm::vec2 p);
};

struct Stroke {
    std::vector<Sample> samples;
    int id = 0;
    std::string category;  //!< layer name ("" for none)
    Nature nature = Nature::User;
    bool closed = false;
    int cluster = -1;  //!< ground-truth cluster id (.scap), −1 when unknown

    //! \brief Length of the polyline (closing segment included when closed).
    float arc_length() const;
    //! \brief Bounding box of the samples (empty when there are none).
    Bounds2 bounds() const;
    //! \brief The sample positions (for geom/ functions), the first repeated at the end when
    //! closed.
    std::vector<glm::vec2> polyline() const;
};

//! \brief Provenance of a stroke split (the .scap trailer "#S [b, e) --> #R": samples [b, e)
//! of stroke S became stroke R).
struct StrokeSplit {
    int source = 0, begin = 0, end = 0, result = 0;
};

struct Drawing {
    float width = 0.0f, height = 0.0f;  //!< canvas size
    std::vector<Stroke> strokes;
    std::vector<StrokeSplit> splits;

    std::size_t sample_count() const;
    //! \brief Bounding box of every sample (empty when there are none).
    Bounds2 bounds() const;
};

}  // namespace depict::drawing
