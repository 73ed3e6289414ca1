#pragma once
//! \file Separable filters (box, gaussian) and resampling, on all four channels, with the
//! image edges extended (clamp-to-edge).

#include "depict/image/image.h"

namespace depict::image {

//! \brief Box blur over a (2r+1)×(2r+1) window; radius 0 returns a copy.
Image box_blur(const Image& img, int radius);
//! \brief Gaussian blur with standard deviation sigma (pixels), kernel cut at 3σ.
Image gaussian_blur(const Image& img, float sigma);

//! \brief Largest width or height resize() produces.
constexpr int kMaxResize = 32768;

enum class ResampleFilter { Nearest, Box, Triangle, Lanczos3 };
//! \brief Resize to width×height. The kernel widens with the scale when shrinking, so
//! down-sampling averages instead of aliasing. \throw InputError for a non-positive size.
Image resize(const Image& img, int width, int height,
             ResampleFilter filter = ResampleFilter::Triangle);

}  // namespace depict::image
