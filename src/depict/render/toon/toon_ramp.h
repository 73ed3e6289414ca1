#pragma once
//! \file 1D toon textures for classic toon shading: colour as a function of tone t = n·l.
//! A ramp is an N×1 image; x = 0 is the darkest tone (n·l ≤ 0), x = N−1 the lit side.

#include <string>
#include <vector>

#include "depict/image/image.h"
#include "depict/scene/style.h"

namespace depict::render {

//! \brief A banded ramp: colours[i] covers the tones between thresholds[i−1] and thresholds[i]
//! (thresholds strictly increasing in (0, 1), one fewer than colours). `smooth` is the width in
//! tone of the blend across each threshold (0: hard steps, the classic cel look).
//! \throw InputError if the counts or ranges are wrong.
image::Image make_banded_ramp(const std::vector<glm::vec4>& colors,
                              const std::vector<float>& thresholds, float smooth = 0.0f,
                              int resolution = 256);

//! \brief Equally spaced thresholds for n bands: 1/n, 2/n, …
std::vector<float> equal_thresholds(int bands);

//! \brief A banded ramp from the "ramp" (colours), "thresholds" and "smooth" keys of a style
//! object. \throw InputError naming the JSON path of a bad value.
image::Image ramp_from_style(const scene::StyleReader& r, int resolution = 256);

//! \brief A ramp from an image file: its top row, resampled to `resolution` texels.
image::Image ramp_from_image(const image::Image& img, int resolution = 256);

}  // namespace depict::render
