#include "depict/image/image.h"

#include <algorithm>

#include "depict/core/check.h"

namespace depict::image {

Image::Image(int width, int height, glm::vec4 fill) : width_(width), height_(height) {
    DEPICT_CHECK(width >= 0 && height >= 0);
    pixels_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

const glm::vec4& Image::clamped(int x, int y) const {
    return at(std::clamp(x, 0, width_ - 1), std::clamp(y, 0, height_ - 1));
}

}  // namespace depict::image
